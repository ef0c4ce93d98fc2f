/// \file TetQuality.h
/// \brief Shape measures of one tetrahedron in a constant metric: mean ratio and orthogonality.
///
/// Mean ratio (UGAWG), with M the cell's vertex metric of largest determinant:
///   Q = (V_M / V_eq)^(2/3) / ( (1/6) sum_e v_e^T M v_e ),
///   V_M = V sqrt(det M), V_eq = 1 / (6 sqrt 2) (volume of the regular unit tet),
/// so Q = 1 for a regular unit tet in metric space, Q in (0, 1]. Inverted or flat tets
/// (V <= 0) get Q = 0 (callers count them separately).
///
/// Orthogonality deviation, in the metric space of M: at each vertex the largest |angle - 90 deg|
/// among the 3 angles between its 3 edges; the tet's value is the smallest over its 4 vertices
/// (0 for a right-corner tet, 30 for a regular tet). Since |angle - 90| = asin|cos angle|, it is
///   asin( min_vertices max_pairs |cos| ), with cos from the 6 squared metric edge lengths L by
///   polarisation: at vertex i, edges ij, ik: cos = (L_ij + L_ik - L_jk) / (2 sqrt(L_ij L_ik)).
///
/// Edge order everywhere: kTetEdgeVertices (01, 02, 03, 12, 13, 23).
#pragma once

#include "metric/Metric.h"

#include <array>

namespace metricalign
{

/// Volume of the regular tet with unit edges, 1 / (6 sqrt 2).
constexpr double kRegularUnitTetVolume = 0.11785113019775792;

/// Edge vectors p_j - p_i in kTetEdgeVertices order.
std::array<Vec3, 6> tetEdgeVectors(const std::array<Vec3, 4>& p);

/// Squared lengths v^T M v of the 6 edge vectors.
std::array<double, 6> edgeLengthsSquared(const Metric& m, const std::array<Vec3, 6>& edges);

/// Mean ratio from the signed Euclidean volume, sqrt(det M) and the squared metric edge lengths.
double meanRatio(double volume, double sqrtDetM, const std::array<double, 6>& lengthsSquared);

/// Mean ratio of tet p in the constant metric m.
double meanRatio(const std::array<Vec3, 4>& p, const Metric& m);

/// Orthogonality deviation (degrees) from the 6 squared edge lengths in one metric.
/// NaN for a tet with a zero-length edge.
double orthogonalityDeviationDeg(const std::array<double, 6>& lengthsSquared);

/// Orthogonality deviation (degrees) of tet p in the constant metric m.
double orthogonalityDeviationDeg(const std::array<Vec3, 4>& p, const Metric& m);

} // namespace metricalign
