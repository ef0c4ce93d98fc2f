/// \file MetricInterpolation.h
/// \brief Log-Euclidean interpolation of metric tensors.
///
/// With normalised weights w_i = weights_i / sum_j weights_j:
///   M = exp( sum_i w_i log(M_i) ).
/// This is the mean that commutes with inversion and scaling, keeps determinants
/// geometric (det M = prod det(M_i)^w_i) and never swells the unit ball the way the
/// linear mean of tensors does.
#pragma once

#include "metric/Metric.h"

namespace metricalign
{

/// Log-Euclidean weighted mean of `count` SPD metrics. Weights need not sum to 1 (they are
/// normalised). `weights == nullptr` means equal weights; so does a weight sum that is not
/// a positive finite number. Returns the identity metric when count < 1. If all inputs are
/// bit-identical the first is returned unchanged (no round-off from log/exp).
Metric interpolateLogEuclidean(const Metric* metrics, const double* weights, int count);

/// Same mean from already computed logarithms logOf(M_i) (the fast path for background
/// meshes that cache logs): returns exp of the weighted mean of `logMetrics`.
Metric interpolateLogs(const Metric* logMetrics, const double* weights, int count);

/// Weighted arithmetic mean of the log tensors (no exponential): the log of the
/// log-Euclidean mean. Same weight rules as above; zero tensor when count < 1.
Metric weightedLogMean(const Metric* logMetrics, const double* weights, int count);

} // namespace metricalign
