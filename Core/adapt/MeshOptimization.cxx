#include "adapt/MeshOptimization.h"

#include "adapt/BoundarySlivers.h"
#include "adapt/EdgeCollapse.h"
#include "adapt/EdgeSet.h"
#include "adapt/EdgeSplit.h"
#include "adapt/LocalReconnection.h"
#include "adapt/Smoothing.h"

#include <algorithm>
#include <chrono>

namespace metricalign
{

namespace
{
/// True when one of `blockers` (tets of v's ball) would fall to `minQuality` or below with v
/// moved onto n: collapseEdge's own first test, on a few tets instead of the whole ball.
bool blockedByKnownTet(
  AdaptContext& ctx, int v, int n, double minQuality, const std::vector<int>& blockers)
{
  const double minQuality3 = minQuality * minQuality * minQuality;
  for (int t : blockers)
  {
    std::array<int, 4> moved = ctx.mesh.tets[t];
    if (ctx.mesh.localIndex(t, n) >= 0)
    {
      continue; // a shell tet: it vanishes with the collapse
    }
    moved[ctx.mesh.localIndex(t, v)] = n;
    if (ctx.qualityCubed(moved) <= minQuality3)
    {
      return true;
    }
  }
  return false;
}

/// Most tets that blocked a removal's earlier tries, checked first on the next ones.
constexpr std::size_t kKnownBlockers = 8;

/// Collapses v onto its nearest neighbour (metric length) that allows it; true on success.
/// The tries are the same and in the same order whatever their cost; a tet that blocked one
/// try is tested first on the next. A 10^4:1 layer over a 10^3 box (the robustness sweep's
/// c09_aniso1e4_cl) leaves coarse input points with huge balls after the surface is refined,
/// and a full scan of the ball per neighbour kept its cleanup busy for over 5 minutes (killed;
/// 28 s now): the tries of one point mostly fail on the same few tets.
bool collapseOntoNearest(AdaptContext& ctx, int v, double minQuality, double maxLength)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<int> ballV, nbrs;
  mesh.ball(v, ballV);
  mesh.neighboursFromBall(v, ballV, nbrs);
  std::vector<std::pair<double, int>> order;
  for (int n : nbrs)
  {
    order.push_back({ ctx.edgeLength(v, n), n });
  }
  std::sort(order.begin(), order.end());
  std::vector<int> blockers;
  for (const auto& [l, n] : order)
  {
    (void)l;
    if (blockedByKnownTet(ctx, v, n, minQuality, blockers))
    {
      continue;
    }
    int blocker = -1;
    if (collapseEdge(ctx, v, n, minQuality, maxLength, ballV, &blocker))
    {
      return true;
    }
    if (blocker >= 0)
    {
      if (blockers.size() == kKnownBlockers)
      {
        blockers.erase(blockers.begin());
      }
      blockers.push_back(blocker);
    }
  }
  return false;
}
} // namespace

std::size_t removeVertices(
  AdaptContext& ctx, const std::vector<int>& vertices, double minQuality, double maxLength)
{
  std::size_t removed = 0;
  for (int v : vertices)
  {
    ctx.poll();
    if (ctx.mesh.vertexTet[v] >= 0 && collapseOntoNearest(ctx, v, minQuality, maxLength))
    {
      ++removed;
    }
  }
  return removed;
}

std::size_t removeCoarseInputPoints(AdaptContext& ctx, double minQuality, int rounds)
{
  std::size_t removed = 0;
  for (int round = 0; round < rounds; ++round)
  {
    std::vector<int> coarse;
    for (std::size_t v = 0; v < ctx.inputVertexCount; ++v)
    {
      if (ctx.mesh.vertexTet[v] >= 0 && ctx.transient(static_cast<int>(v)))
      {
        coarse.push_back(static_cast<int>(v));
      }
    }
    const std::size_t now = coarse.empty() ? 0 : removeVertices(ctx, coarse, minQuality, 1e300);
    removed += now;
    if (now == 0)
    {
      break;
    }
  }
  return removed;
}

void touchedEdges(
  const MutableTetMesh& mesh, std::uint64_t since, std::vector<std::array<int, 2>>& out)
{
  // Each edge is seen from about five tets: deduplicate by hashing first, so only the
  // distinct edges are sorted (the sort of all tet edges dominated the cycle's bookkeeping).
  std::vector<std::uint64_t> keys;
  EdgeSet seen;
  seen.reset(mesh.liveTetCount() * 6 / 5 + 16);
  for (const auto& t : mesh.tets)
  {
    if (t[0] < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        if (mesh.changedSince(t[i], since) || mesh.changedSince(t[j], since))
        {
          const std::uint64_t k = edgeKey(t[i], t[j]);
          if (seen.insert(k))
          {
            keys.push_back(k);
          }
        }
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  out.resize(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    out[k] = { { static_cast<int>(keys[k] >> 32), static_cast<int>(keys[k] & 0xffffffffu) } };
  }
}

std::vector<std::pair<double, int>> tetsBelow(AdaptContext& ctx, double qualityBelow)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<std::pair<double, int>> below;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (mesh.alive(t))
    {
      const double q = ctx.tetQuality(t);
      if (q < qualityBelow)
      {
        below.push_back({ q, t });
      }
    }
  }
  std::sort(below.begin(), below.end());
  return below;
}

std::size_t removeSliverVertices(AdaptContext& ctx, double qualityBelow)
{
  MutableTetMesh& mesh = ctx.mesh;
  const std::vector<std::pair<double, int>> slivers = tetsBelow(ctx, qualityBelow);
  std::size_t removed = 0;
  for (const auto& [q, t] : slivers)
  {
    ctx.poll();
    if (!mesh.alive(t) || ctx.tetQuality(t) > q)
    {
      continue; // already repaired by a neighbour's removal
    }
    // Any edge length: the splits refill what the removal leaves long, whereas no length-
    // bounded operation can leave a cluster of flat tets (a sheet of nearly coplanar points).
    for (int i = 0; i < 4; ++i)
    {
      const int v = mesh.tets[t][i];
      if (mesh.kind[v] == VertexKind::Interior && collapseOntoNearest(ctx, v, 2.0 * q, 1e300))
      {
        ++removed;
        break;
      }
    }
  }
  return removed;
}

std::size_t removeEdgesShorterThan(
  AdaptContext& ctx, const EdgeLengthLimits& limits, double floorQuality)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::vector<std::array<int, 2>> edges;
  touchedEdges(mesh, 0, edges);
  std::vector<std::pair<double, std::array<int, 2>>> shortE;
  for (const auto& e : edges)
  {
    const double l = ctx.edgeLength(e[0], e[1]);
    if (l < limits.shortest)
    {
      shortE.push_back({ l, e });
    }
  }
  std::sort(shortE.begin(), shortE.end());
  std::size_t fixed = 0;
  for (const auto& [l, e] : shortE)
  {
    (void)l;
    ctx.poll();
    const int a = e[0], b = e[1];
    if (mesh.vertexTet[a] < 0 || mesh.vertexTet[b] < 0)
    {
      continue;
    }
    // Lengthening first: it shortens no other edge below the limit, a collapse may.
    if (lengthenEdge(ctx, a, b, limits.shortest, floorQuality) ||
      lengthenEdge(ctx, b, a, limits.shortest, floorQuality) ||
      collapseShortEdge(ctx, a, b, floorQuality, limits.longest))
    {
      ++fixed;
    }
  }
  return fixed;
}

std::size_t removeEdgesLongerThan(
  AdaptContext& ctx, const EdgeLengthLimits& limits, double floorQuality)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::size_t fixed = 0;
  // A split's halves may still be too long: a few rounds, each on what the previous left.
  for (int round = 0; round < 3; ++round)
  {
    std::vector<std::array<int, 2>> edges;
    touchedEdges(mesh, 0, edges);
    std::vector<std::pair<double, std::array<int, 2>>> longE;
    for (const auto& e : edges)
    {
      const double l = ctx.edgeLength(e[0], e[1]);
      if (l > limits.longest)
      {
        longE.push_back({ -l, e });
      }
    }
    std::sort(longE.begin(), longE.end());
    std::size_t removed = 0;
    for (const auto& [l, e] : longE)
    {
      (void)l;
      ctx.poll();
      if (ctx.atVertexCap())
      {
        return fixed;
      }
      const int a = e[0], b = e[1];
      if (mesh.vertexTet[a] < 0 || mesh.vertexTet[b] < 0)
      {
        continue;
      }
      // The new point may come as close as the shortest edge allowed (the cycles keep 0.5).
      // Where it would come closer (a long chord passing a vertex), the edge may go by a swap.
      removed += splitEdge(ctx, a, b, floorQuality, limits.shortest) >= 0 ||
        removeEdgeBySwap(ctx, a, b, floorQuality, limits);
    }
    fixed += removed;
    if (removed == 0)
    {
      break;
    }
  }
  return fixed;
}

namespace
{
/// Adds the wall time since the last lap to one of the stats' operator totals.
class Lap
{
public:
  void to(double& total)
  {
    const auto now = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(now - last).count();
    last = now;
  }

private:
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
};
} // namespace

std::size_t optimizationCycle(
  AdaptContext& ctx, const OptimizationBands& bands, const std::function<void(double)>& stepDone)
{
  auto step = [&](double share)
  {
    if (stepDone)
    {
      stepDone(share);
    }
  };
  Lap lap;
  MutableTetMesh& mesh = ctx.mesh;
  std::size_t changes = 0;
  // Only edges with an end changed since the previous lists: the others were tried then in
  // the same surroundings and would fail again.
  const std::uint64_t since = ctx.sweeps.edges;
  ctx.sweeps.edges = mesh.changeClock;
  std::vector<std::array<int, 2>> edges;
  touchedEdges(mesh, since, edges);
  std::vector<std::pair<double, std::array<int, 2>>> longE, shortE;
  for (const auto& e : edges)
  {
    const double l = ctx.edgeLength(e[0], e[1]);
    // A split depends on the edge's shell only: a changed shell tet changed both ends.
    if (l > bands.splitAbove && mesh.changedSince(e[0], since) && mesh.changedSince(e[1], since))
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
    if (ctx.atVertexCap())
    {
      ctx.sweeps.edges = 0; // edges left untried
      break;
    }
    changes += splitEdge(ctx, e[0], e[1], 0.0, 0.5) >= 0 ? 1 : 0;
  }
  lap.to(ctx.stats.splitSeconds);
  step(0.1);
  for (const auto& [l, e] : shortE)
  {
    ctx.poll();
    if (mesh.vertexTet[e[0]] < 0 || mesh.vertexTet[e[1]] < 0)
    {
      continue;
    }
    const double floorQ = 0.15;
    // Interior edges merge at their midpoint first: collapsing onto an end left 1.5% of the
    // edges just short (0.63-0.70) on cube-linear, each end collapse making a too-long edge
    // or a poor tet on the far side; halfway splits the stretch between both balls.
    if (collapseShortEdge(ctx, e[0], e[1], floorQ, bands.maxCollapsedLength))
    {
      ++changes;
    }
    else if (bands.lengthenShort &&
      (mesh.kind[e[0]] != VertexKind::Interior || mesh.kind[e[1]] != VertexKind::Interior) &&
      (lengthenEdge(ctx, e[0], e[1], bands.collapseBelow, floorQ) ||
        lengthenEdge(ctx, e[1], e[0], bands.collapseBelow, floorQ)))
    {
      // A collapse would make a tet below the floor (typically a surface point next to a
      // ridge): the edge is lengthened instead.
      ++changes;
    }
  }
  lap.to(ctx.stats.collapseSeconds);
  step(0.2);
  // Boundary slivers the volume swaps cannot reach (BoundarySlivers.h), before the swaps so
  // that they re-connect around the new surface edges.
  changes += boundarySliverSweep(ctx, 0.1);
  for (int k = 0; k < 2; ++k)
  {
    changes += reconnectionSweep(ctx, bands.swapBelow, 1e-3, bands.keepLengths);
  }
  lap.to(ctx.stats.swapSeconds);
  step(0.55);
  if (ctx.options.smooth)
  {
    for (int k = 0; k < bands.smoothSweeps; ++k)
    {
      smoothingSweep(ctx, bands.smoothBelow, { bands.smoothMeanAbove, bands.keepLengths });
    }
    lap.to(ctx.stats.smoothSeconds);
    step(0.85);
    reconnectionSweep(ctx, bands.swapBelow, 1e-3, bands.keepLengths);
    lap.to(ctx.stats.swapSeconds);
  }
  return changes;
}

} // namespace metricalign
