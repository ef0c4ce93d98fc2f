#include "mesh/BoundarySurface.h"
#include "mesh/TetMesh.h"

#include <gtest/gtest.h>

#include <set>

using namespace metricalign;

namespace
{

/// Unit cube split into 6 positive tets around the diagonal 0-6 (hexahedron numbering).
TetMesh cubeSixTets()
{
  TetMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(0, 0, 1),
    Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1) };
  mesh.tets = { { { 0, 1, 2, 6 } }, { { 0, 2, 3, 6 } }, { { 0, 3, 7, 6 } }, { { 0, 7, 4, 6 } },
    { { 0, 4, 5, 6 } }, { { 0, 5, 1, 6 } } };
  for (auto& t : mesh.tets)
  {
    if (tetVolume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) < 0)
    {
      std::swap(t[0], t[1]);
    }
  }
  return mesh;
}

} // namespace

TEST(TetMesh, FaceConventionIsOutward)
{
  TetMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
  mesh.tets = { { { 0, 1, 2, 3 } } };
  ASSERT_GT(signedVolume(mesh, 0), 0.0);
  const Vec3 centroid(0.25, 0.25, 0.25);
  for (int i = 0; i < 4; ++i)
  {
    const auto f = tetFace(mesh.tets[0], i);
    const Vec3 n =
      (mesh.points[f[1]] - mesh.points[f[0]]).cross(mesh.points[f[2]] - mesh.points[f[0]]);
    EXPECT_LT(n.dot(centroid - mesh.points[f[0]]), 0.0) << "face " << i;
    for (int v : f)
    {
      EXPECT_NE(v, mesh.tets[0][static_cast<std::size_t>(i)]);
    }
  }
}

TEST(TetMesh, AdjacencyOfCube)
{
  const TetMesh mesh = cubeSixTets();
  EXPECT_NEAR(totalVolume(mesh), 1.0, 1e-14);
  EXPECT_EQ(countNonPositiveTets(mesh), 0u);
  FaceAdjacencyStats stats;
  const auto nb = buildFaceAdjacency(mesh, stats);
  EXPECT_EQ(stats.boundaryFaces, 12u);
  EXPECT_EQ(stats.interiorFaces, 6u);
  EXPECT_EQ(stats.nonManifoldFaces, 0u);
  EXPECT_EQ(stats.misorientedFaces, 0u);
  for (std::size_t t = 0; t < nb.size(); ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const int n = nb[t][static_cast<std::size_t>(i)];
      if (n < 0)
      {
        continue;
      }
      // Symmetric, and the shared face really is shared.
      int back = 0;
      for (int j = 0; j < 4; ++j)
      {
        back += nb[static_cast<std::size_t>(n)][static_cast<std::size_t>(j)] == static_cast<int>(t);
      }
      EXPECT_EQ(back, 1);
      auto f = tetFace(mesh.tets[t], i);
      std::set<int> mine(f.begin(), f.end());
      std::set<int> theirs(mesh.tets[static_cast<std::size_t>(n)].begin(),
        mesh.tets[static_cast<std::size_t>(n)].end());
      for (int v : mine)
      {
        EXPECT_TRUE(theirs.count(v));
      }
    }
  }
  const auto boundary = extractBoundaryFaces(mesh, nb);
  ASSERT_EQ(boundary.size(), 12u);
  // Outward: sum of (area vector . centroid) = 3 * volume (divergence theorem), and each
  // normal points away from the cube centre.
  double flux = 0.0;
  for (const auto& f : boundary)
  {
    const Vec3 n =
      0.5 * (mesh.points[f[1]] - mesh.points[f[0]]).cross(mesh.points[f[2]] - mesh.points[f[0]]);
    const Vec3 c = (mesh.points[f[0]] + mesh.points[f[1]] + mesh.points[f[2]]) / 3.0;
    EXPECT_GT(n.dot(c - Vec3(0.5, 0.5, 0.5)), 0.0);
    flux += n.dot(c);
  }
  EXPECT_NEAR(flux, 3.0, 1e-13);
}

TEST(TetMesh, NonManifoldAndMisorientedFacesAreReported)
{
  TetMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1),
    Vec3(0.1, 0.1, 1) };
  // Three tets on the face (0,1,2): two above (overlapping), one below.
  mesh.tets = { { { 0, 1, 2, 3 } }, { { 0, 2, 1, 4 } }, { { 0, 1, 2, 5 } } };
  FaceAdjacencyStats stats;
  const auto nb = buildFaceAdjacency(mesh, stats);
  EXPECT_EQ(stats.nonManifoldFaces, 1u);
  EXPECT_EQ(stats.nonManifoldSides.size(), 3u);
  EXPECT_FALSE(stats.manifold());
  EXPECT_EQ(nb[0][3], -1);
  EXPECT_EQ(nb[1][3], -1);
  EXPECT_EQ(nb[2][3], -1);
  // Two tets on the same side of a shared face: linked but reported.
  TetMesh twin;
  twin.points = mesh.points;
  twin.tets = { { { 0, 1, 2, 3 } }, { { 0, 1, 2, 5 } } };
  const auto nb2 = buildFaceAdjacency(twin, stats);
  EXPECT_EQ(stats.misorientedFaces, 1u);
  EXPECT_EQ(stats.nonManifoldFaces, 0u);
  EXPECT_EQ(nb2[0][3], 1);
}

TEST(TetMesh, EmptyMesh)
{
  TetMesh mesh;
  FaceAdjacencyStats stats;
  EXPECT_TRUE(buildFaceAdjacency(mesh, stats).empty());
  EXPECT_TRUE(extractBoundaryFaces(mesh, {}).empty());
}
