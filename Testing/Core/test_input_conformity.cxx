// Tests of InputPoints (Auto / Replace / Keep) and the input conformity it is decided on.
#include "test_adapt_meshes.h"

#include "adapt/InputConformity.h"
#include "adapt/MeshAdapter.h"
#include "metric/AnalyticMetric.h"

#include <gtest/gtest.h>

using namespace metricalign;

namespace
{
AdaptResult adapt(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets,
  const MetricField& metric, PointPlacement placement, InputPoints inputPoints)
{
  AdaptInput in;
  in.points = &points;
  in.tets = &tets;
  in.metric = &metric;
  AdaptOptions o;
  o.placement = placement;
  o.inputPoints = inputPoints;
  NullProgress np;
  return adaptMesh(in, o, np);
}

void expectValidBox(const AdaptResult& r)
{
  ASSERT_TRUE(r.ok) << r.message;
  const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
  EXPECT_EQ(v.nonPositive, 0u);
  EXPECT_EQ(v.nonManifold, 0u);
  EXPECT_NEAR(v.volume, 1.0, 1e-9);
}

/// One standard pass from the coarse box: an input that conforms to `metric`.
AdaptResult adaptedBox(const MetricField& metric)
{
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  return adapt(box.points, box.tets, metric, PointPlacement::Standard, InputPoints::Replace);
}
} // namespace

TEST(InputConformity, AutoKeepsTheInputOfASecondPassAndAdaptsItInPlace)
{
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.2);
  const AdaptResult first = adaptedBox(metric);
  expectValidBox(first);
  ASSERT_GT(first.stats.edgesInBand, 0.9);
  const AdaptResult second = adapt(first.points, first.tets, metric, PointPlacement::Standard, InputPoints::Auto);
  expectValidBox(second);
  EXPECT_TRUE(second.stats.inputPointsKept);
  EXPECT_EQ(second.stats.placementUsed, "input");
  EXPECT_EQ(second.stats.inserted, 0u);
  EXPECT_NEAR(second.stats.inputEdgesInBand, first.stats.edgesInBand, 1e-12);
  EXPECT_NEAR(second.stats.inputMinQuality, first.stats.minQuality, 1e-12);
  EXPECT_LT(second.stats.inputAligned, 0.0) << "alignment is measured for orthogonal placement only";
  // In place, the optimiser only improves what it was given.
  EXPECT_GE(second.stats.edgesInBand, first.stats.edgesInBand - 0.01);
  EXPECT_GE(second.stats.minQuality, 0.5 * first.stats.minQuality);
}

TEST(InputConformity, AutoReplacesTheCoarseStartMesh)
{
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.2);
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AdaptResult r = adapt(box.points, box.tets, metric, PointPlacement::Standard, InputPoints::Auto);
  expectValidBox(r);
  EXPECT_FALSE(r.stats.inputPointsKept);
  EXPECT_EQ(r.stats.placementUsed, "standard");
  EXPECT_GT(r.stats.inserted, 0u);
  EXPECT_LT(r.stats.inputEdgesInBand, 0.9);
}

TEST(InputConformity, ReplaceReplacesEvenAConformingInput)
{
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.2);
  const AdaptResult first = adaptedBox(metric);
  const AdaptResult second = adapt(first.points, first.tets, metric, PointPlacement::Standard, InputPoints::Replace);
  expectValidBox(second);
  EXPECT_FALSE(second.stats.inputPointsKept);
  EXPECT_GT(second.stats.inserted, 0u);
}

TEST(InputConformity, KeepAdaptsTheCoarseStartMeshByLocalOperationsOnly)
{
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.2, 0.2);
  const testmesh::Mesh box = testmesh::box(3, 3, 3);
  const AdaptResult r = adapt(box.points, box.tets, metric, PointPlacement::Standard, InputPoints::Keep);
  expectValidBox(r);
  EXPECT_TRUE(r.stats.inputPointsKept);
  EXPECT_EQ(r.stats.inserted, 0u);
  EXPECT_GT(r.stats.split, 0u);
  EXPECT_GT(r.stats.edgesInBand, r.stats.inputEdgesInBand + 0.3);
}

TEST(InputConformity, KeepRepairsANonConformingInputWithoutTheConformingInputsLimits)
{
  // A coarse box kept by force under a graded layer: its cycles repair it as a re-placed mesh
  // is repaired. Held to a conforming input's length limits they made 2.4x the predicted tets
  // with 59% of edges in band (a two-block grid under a sharp layer).
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.01, 0.2);
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AdaptResult r =
    adapt(box.points, box.tets, metric, PointPlacement::Standard, InputPoints::Keep);
  expectValidBox(r);
  EXPECT_TRUE(r.stats.inputPointsKept);
  EXPECT_FALSE(r.stats.inputConformed);
  EXPECT_GT(r.stats.edgesInBand, 0.9);
  EXPECT_LT(static_cast<double>(r.tets.size()), 1.5 * r.stats.predictedTets);
}

TEST(InputConformity, OrthogonalAutoReplacesAConformingButUnalignedInput)
{
  // Isotropic-looking in two directions but with distinct sizes: chance alignment is low.
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.2);
  const AdaptResult first = adaptedBox(metric);
  ASSERT_GT(first.stats.edgesInBand, 0.9);
  const AdaptResult second = adapt(first.points, first.tets, metric, PointPlacement::Orthogonal, InputPoints::Auto);
  expectValidBox(second);
  EXPECT_GE(second.stats.inputAligned, 0.0);
  EXPECT_LT(second.stats.inputAligned, 0.4);
  EXPECT_FALSE(second.stats.inputPointsKept);
}

TEST(InputConformity, OrthogonalAutoKeepsItsOwnLattice)
{
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.15);
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AdaptResult first = adapt(box.points, box.tets, metric, PointPlacement::Orthogonal, InputPoints::Auto);
  expectValidBox(first);
  ASSERT_EQ(first.stats.placementUsed, "orthogonal");
  const AdaptResult second = adapt(first.points, first.tets, metric, PointPlacement::Orthogonal, InputPoints::Auto);
  expectValidBox(second);
  EXPECT_GE(second.stats.inputAligned, 0.4);
  EXPECT_TRUE(second.stats.inputPointsKept);
}

TEST(InputConformity, TargetsNotMetFollowThePlacement)
{
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.2);
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  auto mentions = [](const AdaptResult& r, const std::string& what) {
    for (const std::string& m : r.stats.targetsNotMet)
      if (m.find(what) != std::string::npos)
        return true;
    return false;
  };
  const AdaptResult standard = adapt(box.points, box.tets, metric, PointPlacement::Standard, InputPoints::Auto);
  ASSERT_TRUE(standard.ok);
  ASSERT_LT(standard.stats.edgesInBand, 0.995) << "a small box cannot reach the band target";
  EXPECT_TRUE(mentions(standard, "99.5%"));
  const AdaptResult lattice = adapt(box.points, box.tets, metric, PointPlacement::Orthogonal, InputPoints::Auto);
  ASSERT_TRUE(lattice.ok);
  ASSERT_EQ(lattice.stats.placementUsed, "orthogonal");
  EXPECT_FALSE(mentions(lattice, "99.5%")) << "a lattice is held to [0.4, 2.5], not the band";
  EXPECT_FALSE(mentions(lattice, "< 0.45"));
  const bool outside = lattice.stats.minEdgeLength < 0.4 || lattice.stats.maxEdgeLength > 2.5;
  EXPECT_EQ(mentions(lattice, "[0.4, 2.5]"), outside);
}

TEST(InputConformity, AutoRuleThresholds)
{
  // Band and worst quality for every placement; band 85% and aligned 40% for the lattice.
  EXPECT_TRUE(conformsEnough({ 0.95, 0.06, -1.0 }, false));
  EXPECT_FALSE(conformsEnough({ 0.95, 0.04, -1.0 }, false)) << "near-flat tets: re-place";
  EXPECT_FALSE(conformsEnough({ 0.89, 0.5, -1.0 }, false));
  EXPECT_TRUE(conformsEnough({ 0.87, 0.5, 0.45 }, true));
  EXPECT_FALSE(conformsEnough({ 0.87, 0.5, 0.35 }, true)) << "chance alignment: re-place";
  EXPECT_FALSE(conformsEnough({ 0.84, 0.5, 0.55 }, true));
}
