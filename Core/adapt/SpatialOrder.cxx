#include "adapt/SpatialOrder.h"

#include "adapt/BoundaryModel.h"

#include <algorithm>
#include <cstdint>

namespace metricalign
{

namespace
{
/// Spreads the low 10 bits of x to every third bit.
std::uint32_t spreadBits(std::uint32_t x)
{
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}
} // namespace

bool reorderSpatially(AdaptContext& ctx, std::size_t minTets)
{
  MutableTetMesh& mesh = ctx.mesh;
  if (mesh.liveTetCount() < minTets)
  {
    return false;
  }
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    if (mesh.vertexTet[v] >= 0)
    {
      lo = lo.cwiseMin(mesh.points[v]);
      hi = hi.cwiseMax(mesh.points[v]);
    }
  }
  const Vec3 scale = (hi - lo).cwiseMax(Vec3::Constant(1e-300)).cwiseInverse() * 1023.0;
  std::vector<std::pair<std::uint32_t, int>> keyed;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    if (mesh.vertexTet[v] >= 0)
    {
      const Vec3 q = (mesh.points[v] - lo).cwiseProduct(scale);
      const std::uint32_t key = spreadBits(static_cast<std::uint32_t>(q[0])) |
        (spreadBits(static_cast<std::uint32_t>(q[1])) << 1) | (spreadBits(static_cast<std::uint32_t>(q[2])) << 2);
      keyed.push_back({ key, static_cast<int>(v) });
    }
  }
  // Ties by old id: deterministic.
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> newVertexId(mesh.points.size(), -1);
  for (std::size_t i = 0; i < keyed.size(); ++i)
  {
    newVertexId[keyed[i].second] = static_cast<int>(i);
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
    std::vector<double> weight(keyed.size(), 0.0);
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
