/// \file MutableTetMesh.h
/// \brief Working tetrahedral mesh of the adapter: tets with face adjacency, face tags,
/// regions, per-vertex metric and classification, and one local-replacement primitive.
///
/// Conventions: local face i of a tet is the face opposite its local vertex i; replacing
/// vertex i by a point p gives the tet that p forms with that face, positive iff p lies on
/// the same side as vertex i. neighbours[t][i] is the tet across face i (-1 on the domain
/// boundary). faceTag[t][i] >= 0 marks a boundary or region-interface face (both sides of an
/// interface carry the tag), -1 an ordinary interior face. A dead tet has tets[t][0] == -1
/// and its slot is reused (LIFO, so results are deterministic).
#pragma once

#include "metric/Metric.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace metricalign
{

/// Vertex classification, ordered by how constrained the vertex is.
enum class VertexKind : std::uint8_t
{
  Interior = 0,
  Surface = 1, ///< on a boundary patch (or region interface), free to slide on it
  Ridge = 2,   ///< on a ridge polyline
  Corner = 3   ///< fixed
};

/// \brief A new tet for MutableTetMesh::replace, with its region.
struct NewTet
{
  std::array<int, 4> v;
  int region;
};

class MutableTetMesh
{
public:
  std::vector<Vec3> points;
  std::vector<Metric> metrics;
  std::vector<double> sqrtDet; ///< sqrt(det M) per vertex (the mean-ratio M_max choice)
  std::vector<VertexKind> kind;
  std::vector<int> vertexTet; ///< one incident live tet, -1 for a removed vertex
  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 4>> neighbours;
  std::vector<std::array<int, 4>> faceTag;
  std::vector<int> region;
  /// Cached mean ratio per tet slot (< 0: unknown). New tets start unknown; whoever moves a
  /// vertex must reset the cache of its ball.
  std::vector<double> qualityCache;
  /// Change clock per vertex: the value of `changeClock` when a tet containing the vertex was
  /// last created or removed, or a vertex of its ball last moved (see touchBall). An operator
  /// whose outcome depends only on the balls of some vertices can skip them when none changed
  /// since its last attempt (work queues of the optimisation).
  std::vector<std::uint64_t> vertexChange;
  std::uint64_t changeClock = 1;
  bool changedSince(int v, std::uint64_t since) const { return vertexChange[v] > since; }
  /// True when the ball of a vertex of tet t changed after `since` (always for 0: every
  /// vertex starts at clock 1).
  bool tetVerticesChangedSince(int t, std::uint64_t since) const
  {
    for (int v : tets[t])
    {
      if (changedSince(v, since))
      {
        return true;
      }
    }
    return false;
  }
  /// Change clock per tet slot: when it was created or one of its vertices last moved.
  std::vector<std::uint64_t> tetChange;
  bool tetChangedSince(int t, std::uint64_t since) const { return tetChange[t] > since; }
  /// Marks the given tets (the ball of a moved vertex) and their vertices as changed now.
  void touchTets(const std::vector<int>& tetIds);

  /// Builds adjacency from positive, conforming tets. Faces shared by 3+ tets (not a
  /// manifold mesh) make it return false.
  bool build(const std::vector<Vec3>& pts, const std::vector<std::array<int, 4>>& tetsIn,
    const std::vector<int>* tetRegion);

  int addVertex(const Vec3& p, const Metric& m, VertexKind k);
  void setMetric(int v, const Metric& m);
  /// Removes the last vertex (only valid when no tet uses it: a refused insertion).
  void popVertex();
  bool alive(int t) const { return tets[t][0] >= 0; }
  std::size_t liveTetCount() const { return tets.size() - freeTets.size(); }

  /// Tets containing vertex v (ball), by walking face adjacency from vertexTet[v].
  void ball(int v, std::vector<int>& out);
  /// Tets containing edge (a, b).
  void shell(int a, int b, std::vector<int>& out);
  /// Same, walking only around the edge from tet `start` (which must contain it).
  void shellFrom(int start, int a, int b, std::vector<int>& out);
  /// All unique edges (a < b), sorted.
  void edges(std::vector<std::array<int, 2>>& out) const;
  /// Distinct vertices adjacent to v (sorted), from its already computed ball.
  void neighboursFromBall(int v, const std::vector<int>& ballOfV, std::vector<int>& out) const;
  /// Distinct vertices adjacent to v (sorted).
  void vertexNeighbours(int v, std::vector<int>& out);

  /// Local index of vertex v in tet t, or -1.
  int localIndex(int t, int v) const
  {
    const auto& tt = tets[t];
    return tt[0] == v ? 0 : tt[1] == v ? 1 : tt[2] == v ? 2 : tt[3] == v ? 3 : -1;
  }
  bool isBoundaryFace(int t, int i) const { return faceTag[t][i] >= 0; }

  /// Replaces the tets `removed` by `added`. Faces of the new tets are matched to the outer
  /// faces of the removed set and to each other. A new face that matches nothing, or that
  /// separates two regions, must lie on an old tagged face: `tagOf(face)` returns its tag
  /// (or < 0 to refuse). Returns false (mesh untouched) if the new tets do not close up
  /// exactly against the outer faces. Orientation is NOT checked here: callers check first.
  /// `splitsBoundary`: outer faces on the domain boundary may be left uncovered (an edge or
  /// face split replaces them by smaller unmatched new faces).
  template <class TagFn>
  bool replace(const std::vector<int>& removed, const std::vector<NewTet>& added, TagFn tagOf,
    bool splitsBoundary = false);
  bool replace(const std::vector<int>& removed, const std::vector<NewTet>& added)
  {
    return replace(removed, added, [](const std::array<int, 3>&) { return -1; });
  }

  /// Renumbers the mesh: live vertex v becomes newVertexId[v] (-1 for removed vertices, ids
  /// 0..n-1 for the live ones) and tet tetOrder[i] becomes tet i (tetOrder lists every live tet
  /// once). Removed vertices and tet slots are dropped; change clocks and caches move along.
  void renumber(const std::vector<int>& newVertexId, const std::vector<int>& tetOrder);

  /// Full consistency check (adjacency symmetric and matching, boundary faces tagged,
  /// vertexTet valid). For tests and debugging: O(n). `why` receives the first problem.
  bool checkConsistency(std::string* why) const;

  /// Vertex ids of face i of tet t, sorted ascending (a key).
  std::array<int, 3> faceKey(int t, int i) const;
  /// Vertex centroid of tet t.
  Vec3 centroid(int t) const
  {
    Vec3 g = Vec3::Zero();
    for (int v : tets[t])
    {
      g += 0.25 * points[v];
    }
    return g;
  }
  /// Fresh visit stamp for marker-based traversals.
  unsigned nextStamp();
  std::vector<unsigned> tetStamp;

private:
  std::vector<int> freeTets;
  unsigned stamp = 0;

  struct FaceSide
  {
    std::array<int, 3> key;
    int tet;   ///< index into the new-tet list (>= 0) or ~outer-face index (< 0)
    int local; ///< local face
  };
  std::vector<FaceSide> sides;
  struct OuterFace
  {
    int outsideTet;
    int outsideLocal;
    int tag;
    int region; ///< region of the removed tet that owned the face
  };
  std::vector<OuterFace> outer;
  std::vector<int> slots;

  int allocTet();
  bool matchFaces(
    const std::vector<int>& removed, const std::vector<NewTet>& added, bool splitsBoundary);
  void commit(const std::vector<int>& removed, const std::vector<NewTet>& added,
    const std::vector<int>& pendingTags);
  std::vector<int> pending;
  std::vector<int> scratchBall;
  // Scratch visit marks of neighboursFromBall (const: the marks are not mesh state).
  mutable std::vector<unsigned> vertexMark;
  mutable unsigned vertexMarkStamp = 0;
};

/// Sorted key of three vertex ids.
inline std::array<int, 3> sortedKey(int a, int b, int c)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  if (b > c)
  {
    std::swap(b, c);
  }
  if (a > b)
  {
    std::swap(a, b);
  }
  return { { a, b, c } };
}

template <class TagFn>
bool MutableTetMesh::replace(const std::vector<int>& removed, const std::vector<NewTet>& added,
  TagFn tagOf, bool splitsBoundary)
{
  if (!matchFaces(removed, added, splitsBoundary))
  {
    return false;
  }
  // Faces that need a tag: unmatched new faces and region interfaces between new tets.
  pending.assign(added.size() * 4, -1);
  for (std::size_t s = 0; s < sides.size(); ++s)
  {
    const FaceSide& f = sides[s];
    if (f.tet < 0)
    {
      continue;
    }
    const bool last = s + 1 == sides.size() || sides[s + 1].key != f.key;
    const bool first = s == 0 || sides[s - 1].key != f.key;
    int other = -1;
    if (!last)
    {
      other = sides[s + 1].tet;
    }
    else if (!first)
    {
      other = sides[s - 1].tet;
    }
    const bool unmatched = first && last;
    const bool interface = other >= 0 && added[other].region != added[f.tet].region;
    if (unmatched || interface)
    {
      const int tag = tagOf(f.key);
      if (tag < 0)
      {
        return false;
      }
      pending[static_cast<std::size_t>(f.tet) * 4 + f.local] = tag;
    }
  }
  commit(removed, added, pending);
  return true;
}

} // namespace metricalign
