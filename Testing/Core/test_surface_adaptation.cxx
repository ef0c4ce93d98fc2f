// Tests of the boundary surface adaptation (SurfaceAdaptation.h): its predicted point count
// and the point budget that stops the splits where the metric is far finer across the surface
// than its triangulation can follow.
#include "test_adapt_meshes.h"

#include "adapt/AdaptContext.h"
#include "adapt/BoundaryModel.h"
#include "adapt/SurfaceAdaptation.h"
#include "mesh/BackgroundMesh.h"
#include "metric/AnalyticMetric.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace metricalign;

namespace
{
/// A 4^3 box with its boundary model and the given metric.
struct SurfaceFixture
{
  testmesh::Mesh box = testmesh::box(4, 4, 4);
  MutableTetMesh mesh;
  BoundaryModel boundary;
  AnalyticMetric metric;
  AdaptOptions options;
  AdaptStats stats;
  NullProgress progress;
  AdaptContext ctx{ mesh, boundary, metric, options, stats, progress };

  explicit SurfaceFixture(const AnalyticMetric& m)
    : metric(m)
  {
    EXPECT_TRUE(mesh.build(box.points, box.tets, nullptr));
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
    {
      mesh.setMetric(static_cast<int>(v), metric.at(mesh.points[v]));
    }
    boundary.build(mesh, 30.0, nullptr, nullptr);
    ctx.maxVertices = 10000000;
  }
};

/// A grid with its vertex metrics interpolated from themselves (as the CLI's passes see their
/// input), its boundary model built.
struct InterpolatedSurfaceFixture
{
  testmesh::Mesh grid;
  std::vector<Metric> vertexMetrics;
  BackgroundMesh background;
  MutableTetMesh mesh;
  BoundaryModel boundary;
  AdaptOptions options;
  AdaptStats stats;
  NullProgress progress;
  AdaptContext ctx{ mesh, boundary, background, options, stats, progress };

  InterpolatedSurfaceFixture(const testmesh::Mesh& g, const std::vector<Metric>& metrics)
    : grid(g)
    , vertexMetrics(metrics)
    , background(TetMesh{ grid.points, grid.tets }, vertexMetrics)
  {
    EXPECT_TRUE(mesh.build(grid.points, grid.tets, nullptr));
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
    {
      mesh.setMetric(static_cast<int>(v), vertexMetrics[v]);
    }
    boundary.build(mesh, 30.0, nullptr, nullptr);
    ctx.maxVertices = 10000000;
  }
};
} // namespace

TEST(SurfaceAdaptation, PredictsThePointsOfAUniformSurface)
{
  // The unit box's surface (area 6) in a uniform metric h = 0.05: 6 / (h^2 sqrt(3)/4)
  // unit equilateral triangles, about half as many points.
  SurfaceFixture f(AnalyticMetric(AnalyticMetricKind::Uniform, 0.05, 0.05));
  const double expected = 0.5 * 6.0 / (0.05 * 0.05 * std::sqrt(3.0) / 4.0);
  EXPECT_NEAR(predictSurfaceVertexCount(f.mesh), expected, 1e-6 * expected);
}

TEST(SurfaceAdaptation, AFollowableMetricDoesNotReachTheBudget)
{
  SurfaceFixture f(AnalyticMetric(AnalyticMetricKind::CubeLinear, 0.01, 0.1));
  adaptSurface(f.ctx);
  EXPECT_TRUE(f.stats.surfaceBudgetMessage.empty()) << f.stats.surfaceBudgetMessage;
}

TEST(SurfaceAdaptation, SplitsStopAtTheBudgetWhereTheMetricIsFinerAcrossThanTheSurfaceFollows)
{
  // A curved 10^4:1 layer (polar-1, h = 1e-5 across the cylinder r = 0.5, 0.1 along) over a
  // 4^3 box's triangulation: where it crosses the faces z = 0 and z = 1, midpoint splits
  // refine isotropically around it and would not end.
  // (This one ends near 150k points; a tight cap keeps the test short.)
  SurfaceFixture f(AnalyticMetric(AnalyticMetricKind::Polar1, 1e-5, 0.1));
  const std::size_t before = f.mesh.points.size();
  const double predicted = predictSurfaceVertexCount(f.mesh);
  f.options.surfaceVertexCapFactor = 5000.0 / predicted;
  adaptSurface(f.ctx);
  EXPECT_FALSE(f.stats.surfaceBudgetMessage.empty());
  EXPECT_NE(f.stats.surfaceBudgetMessage.find("boundary surface"), std::string::npos);
  const double budget = std::max(1000.0, f.options.surfaceVertexCapFactor * predicted);
  EXPECT_LE(static_cast<double>(f.mesh.points.size()), static_cast<double>(before) + budget);
  // It counts the points the splits added, not the input's volume points with them.
  EXPECT_NE(f.stats.surfaceBudgetMessage.find(
              "after adding " + std::to_string(f.mesh.points.size() - before) + " points"),
    std::string::npos)
    << f.stats.surfaceBudgetMessage;
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<int> remap(f.mesh.points.size(), -1);
  for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
  {
    if (f.mesh.vertexTet[v] >= 0)
    {
      remap[v] = static_cast<int>(points.size());
      points.push_back(f.mesh.points[v]);
    }
  }
  for (std::size_t t = 0; t < f.mesh.tets.size(); ++t)
  {
    if (f.mesh.alive(static_cast<int>(t)))
    {
      const auto& v = f.mesh.tets[t];
      tets.push_back({ { remap[v[0]], remap[v[1]], remap[v[2]], remap[v[3]] } });
    }
  }
  const testmesh::Validity validity = testmesh::checkValidity(points, tets);
  EXPECT_EQ(validity.nonPositive, 0u);
  EXPECT_EQ(validity.nonManifold, 0u);
}

TEST(SurfaceAdaptation, ALayerMeetingAWallLeavesFewShortBoundaryEdges)
{
  // Cube-linear (h0 = 0.001) interpolated from a 10^3 box's vertices, as the CLI's first pass
  // sees it: the layer z = 0.5 crosses the four side faces. The splits refine the coarse
  // triangles isotropically there; the collapses must then be able to remove the points left
  // a fraction of a unit apart along the layer, through the needle tets behind the surface
  // (with a floor of 1e-3 on those tets, 20% of the boundary edges stayed below 0.5).
  const testmesh::Mesh box = testmesh::box(10, 10, 10);
  const AnalyticMetric analytic(AnalyticMetricKind::CubeLinear, 0.001, 0.1);
  std::vector<Metric> vertexMetrics;
  for (const Vec3& p : box.points)
  {
    vertexMetrics.push_back(analytic.at(p));
  }
  InterpolatedSurfaceFixture f(box, vertexMetrics);
  adaptSurface(f.ctx);
  std::vector<std::array<int, 2>> edges;
  boundaryEdges(f.mesh, edges);
  std::size_t shortEdges = 0;
  for (const auto& e : edges)
  {
    shortEdges += f.ctx.edgeLength(e[0], e[1]) < 0.5 ? 1 : 0;
  }
  ASSERT_GT(edges.size(), 5000u);
  EXPECT_LT(static_cast<double>(shortEdges), 0.06 * static_cast<double>(edges.size()))
    << shortEdges << " of " << edges.size() << " boundary edges below 0.5";
}

TEST(SurfaceAdaptation, AMetricFarFinerAcrossASlabThanItsInputEndsNearThePredictedPoints)
{
  // A slab 10 x 10 x 0.01 of 10 x 10 x 2 hexes, sizes 1, 1 and 1e-4 (the robustness sweep's
  // c09_aniso1e4_slab): on its side faces two long edges of each split triangle leave a
  // short edge between their midpoints. With the splits alone they made 10x the predicted
  // points before the budget stopped them, and left 2.8x on the surface, 16% of its edges
  // longer than sqrt 2; once the splits pass 2x, collapses between them keep the count down.
  testmesh::Mesh slab = testmesh::box(10, 10, 2);
  for (Vec3& p : slab.points)
  {
    p = Vec3(10.0 * p[0], 10.0 * p[1], 0.01 * p[2]);
  }
  const Metric sizes = Metric::fromSizes(Vec3(1.0, 1.0, 1e-4), Mat3::Identity());
  InterpolatedSurfaceFixture f(slab, std::vector<Metric>(slab.points.size(), sizes));
  const double predicted = predictSurfaceVertexCount(f.mesh);
  adaptSurface(f.ctx);
  EXPECT_TRUE(f.stats.surfaceBudgetMessage.empty()) << f.stats.surfaceBudgetMessage;
  std::vector<std::array<int, 2>> edges;
  boundaryEdges(f.mesh, edges);
  std::vector<char> onSurface(f.mesh.points.size(), 0);
  std::size_t surfacePoints = 0, longEdges = 0;
  for (const auto& e : edges)
  {
    longEdges += f.ctx.edgeLength(e[0], e[1]) > std::sqrt(2.0) ? 1 : 0;
    for (int v : e)
    {
      surfacePoints += onSurface[v] ? 0 : 1;
      onSurface[v] = 1;
    }
  }
  EXPECT_LT(static_cast<double>(surfacePoints), 1.5 * predicted)
    << surfacePoints << " surface points for " << predicted << " predicted";
  EXPECT_LT(static_cast<double>(longEdges), 0.01 * static_cast<double>(edges.size()))
    << longEdges << " of " << edges.size() << " boundary edges above sqrt 2";
}
