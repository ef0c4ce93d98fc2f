#include "adapt/EdgeCollapse.h"

#include "adapt/EdgeSplit.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
/// Vertices joined to v by an edge of a tagged face of its ball.
void boundaryNeighbours(MutableTetMesh& mesh, const std::vector<int>& ballOfV, int v, std::vector<int>& out)
{
  out.clear();
  for (int t : ballOfV)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.faceTag[t][i] < 0 || mesh.tets[t][i] == v)
      {
        continue;
      }
      for (int j = 0; j < 4; ++j)
      {
        if (j != i && mesh.tets[t][j] != v)
        {
          out.push_back(mesh.tets[t][j]);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

/// Whether vertex w's tets after the collapse of a (w's ball without a's tets, which include
/// the shell, plus the `added` tets that contain w) stay one fan, connected through faces that
/// contain w.
bool keepsOneFan(MutableTetMesh& mesh, int w, int a, const std::vector<NewTet>& added)
{
  std::vector<int> ballW;
  mesh.ball(w, ballW);
  std::vector<std::array<int, 4>> fan;
  for (int t : ballW)
  {
    if (mesh.localIndex(t, a) < 0)
    {
      fan.push_back(mesh.tets[t]);
    }
  }
  for (const NewTet& nt : added)
  {
    if (std::find(nt.v.begin(), nt.v.end(), w) != nt.v.end())
    {
      fan.push_back(nt.v);
    }
  }
  // Union-find over the fan's tets, joined through the faces (w, x, y) they share.
  std::vector<int> root(fan.size());
  for (std::size_t i = 0; i < fan.size(); ++i)
  {
    root[i] = static_cast<int>(i);
  }
  auto find = [&](int i)
  {
    while (root[i] != i)
    {
      i = root[i] = root[root[i]];
    }
    return i;
  };
  std::vector<std::pair<std::uint64_t, int>> faces;
  for (std::size_t i = 0; i < fan.size(); ++i)
  {
    for (int x : fan[i])
    {
      for (int y : fan[i])
      {
        if (x < y && x != w && y != w)
        {
          faces.push_back({ edgeKey(x, y), static_cast<int>(i) });
        }
      }
    }
  }
  std::sort(faces.begin(), faces.end());
  std::size_t components = fan.size();
  for (std::size_t k = 1; k < faces.size(); ++k)
  {
    if (faces[k].first == faces[k - 1].first)
    {
      const int r1 = find(faces[k].second), r2 = find(faces[k - 1].second);
      if (r1 != r2)
      {
        root[r1] = r2;
        --components;
      }
    }
  }
  return components <= 1;
}

/// Relative change of the ball's volume above which a boundary collapse is refused: removing
/// a boundary vertex on a fold of the input surface (a smooth edge below the feature angle,
/// e.g. between facets of a faceted cylinder) would replace the fold by a chord.
constexpr double kMaxBoundaryVolumeChange = 1e-2;
/// maxLength at or above this means "no limit" (the coarse-point removal passes 1e300): the
/// new edges are then not measured at all.
constexpr double kNoLengthLimit = 1e300;

bool keepsBoundaryVolume(const MutableTetMesh& mesh, const std::vector<int>& ballA, const std::vector<NewTet>& added)
{
  auto volumeOf = [&](const std::array<int, 4>& v) {
    return tetVolume(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
  };
  double before = 0.0;
  for (int t : ballA)
  {
    before += volumeOf(mesh.tets[t]);
  }
  double after = 0.0;
  for (const NewTet& nt : added)
  {
    after += volumeOf(nt.v);
  }
  return std::abs(after - before) <= kMaxBoundaryVolumeChange * std::abs(before);
}
/// Tag of a boundary face containing edge (a, b), from b's ball; -1 when there is none.
int boundaryTagOfEdge(const MutableTetMesh& mesh, const std::vector<int>& ballB, int a, int b)
{
  for (int t : ballB)
  {
    if (mesh.localIndex(t, a) < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const int opposite = mesh.tets[t][i];
      if (opposite != a && opposite != b && mesh.faceTag[t][i] >= 0)
      {
        return mesh.faceTag[t][i];
      }
    }
  }
  return -1;
}
} // namespace

bool collapseAllowedByBoundary(AdaptContext& ctx, int a, int b)
{
  const MutableTetMesh& mesh = ctx.mesh;
  const VertexKind ka = mesh.kind[a];
  if (ka == VertexKind::Interior)
  {
    return true;
  }
  if (ctx.options.keepInputBoundary || ka == VertexKind::Corner)
  {
    return false;
  }
  if (ka == VertexKind::Ridge)
  {
    return ctx.boundary.isRidgeEdge(a, b);
  }
  // Surface: b on the boundary and ab a boundary edge (checked with the faces later).
  return mesh.kind[b] != VertexKind::Interior && !ctx.boundary.isRidgeEdge(a, b);
}

bool collapseEdge(AdaptContext& ctx, int a, int b, double minQuality, double maxLength)
{
  if (!collapseAllowedByBoundary(ctx, a, b))
  {
    return false;
  }
  std::vector<int> ballA;
  ctx.mesh.ball(a, ballA);
  return collapseEdge(ctx, a, b, minQuality, maxLength, ballA);
}

bool collapseEdge(AdaptContext& ctx, int a, int b, double minQuality, double maxLength,
  const std::vector<int>& ballA, int* blockingTet)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (blockingTet)
  {
    *blockingTet = -1;
  }
  if (!collapseAllowedByBoundary(ctx, a, b))
  {
    return false;
  }
  std::vector<int> ballB, nbA, nbB, shellVerts;
  std::vector<NewTet> added;
  added.reserve(ballA.size());
  const double minQuality3 = minQuality * minQuality * minQuality;
  bool boundaryEdge = false;
  for (int t : ballA)
  {
    const int lb = mesh.localIndex(t, b);
    if (lb >= 0)
    {
      for (int i = 0; i < 4; ++i)
      {
        const int v = mesh.tets[t][i];
        if (v != a && v != b)
        {
          shellVerts.push_back(v);
          if (mesh.faceTag[t][i] >= 0)
          {
            boundaryEdge = true;
          }
        }
      }
      continue;
    }
    NewTet nt{ mesh.tets[t], mesh.region[t] };
    nt.v[mesh.localIndex(t, a)] = b;
    if (ctx.qualityCubed(nt.v) <= minQuality3)
    {
      if (blockingTet)
      {
        *blockingTet = t;
      }
      return false;
    }
    added.push_back(nt);
  }
  if (shellVerts.empty())
  {
    return false;
  }
  if (mesh.kind[a] != VertexKind::Interior && !keepsBoundaryVolume(mesh, ballA, added))
  {
    return false;
  }
  if (mesh.kind[a] != VertexKind::Interior && !boundaryEdge)
  {
    return false;
  }
  std::sort(shellVerts.begin(), shellVerts.end());
  shellVerts.erase(std::unique(shellVerts.begin(), shellVerts.end()), shellVerts.end());
  // Link condition on vertices.
  mesh.neighboursFromBall(a, ballA, nbA);
  mesh.ball(b, ballB);
  mesh.neighboursFromBall(b, ballB, nbB);
  std::vector<int> common;
  std::set_intersection(nbA.begin(), nbA.end(), nbB.begin(), nbB.end(), std::back_inserter(common));
  if (common != shellVerts)
  {
    return false;
  }
  // New edges from b must not be too long. A very short edge (< 0.3) is worse than any
  // edge as long as a's longest one, so then that length is allowed too.
  double limit = maxLength;
  if (limit < kNoLengthLimit && ctx.edgeLength(a, b) < 0.3)
  {
    for (int v : nbA)
    {
      limit = std::max(limit, ctx.edgeLength(a, v));
    }
  }
  for (int v : nbA)
  {
    if (limit < kNoLengthLimit && v != b && !std::binary_search(shellVerts.begin(), shellVerts.end(), v))
    {
      if (metricalign::edgeLength(mesh.metrics[b], mesh.metrics[v], mesh.points[v] - mesh.points[b]) > limit)
      {
        return false;
      }
    }
  }
  if (mesh.kind[a] != VertexKind::Interior)
  {
    // Link condition on the boundary surface.
    boundaryNeighbours(mesh, ballA, a, nbA);
    boundaryNeighbours(mesh, ballB, b, nbB);
    common.clear();
    std::set_intersection(nbA.begin(), nbA.end(), nbB.begin(), nbB.end(), std::back_inserter(common));
    std::vector<int> apexes;
    for (int t : ballA)
    {
      if (mesh.localIndex(t, b) < 0)
      {
        continue;
      }
      for (int i = 0; i < 4; ++i)
      {
        const int v = mesh.tets[t][i];
        if (v != a && v != b && mesh.faceTag[t][i] >= 0)
        {
          // The face opposite v contains a and b: its apex is the fourth vertex.
          for (int j = 0; j < 4; ++j)
          {
            const int w = mesh.tets[t][j];
            if (j != i && w != a && w != b)
            {
              apexes.push_back(w);
            }
          }
        }
      }
    }
    std::sort(apexes.begin(), apexes.end());
    apexes.erase(std::unique(apexes.begin(), apexes.end()), apexes.end());
    if (common != apexes)
    {
      return false;
    }
    // The link conditions hold, yet next to a folded surface a boundary vertex of the shell
    // (an apex too: skipping those let the pinch below through) can still end with its tets in
    // two fans that share no face: a pinch. Its later moves see one fan only
    // (MutableTetMesh::ball) and invert tets of the other (a sphere in a box, orthogonal
    // placement: 2 inverted tets in the output, Testing/Python/test_mesher_curved_hole.py;
    // with the swaps' duplicate-edge guard off, this refuses 6 surface collapses there, each
    // of two wall points pinching a third, and no tet inverts; with it on, the path differs and
    // none is refused).
    for (int w : shellVerts)
    {
      if (mesh.kind[w] != VertexKind::Interior && !keepsOneFan(mesh, w, a, added))
      {
        return false;
      }
    }
  }
  auto tagOf = [&](const std::array<int, 3>& key) {
    // An interface face (b, x, y) was the tagged face (a, x, y).
    std::array<int, 3> old = key;
    for (int& v : old)
    {
      if (v == b)
      {
        v = a;
      }
    }
    old = sortedKey(old[0], old[1], old[2]);
    for (int t : ballA)
    {
      for (int i = 0; i < 4; ++i)
      {
        if (mesh.faceTag[t][i] >= 0 && mesh.faceKey(t, i) == old)
        {
          return mesh.faceTag[t][i];
        }
      }
    }
    return -1;
  };
  // Boundary faces around a are replaced by faces around b (tags through tagOf).
  if (!mesh.replace(ballA, added, tagOf, mesh.kind[a] != VertexKind::Interior))
  {
    return false;
  }
  if (mesh.kind[a] == VertexKind::Ridge)
  {
    // a had two ridge edges: (a, b) and (a, c); (b, c) replaces them.
    ctx.boundary.removeRidgeEdge(a, b);
    for (int v : nbA)
    {
      if (v != b && ctx.boundary.isRidgeEdge(a, v))
      {
        ctx.boundary.removeRidgeEdge(a, v);
        ctx.boundary.addRidgeEdge(b, v);
      }
    }
  }
  ++ctx.stats.collapsed;
  return true;
}

bool collapseEdgeAtMidpoint(AdaptContext& ctx, int a, int b, double minQuality, double maxLength)
{
  MutableTetMesh& mesh = ctx.mesh;
  const bool interior = mesh.kind[a] == VertexKind::Interior && mesh.kind[b] == VertexKind::Interior;
  const bool surface = mesh.kind[a] == VertexKind::Surface && mesh.kind[b] == VertexKind::Surface &&
    !ctx.options.keepInputBoundary && !ctx.boundary.isRidgeEdge(a, b);
  if (!interior && !surface)
  {
    return false;
  }
  std::vector<int> ballB;
  mesh.ball(b, ballB);
  const Vec3 d = mesh.points[a] - mesh.points[b];
  const double t = metricMidpointParameter(mesh.metrics[b].length(d), mesh.metrics[a].length(d));
  Vec3 p = mesh.points[b] + t * d;
  if (surface)
  {
    const int tag = boundaryTagOfEdge(mesh, ballB, a, b);
    if (tag < 0)
    {
      return false; // both ends on the boundary, the edge through the volume
    }
    p = ctx.boundary.projectToSurface(p, tag);
  }
  const Metric m = ctx.metricAt(p);
  const double sd = std::sqrt(std::max(0.0, m.determinant()));
  const double minQuality3 = minQuality * minQuality * minQuality;
  // b's own tets (those not in the shell of ab) must stay good with b at p. On a curved patch
  // the whole ball must keep its volume (the projection moves b off the chord); a move within
  // a flat patch keeps it exactly.
  double before = 0.0, after = 0.0;
  for (int t2 : ballB)
  {
    const bool inShell = mesh.localIndex(t2, a) >= 0;
    if (!inShell && ctx.qualityCubed(mesh.tets[t2], b, p, m, sd) <= minQuality3)
    {
      return false;
    }
    if (surface)
    {
      std::array<Vec3, 4> x;
      for (int i = 0; i < 4; ++i)
      {
        x[i] = mesh.tets[t2][i] == b ? p : mesh.points[mesh.tets[t2][i]];
      }
      const auto& v = mesh.tets[t2];
      before += tetVolume(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]);
      after += tetVolume(x[0], x[1], x[2], x[3]);
    }
  }
  if (surface && std::abs(after - before) > kMaxBoundaryVolumeChange * std::abs(before))
  {
    return false;
  }
  const Vec3 oldPoint = mesh.points[b];
  const Metric oldMetric = mesh.metrics[b];
  auto invalidate = [&]() {
    for (int t2 : ballB)
    {
      mesh.qualityCache[t2] = -1.0;
    }
  };
  mesh.points[b] = p;
  mesh.setMetric(b, m);
  invalidate();
  if (collapseEdge(ctx, a, b, minQuality, maxLength))
  {
    ballB.clear();
    mesh.ball(b, ballB);
    invalidate();
    mesh.touchTets(ballB);
    return true;
  }
  mesh.points[b] = oldPoint;
  mesh.setMetric(b, oldMetric);
  invalidate();
  return false;
}

bool collapseShortEdge(AdaptContext& ctx, int a, int b, double minQuality, double maxLength)
{
  return collapseEdgeAtMidpoint(ctx, a, b, minQuality, maxLength) ||
    collapseEdge(ctx, a, b, minQuality, maxLength) || collapseEdge(ctx, b, a, minQuality, maxLength);
}

} // namespace metricalign
