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

} // namespace metricalign
