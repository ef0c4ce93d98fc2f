// Tests of the removal of boundary slivers (BoundarySlivers.h): flat tets whose vertices all lie
// on a slightly curved boundary, next to a kept ridge.
#include "adapt/AdaptContext.h"
#include "adapt/BoundaryModel.h"
#include "adapt/BoundarySlivers.h"
#include "adapt/LocalReconnection.h"
#include "adapt/Predicates.h"
#include "metric/AnalyticMetric.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace metricalign;

namespace
{
/// A hand-made mesh with its boundary model and a uniform isotropic metric.
struct SliverFixture
{
  MutableTetMesh mesh;
  BoundaryModel boundary;
  AnalyticMetric metric{ AnalyticMetricKind::Uniform, 0.5, 0.5 };
  AdaptOptions options;
  AdaptStats stats;
  NullProgress progress;
  AdaptContext ctx{ mesh, boundary, metric, options, stats, progress };

  SliverFixture(const std::vector<Vec3>& points, std::vector<std::array<int, 4>> tets)
  {
    for (auto& t : tets)
    {
      if (orient3dSign(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
      {
        std::swap(t[2], t[3]);
      }
    }
    EXPECT_TRUE(mesh.build(points, tets, nullptr));
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
    {
      mesh.setMetric(static_cast<int>(v), metric.at(mesh.points[v]));
    }
    boundary.build(mesh, 30.0, nullptr, nullptr);
  }

  double minQuality()
  {
    double q = 1.0;
    for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
    {
      if (mesh.alive(t))
      {
        q = std::min(q, ctx.tetQuality(t));
      }
    }
    return q;
  }

  /// Tagged domain-boundary faces: sorted vertex key -> tag.
  std::map<std::array<int, 3>, int> boundaryFaces() const
  {
    std::map<std::array<int, 3>, int> faces;
    for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
    {
      for (int i = 0; i < 4 && mesh.alive(t); ++i)
      {
        if (mesh.neighbours[t][i] < 0)
        {
          faces[mesh.faceKey(t, i)] = mesh.faceTag[t][i];
        }
      }
    }
    return faces;
  }

  double area(const std::array<int, 3>& f) const
  {
    const auto& p = mesh.points;
    return 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).norm();
  }

  /// Area per tag of the boundary.
  /// Each tag's boundary area is what it was (within 0.1%), and no tag appeared or vanished.
  void expectAreasKept(const std::map<int, double>& before) const
  {
    const std::map<int, double> after = areaByTag();
    ASSERT_EQ(after.size(), before.size());
    for (const auto& [tag, a] : before)
    {
      ASSERT_EQ(after.count(tag), 1u);
      EXPECT_NEAR(after.at(tag), a, 1e-3 * a) << "tag " << tag;
    }
  }

  std::map<int, double> areaByTag() const
  {
    std::map<int, double> out;
    for (const auto& [f, tag] : boundaryFaces())
    {
      out[tag] += area(f);
    }
    return out;
  }

  /// Ridge edges among the boundary edges.
  std::vector<std::array<int, 2>> ridges() const
  {
    std::vector<std::array<int, 2>> out;
    for (const auto& [f, tag] : boundaryFaces())
    {
      (void)tag;
      for (int i = 0; i < 3; ++i)
      {
        const int a = f[i], b = f[(i + 1) % 3];
        if (boundary.isRidgeEdge(a, b))
        {
          out.push_back({ { std::min(a, b), std::max(a, b) } });
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  /// Number of domain-boundary faces containing edge (a, b).
  int facesOnEdge(int a, int b) const
  {
    int n = 0;
    for (const auto& [f, tag] : boundaryFaces())
    {
      (void)tag;
      n += (f[0] == a || f[1] == a || f[2] == a) && (f[0] == b || f[1] == b || f[2] == b) ? 1 : 0;
    }
    return n;
  }

  /// Every tet positive, adjacency consistent, every face tagged on the domain boundary, the
  /// given ridges still covered by two boundary faces each.
  void expectValid(const std::vector<std::array<int, 2>>& ridgesBefore)
  {
    std::string why;
    EXPECT_TRUE(mesh.checkConsistency(&why)) << why;
    for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
    {
      if (mesh.alive(t))
      {
        const auto& v = mesh.tets[t];
        EXPECT_GT(
          orient3dSign(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]], mesh.points[v[3]]),
          0);
      }
    }
    for (const auto& [f, tag] : boundaryFaces())
    {
      EXPECT_GE(tag, 0);
    }
    for (const auto& e : ridgesBefore)
    {
      EXPECT_EQ(facesOnEdge(e[0], e[1]), 2) << "ridge " << e[0] << "-" << e[1];
    }
  }
};

// Ridge R0-R1-R2 (R1 pushed out of the line by 0.003 in the base plane: a kept turn), base quad
// (R0, R1, R2, S) bent by 5.7 degrees (S raised 0.1), apex T. The base triangulated through the
// diagonal R0-R2 has the degenerate boundary triangle (R0, R1, R2) and the sliver (R0, R1, R2, T).
enum : int
{
  R0 = 0,
  R1 = 1,
  R2 = 2,
  S = 3,
  T = 4
};
SliverFixture ridgeSliver()
{
  const std::vector<Vec3> p{ Vec3(0, 0, 0), Vec3(0.5, -0.003, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0.1),
    Vec3(0.5, 0, 1) };
  return SliverFixture(p, { { { R0, R1, R2, T } }, { { R0, R2, S, T } } });
}
} // namespace

TEST(BoundarySlivers, RidgeSliverIsBuiltAsIntended)
{
  SliverFixture f = ridgeSliver();
  EXPECT_TRUE(f.boundary.isRidgeEdge(R0, R1));
  EXPECT_TRUE(f.boundary.isRidgeEdge(R1, R2));
  EXPECT_FALSE(f.boundary.isRidgeEdge(R0, R2)) << "the diagonal lies inside the base patch";
  EXPECT_NE(f.mesh.kind[R1], VertexKind::Surface);
  EXPECT_LT(f.minQuality(), 0.05);
}

TEST(BoundarySlivers, ExistingOperatorsLeaveTheRidgeSliver)
{
  SliverFixture f = ridgeSliver();
  // The planar-patch flip needs the faces coplanar within 2 degrees; volume swaps need an
  // interior edge. Both refuse: the sliver stays.
  EXPECT_FALSE(swapBoundaryEdge(f.ctx, R0, R2, 1e-3));
  reconnectionSweep(f.ctx, 0.8, 1e-3);
  EXPECT_LT(f.minQuality(), 0.05);
}

TEST(BoundarySlivers, FlipRemovesTheRidgeSliverAndKeepsTheRidge)
{
  SliverFixture f = ridgeSliver();
  const auto ridges = f.ridges();
  const auto areaBefore = f.areaByTag();
  const double qBefore = f.minQuality();
  ASSERT_FALSE(ridges.empty());
  EXPECT_FALSE(flipBoundaryEdge(f.ctx, R0, R1, BoundarySliverRules{})) << "ridge edges never flip";
  EXPECT_EQ(boundarySliverSweep(f.ctx, 0.2), 1u);
  EXPECT_GT(f.minQuality(), 0.3) << "was " << qBefore;
  std::vector<int> shell;
  f.mesh.shell(R0, R2, shell);
  EXPECT_TRUE(shell.empty()) << "the edge skipping R1 is gone";
  f.mesh.shell(R1, S, shell);
  EXPECT_EQ(shell.size(), 2u) << "replaced by the edge from the ridge vertex to the far apex";
  EXPECT_EQ(f.boundaryFaces().size(), 6u);
  // The base moved by less than the sliver's thickness: its area within 0.1%, tags the same.
  f.expectAreasKept(areaBefore);
  f.expectValid(ridges);
}

TEST(BoundarySlivers, FlipRefusedBeyondTheDeviationBound)
{
  SliverFixture f = ridgeSliver();
  BoundarySliverRules strict;
  strict.maxDeviation = 1e-4; // the base would move by 3e-4 of the edge
  EXPECT_FALSE(flipBoundaryEdge(f.ctx, R0, R2, strict));
  EXPECT_LT(f.minQuality(), 0.05);
  f.options.surfaceFlips = false;
  EXPECT_EQ(boundarySliverSweep(f.ctx, 0.2), 0u) << "surface flips disabled";
}

namespace
{
// Roof: faces (A, B, P) and (A, B, M) meet at the edge A-B, bent by 0.6 degrees (not a ridge);
// the flat tet (A, B, P, M) lies on them, the tets (A, P, M, C) and (B, P, M, C) above it.
enum : int
{
  A = 0,
  B = 1,
  P = 2,
  M = 3,
  C = 4
};
SliverFixture roofSliver()
{
  const std::vector<Vec3> p{ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0.005),
    Vec3(0.5, -1, 0.005), Vec3(0.5, 0, 1) };
  return SliverFixture(p, { { { A, B, P, M } }, { { A, P, M, C } }, { { B, P, M, C } } });
}
} // namespace

TEST(BoundarySlivers, PeelRemovesATetLyingOnTwoFacesOfOnePatch)
{
  SliverFixture f = roofSliver();
  ASSERT_FALSE(f.boundary.isRidgeEdge(A, B));
  const auto ridges = f.ridges();
  const auto areaBefore = f.areaByTag();
  EXPECT_LT(f.minQuality(), 0.05);
  EXPECT_FALSE(swapBoundaryEdge(f.ctx, A, B, 1e-3)) << "a shell of one tet: no planar-patch flip";
  EXPECT_EQ(boundarySliverSweep(f.ctx, 0.2), 1u);
  EXPECT_EQ(f.mesh.liveTetCount(), 2u);
  EXPECT_GT(f.minQuality(), 0.2);
  std::vector<int> shell;
  f.mesh.shell(A, B, shell);
  EXPECT_TRUE(shell.empty());
  // Faces (A, P, M) and (B, P, M) are now the roof, with its tag.
  const auto faces = f.boundaryFaces();
  EXPECT_EQ(faces.size(), 6u);
  ASSERT_EQ(faces.count(sortedKey(A, P, M)), 1u);
  ASSERT_EQ(faces.count(sortedKey(B, P, M)), 1u);
  EXPECT_EQ(faces.at(sortedKey(A, P, M)), faces.at(sortedKey(B, P, M)));
  f.expectAreasKept(areaBefore);
  f.expectValid(ridges);
}

TEST(BoundarySlivers, PeelRefusedWhenTheRoofIsAFold)
{
  // Raised to 0.2 the tet is 20% of the edge thick: removing it would cut the surface.
  const std::vector<Vec3> p{ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1, 0.2), Vec3(0.5, -1, 0.2),
    Vec3(0.5, 0, 1) };
  SliverFixture f(p, { { { A, B, P, M } }, { { A, P, M, C } }, { { B, P, M, C } } });
  ASSERT_FALSE(f.boundary.isRidgeEdge(A, B));
  int t = -1;
  for (int s = 0; s < 3; ++s)
  {
    t = f.mesh.localIndex(s, C) < 0 ? s : t;
  }
  ASSERT_GE(t, 0);
  EXPECT_FALSE(peelBoundaryTet(f.ctx, t, BoundarySliverRules{}));
  EXPECT_EQ(f.mesh.liveTetCount(), 3u);
}
