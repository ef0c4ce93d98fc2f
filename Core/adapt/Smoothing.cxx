#include "adapt/Smoothing.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

bool smoothVertex(AdaptContext& ctx, int v)
{
  MutableTetMesh& mesh = ctx.mesh;
  const VertexKind kind = mesh.kind[v];
  if (kind == VertexKind::Corner || (kind != VertexKind::Interior && ctx.options.keepInputBoundary))
  {
    return false;
  }
  std::vector<int> ballV, nbrs;
  mesh.ball(v, ballV);
  if (ballV.empty())
  {
    return false;
  }
  double oldMin = 1e300;
  for (int t : ballV)
  {
    oldMin = std::min(oldMin, ctx.tetQuality(t));
  }
  // A relative margin keeps a null move (p == x, e.g. a projection back onto the same
  // point) from passing on the rounding of the cube.
  const double oldMin3 = oldMin * oldMin * oldMin * (1.0 + 1e-9);
  mesh.neighboursFromBall(v, ballV, nbrs);
  const Vec3 x = mesh.points[v];
  Vec3 target = Vec3::Zero();
  int count = 0;
  std::vector<int> ridgeNbrs;
  for (int j : nbrs)
  {
    if (kind == VertexKind::Ridge && !ctx.boundary.isRidgeEdge(v, j))
    {
      continue;
    }
    if (kind == VertexKind::Ridge)
    {
      ridgeNbrs.push_back(j);
    }
    const double l = ctx.edgeLength(v, j);
    if (!(l > 0.0))
    {
      continue;
    }
    target += mesh.points[j] + (x - mesh.points[j]) / l;
    ++count;
  }
  if (count == 0 || (kind == VertexKind::Ridge && ridgeNbrs.size() != 2))
  {
    return false;
  }
  target /= count;
  int tag = -1;
  if (kind == VertexKind::Surface)
  {
    for (int t : ballV)
    {
      for (int i = 0; i < 4 && tag < 0; ++i)
      {
        if (mesh.tets[t][i] != v && mesh.faceTag[t][i] >= 0)
        {
          tag = mesh.faceTag[t][i];
        }
      }
    }
  }
  for (double w : { 1.0, 0.5, 0.25 })
  {
    Vec3 p = x + w * (target - x);
    if (kind == VertexKind::Ridge)
    {
      // Only along the straight ridge run between its two ridge neighbours.
      p = closestPointOnSegment(p, mesh.points[ridgeNbrs[0]], mesh.points[ridgeNbrs[1]]);
    }
    else if (kind == VertexKind::Surface)
    {
      if (tag < 0)
      {
        return false;
      }
      p = ctx.boundary.projectToSurface(p, tag);
    }
    const Metric m = ctx.metricAt(p);
    const double sd = std::sqrt(std::max(0.0, m.determinant()));
    double newMin3 = 1e300; // Q^3: same order as Q without cube roots
    for (int t : ballV)
    {
      newMin3 = std::min(newMin3, ctx.qualityCubed(mesh.tets[t], v, p, m, sd));
      if (newMin3 <= oldMin3)
      {
        break;
      }
    }
    if (newMin3 > oldMin3)
    {
      mesh.points[v] = p;
      mesh.setMetric(v, m);
      for (int t : ballV)
      {
        mesh.qualityCache[t] = -1.0;
      }
      mesh.touchTets(ballV);
      ++ctx.stats.smoothed;
      return true;
    }
  }
  return false;
}

std::size_t smoothingSweep(AdaptContext& ctx, double qualityBelow)
{
  MutableTetMesh& mesh = ctx.mesh;
  // Vertices of tets below the threshold, in id order; a vertex whose ball did not change
  // since the previous sweep would fail again.
  const std::uint64_t since = ctx.sweeps.smoothing;
  ctx.sweeps.smoothing = mesh.changeClock;
  std::vector<char> mark(mesh.points.size(), 0);
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (mesh.alive(t) && ctx.tetQuality(t) < qualityBelow)
    {
      for (int v : mesh.tets[t])
      {
        if (mesh.changedSince(v, since))
        {
          mark[v] = 1;
        }
      }
    }
  }
  std::size_t moved = 0;
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v)
  {
    if (mark[v] && mesh.vertexTet[v] >= 0)
    {
      ctx.poll();
      moved += smoothVertex(ctx, v) ? 1 : 0;
    }
  }
  return moved;
}

} // namespace metricalign
