#include "adapt/SurfaceAdaptation.h"

#include "adapt/EdgeCollapse.h"
#include "adapt/EdgeSplit.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

void boundaryEdges(const MutableTetMesh& mesh, std::vector<std::array<int, 2>>& out)
{
  out.clear();
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    if (mesh.tets[t][0] < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.faceTag[t][i] < 0)
      {
        continue;
      }
      std::array<int, 3> f{};
      int k = 0;
      for (int j = 0; j < 4; ++j)
      {
        if (j != i)
        {
          f[k++] = mesh.tets[t][j];
        }
      }
      for (int e = 0; e < 3; ++e)
      {
        out.push_back({ { std::min(f[e], f[(e + 1) % 3]), std::max(f[e], f[(e + 1) % 3]) } });
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void adaptSurface(AdaptContext& ctx)
{
  if (ctx.options.keepInputBoundary)
  {
    return;
  }
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<std::array<int, 2>> edges;
  const double longEdge = std::sqrt(2.0);
  for (int pass = 0; pass < 60; ++pass)
  {
    boundaryEdges(mesh, edges);
    std::vector<std::pair<double, std::array<int, 2>>> todo;
    for (const auto& e : edges)
    {
      const double l = ctx.edgeLength(e[0], e[1]);
      if (l > longEdge)
      {
        todo.push_back({ -l, e });
      }
    }
    if (todo.empty() || mesh.points.size() >= ctx.maxVertices)
    {
      break;
    }
    std::sort(todo.begin(), todo.end());
    std::size_t done = 0;
    for (const auto& [negL, e] : todo)
    {
      ctx.poll();
      (void)negL;
      done += splitEdge(ctx, e[0], e[1], 0.0) >= 0 ? 1 : 0;
    }
    if (done == 0)
    {
      break;
    }
  }
  const double shortEdge = 1.0 / std::sqrt(2.0);
  for (int pass = 0; pass < 10; ++pass)
  {
    boundaryEdges(mesh, edges);
    std::vector<std::pair<double, std::array<int, 2>>> todo;
    for (const auto& e : edges)
    {
      const double l = ctx.edgeLength(e[0], e[1]);
      if (l < shortEdge)
      {
        todo.push_back({ l, e });
      }
    }
    std::sort(todo.begin(), todo.end());
    std::size_t done = 0;
    for (const auto& [l, e] : todo)
    {
      ctx.poll();
      (void)l;
      if (mesh.vertexTet[e[0]] < 0 || mesh.vertexTet[e[1]] < 0)
      {
        continue;
      }
      if (collapseEdge(ctx, e[0], e[1], 1e-3, longEdge) || collapseEdge(ctx, e[1], e[0], 1e-3, longEdge))
      {
        ++done;
      }
    }
    if (done == 0)
    {
      break;
    }
  }
}

} // namespace metricalign
