/// \file TetMesh.h
/// \brief Plain tetrahedral mesh container, orientation convention and face adjacency.
///
/// Orientation: a tet (p0, p1, p2, p3) is positive when
///   V = (p1 - p0) . ((p2 - p0) x (p3 - p0)) / 6 > 0   (same as tetVolume()).
/// Local face i is the face opposite local vertex i; tetFace(t, i) lists its vertices so that
/// the right-hand normal points out of a positive tet:
///   face 0 = (1, 2, 3), face 1 = (0, 3, 2), face 2 = (0, 1, 3), face 3 = (0, 2, 1).
#pragma once

#include "metric/Metric.h"

#include <array>
#include <cstddef>
#include <vector>

namespace metricalign
{

/// \brief Tetrahedral mesh: points and 4 point ids per tet (any orientation is storable;
/// generators and the tetrahedraliser produce positive tets).
struct TetMesh
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
};

/// Local vertex indices of face i (opposite vertex i), outward for a positive tet.
constexpr std::array<std::array<int, 3>, 4> kTetFaceVertices{ { { { 1, 2, 3 } }, { { 0, 3, 2 } },
  { { 0, 1, 3 } }, { { 0, 2, 1 } } } };

/// Global point ids of face i of tet `tet`, outward for a positive tet.
inline std::array<int, 3> tetFace(const std::array<int, 4>& tet, int i)
{
  const auto& f = kTetFaceVertices[static_cast<std::size_t>(i)];
  return { { tet[f[0]], tet[f[1]], tet[f[2]] } };
}

/// Signed volume of tet t of the mesh.
double signedVolume(const TetMesh& mesh, int t);

/// Sum of signed volumes.
double totalVolume(const TetMesh& mesh);

/// Number of tets with signed volume <= 0.
std::size_t countNonPositiveTets(const TetMesh& mesh);

/// \brief What buildFaceAdjacency found besides ordinary interior/boundary faces.
struct FaceAdjacencyStats
{
  std::size_t interiorFaces = 0;    ///< faces shared by exactly 2 tets
  std::size_t boundaryFaces = 0;    ///< faces of exactly 1 tet
  std::size_t nonManifoldFaces = 0; ///< distinct faces shared by 3 or more tets (left unlinked: -1)
  /// Faces shared by 2 tets with the same orientation on both sides (overlapping or
  /// inconsistently oriented tets). They are linked anyway.
  std::size_t misorientedFaces = 0;
  /// (tet, local face) of every face side involved in a non-manifold face.
  std::vector<std::array<int, 2>> nonManifoldSides;
  bool manifold() const { return nonManifoldFaces == 0; }
};

/// neighbours[t][i] = tet across the face opposite local vertex i, or -1 on the boundary.
/// Faces shared by 3+ tets are not linked (all their sides get -1); use the overload with
/// stats to detect them. Cost: O(n) bucket pass on the smallest vertex id plus tiny sorts.
std::vector<std::array<int, 4>> buildFaceAdjacency(const TetMesh& mesh);
std::vector<std::array<int, 4>> buildFaceAdjacency(const TetMesh& mesh, FaceAdjacencyStats& stats);

} // namespace metricalign
