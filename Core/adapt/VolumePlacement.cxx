#include "adapt/VolumePlacement.h"

#include "adapt/CavityInsertion.h"
#include "adapt/PointPlacement.h"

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
    for (int t : newTets)
    {
      const int lp = mesh.localIndex(t, pv);
      const int n = mesh.neighbours[t][lp];
      if (n >= 0 && mesh.faceTag[t][lp] < 0)
      {
        for (int j = 0; j < 4; ++j)
        {
          if (mesh.neighbours[n][j] == t)
          {
            front.push_back({ n, j, mesh.faceKey(n, j) });
          }
        }
      }
    }
  }
  return inserted;
}

std::size_t placeOrthogonal(AdaptContext& ctx)
{
  MutableTetMesh& mesh = ctx.mesh;
  std::deque<int> front;
  for (int v = 0; v < static_cast<int>(mesh.points.size()); ++v)
  {
    if (mesh.kind[v] != VertexKind::Interior && mesh.vertexTet[v] >= 0)
    {
      front.push_back(v);
    }
  }
  const double s = ctx.options.orthogonalSpacing;
  const double minDist = ctx.options.minPointDistance * s;
  std::size_t inserted = 0;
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
      const InsertStatus st = insertPoint(ctx, p, mesh.vertexTet[v], minDist, &pv);
      count(ctx, st);
      if (st == InsertStatus::Inserted)
      {
        ++inserted;
        front.push_back(pv);
      }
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
