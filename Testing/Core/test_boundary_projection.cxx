// Projection onto the input boundary: the nearest point of one patch, of the ridges, and
// nothing for a tag that no face carries.
#include "test_adapt_meshes.h"

#include "adapt/BoundaryModel.h"
#include "adapt/MutableTetMesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace metricalign
{
namespace
{

/// The tag of the boundary patch whose faces all lie on the plane coordinate k == value.
int patchTagOnPlane(const MutableTetMesh& mesh, int k, double value)
{
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      if (mesh.faceTag[t][f] < 0)
      {
        continue;
      }
      bool onPlane = true;
      for (int i = 0; i < 4; ++i)
      {
        onPlane = onPlane && (i == f || std::abs(mesh.points[mesh.tets[t][i]][k] - value) < 1e-12);
      }
      if (onPlane)
      {
        return mesh.faceTag[t][f];
      }
    }
  }
  return -1;
}

struct BoxBoundary : ::testing::Test
{
  MutableTetMesh mesh;
  BoundaryModel boundary;
  void SetUp() override
  {
    const testmesh::Mesh box = testmesh::box(6, 5, 4);
    ASSERT_TRUE(mesh.build(box.points, box.tets, nullptr));
    boundary.build(mesh, 30.0, nullptr, nullptr);
  }
};

TEST_F(BoxBoundary, SurfaceProjectionIsTheNearestPointOfThePatchAsked)
{
  const int bottom = patchTagOnPlane(mesh, 2, 0.0);
  const int side = patchTagOnPlane(mesh, 0, 1.0);
  ASSERT_GE(bottom, 0);
  ASSERT_GE(side, 0);
  ASSERT_NE(bottom, side);
  // Nearer to the side wall, but projected onto the bottom as asked.
  const Vec3 p(0.93, 0.37, 0.2);
  EXPECT_LT((boundary.projectToSurface(p, bottom) - Vec3(0.93, 0.37, 0.0)).norm(), 1e-12);
  EXPECT_LT((boundary.projectToSurface(p, side) - Vec3(1.0, 0.37, 0.2)).norm(), 1e-12);
  // Outside the box, beyond the patch's edge: its nearest point is on the patch's border.
  EXPECT_LT(
    (boundary.projectToSurface(Vec3(1.5, 0.4, -0.3), bottom) - Vec3(1.0, 0.4, 0.0)).norm(), 1e-12);
}

TEST_F(BoxBoundary, RidgeProjectionIsTheNearestPointOfTheBoxEdges)
{
  EXPECT_LT((boundary.projectToRidge(Vec3(0.3, 0.05, 0.02)) - Vec3(0.3, 0.0, 0.0)).norm(), 1e-12);
  EXPECT_LT((boundary.projectToRidge(Vec3(0.97, 0.6, 0.95)) - Vec3(1.0, 0.6, 1.0)).norm(), 1e-12);
  // The centre is sqrt(1/2) from each of the twelve edges.
  const Vec3 centre(0.5, 0.5, 0.5);
  EXPECT_NEAR((boundary.projectToRidge(centre) - centre).norm(), std::sqrt(0.5), 1e-12);
}

TEST_F(BoxBoundary, UnknownTagLeavesThePointWhereItIs)
{
  std::set<int> tags;
  for (const auto& t : mesh.faceTag)
  {
    tags.insert(t.begin(), t.end());
  }
  const int unknown = *tags.rbegin() + 1;
  const Vec3 p(0.2, 0.3, 0.4);
  EXPECT_EQ(boundary.projectToSurface(p, unknown), p);
}

} // namespace
} // namespace metricalign
