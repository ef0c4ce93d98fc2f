#include "adapt/MeshOptimization.h"

#include "adapt/EdgeCollapse.h"
#include "adapt/EdgeSplit.h"
#include "adapt/LocalReconnection.h"
#include "adapt/Smoothing.h"

#include <algorithm>

namespace metricalign
{

std::size_t removeVertices(AdaptContext& ctx, const std::vector<int>& vertices, double minQuality, double maxLength)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::size_t removed = 0;
  std::vector<int> nbrs;
  for (int v : vertices)
  {
    ctx.poll();
    if (mesh.vertexTet[v] < 0)
    {
      continue;
    }
    mesh.vertexNeighbours(v, nbrs);
    std::vector<std::pair<double, int>> order;
    for (int n : nbrs)
    {
      order.push_back({ ctx.edgeLength(v, n), n });
    }
    std::sort(order.begin(), order.end());
    for (const auto& [l, n] : order)
    {
      (void)l;
      if (collapseEdge(ctx, v, n, minQuality, maxLength))
      {
        ++removed;
        break;
      }
    }
  }
  return removed;
}

std::size_t optimizationCycle(AdaptContext& ctx, const OptimizationBands& bands)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::size_t changes = 0;
  std::vector<std::array<int, 2>> edges;
  mesh.edges(edges);
  std::vector<std::pair<double, std::array<int, 2>>> longE, shortE;
  for (const auto& e : edges)
  {
    const double l = ctx.edgeLength(e[0], e[1]);
    if (l > bands.splitAbove)
    {
      longE.push_back({ -l, e });
    }
    else if (l < bands.collapseBelow)
    {
      shortE.push_back({ l, e });
    }
  }
  std::sort(longE.begin(), longE.end());
  std::sort(shortE.begin(), shortE.end());
  for (const auto& [l, e] : longE)
  {
    (void)l;
    ctx.poll();
    if (mesh.points.size() >= ctx.maxVertices)
    {
      break;
    }
    changes += splitEdge(ctx, e[0], e[1], 0.0, 0.5) >= 0 ? 1 : 0;
  }
  for (const auto& [l, e] : shortE)
  {
    (void)l;
    ctx.poll();
    if (mesh.vertexTet[e[0]] < 0 || mesh.vertexTet[e[1]] < 0)
    {
      continue;
    }
    const double floorQ = 0.15;
    if (collapseEdge(ctx, e[0], e[1], floorQ, bands.maxCollapsedLength) ||
      collapseEdge(ctx, e[1], e[0], floorQ, bands.maxCollapsedLength))
    {
      ++changes;
    }
  }
  for (int k = 0; k < 2; ++k)
  {
    changes += reconnectionSweep(ctx, bands.swapBelow, 1e-3);
  }
  if (ctx.options.smooth)
  {
    for (int k = 0; k < bands.smoothSweeps; ++k)
    {
      smoothingSweep(ctx, bands.smoothBelow);
    }
    reconnectionSweep(ctx, bands.swapBelow, 1e-3);
  }
  return changes;
}

} // namespace metricalign
