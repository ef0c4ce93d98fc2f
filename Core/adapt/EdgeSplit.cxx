#include "adapt/EdgeSplit.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

double metricMidpointParameter(double la, double lb)
{
  if (!(la > 0.0) || !(lb > 0.0))
  {
    return 0.5;
  }
  const double r = lb / la;
  if (std::abs(r - 1.0) < 1e-6)
  {
    return 0.5;
  }
  return std::log(0.5 * (1.0 + r)) / std::log(r);
}

namespace
{
/// Parameters a surface split tries when the projected metric midpoint leaves a new tet flat
/// or inverted: on a curved patch the projection can move it out of the shell's kernel (a
/// corner-surface edge of metric length 2.9 on a twisted box's face stayed, the orthogonal
/// placement's [0.4, 2.5] unmet, its tets the mesh's worst). Not after a refusal for
/// proximity: a point nearer an end only moves the short edge there.
constexpr double kSurfaceRetries[] = { 0.35, 0.65, 0.2, 0.8 };
/// Metric length each part of the edge keeps at a retried parameter.
constexpr double kRetryMinPart = 0.5;
} // namespace

int splitEdge(AdaptContext& ctx, int a, int b, double minQuality, double minDistance)
{
  MutableTetMesh& mesh = ctx.mesh;
  const bool nonManifold = ctx.boundary.isNonManifoldEdge(a, b);
  std::vector<int> shell;
  if (nonManifold)
  {
    // Several fans: the walk from a sees one of them, so every tet of the edge is gathered
    // (rare edges, a linear scan) and all fans are split by the same point.
    for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
    {
      if (mesh.alive(t) && mesh.localIndex(t, a) >= 0 && mesh.localIndex(t, b) >= 0)
      {
        shell.push_back(t);
      }
    }
  }
  else
  {
    mesh.shell(a, b, shell);
  }
  if (shell.empty())
  {
    return -1;
  }
  // Boundary edge: some tagged face of the shell contains both ends.
  int tag = -1;
  for (int t : shell)
  {
    for (int i = 0; i < 4 && tag < 0; ++i)
    {
      const int v = mesh.tets[t][i];
      if (v != a && v != b && mesh.faceTag[t][i] >= 0)
      {
        tag = mesh.faceTag[t][i];
      }
    }
  }
  const bool ridge = ctx.boundary.isRidgeEdge(a, b);
  if ((tag >= 0 || ridge) && ctx.options.keepInputBoundary)
  {
    return -1;
  }
  const Vec3 d = mesh.points[b] - mesh.points[a];
  VertexKind kind = VertexKind::Interior;
  if (nonManifold)
  {
    kind = VertexKind::Corner;
  }
  else if (ridge)
  {
    // Ridge edges lie on straight runs of the input ridges (every turn is a corner): the
    // point on the segment is on the ridge; a projection could pick another sheet or ridge.
    kind = VertexKind::Ridge;
  }
  else if (tag >= 0)
  {
    kind = VertexKind::Surface;
  }
  auto tagOf = [&](int pv, const std::array<int, 3>& key)
  {
    // New face (pv, x, y) lies on the old tagged face (a, b, c), c the end that is not a or b.
    int c = -1;
    for (int v : key)
    {
      if (v != pv && v != a && v != b)
      {
        c = v;
      }
    }
    if (c < 0)
    {
      return -1;
    }
    const std::array<int, 3> old = sortedKey(a, b, c);
    for (int s : shell)
    {
      for (int i = 0; i < 4; ++i)
      {
        if (mesh.faceTag[s][i] >= 0 && mesh.faceKey(s, i) == old)
        {
          return mesh.faceTag[s][i];
        }
      }
    }
    return -1;
  };
  // The split at parameter t along the edge: the new vertex, or -1 (mesh untouched), and
  // in `poorTet` whether a new tet failed (rather than the proximity test).
  bool poorTet = false;
  auto splitAt = [&](double t)
  {
    poorTet = false;
    Vec3 p = mesh.points[a] + t * d;
    if (kind == VertexKind::Surface)
    {
      p = ctx.boundary.projectToSurface(p, tag);
    }
    const Metric m = ctx.metricAt(p);
    if (minDistance > 0.0)
    {
      for (int s : shell)
      {
        for (int v : mesh.tets[s])
        {
          if (v != a && v != b && ctx.distance(p, m, v) < minDistance)
          {
            return -1;
          }
        }
      }
    }
    const int pv = mesh.addVertex(p, m, kind);
    std::vector<NewTet> added;
    added.reserve(shell.size() * 2);
    const double minQuality3 = minQuality * minQuality * minQuality;
    for (int s : shell)
    {
      for (int end : { a, b })
      {
        NewTet nt{ mesh.tets[s], mesh.region[s] };
        nt.v[mesh.localIndex(s, end == a ? b : a)] = pv;
        if (ctx.qualityCubed(nt.v) <= minQuality3)
        {
          mesh.popVertex();
          poorTet = true;
          return -1;
        }
        added.push_back(nt);
      }
    }
    if (!mesh.replace(
          shell, added, [&](const std::array<int, 3>& key) { return tagOf(pv, key); }, true))
    {
      mesh.popVertex();
      return -1;
    }
    return pv;
  };
  int pv = splitAt(metricMidpointParameter(mesh.metrics[a].length(d), mesh.metrics[b].length(d)));
  // Retries are rare: the edge's length is measured only for them.
  const double minPart = std::max(kRetryMinPart, minDistance);
  double length = -1.0;
  for (double t : kSurfaceRetries)
  {
    if (pv >= 0 || !poorTet || kind != VertexKind::Surface)
    {
      break;
    }
    if (length < 0.0)
    {
      length = ctx.edgeLength(a, b);
    }
    if (std::min(t, 1.0 - t) * length >= minPart)
    {
      pv = splitAt(t);
    }
  }
  if (pv < 0)
  {
    return -1;
  }
  if (nonManifold)
  {
    ctx.boundary.removeNonManifoldEdge(a, b);
    ctx.boundary.addNonManifoldEdge(a, pv);
    ctx.boundary.addNonManifoldEdge(pv, b);
  }
  if (ridge)
  {
    ctx.boundary.removeRidgeEdge(a, b);
    ctx.boundary.addRidgeEdge(a, pv);
    ctx.boundary.addRidgeEdge(pv, b);
  }
  ++ctx.stats.split;
  return pv;
}

} // namespace metricalign
