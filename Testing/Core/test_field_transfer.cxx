// Field transfer: exact for linear fields (inside and on the boundary), nearest boundary value
// outside, cell values by centroid, Morton order is a permutation.
#include "test_field_meshes.h"
#include "transfer/FieldTransfer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace metricalign;

namespace
{

BackgroundMesh sourceMesh(const TetMesh& mesh)
{
  return BackgroundMesh(mesh, std::vector<Metric>(mesh.points.size(), Metric()));
}

/// Three linear components per point.
std::vector<double> linearField(const std::vector<Vec3>& points)
{
  std::vector<double> v;
  for (const Vec3& p : points)
  {
    v.push_back(1.0 + 2.0 * p.x() - 3.0 * p.y() + 0.5 * p.z());
    v.push_back(-4.0 * p.x() + p.z());
    v.push_back(7.0);
  }
  return v;
}

std::vector<Vec3> centroids(const TetMesh& mesh)
{
  std::vector<Vec3> c;
  for (const auto& t : mesh.tets)
  {
    c.push_back(
      0.25 * (mesh.points[t[0]] + mesh.points[t[1]] + mesh.points[t[2]] + mesh.points[t[3]]));
  }
  return c;
}

} // namespace

TEST(FieldTransfer, ExactForLinearFields)
{
  const TetMesh source = fieldtest::kuhnBox(8, 0.25);
  const BackgroundMesh bg = sourceMesh(source);
  // Target: another perturbed lattice of the same box plus random interior points.
  TetMesh target = fieldtest::kuhnBox(5, 0.3, 1.0, 99);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i)
  {
    target.points.push_back(Vec3(u(rng), u(rng), u(rng)));
  }
  const TransferMap map = buildTransferMap(bg, target.points, {});
  EXPECT_EQ(map.outsidePoints, 0u);
  const std::vector<double> in = linearField(source.points);
  std::vector<double> out(3 * target.points.size());
  transferPointArray(map, in.data(), 3, out.data());
  const std::vector<double> expected = linearField(target.points);
  double err = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    err = std::max(err, std::abs(out[i] - expected[i]));
  }
  std::printf(
    "[ figures ] linear transfer max error %.3g over %zu points\n", err, target.points.size());
  EXPECT_LT(err, 1e-12);
}

TEST(FieldTransfer, OutsidePointsTakeTheNearestBoundaryValue)
{
  const TetMesh source = fieldtest::kuhnBox(4);
  const BackgroundMesh bg = sourceMesh(source);
  const std::vector<Vec3> targets{ Vec3(1.5, 0.3, 0.4), Vec3(0.2, -2.0, 0.7) };
  const TransferMap map = buildTransferMap(bg, targets, {});
  EXPECT_EQ(map.outsidePoints, 2u);
  EXPECT_NEAR(map.maxDistance, 2.0, 1e-12);
  const std::vector<double> in = linearField(source.points);
  std::vector<double> out(6);
  transferPointArray(map, in.data(), 3, out.data());
  const std::vector<double> expected = linearField({ Vec3(1.0, 0.3, 0.4), Vec3(0.2, 0.0, 0.7) });
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(out[i], expected[i], 1e-12);
  }
}

TEST(FieldTransfer, CellValuesByCentroid)
{
  const TetMesh source = fieldtest::kuhnBox(4, 0.2);
  const BackgroundMesh bg = sourceMesh(source);
  // Target = source itself: every centroid lies in its own tet.
  const TransferMap self = buildTransferMap(bg, {}, centroids(source));
  std::vector<double> ids(source.tets.size());
  for (std::size_t t = 0; t < ids.size(); ++t)
  {
    ids[t] = static_cast<double>(t);
  }
  std::vector<double> out(ids.size());
  transferCellArray(self, nullptr, ids.data(), 1, out.data());
  EXPECT_EQ(out, ids);
  // Tet -> parent cell map: 6 Kuhn tets per cube, parent = tet / 6; a refined target's
  // centroids all land in the parent cube of their own cube.
  std::vector<std::int64_t> parent(source.tets.size());
  for (std::size_t t = 0; t < parent.size(); ++t)
  {
    parent[t] = static_cast<std::int64_t>(t / 6);
  }
  std::vector<double> cubeValue(64);
  for (int c = 0; c < 64; ++c)
  {
    cubeValue[static_cast<std::size_t>(c)] = 10.0 * c;
  }
  const TetMesh unperturbed = fieldtest::kuhnBox(4);
  const TetMesh fine = fieldtest::kuhnBox(8);
  const BackgroundMesh bg2 = sourceMesh(unperturbed);
  const auto fineCentroids = centroids(fine);
  const TransferMap map = buildTransferMap(bg2, {}, fineCentroids);
  std::vector<double> cells(fine.tets.size() * 2);
  std::vector<double> two;
  for (double v : cubeValue)
  {
    two.push_back(v);
    two.push_back(-v);
  }
  transferCellArray(map, parent.data(), two.data(), 2, cells.data());
  for (std::size_t t = 0; t < fine.tets.size(); ++t)
  {
    const Vec3 c = fineCentroids[t] * 4.0;
    const int cube =
      (static_cast<int>(c.z()) * 4 + static_cast<int>(c.y())) * 4 + static_cast<int>(c.x());
    EXPECT_EQ(cells[2 * t], 10.0 * cube);
    EXPECT_EQ(cells[2 * t + 1], -10.0 * cube);
  }
}

TEST(FieldTransfer, MortonOrderIsAPermutation)
{
  const TetMesh mesh = fieldtest::kuhnBox(6, 0.3);
  std::vector<std::size_t> order = mortonOrder(mesh.points);
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    EXPECT_EQ(order[i], i);
  }
  EXPECT_TRUE(mortonOrder({}).empty());
}

TEST(FieldTransfer, EmptySourceGivesZeros)
{
  const BackgroundMesh bg(TetMesh{}, {});
  const TransferMap map = buildTransferMap(bg, { Vec3(0, 0, 0) }, { Vec3(0, 0, 0) });
  EXPECT_EQ(map.cellTets[0], -1);
  std::vector<double> in{ 5.0 };
  double out = 1.0;
  transferCellArray(map, nullptr, in.data(), 1, &out);
  EXPECT_EQ(out, 0.0);
}
