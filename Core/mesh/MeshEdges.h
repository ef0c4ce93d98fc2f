/// \file MeshEdges.h
/// \brief Unique edges of a tetrahedral mesh and the tet -> edge incidence.
///
/// Edges are stored as sorted pairs (a < b) in lexicographic order of (a, b), so the numbering
/// depends only on the connectivity. For every tet, `tetEdges` holds its 6 edge ids in the local
/// order (01, 02, 03, 12, 13, 23) of `kTetEdgeVertices`.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace metricalign
{

/// Local vertex pairs of the 6 edges of a tet, in the order used by `MeshEdges::tetEdges`.
constexpr std::array<std::array<int, 2>, 6> kTetEdgeVertices{ { { { 0, 1 } }, { { 0, 2 } },
  { { 0, 3 } }, { { 1, 2 } }, { { 1, 3 } }, { { 2, 3 } } } };

/// \brief Unique edges (sorted pairs, lexicographic order) and, per tet, its 6 edge ids.
struct MeshEdges
{
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 6>> tetEdges;
};

/// Extracts the unique edges in O(numTets) through a per-vertex adjacency (no global sort).
/// Throws std::invalid_argument on a vertex index outside [0, numPoints).
/// A tet with a repeated vertex yields a degenerate edge (a, a); it is kept so ids stay valid.
MeshEdges extractEdges(const std::array<int, 4>* tets, std::size_t numTets, std::size_t numPoints);

/// Convenience overload.
inline MeshEdges extractEdges(const std::vector<std::array<int, 4>>& tets, std::size_t numPoints)
{
  return extractEdges(tets.data(), tets.size(), numPoints);
}

} // namespace metricalign
