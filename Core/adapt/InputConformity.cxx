#include "adapt/InputConformity.h"

#include "quality/EdgeAlignment.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{
double alignedShare(AdaptContext& ctx, const std::vector<std::array<int, 2>>& edges)
{
  const MutableTetMesh& mesh = ctx.mesh;
  std::vector<Metric> logs(mesh.points.size());
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    ctx.poll();
    logs[v] = logOf(mesh.metrics[v]);
  }
  std::size_t aligned = 0;
  for (const auto& e : edges)
  {
    ctx.poll();
    const double angle =
      edgeAlignmentDeg(logs[e[0]], logs[e[1]], mesh.points[e[1]] - mesh.points[e[0]]);
    aligned += angle < 10.0 ? 1 : 0;
  }
  return edges.empty() ? 0.0 : static_cast<double>(aligned) / static_cast<double>(edges.size());
}
} // namespace

InputConformity measureInputConformity(
  AdaptContext& ctx, bool withAlignment, const ConformityThresholds& thresholds)
{
  InputConformity c;
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<std::array<int, 2>> edges;
  mesh.edges(edges);
  std::size_t inBand = 0;
  for (const auto& e : edges)
  {
    ctx.poll();
    const double l = ctx.edgeLength(e[0], e[1]);
    inBand += (l >= 1.0 / std::sqrt(2.0) && l <= std::sqrt(2.0)) ? 1 : 0;
  }
  c.edgesInBand =
    edges.empty() ? 0.0 : static_cast<double>(inBand) / static_cast<double>(edges.size());
  c.minQuality = 1.0;
  c.minUgawgQuality = 1.0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    ctx.poll();
    if (mesh.alive(static_cast<int>(t)))
    {
      c.minQuality = std::min(c.minQuality, ctx.tetQuality(static_cast<int>(t)));
      c.minUgawgQuality = std::min(c.minUgawgQuality, ctx.ugawgQuality(mesh.tets[t]));
    }
  }
  ConformityThresholds bandAndQualityOnly = thresholds;
  bandAndQualityOnly.edgesInBand =
    withAlignment ? thresholds.latticeEdgesInBand : thresholds.edgesInBand;
  if (withAlignment && conformsEnough(c, false, bandAndQualityOnly))
  {
    c.aligned = alignedShare(ctx, edges);
  }
  return c;
}

bool conformsEnough(
  const InputConformity& c, bool needAlignment, const ConformityThresholds& thresholds)
{
  const double band = needAlignment ? thresholds.latticeEdgesInBand : thresholds.edgesInBand;
  if (c.edgesInBand < band || c.minQuality < thresholds.minQuality)
  {
    return false;
  }
  return !needAlignment || c.aligned >= thresholds.aligned;
}

} // namespace metricalign
