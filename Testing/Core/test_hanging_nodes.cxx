#include "mesh/CellTetrahedralizer.h"
#include "mesh/HangingNodes.h"

#include <gtest/gtest.h>

#include <map>

using namespace metricalign;

namespace
{
/// A cube [0,1]^3 of one hexahedron next to the cubes of [1, 1 + 0.5 n] x [0,1]^2 split into
/// hexahedra of size 1/n (n = 1: one cube, the grids conform; n = 2: four small cubes share
/// the coarse cube's face, whose 5 extra points hang), tetrahedralised.
TetMesh coarseNextToFine(int n)
{
  std::vector<Vec3> points;
  std::map<std::array<int, 3>, std::int64_t> idOf; // in units of 1 / (2n)
  auto id = [&](int i, int j, int k)
  {
    const auto [at, added] = idOf.try_emplace({ i, j, k }, static_cast<std::int64_t>(points.size()));
    if (added)
    {
      points.emplace_back(i / (2.0 * n), j / (2.0 * n), k / (2.0 * n));
    }
    return at->second;
  };
  std::vector<std::int64_t> offsets{ 0 }, connectivity;
  std::vector<unsigned char> types;
  auto hex = [&](int i, int j, int k, int s)
  {
    for (const std::int64_t v : { id(i, j, k), id(i + s, j, k), id(i + s, j + s, k), id(i, j + s, k),
           id(i, j, k + s), id(i + s, j, k + s), id(i + s, j + s, k + s), id(i, j + s, k + s) })
    {
      connectivity.push_back(v);
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    types.push_back(kVtkHexahedron);
  };
  hex(0, 0, 0, 2 * n);
  for (int j = 0; j < n; ++j)
  {
    for (int k = 0; k < n; ++k)
    {
      hex(2 * n, 2 * j, 2 * k, 2);
    }
  }
  const CellArrays cells{ offsets.data(), connectivity.data(), types.data(), types.size() };
  return tetrahedralizeCells(points, cells).mesh;
}
} // namespace

TEST(HangingNodes, AConformingGridHasNone)
{
  const HangingNodes found = findHangingNodes(coarseNextToFine(1));
  EXPECT_EQ(found.count, 0u);
  EXPECT_EQ(found.example, -1);
}

TEST(HangingNodes, TheFinerFacesExtraPointsHangOnTheCoarseFace)
{
  const TetMesh mesh = coarseNextToFine(2);
  const HangingNodes found = findHangingNodes(mesh);
  EXPECT_EQ(found.count, 5u); // 4 edge midpoints and the centre of the shared face x = 1
  ASSERT_GE(found.example, 0);
  EXPECT_NEAR(mesh.points[static_cast<std::size_t>(found.example)][0], 1.0, 1e-12);
}
