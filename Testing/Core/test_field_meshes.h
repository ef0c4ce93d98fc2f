// Meshes for the field tests (Hessian recovery, multiscale metric, field transfer): a Kuhn-split
// lattice of the box [0, L]^3, optionally with a deterministic random perturbation of its points.
#pragma once

#include "mesh/TetMesh.h"

#include <random>

namespace metricalign
{
namespace fieldtest
{

/// n^3 cubes of side L/n, each split into the 6 Kuhn tets around its main diagonal. With
/// perturbation > 0, interior points move by up to perturbation * h per axis and boundary
/// points within their face/edge (corners stay), all from a fixed seed.
inline TetMesh kuhnBox(int n, double perturbation = 0.0, double length = 1.0, unsigned seed = 7)
{
  TetMesh mesh;
  const double h = length / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        Vec3 p(i * h, j * h, k * h);
        const int idx[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          const double d = u(rng) * perturbation * h;
          if (idx[a] > 0 && idx[a] < n)
          {
            p[a] += d;
          }
        }
        mesh.points.push_back(p);
      }
    }
  }
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        auto corner = [&](int b)
        { return id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)); };
        for (const auto& path : paths)
        {
          std::array<int, 4> tet{ { corner(0), corner(path[0]), corner(path[1]), corner(7) } };
          mesh.tets.push_back(tet);
          if (signedVolume(mesh, static_cast<int>(mesh.tets.size()) - 1) < 0)
          {
            std::swap(mesh.tets.back()[1], mesh.tets.back()[2]);
          }
        }
      }
    }
  }
  return mesh;
}

} // namespace fieldtest
} // namespace metricalign
