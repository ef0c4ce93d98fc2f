#include "mesh/CoincidentPoints.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace metricalign
{

namespace
{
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

using IdIterator = std::vector<int>::iterator;

/// Unites the coincident points among ids [first, last). Points are split into runs whose
/// coordinate `axis` chains within the tolerance (consecutive sorted values at most tolerance
/// apart): two coincident points always share a run, on every axis. After the three axes the
/// runs are tiny (a point and its copies), and their pairs are tested directly. Cost
/// O(n log n), also on grids whose points share planes and lines.
void uniteCoincident(const std::vector<Vec3>& points, double tolerance, int axis, IdIterator first,
  IdIterator last, std::vector<int>& parent)
{
  if (axis == 3)
  {
    for (IdIterator a = first; a != last; ++a)
    {
      for (IdIterator b = a + 1; b != last; ++b)
      {
        if (coincident(points[*a], points[*b], tolerance))
        {
          unite(parent, *a, *b);
        }
      }
    }
    return;
  }
  std::sort(first, last, [&points, axis](int a, int b) {
    return points[a][axis] != points[b][axis] ? points[a][axis] < points[b][axis] : a < b;
  });
  IdIterator run = first;
  for (IdIterator k = first; k != last; ++k)
  {
    if (k + 1 == last || points[*(k + 1)][axis] - points[*k][axis] > tolerance)
    {
      if (k != run)
      {
        uniteCoincident(points, tolerance, axis + 1, run, k + 1, parent);
      }
      run = k + 1;
    }
  }
}
} // namespace

WeldResult findCoincidentPoints(const std::vector<Vec3>& points, double tolerance)
{
  const int n = static_cast<int>(points.size());
  WeldResult result;
  std::vector<int> parent(points.size());
  std::vector<int> ids;
  ids.reserve(points.size());
  for (int v = 0; v < n; ++v)
  {
    parent[v] = v;
    if (points[v].allFinite())
    {
      ids.push_back(v);
    }
  }
  uniteCoincident(points, std::max(tolerance, 0.0), 0, ids.begin(), ids.end(), parent);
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
