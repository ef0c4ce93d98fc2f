#include "adapt/VolumePlacement.h"

#include "adapt/CavityInsertion.h"
#include "adapt/PointPlacement.h"

#include <algorithm>
#include <deque>

namespace metricalign
{

namespace
{
void count(AdaptContext& ctx, InsertStatus s)
{
  if (s == InsertStatus::TooClose)
  {
    ++ctx.stats.rejectedTooClose;
  }
  else if (s != InsertStatus::Inserted)
  {
    ++ctx.stats.rejectedOutside;
  }
}

std::size_t placeFromFaces(AdaptContext& ctx, bool aligned)
{
  MutableTetMesh& mesh = ctx.mesh;
  struct FrontFace
  {
    int tet;
    int local;
    std::array<int, 3> key;
  };
  std::deque<FrontFace> front;
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
  {
    if (!mesh.alive(t))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (mesh.faceTag[t][i] >= 0)
      {
        front.push_back({ t, i, mesh.faceKey(t, i) });
      }
    }
  }
  std::size_t inserted = 0;
  std::vector<int> newTets;
  while (!front.empty() && mesh.points.size() < ctx.maxVertices)
  {
    ctx.poll();
    const FrontFace f = front.front();
    front.pop_front();
    if (!mesh.alive(f.tet) || mesh.faceKey(f.tet, f.local) != f.key)
    {
      continue;
    }
    const auto& v = mesh.tets[f.tet];
    std::array<Vec3, 3> tri;
    int k = 0;
    for (int j = 0; j < 4; ++j)
    {
      if (j != f.local)
      {
        tri[k++] = mesh.points[v[j]];
      }
    }
    const Vec3 g = (tri[0] + tri[1] + tri[2]) / 3.0;
    const Metric m = ctx.metricAt(g);
    Vec3 p;
    if (!facePlacement(tri, mesh.points[v[f.local]], m, aligned, p))
    {
      continue;
    }
    int pv = -1;
    const InsertStatus s = insertPoint(ctx, p, f.tet, ctx.options.minPointDistance, &pv, &newTets);
    count(ctx, s);
    if (s != InsertStatus::Inserted)
    {
      continue;
    }
    ++inserted;
    // The new point's faces, each seen from its own new tet, join the front.
    for (int t : newTets)
    {
      const int lp = mesh.localIndex(t, pv);
      for (int j = 0; j < 4; ++j)
      {
        if (j != lp)
        {
          front.push_back({ t, j, mesh.faceKey(t, j) });
        }
      }
    }
  }
  return inserted;
}

std::size_t placeOrthogonal(AdaptContext& ctx)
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
        count(ctx, st);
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
} // namespace

std::size_t placeVolumePoints(AdaptContext& ctx)
{
  std::size_t n = 0;
  switch (ctx.options.placement)
  {
    case PointPlacement::Standard:
      n = placeFromFaces(ctx, false);
      break;
    case PointPlacement::Aligned:
      n = placeFromFaces(ctx, true);
      break;
    case PointPlacement::Orthogonal:
      n = placeOrthogonal(ctx);
      break;
  }
  ctx.stats.inserted += n;
  return n;
}

} // namespace metricalign
