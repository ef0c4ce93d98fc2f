// Tests of the operators' tet score (AdaptContext::quality): the worst UGAWG mean ratio over
// the metrics of the vertices tied with the largest determinant (kTiedSqrtDetRatio), against
// the UGAWG value itself (AdaptContext::ugawgQuality) and TetQuality's meanRatio.
#include "adapt/AdaptContext.h"
#include "adapt/BoundaryModel.h"
#include "metric/AnalyticMetric.h"
#include "quality/TetQuality.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace metricalign;

namespace
{
/// One tet whose vertex metrics are set by the test.
struct OneTet
{
  std::vector<Vec3> points{ Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.004, 0.5, 0),
    Vec3(0.005, 0.2, 0.6) };
  std::vector<std::array<int, 4>> tets{ { { 0, 1, 2, 3 } } };
  MutableTetMesh mesh;
  BoundaryModel boundary;
  AnalyticMetric field{ AnalyticMetricKind::Uniform, 1.0, 1.0 };
  AdaptOptions options;
  AdaptStats stats;
  NullProgress progress;
  AdaptContext ctx{ mesh, boundary, field, options, stats, progress };

  OneTet() { EXPECT_TRUE(mesh.build(points, tets, nullptr)); }
  OneTet(const OneTet&) = delete;

  std::array<Vec3, 4> corners() const { return { { points[0], points[1], points[2], points[3] } }; }
};

/// 100:1 across x, turned by `angle` (radians) about z, scaled by `scale` (sizes / scale).
Metric layerMetric(double angle, double scale)
{
  Mat3 R;
  R << std::cos(angle), -std::sin(angle), 0, std::sin(angle), std::cos(angle), 0, 0, 0, 1;
  return Metric::fromSizes(Vec3(0.01, 1.0, 1.0) / scale, R);
}
} // namespace

TEST(AdaptQuality, TiedVerticesScoreTheTetInTheWorstOfTheirMetrics)
{
  // Two vertices of nearly equal determinant whose frames differ by 3 degrees. The UGAWG value
  // takes the metric of the (slightly) larger one, here made the frame in which the tet is
  // better; the score is the worse of the two.
  const OneTet probe;
  const Metric a = layerMetric(0.0, 1.0), b = layerMetric(0.05, 1.0);
  const double qa = meanRatio(probe.corners(), a), qb = meanRatio(probe.corners(), b);
  ASSERT_GT(std::abs(qa - qb), 0.05) << "the frames should matter for this tet";
  const double better = std::max(qa, qb), worse = std::min(qa, qb);
  const Metric larger = layerMetric(qa > qb ? 0.0 : 0.05, 1.001);
  const Metric smaller = qa > qb ? b : a;
  for (int first = 0; first < 2; ++first)
  {
    OneTet f;
    f.mesh.setMetric(0, first == 0 ? larger : smaller);
    f.mesh.setMetric(1, first == 0 ? smaller : larger);
    f.mesh.setMetric(2, layerMetric(0.0, 0.2)); // det 0.2^3 of the others: not tied
    f.mesh.setMetric(3, layerMetric(0.0, 0.2));
    EXPECT_NEAR(f.ctx.quality(f.tets[0]), worse, 1e-3) << "first " << first;
    EXPECT_NEAR(f.ctx.tetQuality(0), worse, 1e-3) << "first " << first;
    EXPECT_NEAR(f.ctx.ugawgQuality(f.tets[0]), better, 1e-3) << "first " << first;
  }
}

TEST(AdaptQuality, AVertexWellBelowTheLargestDeterminantIsNotTied)
{
  // sqrt(det) ratio 0.6 (sizes 1.186x): outside the 0.7 window, the score is the UGAWG value.
  OneTet f;
  const double scale = std::cbrt(0.6);
  const Metric a = layerMetric(0.0, 1.0), b = layerMetric(0.05, scale);
  f.mesh.setMetric(0, a);
  f.mesh.setMetric(1, b);
  f.mesh.setMetric(2, layerMetric(0.0, 0.2));
  f.mesh.setMetric(3, layerMetric(0.0, 0.2));
  const double qa = meanRatio(f.corners(), a);
  ASSERT_GT(std::abs(qa - meanRatio(f.corners(), b)), 0.05);
  EXPECT_NEAR(f.ctx.quality(f.tets[0]), qa, 1e-12);
  EXPECT_NEAR(f.ctx.ugawgQuality(f.tets[0]), qa, 1e-12);
  // Inside the window (ratio 0.8) the same vertex counts.
  f.mesh.setMetric(1, layerMetric(0.05, std::cbrt(0.8)));
  f.mesh.qualityCache[0] = -1.0;
  const double qb = meanRatio(f.corners(), layerMetric(0.05, std::cbrt(0.8)));
  EXPECT_NEAR(f.ctx.tetQuality(0), std::min(qa, qb), 1e-12);
  EXPECT_NEAR(f.ctx.ugawgQuality(f.tets[0]), qa, 1e-12);
}

TEST(AdaptQuality, TrialMovesAreScoredTheSameWay)
{
  // The moved-vertex variant (smoothing, repair) agrees with the score of the moved tet.
  OneTet f;
  const Metric a = layerMetric(0.0, 1.0), b = layerMetric(0.05, 1.0);
  f.mesh.setMetric(0, a);
  f.mesh.setMetric(1, b);
  f.mesh.setMetric(2, layerMetric(0.0, 0.2));
  f.mesh.setMetric(3, layerMetric(0.0, 0.2));
  const Vec3 p(0.012, 0.01, 0.0);
  const Metric m = layerMetric(0.02, 1.0);
  const double moved = f.ctx.quality(f.tets[0], 1, p, m, std::sqrt(m.determinant()));
  f.points[1] = p;
  const double qa = meanRatio(f.corners(), a), qm = meanRatio(f.corners(), m);
  EXPECT_NEAR(moved, std::min(qa, qm), 1e-12);
}
