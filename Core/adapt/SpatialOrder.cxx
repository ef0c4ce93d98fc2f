#include "adapt/SpatialOrder.h"

#include "adapt/BoundaryModel.h"
#include "transfer/FieldTransfer.h"

#include <algorithm>

namespace metricalign
{

bool reorderSpatially(AdaptContext& ctx, std::size_t minTets)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (mesh.liveTetCount() < minTets)
  {
    return false;
  }
  std::vector<int> live;
  std::vector<Vec3> livePoints;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    if (mesh.vertexTet[v] >= 0)
    {
      live.push_back(static_cast<int>(v));
      livePoints.push_back(mesh.points[v]);
    }
  }
  // Ties keep the id order: deterministic.
  const std::vector<std::size_t> order = mortonOrder(livePoints);
  std::vector<int> newVertexId(mesh.points.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    newVertexId[live[order[i]]] = static_cast<int>(i);
  }
  std::vector<std::pair<int, int>> tetKeys;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (mesh.alive(t))
    {
      const auto& v = mesh.tets[t];
      tetKeys.push_back({ std::min({ newVertexId[v[0]], newVertexId[v[1]], newVertexId[v[2]], newVertexId[v[3]] }), t });
    }
  }
  std::sort(tetKeys.begin(), tetKeys.end());
  std::vector<int> tetOrder(tetKeys.size());
  for (std::size_t i = 0; i < tetKeys.size(); ++i)
  {
    tetOrder[i] = tetKeys[i].second;
  }
  if (!ctx.weight.empty())
  {
    std::vector<double> weight(live.size(), 0.0);
    for (std::size_t v = 0; v < newVertexId.size(); ++v)
    {
      if (newVertexId[v] >= 0)
      {
        weight[newVertexId[v]] = ctx.weightOf(static_cast<int>(v));
      }
    }
    ctx.weight.swap(weight);
  }
  mesh.renumber(newVertexId, tetOrder);
  ctx.boundary.renumberVertices(newVertexId);
  return true;
}

} // namespace metricalign
