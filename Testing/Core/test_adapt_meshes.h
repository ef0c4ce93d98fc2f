/// \file test_adapt_meshes.h
/// \brief Small input meshes for the adapter tests and benchmark: boxes and unions of cubes
/// split into positive Kuhn tets (6 per hex, conforming because every cube uses the same
/// diagonal), and a point-and-tet validity checker.
#pragma once

#include "adapt/Predicates.h"
#include "metric/Metric.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <vector>

namespace metricalign
{
namespace testmesh
{

struct Mesh
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
};

/// Grid of n^3 cells of [lo, hi]; keep(i, j, k) selects the cells (all by default).
inline Mesh box(int nx, int ny, int nz, const Vec3& lo = Vec3(0, 0, 0), const Vec3& hi = Vec3(1, 1, 1),
  const std::function<bool(int, int, int)>& keep = nullptr)
{
  Mesh m;
  auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.points.push_back(lo + Vec3(double(i) / nx * (hi[0] - lo[0]), double(j) / ny * (hi[1] - lo[1]),
                                  double(k) / nz * (hi[2] - lo[2])));
  static const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        if (keep && !keep(i, j, k))
        {
          continue;
        }
        for (const auto& p : perms)
        {
          std::array<int, 3> c{ { i, j, k } };
          std::array<int, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[p[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (tetVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
          {
            std::swap(t[2], t[3]);
          }
          m.tets.push_back(t);
        }
      }
  // Drop unused points (keep order) so the mesh has no orphan vertices.
  std::vector<int> used(m.points.size(), -1);
  for (const auto& t : m.tets)
    for (int v : t)
      used[v] = 0;
  Mesh out;
  for (std::size_t v = 0; v < m.points.size(); ++v)
  {
    if (used[v] == 0)
    {
      used[v] = static_cast<int>(out.points.size());
      out.points.push_back(m.points[v]);
    }
  }
  for (auto t : m.tets)
  {
    for (int& v : t)
      v = used[v];
    out.tets.push_back(t);
  }
  return out;
}

/// Validity report of a tet mesh.
struct Validity
{
  std::size_t nonPositive = 0;   ///< tets not certainly positive
  std::size_t nonManifold = 0;   ///< faces shared by 3+ tets
  std::size_t boundaryFaces = 0; ///< faces of one tet
  double volume = 0.0;
};

inline Validity checkValidity(const std::vector<Vec3>& p, const std::vector<std::array<int, 4>>& tets)
{
  Validity v;
  std::map<std::array<int, 3>, int> faces;
  for (const auto& t : tets)
  {
    if (!isPositiveTet(p[t[0]], p[t[1]], p[t[2]], p[t[3]]))
    {
      ++v.nonPositive;
    }
    v.volume += tetVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
    for (int i = 0; i < 4; ++i)
    {
      std::array<int, 3> f{};
      int k = 0;
      for (int j = 0; j < 4; ++j)
        if (j != i)
          f[k++] = t[j];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  for (const auto& [f, n] : faces)
  {
    if (n > 2)
      ++v.nonManifold;
    if (n == 1)
      ++v.boundaryFaces;
  }
  return v;
}

} // namespace testmesh
} // namespace metricalign
