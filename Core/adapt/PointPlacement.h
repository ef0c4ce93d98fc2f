/// \file PointPlacement.h
/// \brief Candidate points of the three placement strategies.
///
/// With M = R diag(lambda) R^T, L = M^(1/2) maps physical to metric space. For a front face
/// (x0, x1, x2) with centroid g, n' is the unit normal of (L x0, L x1, L x2) pointing to the
/// unmeshed side and H = sqrt(2/3) the height of the regular unit tet:
///  - Standard:  p = g + H L^(-1) n'  (the ideal point of the face in metric space);
///  - Aligned:   p = g + d h_k s_k e_k with e_k the principal direction (columns of R, size
///               h_k) nearest n' (largest |n' . e_k|), s_k = sign(n' . e_k), and
///               d = H / |n' . e_k| capped at 1 (same height above the face when it fits);
///  - Orthogonal: from a front vertex x, the six points x +- s h_k e_k (s the lattice spacing
///               in metric units), i.e. unit steps along the principal directions.
///  - Principal direction near a given one (for walking integral curves of the principal
///    directions): d = the unit eigenvector e_k with the largest |e_k . v| (sign of v), or, when
///    lambda_k is tied with a neighbour (ratio <= tieRatio), v projected on that eigenspace, so
///    that a direction inside a tied plane is carried along instead of being re-chosen at
///    random; its size is h = (d^T M d)^(-1/2).
#pragma once

#include "metric/Metric.h"

#include <array>

namespace metricalign
{

/// Ideal height of the regular unit tet over a face, sqrt(2/3).
constexpr double kUnitTetHeight = 0.816496580927726;

/// Standard (aligned = false) or metric-aligned (aligned = true) point of face f; `inside` is
/// any point on the unmeshed side. False for a degenerate face.
bool facePlacement(const std::array<Vec3, 3>& f, const Vec3& inside, const Metric& m, bool aligned, Vec3& out);

/// The six orthogonal points around x (order: +e0, -e0, +e1, -e1, +e2, -e2).
std::array<Vec3, 6> orthogonalPlacement(const Vec3& x, const Metric& m, double spacing);

/// Unit principal direction of m nearest v (see the file comment); `size` receives its h.
Vec3 principalDirectionNear(const Metric& m, const Vec3& v, double tieRatio, double& size);

} // namespace metricalign
