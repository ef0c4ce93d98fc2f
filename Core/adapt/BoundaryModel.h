/// \file BoundaryModel.h
/// \brief The input boundary (geometry kept for projection), its patches, ridges and corners.
///
/// Boundary faces are faces of one tet (domain boundary) and faces between two regions
/// (interfaces). Ridges: boundary edges whose two faces' normals differ by more than the
/// feature angle, edges between faces of different tags, and edges with other than two
/// boundary faces (non-manifold edges, interface junctions). Corners: vertices with a number
/// of ridge edges other than 0 or 2, where two ridge edges are not collinear (any turn beyond
/// round-off), and boundary vertices whose tets form several fans (non-manifold vertices). Tags:
/// the input boundary-face tags when given, else the connected components of the boundary separated
/// by ridges. Projection returns the nearest point of the input surface of one tag, or of the input
/// ridge polylines, through bounding-box trees of the primitives.
#pragma once

#include "adapt/MutableTetMesh.h"
#include "mesh/BoxTree.h"

#include <cstdint>
#include <unordered_set>
#include <vector>

namespace metricalign
{

/// Sine of the smallest turn of an input ridge polyline kept as a corner (beyond round-off).
constexpr double kRidgeTurnTolerance = 1e-6;

/// Key of an undirected edge.
inline std::uint64_t edgeKey(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

class BoundaryModel
{
public:
  /// Classifies the boundary of `mesh` (sets mesh.faceTag and mesh.kind). `faces`/`tags`
  /// (optional) are input tags of boundary faces by vertex ids.
  void build(MutableTetMesh& mesh, double featureAngleDeg,
    const std::vector<std::array<int, 3>>* faces, const std::vector<int>* tags);

  /// Nearest point of the input surface carrying `tag`.
  Vec3 projectToSurface(const Vec3& p, int tag) const;
  /// Nearest point of the input ridges.
  Vec3 projectToRidge(const Vec3& p) const;

  bool isRidgeEdge(int a, int b) const { return ridgeEdges.count(edgeKey(a, b)) > 0; }
  void addRidgeEdge(int a, int b) { ridgeEdges.insert(edgeKey(a, b)); }
  void removeRidgeEdge(int a, int b) { ridgeEdges.erase(edgeKey(a, b)); }

  /// Edges of more than two domain-boundary faces (e.g. two cubes sharing an edge): their tets
  /// form several fans, which the adjacency walks do not join. Their vertices are frozen
  /// (corners); splitEdge splits all fans at once on the edge line and keeps this set.
  bool isNonManifoldEdge(int a, int b) const { return nonManifoldEdges.count(edgeKey(a, b)) > 0; }
  void addNonManifoldEdge(int a, int b) { nonManifoldEdges.insert(edgeKey(a, b)); }
  void removeNonManifoldEdge(int a, int b) { nonManifoldEdges.erase(edgeKey(a, b)); }

  /// Follows MutableTetMesh::renumber: vertex v becomes newVertexId[v].
  void renumberVertices(const std::vector<int>& newVertexId);

  std::size_t ridgeEdgeCount() const { return ridgeEdges.size(); }
  std::size_t cornerCount() const { return corners.size(); }
  const std::vector<int>& cornerVertices() const { return corners; }
  /// Input boundary triangles and their tags (the geometry).
  const std::vector<std::array<Vec3, 3>>& triangles() const { return tris; }
  /// Diagonal of the boundary's bounding box.
  double diagonal() const { return (hi - lo).norm(); }

private:
  std::vector<std::array<Vec3, 3>> tris;
  std::vector<int> triTag;
  std::vector<std::array<Vec3, 2>> segs;
  std::unordered_set<std::uint64_t> ridgeEdges;
  std::unordered_set<std::uint64_t> nonManifoldEdges;
  std::vector<int> corners;

  // Search trees: one per tag over its triangles (patchTriangles[k] maps tree items to
  // triangle ids), one over the ridge segments. Polar-1's layer packs hundreds of thin
  // triangles into a cell of a uniform grid sized for the mean density.
  Vec3 lo{ 0, 0, 0 };
  Vec3 hi{ 0, 0, 0 };
  std::vector<int> patchTags; ///< sorted
  std::vector<std::vector<int>> patchTriangles;
  std::vector<BoxTree> patchTrees;
  BoxTree ridgeTree;
  void buildSearchTrees();
  /// Index of `tag` in patchTags, patchTags.size() if absent.
  std::size_t patchIndex(int tag) const;
};

/// Closest point to p on triangle (a, b, c).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
/// Closest point to p on segment (a, b).
Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b);

} // namespace metricalign
