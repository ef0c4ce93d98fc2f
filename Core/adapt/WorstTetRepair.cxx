#include "adapt/WorstTetRepair.h"

#include "adapt/EdgeCollapse.h"
#include "adapt/LocalReconnection.h"
#include "adapt/MeshOptimization.h"
#include "adapt/VertexMove.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace metricalign
{

namespace
{
/// Search steps (metric units), coarse to fine, and the improving moves allowed per step.
constexpr double kSteps[] = { 0.3, 0.1, 0.03 };
constexpr int kMovesPerStep = 8;
/// Rounds of mendPoorTets: each mends what the previous one's changes made reachable.
constexpr int kMendRounds = 8;

/// One poor tet t of quality q: the first of its edge swaps and face swaps that raises the
/// worst of the tets it replaces, else the first collapse of one of its edges whose new tets
/// all beat q. True if one was done.
bool mendPoorTet(AdaptContext& ctx, int t, double q, const EdgeLengthLimits& lengths)
{
  MutableTetMesh& mesh = ctx.mesh;
  const std::array<int, 4> v = mesh.tets[t];
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      if (swapEdge(ctx, v[i], v[j], 1e-6, t, lengths))
      {
        return true;
      }
    }
  }
  for (int i = 0; i < 4; ++i)
  {
    if (swapFace(ctx, t, i, 1e-6, lengths))
    {
      return true;
    }
  }
  // Any edge of the tet, either way: collapseEdge keeps the boundary's constraints.
  const double floor = q * (1.0 + 1e-2);
  for (int i = 0; i < 4; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (i != j && collapseEdge(ctx, v[i], v[j], floor, lengths.longest))
      {
        return true;
      }
    }
  }
  return false;
}
} // namespace

std::size_t mendPoorTets(AdaptContext& ctx, double qualityBelow, const EdgeLengthLimits& lengths)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::size_t changes = 0;
  std::uint64_t since = 0; // the first round tries every poor tet
  for (int round = 0; round < kMendRounds; ++round)
  {
    const std::vector<std::pair<double, int>> poor = tetsBelow(ctx, qualityBelow);
    if (poor.empty())
    {
      break;
    }
    const std::uint64_t roundStart = mesh.changeClock;
    std::size_t changed = 0;
    for (const auto& [q, t] : poor)
    {
      ctx.poll();
      if (mesh.alive(t) && ctx.tetQuality(t) <= q && mesh.tetVerticesChangedSince(t, since) &&
        mendPoorTet(ctx, t, q, lengths))
      {
        ++changed;
      }
    }
    changed += repairWorstTets(ctx, qualityBelow, lengths, since);
    since = roundStart;
    changes += changed;
    if (changed == 0)
    {
      break;
    }
  }
  return changes;
}

bool raiseWorstQuality(AdaptContext& ctx, int v, const EdgeLengthLimits& lengths)
{
  MutableTetMesh& mesh = ctx.mesh;
  const MoveSite site(ctx, v);
  if (!site.movable())
  {
    return false;
  }
  // No edge of v leaves the limits (or further than it was): the band is not traded away.
  auto keepsLengths = [&](const Vec3& p, const Metric& m)
  {
    for (int j : site.neighbours)
    {
      const Vec3 d = mesh.points[j] - p;
      if (!lengths.allowsChange(ctx.edgeLength(v, j), edgeLength(m, mesh.metrics[j], d)))
      {
        return false;
      }
    }
    return true;
  };
  Vec3 best = mesh.points[v];
  Metric bestMetric = mesh.metrics[v];
  double best3 = worstQualityCubed(ctx, v, site.ball, best, bestMetric, -1.0);
  const double start3 = best3;
  for (double step : kSteps)
  {
    for (int move = 0; move < kMovesPerStep; ++move)
    {
      // The axes of the metric where the vertex is now: a step is `step` metric units.
      const MetricEigen e = decompose(bestMetric);
      const Vec3 h = e.sizes();
      bool improved = false;
      for (int k = 0; k < 6 && !improved; ++k)
      {
        const Vec3 d = (k % 2 == 0 ? 1.0 : -1.0) * step * h[k / 2] * e.R.col(k / 2);
        const Vec3 p = site.constraint.apply(best + d);
        const Metric m = ctx.metricAt(p);
        if (!keepsLengths(p, m))
        {
          continue;
        }
        // A relative margin: no move on the rounding of the cube.
        const double q3 = worstQualityCubed(ctx, v, site.ball, p, m, best3 * (1.0 + 1e-6));
        if (q3 > best3 * (1.0 + 1e-6))
        {
          best = p;
          bestMetric = m;
          best3 = q3;
          improved = true;
        }
      }
      if (!improved)
      {
        break;
      }
    }
  }
  if (!(best3 > start3))
  {
    return false;
  }
  moveVertex(ctx, v, site.ball, best, bestMetric);
  ++ctx.stats.smoothed;
  return true;
}

std::size_t repairWorstTets(AdaptContext& ctx, double qualityBelow, const EdgeLengthLimits& lengths,
  std::uint64_t changedSince)
{
  MutableTetMesh& mesh = ctx.mesh;
  const std::vector<std::pair<double, int>> poor = tetsBelow(ctx, qualityBelow);
  std::size_t moved = 0;
  // A vertex shared by several poor tets whose search failed fails again until its ball
  // changes (the search depends on the ball only): the clock of each failure.
  std::vector<std::uint64_t> failedAt(mesh.points.size(), 0);
  for (const auto& [q, t] : poor)
  {
    ctx.poll();
    if (!mesh.alive(t) || ctx.tetQuality(t) > q || !mesh.tetVerticesChangedSince(t, changedSince))
    {
      continue; // already raised by a neighbour's move, or unchanged since the last search
    }
    const std::array<int, 4> vertices = mesh.tets[t];
    for (int v : vertices)
    {
      if (failedAt[v] != 0 && !mesh.changedSince(v, failedAt[v]))
      {
        continue;
      }
      if (raiseWorstQuality(ctx, v, lengths))
      {
        ++moved;
      }
      else
      {
        failedAt[v] = mesh.changeClock;
      }
    }
  }
  return moved;
}

} // namespace metricalign
