/// \file MetricIntersection.h
/// \brief Metric intersection by simultaneous reduction (Alauzet).
///
/// With N = A^-1 B and P the matrix of its eigenvectors p_i,
///   lambda_i = max(p_i^T A p_i, p_i^T B p_i),   A ∩ B = P^-T diag(lambda) P^-1.
/// The unit ball of A ∩ B is the largest ellipsoid (in this family) contained in both unit
/// balls: v^T (A ∩ B) v >= max(v^T A v, v^T B v) for every v, with equality along the p_i.
///
/// Computed through the symmetric form C = A^(-1/2) B A^(-1/2) = Q diag(mu) Q^T, so that
/// P = A^(-1/2) Q and A ∩ B = A^(1/2) Q diag(max(1, mu)) Q^T A^(1/2): a symmetric
/// eigenproblem, robust when A ≈ B (C ≈ I) and exact in exact arithmetic when A is isotropic.
/// Inputs must be SPD.
#pragma once

#include "metric/Metric.h"

namespace metricalign
{

/// A ∩ B: the metric whose unit ball is the largest ellipsoid inside both unit balls.
/// Symmetric in its arguments (up to round-off); the less anisotropic input is used as
/// the reduction frame A for accuracy.
Metric intersect(const Metric& a, const Metric& b);

/// max over v != 0 of (v^T B v) / (v^T A v), the largest eigenvalue of A^-1 B, given the
/// decomposition of A. A value <= 1 means B's unit ball contains A's (A ∩ B = A).
double maxLengthRatioSquared(const MetricEigen& aEigen, const Metric& b);

} // namespace metricalign
