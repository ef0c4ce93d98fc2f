// Tests of the metric-orthogonal lattice placement: carried principal directions and the
// right-angle lattice it grows in a constant metric.
#include "test_adapt_meshes.h"

#include "adapt/MeshAdapter.h"
#include "adapt/PointPlacement.h"
#include "adapt/PrincipalCurveStep.h"
#include "metric/AnalyticMetric.h"
#include "quality/MeshQuality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace metricalign;

namespace
{
/// Constant metric diag(hx^-2, hy^-2, hz^-2).
class ConstantMetric : public MetricField
{
public:
  explicit ConstantMetric(const Vec3& h)
    : m(1.0 / (h[0] * h[0]), 1.0 / (h[1] * h[1]), 1.0 / (h[2] * h[2]), 0.0, 0.0, 0.0)
  {
  }
  Metric evaluate(const Vec3&, int*) const override { return m; }

private:
  Metric m;
};

/// Orthogonal placement on `box` in metric f (options as given, placement set).
AdaptResult adaptOrthogonal(const testmesh::Mesh& box, const MetricField& f, AdaptOptions o = {})
{
  AdaptInput in;
  in.points = &box.points;
  in.tets = &box.tets;
  in.metric = &f;
  o.placement = PointPlacement::Orthogonal;
  NullProgress np;
  return adaptMesh(in, o, np);
}

/// Quality measures of an output in metric f evaluated at its points.
MeshQualityResult qualityOf(const AdaptResult& r, const MetricField& f)
{
  std::vector<Metric> metrics;
  for (const Vec3& p : r.points)
  {
    metrics.push_back(f.evaluate(p, nullptr));
  }
  MeshQualityOptions qo;
  qo.threads = 1;
  NullProgress np;
  return computeMeshQuality(r.points, r.tets, metrics, qo, np);
}

/// Median orthogonality deviation (deg) of the tets with no boundary vertex, and the share
/// of aligned edges among edges with two interior ends.
void interiorFigures(
  const AdaptResult& r, const MetricField& f, double& orthoMedian, double& alignedShare)
{
  const MeshQualityResult q = qualityOf(r, f);
  std::vector<double> ortho;
  for (std::size_t t = 0; t < r.tets.size(); ++t)
  {
    bool boundary = false;
    for (int v : r.tets[t])
    {
      boundary = boundary || r.pointKind[v] > 0;
    }
    if (!boundary)
    {
      ortho.push_back(q.cells.orthogonalityDeviationDeg[t]);
    }
  }
  ASSERT_FALSE(ortho.empty());
  std::sort(ortho.begin(), ortho.end());
  orthoMedian = ortho[ortho.size() / 2];
  std::size_t n = 0, aligned = 0;
  for (std::size_t e = 0; e < q.topology.edges.size(); ++e)
  {
    const auto& ed = q.topology.edges[e];
    if (r.pointKind[ed[0]] > 0 || r.pointKind[ed[1]] > 0)
    {
      continue;
    }
    ++n;
    aligned += q.edges.alignmentDeg[e] < 10.0 ? 1 : 0;
  }
  alignedShare = n ? static_cast<double>(aligned) / static_cast<double>(n) : 0.0;
}
} // namespace

TEST(LatticePlacement, PrincipalDirectionNearPicksTheNearestAxisWithItsSign)
{
  const Metric m(1e4, 100.0, 25.0, 0.0, 0.0, 0.0); // sizes 0.01, 0.1, 0.2
  double h = 0.0;
  const Vec3 d = principalDirectionNear(m, Vec3(-0.9, 0.3, 0.2), 1.01, h);
  EXPECT_NEAR(d[0], -1.0, 1e-12);
  EXPECT_NEAR(d[1], 0.0, 1e-12);
  EXPECT_NEAR(d[2], 0.0, 1e-12);
  EXPECT_NEAR(h, 0.01, 1e-12);
  const Vec3 e = principalDirectionNear(m, Vec3(0.1, 0.2, 0.9), 1.01, h);
  EXPECT_NEAR(e[2], 1.0, 1e-12);
  EXPECT_NEAR(h, 0.2, 1e-12);
}

TEST(LatticePlacement, PrincipalDirectionNearCarriesADirectionInsideATiedPlane)
{
  // Sizes 0.01 along x and 0.1 in the tied (y, z) plane: a direction in that plane is kept
  // (projected), not replaced by the solver's arbitrary basis vector.
  const Metric m(1e4, 100.0, 100.0, 0.0, 0.0, 0.0);
  double h = 0.0;
  const Vec3 d = principalDirectionNear(m, Vec3(0.05, 0.6, 0.8), 1.01, h);
  EXPECT_NEAR(d[0], 0.0, 1e-12);
  EXPECT_NEAR(d[1], 0.6, 1e-9);
  EXPECT_NEAR(d[2], 0.8, 1e-9);
  EXPECT_NEAR(h, 0.1, 1e-9);
}

TEST(LatticePlacement, ConstantAnisotropicMetricGivesRightAngleInteriorLattice)
{
  // Placement only (no optimisation), so the figures are the lattice's own. 10:1 anisotropy:
  // away from the (non-lattice) boundary surface, lattice cells split into 4 right-corner
  // tets + 1 regular one (median deviation 0, here 0.24 deg from the 0.2% jitter) and the
  // edges run along z or in the tied (x, y) plane (measured aligned share 0.62; 4/6 for a
  // perfect 5-split lattice; a Kuhn-split lattice would give a median of 45 deg).
  const ConstantMetric f(Vec3(0.1, 0.1, 0.01));
  AdaptOptions placementOnly;
  placementOnly.maxIterations = 0;
  const AdaptResult r = adaptOrthogonal(testmesh::box(4, 4, 4), f, placementOnly);
  ASSERT_TRUE(r.ok) << r.message;
  const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
  EXPECT_EQ(v.nonPositive, 0u);
  EXPECT_NEAR(v.volume, 1.0, 1e-9);
  double ortho = 90.0, aligned = 0.0;
  interiorFigures(r, f, ortho, aligned);
  EXPECT_LT(ortho, 2.0) << "aligned " << aligned;
  EXPECT_GT(aligned, 0.55) << "ortho " << ortho;
}

namespace
{
std::function<Metric(const Vec3&)> metricOf(const MetricField& f)
{
  return [&f](const Vec3& p) { return f.evaluate(p, nullptr); };
}
} // namespace

TEST(LatticePlacement, CurveStepIsUnitAsAnEdgeWhereTheFrameTurns)
{
  // Polar-1's layer at r = 0.5 (radial size 0.001): a tangential step of 0.8 tangential sizes
  // (0.08) turns the frame by 9 deg, and as an edge its chord would be about 6.4 units long.
  const AnalyticMetric f(AnalyticMetricKind::Polar1, 0.001, 0.1);
  const double angle = 0.7;
  const Vec3 from(0.5 * std::cos(angle), 0.5 * std::sin(angle), 0.5);
  const Vec3 tangent(-std::sin(angle), std::cos(angle), 0.0);
  Vec3 end, endDirection;
  ASSERT_TRUE(principalCurveStep(metricOf(f), from, tangent, 0.8, 1.05, end, endDirection));
  const double length = edgeLength(f.evaluate(from, nullptr), f.evaluate(end, nullptr), end - from);
  EXPECT_NEAR(length, 0.8, 0.8 * 0.05);
  EXPECT_GT((end - from).dot(tangent), 0.0);
  // Still on the layer (the midpoint rule follows the circle), within a third of its size.
  EXPECT_NEAR(std::hypot(end[0], end[1]), 0.5, 0.0003);
  EXPECT_LT((end - from).norm(), 0.04);
  EXPECT_GT(std::abs(endDirection.dot(tangent)), 0.99);
}

TEST(LatticePlacement, CurveStepInAStraightFrameIsTheMidpointStep)
{
  // Cube-linear's frame does not turn along x: the step is 0.8 x-sizes (0.08), unshortened.
  const AnalyticMetric f(AnalyticMetricKind::CubeLinear, 0.001, 0.1);
  const Vec3 from(0.3, 0.3, 0.25);
  Vec3 end, endDirection;
  ASSERT_TRUE(
    principalCurveStep(metricOf(f), from, Vec3(1.0, 0.0, 0.0), 0.8, 1.05, end, endDirection));
  EXPECT_NEAR(end[0], 0.38, 1e-12);
  EXPECT_NEAR(end[1], 0.3, 1e-12);
  EXPECT_NEAR(end[2], 0.25, 1e-12);
}

TEST(LatticePlacement, CurvedFramesGrowTheFloodWithinItsBands)
{
  // Polar-1's principal frame turns by 45 deg over the seed's sheet: the point-local flood
  // runs. Its bands (halfway to the standard ones) and its 0.8-step clearance keep the count
  // near the prediction and most edges in band; with the lattice's bands and the front's 0.7
  // clearance this case gave 1.40x the predicted tets and 87.7% in band (now 1.21x, 90.2%).
  const AnalyticMetric f(AnalyticMetricKind::Polar1, 0.01, 0.1);
  const AdaptResult r = adaptOrthogonal(testmesh::box(6, 6, 6), f);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.stats.pointLocalFlood);
  EXPECT_EQ(r.stats.placementUsed, "orthogonal");
  const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
  EXPECT_EQ(v.nonPositive, 0u);
  EXPECT_NEAR(v.volume, 1.0, 1e-9);
  const double overFill = static_cast<double>(r.tets.size()) / r.stats.predictedTets;
  EXPECT_LT(overFill, 1.3) << r.tets.size() << " tets for " << r.stats.predictedTets
                           << " predicted";
  EXPECT_GT(r.stats.edgesInBand, 0.89);
}

namespace
{
/// Share of tets whose orthogonality deviation is below 10 deg (right-corner tets).
double rightCornerShare(const AdaptResult& r, const MetricField& f)
{
  const MeshQualityResult q = qualityOf(r, f);
  std::size_t n = 0;
  for (double d : q.cells.orthogonalityDeviationDeg)
  {
    n += d < 10.0 ? 1 : 0;
  }
  return static_cast<double>(n) / static_cast<double>(r.tets.size());
}
} // namespace

TEST(LatticePlacement, RefillFromAFarInputGivesMoreRightCornerTets)
{
  // The 8^3 box has 31% of its edges in band for cube-linear h0=0.005: the lattice is grown
  // twice. Measured: 47.7% right-corner tets and 93.7% in band, against 39.5% and 93.2%
  // grown once (over 4^3-8^3 boxes at h0 0.01 and 0.005 the refill won 5 of 6 on right
  // corners and 6 of 6 on band).
  const testmesh::Mesh box = testmesh::box(8, 8, 8);
  const AnalyticMetric f(AnalyticMetricKind::CubeLinear, 0.005, 0.1);
  const AdaptResult twice = adaptOrthogonal(box, f);
  AdaptOptions single;
  single.refillLattice = false;
  const AdaptResult once = adaptOrthogonal(box, f, single);
  ASSERT_TRUE(twice.ok && once.ok) << twice.message << once.message;
  EXPECT_TRUE(twice.stats.latticeRefilled);
  EXPECT_FALSE(once.stats.latticeRefilled);
  const testmesh::Validity v = testmesh::checkValidity(twice.points, twice.tets);
  EXPECT_EQ(v.nonPositive, 0u);
  EXPECT_NEAR(v.volume, 1.0, 1e-9);
  EXPECT_GT(rightCornerShare(twice, f), rightCornerShare(once, f) + 0.03);
  EXPECT_GE(twice.stats.edgesInBand, once.stats.edgesInBand);

  // Its output is near the metric (> 85% in band): re-placed from it, the lattice grows once.
  testmesh::Mesh adapted;
  adapted.points = twice.points;
  adapted.tets = twice.tets;
  AdaptOptions replace;
  replace.inputPoints = InputPoints::Replace;
  const AdaptResult next = adaptOrthogonal(adapted, f, replace);
  ASSERT_TRUE(next.ok) << next.message;
  EXPECT_FALSE(next.stats.latticeRefilled);
  EXPECT_EQ(next.stats.placementUsed, "orthogonal");
}

namespace
{
/// Share of right-corner tets (deviation < 10 deg) among those with a boundary vertex.
double boundaryRightCornerShare(const AdaptResult& r, const MetricField& f)
{
  const MeshQualityResult q = qualityOf(r, f);
  std::size_t n = 0, right = 0;
  for (std::size_t t = 0; t < r.tets.size(); ++t)
  {
    bool boundary = false;
    for (int v : r.tets[t])
    {
      boundary = boundary || r.pointKind[v] > 0;
    }
    if (boundary)
    {
      ++n;
      right += q.cells.orthogonalityDeviationDeg[t] < 10.0 ? 1 : 0;
    }
  }
  return n ? static_cast<double>(right) / static_cast<double>(n) : 0.0;
}
} // namespace

TEST(LatticePlacement, WallTracesGiveRightCornerTetsAgainstTheWalls)
{
  // The box's walls are orthogonal to the metric's principal axes: the lattice's rows meet
  // them at right angles, and the surface points moved onto their traces make the wall layer
  // lattice cells too. Measured (tets touching the boundary / all tets right-corner):
  // h0 0.005 20.6% / 54.5%, h0 0.02 33.3% / 44.4%; without the traces 2.0% / 48.1% and
  // 2.9% / 26.0%.
  const testmesh::Mesh box = testmesh::box(8, 8, 8);
  for (const AnalyticMetric& f : { AnalyticMetric(AnalyticMetricKind::CubeLinear, 0.005, 0.1),
         AnalyticMetric(AnalyticMetricKind::CubeLinear, 0.02, 0.2) })
  {
    const AdaptResult r = adaptOrthogonal(box, f);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_GT(r.stats.wallTraces, 0u);
    const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
    EXPECT_EQ(v.nonPositive, 0u);
    EXPECT_NEAR(v.volume, 1.0, 1e-9);
    EXPECT_GT(boundaryRightCornerShare(r, f), 0.12);
    EXPECT_GT(rightCornerShare(r, f), 0.4);
    // Switched off, the surface stays as adapted and the wall layer has no right corners.
    AdaptOptions noTraces;
    noTraces.wallTraces = false;
    const AdaptResult plain = adaptOrthogonal(box, f, noTraces);
    ASSERT_TRUE(plain.ok) << plain.message;
    EXPECT_EQ(plain.stats.wallTraces, 0u);
    EXPECT_LT(boundaryRightCornerShare(plain, f), 0.06);
  }
}
