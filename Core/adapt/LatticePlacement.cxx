#include "adapt/LatticePlacement.h"

#include "adapt/CavityInsertion.h"
#include "adapt/PointPlacement.h"

#include <algorithm>
#include <deque>

namespace metricalign
{

OptimizationBands latticeOptimizationBands()
{
  // Keep the lattice: only repair what leaves [0.4, 2.5] or is really poor.
  OptimizationBands bands;
  bands.splitAbove = 2.0;
  bands.collapseBelow = 0.5;
  bands.maxCollapsedLength = 2.0;
  bands.swapBelow = 0.35;
  bands.smoothBelow = 0.4;
  return bands;
}

std::size_t placeLattice(AdaptContext& ctx)
{
  MutableTetMesh& mesh = ctx.mesh;
  // One seed per connected component, so that each component grows one consistent lattice
  // (seeds at every boundary point would grow lattices at incommensurate offsets that
  // collide). The seed is the centroid of the component's tet of densest metric, so the
  // lattice is regular where the metric asks for most points.
  std::deque<int> front;
  std::vector<int> component(mesh.tets.size(), -1);
  std::vector<int> seedTets;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (!mesh.alive(t) || component[t] >= 0)
    {
      continue;
    }
    const int c = static_cast<int>(seedTets.size());
    int best = t;
    double bestDensity = -1.0;
    std::vector<int> stack{ t };
    component[t] = c;
    while (!stack.empty())
    {
      const int u = stack.back();
      stack.pop_back();
      double density = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        density += mesh.sqrtDet[mesh.tets[u][i]];
        const int n = mesh.neighbours[u][i];
        if (n >= 0 && component[n] < 0)
        {
          component[n] = c;
          stack.push_back(n);
        }
      }
      if (density > bestDensity || (density == bestDensity && u < best))
      {
        bestDensity = density;
        best = u;
      }
    }
    seedTets.push_back(best);
  }
  for (int t : seedTets)
  {
    Vec3 g = Vec3::Zero();
    for (int v : mesh.tets[t])
    {
      g += 0.25 * mesh.points[v];
    }
    int pv = -1;
    if (insertPoint(ctx, g, t, 0.0, &pv) == InsertStatus::Inserted)
    {
      front.push_back(pv);
    }
  }
  const double s = ctx.options.orthogonalSpacing;
  const double minDist = ctx.options.minPointDistance * s;
  // Lattice parity: points an even number of steps from their seed are "heavy".
  const double heavy = ctx.options.orthogonalWeight * s * s;
  std::vector<signed char> parity(mesh.points.size(), -1);
  for (int v : front)
  {
    parity.resize(mesh.points.size(), -1);
    parity[v] = 0;
    ctx.weight.resize(mesh.points.size(), 0.0);
    ctx.weight[v] = heavy;
  }
  std::size_t inserted = 0;
  auto flood = [&]() {
    while (!front.empty() && mesh.points.size() < ctx.maxVertices)
    {
      const int v = front.front();
      front.pop_front();
      if (mesh.vertexTet[v] < 0)
      {
        continue;
      }
      const std::array<Vec3, 6> cand = orthogonalPlacement(mesh.points[v], mesh.metrics[v], s);
      for (const Vec3& p : cand)
      {
        ctx.poll();
        if (mesh.vertexTet[v] < 0)
        {
          break;
        }
        int pv = -1;
        const int par = parity[v] == 0 ? 1 : 0;
        const InsertStatus st = insertPoint(ctx, p, mesh.vertexTet[v], minDist, &pv, nullptr, par == 0 ? heavy : 0.0);
        countInsertStatus(ctx.stats, st);
        if (st == InsertStatus::Inserted)
        {
          ++inserted;
          parity.resize(mesh.points.size(), -1);
          parity[pv] = static_cast<signed char>(par);
          front.push_back(pv);
        }
      }
    }
  };
  flood();
  // Re-seed where the lattice did not reach (a flood can die against the boundary or be
  // cut off by a narrow passage): the centroid of a tet with an edge longer than 4, if it is
  // clear of every point by two metric units, starts a new flood. (Smaller gaps are left to
  // the optimisation's splits: a second lattice there would collide with the first.) Tets are scanned in index order (deterministic).
  for (int round = 0; round < 50 && mesh.points.size() < ctx.maxVertices; ++round)
  {
    std::size_t seeded = 0;
    const int nt = static_cast<int>(mesh.tets.size());
    for (int t = 0; t < nt; ++t)
    {
      ctx.poll();
      if (!mesh.alive(t))
      {
        continue;
      }
      const auto& v = mesh.tets[t];
      double longest = 0.0;
      for (int i = 0; i < 4; ++i)
      {
        for (int j = i + 1; j < 4; ++j)
        {
          longest = std::max(longest, ctx.edgeLength(v[i], v[j]));
        }
      }
      if (longest <= 4.0)
      {
        continue;
      }
      Vec3 g = Vec3::Zero();
      for (int w : v)
      {
        g += 0.25 * mesh.points[w];
      }
      int pv = -1;
      if (insertPoint(ctx, g, t, 2.0, &pv, nullptr, heavy) == InsertStatus::Inserted)
      {
        ++inserted;
        ++seeded;
        parity.resize(mesh.points.size(), -1);
        parity[pv] = 0;
        front.push_back(pv);
        flood();
      }
    }
    if (seeded == 0)
    {
      break;
    }
  }
  return inserted;
}
} // namespace metricalign
