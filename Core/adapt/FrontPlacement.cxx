#include "adapt/FrontPlacement.h"

#include "adapt/CavityInsertion.h"
#include "adapt/MeshOptimization.h"
#include "adapt/PointPlacement.h"

#include <algorithm>
#include <deque>

namespace metricalign
{

namespace
{
/// Inserted points after which the front first retries removing the coarse input's points.
constexpr std::size_t kFirstCoarseRemovalAfter = 256;
} // namespace

std::size_t placeFromFrontFaces(AdaptContext& ctx, bool aligned)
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
  std::size_t nextCoarseRemoval = kFirstCoarseRemovalAfter;
  std::vector<int> newTets;
  while (!front.empty() && !ctx.atVertexCap())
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
    countInsertStatus(ctx.stats, s);
    if (s != InsertStatus::Inserted)
    {
      continue;
    }
    ctx.reportPlacedPoints(++inserted);
    if (inserted == nextCoarseRemoval)
    {
      // Coarse points the cleanup left (kCoarseRemovalFloorQuality) get neighbours to
      // collapse onto as the front arrives; a doubling schedule keeps the scans O(log n).
      nextCoarseRemoval *= 2;
      removeCoarseInputPoints(ctx, kCoarseRemovalFloorQuality, 1);
    }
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

} // namespace metricalign
