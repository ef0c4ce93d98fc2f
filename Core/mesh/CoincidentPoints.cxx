#include "mesh/CoincidentPoints.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace metricalign
{

namespace
{
using CellKey = std::array<std::int64_t, 3>;

struct CellKeyHash
{
  std::size_t operator()(const CellKey& k) const
  {
    // Large odd multipliers spread neighbouring cells over the table.
    const std::uint64_t h = static_cast<std::uint64_t>(k[0]) * 0x9E3779B97F4A7C15ull ^
      static_cast<std::uint64_t>(k[1]) * 0xC2B2AE3D27D4EB4Full ^ static_cast<std::uint64_t>(k[2]) * 0x165667B19E3779F9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

int findRoot(std::vector<int>& parent, int v)
{
  while (parent[v] != v)
  {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

void unite(std::vector<int>& parent, int a, int b)
{
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b)
  {
    // The smaller id becomes the representative: deterministic and stable.
    parent[std::max(a, b)] = std::min(a, b);
  }
}

bool coincident(const Vec3& a, const Vec3& b, double tolerance)
{
  return (a - b).cwiseAbs().maxCoeff() <= tolerance;
}
} // namespace

WeldResult findCoincidentPoints(const std::vector<Vec3>& points, double tolerance)
{
  const int n = static_cast<int>(points.size());
  WeldResult result;
  std::vector<int> parent(points.size());
  for (int v = 0; v < n; ++v)
  {
    parent[v] = v;
  }
  // Exact duplicates need a cell size too; any positive one works for them.
  const double cell = tolerance > 0.0 ? tolerance : 1.0;
  std::unordered_map<CellKey, std::vector<int>, CellKeyHash> grid;
  grid.reserve(points.size());
  auto keyOf = [cell](const Vec3& p) {
    return CellKey{ { static_cast<std::int64_t>(std::floor(p[0] / cell)),
      static_cast<std::int64_t>(std::floor(p[1] / cell)), static_cast<std::int64_t>(std::floor(p[2] / cell)) } };
  };
  for (int v = 0; v < n; ++v)
  {
    const Vec3& p = points[v];
    if (!p.allFinite())
    {
      continue;
    }
    const CellKey k = keyOf(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
    {
      for (std::int64_t dy = -1; dy <= 1; ++dy)
      {
        for (std::int64_t dz = -1; dz <= 1; ++dz)
        {
          const auto it = grid.find(CellKey{ { k[0] + dx, k[1] + dy, k[2] + dz } });
          if (it == grid.end())
          {
            continue;
          }
          for (int u : it->second)
          {
            if (coincident(points[u], p, tolerance))
            {
              unite(parent, u, v);
            }
          }
        }
      }
    }
    grid[k].push_back(v);
  }
  result.canonical.resize(points.size());
  for (int v = 0; v < n; ++v)
  {
    result.canonical[v] = findRoot(parent, v);
    result.weldedPoints += result.canonical[v] != v ? 1 : 0;
  }
  return result;
}

WeldResult weldCoincidentPoints(TetMesh& mesh, double tolerance, std::vector<std::size_t>* keptTets)
{
  WeldResult result = findCoincidentPoints(mesh.points, tolerance);
  if (keptTets)
  {
    keptTets->clear();
  }
  std::size_t kept = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    std::array<int, 4> tet = mesh.tets[t];
    for (int& v : tet)
    {
      v = result.canonical[static_cast<std::size_t>(v)];
    }
    std::array<int, 4> sorted = tet;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      ++result.droppedTets;
      continue;
    }
    mesh.tets[kept++] = tet;
    if (keptTets)
    {
      keptTets->push_back(t);
    }
  }
  mesh.tets.resize(kept);
  return result;
}

double relativeWeldTolerance(const std::vector<Vec3>& points, double relative)
{
  if (points.empty())
  {
    return 0.0;
  }
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : points)
  {
    if (p.allFinite())
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  return (hi[0] >= lo[0]) ? relative * (hi - lo).norm() : 0.0;
}

} // namespace metricalign
