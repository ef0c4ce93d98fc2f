// Metric operators: interpolation, intersection, bounds, gradation.
#include "metric/MetricBounds.h"
#include "metric/MetricGradation.h"
#include "metric/MetricInterpolation.h"
#include "metric/MetricIntersection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace metricalign;

namespace
{

Mat3 rotation(double angle, const Vec3& axis)
{
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

double maxRelativeDifference(const Metric& a, const Metric& b)
{
  double scale = 0.0;
  double diff = 0.0;
  for (int k = 0; k < 6; ++k)
  {
    scale = std::max(scale, std::abs(a[k]));
    diff = std::max(diff, std::abs(a[k] - b[k]));
  }
  return diff / scale;
}

Vec3 randomDirection(std::mt19937& rng)
{
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

/// A fixed family of SPD metrics covering isotropic, mildly and strongly anisotropic cases.
std::vector<Metric> sampleMetrics()
{
  return { Metric::isotropic(0.1), Metric::isotropic(2.0),
    Metric::fromSizes(Vec3(0.01, 0.1, 1.0), rotation(0.7, Vec3(1, 2, 3))),
    Metric::fromSizes(Vec3(0.001, 0.1, 0.1), rotation(1.3, Vec3(0, 1, 1))),
    Metric::fromSizes(Vec3(0.5, 0.5, 0.05), rotation(-0.4, Vec3(3, -1, 2))),
    Metric::fromSizes(Vec3(1e-4, 1.0, 10.0), rotation(2.2, Vec3(1, 0, 0.2))) };
}

} // namespace

// ---------------------------------------------------------------- Metric.cxx accuracy fixes

TEST(MetricAccuracy, DeterminantOfStronglyAnisotropicMetric)
{
  // Sizes 1e-4, 1, 10: det = 1e8 * 1 * 1e-2. The cofactor expansion was 1.6% off here.
  const Metric m = Metric::fromSizes(Vec3(1e-4, 1.0, 10.0), rotation(2.2, Vec3(1, 0, 0.2)));
  EXPECT_NEAR(m.determinant(), 1e6, 1e-5 * 1e6);
  EXPECT_NEAR(Metric(4.0, 9.0, 1.0, 0, 0, 0).determinant(), 36.0, 1e-14);
  EXPECT_NEAR(Metric(2.0, 2.0, 2.0, 1.0, 1.0, 1.0).determinant(), 4.0, 1e-14);
  EXPECT_NEAR(Metric(1.0, 1.0, 1.0, 2.0, 0.0, 0.0).determinant(), -3.0, 1e-14); // indefinite
}

TEST(MetricAccuracy, RepeatedEigenvaluePair)
{
  // The closed-form solver gave 4e-7 relative error on this repeated pair.
  // (The frame is the one applyBounds meets in MetricBounds.ClampsAnisotropy...)
  const Mat3 R =
    decompose(Metric::fromSizes(Vec3(0.001, 0.05, 1.0), rotation(1.2, Vec3(0, 1, 2)))).R;
  const Metric m = Metric::fromEigen(Vec3(1e6, 1e4, 1e4), R);
  const MetricEigen e = decompose(m);
  EXPECT_NEAR(e.lambda[1], 1e4, 1e-9 * 1e4);
  EXPECT_NEAR(e.lambda[2], 1e4, 1e-9 * 1e4);
  EXPECT_GE(e.lambda[0], e.lambda[1]);
  EXPECT_GE(e.lambda[1], e.lambda[2]);
}

// ---------------------------------------------------------------- interpolation

TEST(MetricInterpolation, EqualMetricsAreReturnedForAnyWeights)
{
  for (const Metric& m : sampleMetrics())
  {
    const Metric inputs[4] = { m, m, m, m };
    const double weights[4] = { 0.1, 3.0, 0.0, 7.5 };
    const Metric r = interpolateLogEuclidean(inputs, weights, 4);
    EXPECT_LT(maxRelativeDifference(r, m), 1e-14);
    const Metric single = interpolateLogEuclidean(&m, weights + 1, 1);
    EXPECT_LT(maxRelativeDifference(single, m), 1e-14);
    // Through the log path too (no identical-input shortcut there).
    const Metric logs[2] = { logOf(m), logOf(m) };
    const double w2[2] = { 0.25, 0.75 };
    EXPECT_LT(maxRelativeDifference(interpolateLogs(logs, w2, 2), m), 1e-9);
  }
}

TEST(MetricInterpolation, CommutingMetricsMatchClosedForm)
{
  // Diagonal metrics commute: exp(sum w log) is the element-wise weighted geometric mean.
  const Metric a(100.0, 4.0, 1e6, 0, 0, 0);
  const Metric b(1.0, 25.0, 1e2, 0, 0, 0);
  const Metric c(9.0, 1.0, 1e4, 0, 0, 0);
  const Metric inputs[3] = { a, b, c };
  const double weights[3] = { 2.0, 1.0, 1.0 }; // not normalised on purpose
  const Metric r = interpolateLogEuclidean(inputs, weights, 3);
  for (int k = 0; k < 3; ++k)
  {
    const double expected = std::pow(a[k], 0.5) * std::pow(b[k], 0.25) * std::pow(c[k], 0.25);
    EXPECT_NEAR(r[k], expected, 1e-12 * expected) << k;
  }
  for (int k = 3; k < 6; ++k)
  {
    EXPECT_NEAR(r[k], 0.0, 1e-12 * r[2]) << k;
  }
}

TEST(MetricInterpolation, RotatedCommutingMetricsMatchClosedForm)
{
  const Mat3 R = rotation(0.9, Vec3(1, -2, 0.5));
  const Metric a = Metric::fromEigen(Vec3(1e4, 10.0, 0.5), R);
  const Metric b = Metric::fromEigen(Vec3(1.0, 1e3, 2.0), R);
  const Metric inputs[2] = { a, b };
  const double weights[2] = { 0.3, 0.7 };
  const Metric r = interpolateLogEuclidean(inputs, weights, 2);
  const Vec3 expected(std::pow(1e4, 0.3) * 1.0, std::pow(10.0, 0.3) * std::pow(1e3, 0.7),
    std::pow(0.5, 0.3) * std::pow(2.0, 0.7));
  EXPECT_LT(maxRelativeDifference(r, Metric::fromEigen(expected, R)), 1e-11);
}

TEST(MetricInterpolation, LogPathEqualsDirectPath)
{
  const std::vector<Metric> ms = sampleMetrics();
  std::vector<Metric> logs;
  for (const Metric& m : ms)
  {
    logs.push_back(logOf(m));
  }
  const double weights[6] = { 1, 2, 3, 4, 5, 6 };
  const Metric direct = interpolateLogEuclidean(ms.data(), weights, 6);
  const Metric viaLogs = interpolateLogs(logs.data(), weights, 6);
  EXPECT_LT(maxRelativeDifference(direct, viaLogs), 1e-14);
  // Determinant is the weighted geometric mean of the determinants.
  double logDet = 0.0;
  for (int i = 0; i < 6; ++i)
  {
    logDet += weights[i] / 21.0 * std::log(ms[i].determinant());
  }
  EXPECT_NEAR(std::log(direct.determinant()), logDet, 1e-8 * std::abs(logDet));
}

TEST(MetricInterpolation, DegenerateWeightsFallBackToEqualWeights)
{
  const Metric a = Metric::isotropic(1.0);
  const Metric b = Metric::isotropic(0.25); // lambda 16
  const Metric inputs[2] = { a, b };
  const double zeros[2] = { 0.0, 0.0 };
  const double nans[2] = { std::nan(""), 1.0 };
  for (const double* w : { static_cast<const double*>(zeros), static_cast<const double*>(nans),
         static_cast<const double*>(nullptr) })
  {
    const Metric r = interpolateLogEuclidean(inputs, w, 2);
    EXPECT_NEAR(r[0], 4.0, 1e-13);
    EXPECT_NEAR(r[3], 0.0, 1e-13);
  }
  EXPECT_EQ(interpolateLogEuclidean(inputs, nullptr, 0).m, Metric().m);
}

// ---------------------------------------------------------------- intersection

TEST(MetricIntersection, ContainsBothUnitBalls)
{
  std::mt19937 rng(7);
  const std::vector<Metric> ms = sampleMetrics();
  for (const Metric& a : ms)
  {
    for (const Metric& b : ms)
    {
      const Metric m = intersect(a, b);
      for (int k = 0; k < 200; ++k)
      {
        const Vec3 v = randomDirection(rng);
        const double bound = std::max(a.lengthSquared(v), b.lengthSquared(v));
        EXPECT_GE(m.lengthSquared(v), bound * (1.0 - 1e-9));
      }
      // Symmetric in its arguments (up to round-off).
      EXPECT_LT(maxRelativeDifference(m, intersect(b, a)), 1e-9);
    }
  }
}

TEST(MetricIntersection, NestedMetricsGiveTheLarger)
{
  const Mat3 R = rotation(0.4, Vec3(2, 1, -1));
  const Metric big = Metric::fromSizes(Vec3(0.01, 0.2, 0.5), R);
  // Strictly inside `big`'s unit ball in every direction: smaller sizes, other frame.
  const Metric small = Metric::fromSizes(Vec3(0.005, 0.05, 0.1), rotation(1.1, Vec3(0, 0, 1)) * R);
  const Metric inner = intersect(big, small);
  // `small` is not nested in general; build a truly nested pair: B = A + SPD.
  const Metric nested = Metric::fromMatrix(big.matrix() + small.matrix());
  EXPECT_LT(maxRelativeDifference(intersect(big, nested), nested), 1e-10);
  EXPECT_LT(maxRelativeDifference(intersect(nested, big), nested), 1e-10);
  const Metric iso = Metric::isotropic(1e-3); // inside everything above
  EXPECT_LT(maxRelativeDifference(intersect(big, iso), iso), 1e-12);
  EXPECT_LT(maxRelativeDifference(intersect(iso, big), iso), 1e-12);
  EXPECT_LT(maxRelativeDifference(intersect(inner, big), inner), 1e-9);
  EXPECT_EQ(intersect(big, big).m, big.m);
}

TEST(MetricIntersection, CommutingDiagonalIsElementwiseMax)
{
  const Metric a(100.0, 4.0, 1e6, 0, 0, 0);
  const Metric b(1.0, 25.0, 1e2, 0, 0, 0);
  const Metric m = intersect(a, b);
  EXPECT_NEAR(m[0], 100.0, 1e-12 * 100.0);
  EXPECT_NEAR(m[1], 25.0, 1e-12 * 25.0);
  EXPECT_NEAR(m[2], 1e6, 1e-12 * 1e6);
  for (int k = 3; k < 6; ++k)
  {
    EXPECT_NEAR(m[k], 0.0, 1e-10) << k;
  }
  // Same in a rotated common frame.
  const Mat3 R = rotation(0.8, Vec3(1, 1, 1));
  const Metric ra = Metric::fromEigen(Vec3(100.0, 4.0, 1e6), R);
  const Metric rb = Metric::fromEigen(Vec3(1.0, 25.0, 1e2), R);
  EXPECT_LT(
    maxRelativeDifference(intersect(ra, rb), Metric::fromEigen(Vec3(100.0, 25.0, 1e6), R)), 1e-10);
}

TEST(MetricIntersection, NearlyEqualMetricsAreRobust)
{
  const Metric a = Metric::fromSizes(Vec3(0.01, 0.1, 1.0), rotation(0.7, Vec3(1, 2, 3)));
  Metric b = a;
  b[3] *= 1.0 + 1e-13;
  b[0] *= 1.0 - 1e-13;
  const Metric m = intersect(a, b);
  EXPECT_LT(maxRelativeDifference(m, a), 1e-10);
  const Metric iso = Metric::isotropic(0.3);
  Metric iso2 = iso;
  iso2[1] *= 1.0 + 1e-14;
  EXPECT_LT(maxRelativeDifference(intersect(iso, iso2), iso2), 1e-13);
}

TEST(MetricIntersection, MaxLengthRatio)
{
  const Metric a(4.0, 1.0, 1.0, 0, 0, 0);
  const Metric b(1.0, 9.0, 2.0, 0, 0, 0);
  EXPECT_NEAR(maxLengthRatioSquared(decompose(a), b), 9.0, 1e-12);
  EXPECT_NEAR(maxLengthRatioSquared(decompose(b), a), 4.0, 1e-12);
}

// ---------------------------------------------------------------- bounds

TEST(MetricBounds, ClampsSizes)
{
  const Mat3 R = rotation(0.5, Vec3(1, 0, 1));
  const Metric m = Metric::fromSizes(Vec3(0.001, 0.5, 20.0), R);
  MetricBounds b;
  b.hMin = 0.01;
  b.hMax = 2.0;
  const MetricEigen e = decompose(applyBounds(m, b));
  EXPECT_NEAR(e.sizes()[0], 0.01, 1e-12);
  EXPECT_NEAR(e.sizes()[1], 0.5, 1e-10);
  EXPECT_NEAR(e.sizes()[2], 2.0, 1e-9);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(std::abs(e.R.col(i).dot(R.col(i))), 1.0, 1e-10) << i;
  }
  // Inside the bounds: unchanged, bit for bit.
  EXPECT_EQ(applyBounds(Metric::isotropic(0.1), b).m, Metric::isotropic(0.1).m);
}

TEST(MetricBounds, ClampsAnisotropyKeepingTheSmallSize)
{
  const Mat3 R = rotation(1.2, Vec3(0, 1, 2));
  const Metric m = Metric::fromSizes(Vec3(0.001, 0.05, 1.0), R);
  MetricBounds b;
  b.maxAnisotropy = 10.0;
  const MetricEigen e = decompose(applyBounds(m, b));
  EXPECT_NEAR(e.sizes()[0], 0.001, 1e-14);
  EXPECT_NEAR(e.sizes()[1], 0.01, 1e-12);
  EXPECT_NEAR(e.sizes()[2], 0.01, 1e-12);
  EXPECT_NEAR(std::abs(e.R.col(0).dot(R.col(0))), 1.0, 1e-10);
  EXPECT_NEAR(std::sqrt(e.lambda[0] / e.lambda[2]), 10.0, 1e-9);
  // Size clamp first, then anisotropy.
  b.hMin = 0.01;
  const Vec3 h = decompose(applyBounds(m, b)).sizes();
  EXPECT_NEAR(h[0], 0.01, 1e-14);
  EXPECT_NEAR(h[1], 0.05, 1e-12);
  EXPECT_NEAR(h[2], 0.1, 1e-11);
  b.maxAnisotropy = 0.5; // treated as 1: isotropic at the smallest size
  const Metric iso = applyBounds(m, b);
  EXPECT_LT(maxRelativeDifference(iso, Metric::isotropic(0.01)), 1e-12);
}

TEST(MetricBounds, MeasureRange)
{
  const Metric ms[3] = { Metric::isotropic(0.2),
    Metric::fromSizes(Vec3(0.01, 0.1, 0.5), rotation(0.3, Vec3(1, 1, 0))),
    Metric::fromSizes(Vec3(0.1, 3.0, 3.0), Mat3::Identity()) };
  const MetricRange r = measureRange(ms, 3);
  EXPECT_NEAR(r.hMin, 0.01, 1e-13);
  EXPECT_NEAR(r.hMax, 3.0, 1e-12);
  EXPECT_NEAR(r.maxAnisotropy, 50.0, 1e-9);
  const MetricRange empty = measureRange(nullptr, 0);
  EXPECT_EQ(empty.hMin, 0.0);
  EXPECT_EQ(empty.maxAnisotropy, 1.0);
}

// ---------------------------------------------------------------- gradation

namespace
{

/// n^3 grid of the unit cube with its axis and face-diagonal edges.
void makeGrid(int n, std::vector<Vec3>& points, std::vector<std::array<int, 2>>& edges)
{
  auto id = [n](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        points.emplace_back(i / double(n - 1), j / double(n - 1), k / double(n - 1));
        if (i + 1 < n)
          edges.push_back({ id(i, j, k), id(i + 1, j, k) });
        if (j + 1 < n)
          edges.push_back({ id(i, j, k), id(i, j + 1, k) });
        if (k + 1 < n)
          edges.push_back({ id(i, j, k), id(i, j, k + 1) });
        if (i + 1 < n && j + 1 < n)
          edges.push_back({ id(i, j, k), id(i + 1, j + 1, k) });
        if (j + 1 < n && k + 1 < n)
          edges.push_back({ id(i, j, k), id(i, j + 1, k + 1) });
      }
}

} // namespace

TEST(MetricGradation, UniformFieldIsUnchanged)
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 2>> edges;
  makeGrid(5, points, edges);
  const Metric m = Metric::fromSizes(Vec3(0.01, 0.1, 0.3), rotation(0.3, Vec3(1, 2, 0)));
  std::vector<Metric> metrics(points.size(), m);
  const GradationResult r = applyGradation(metrics, points, edges, 1.3);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.modifiedPoints, 0u);
  for (const Metric& x : metrics)
  {
    EXPECT_EQ(x.m, m.m);
  }
}

TEST(MetricGradation, ReportsItsSweepsAndStopsWhenAborted)
{
  // The gradation of a large input takes seconds (a 50^3 box: 5 s): it reports each sweep and
  // honours an abort within one.
  struct Recorder final : ProgressObserver
  {
    std::vector<double> fractions;
    std::size_t abortAfterPolls = 0;
    std::size_t polls = 0;
    void progress(double f, const char* stage) override
    {
      EXPECT_STREQ(stage, "gradation");
      fractions.push_back(f);
    }
    bool shouldAbort() override { return abortAfterPolls > 0 && ++polls >= abortAfterPolls; }
  };
  std::vector<Vec3> points;
  std::vector<std::array<int, 2>> edges;
  makeGrid(9, points, edges);
  std::vector<Metric> start(points.size(), Metric::isotropic(0.5));
  start[0] = Metric::isotropic(0.001); // a point that grades its whole grid
  std::vector<Metric> metrics = start;
  Recorder watch;
  const GradationResult r = applyGradation(metrics, points, edges, 1.3, 100, &watch);
  ASSERT_TRUE(r.converged);
  ASSERT_GE(r.iterations, 2);
  ASSERT_EQ(watch.fractions.size(), static_cast<std::size_t>(r.iterations));
  for (std::size_t k = 1; k < watch.fractions.size(); ++k)
  {
    EXPECT_GT(watch.fractions[k], watch.fractions[k - 1]);
  }
  EXPECT_LT(watch.fractions.back(), 1.0);
  metrics = start;
  Recorder aborting;
  aborting.abortAfterPolls = 1;
  EXPECT_THROW(applyGradation(metrics, points, edges, 1.3, 100, &aborting), AbortedError);
}

TEST(MetricGradation, IsotropicChainGrowsLinearly)
{
  // Isotropic law: h(q) = h(p) + |pq| ln(beta), so h_k = h_0 + k dx ln(beta) along a chain.
  const int n = 21;
  const double dx = 0.05;
  const double beta = 1.5;
  std::vector<Vec3> points;
  std::vector<std::array<int, 2>> edges;
  std::vector<Metric> metrics;
  for (int i = 0; i < n; ++i)
  {
    points.emplace_back(i * dx, 0.0, 0.0);
    metrics.push_back(Metric::isotropic(i == 10 ? 0.001 : 1.0));
    if (i + 1 < n)
      edges.push_back({ i, i + 1 });
  }
  const GradationResult r = applyGradation(metrics, points, edges, beta);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.modifiedPoints, 20u);
  for (int i = 0; i < n; ++i)
  {
    const double expected = std::min(1.0, 0.001 + std::abs(i - 10) * dx * std::log(beta));
    const Vec3 h = decompose(metrics[i]).sizes();
    EXPECT_NEAR(h[0], expected, 1e-12) << i;
    EXPECT_NEAR(h[2], expected, 1e-12) << i;
  }
}

TEST(MetricGradation, BoundsGrowthAlongEveryEdge)
{
  std::vector<Vec3> points;
  std::vector<std::array<int, 2>> edges;
  makeGrid(7, points, edges);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> logSize(std::log(0.005), std::log(0.5));
  std::vector<Metric> metrics;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Vec3 h(std::exp(logSize(rng)), std::exp(logSize(rng)), std::exp(logSize(rng)));
    const Vec3 axis = randomDirection(rng);
    metrics.push_back(Metric::fromSizes(h, rotation(logSize(rng), axis)));
  }
  const std::vector<Metric> before = metrics;
  const double beta = 1.3;
  const GradationResult r = applyGradation(metrics, points, edges, beta);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.modifiedPoints, 0u);
  const double tol = std::pow(1.0 + kGradationTolerance, -2) * (1.0 - 1e-9);
  for (const auto& e : edges)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int p = e[side];
      const int q = e[1 - side];
      const double eta = 1.0 + metrics[p].length(points[q] - points[p]) * std::log(beta);
      for (int k = 0; k < 20; ++k)
      {
        const Vec3 v = randomDirection(rng);
        EXPECT_GE(metrics[q].lengthSquared(v), tol * metrics[p].lengthSquared(v) / (eta * eta));
      }
    }
  }
  // Gradation only shrinks: every new unit ball lies inside the old one.
  for (std::size_t i = 0; i < metrics.size(); ++i)
  {
    for (int k = 0; k < 20; ++k)
    {
      const Vec3 v = randomDirection(rng);
      EXPECT_GE(metrics[i].lengthSquared(v), before[i].lengthSquared(v) * (1.0 - 1e-9));
    }
  }
}

TEST(MetricGradation, RejectsBadInput)
{
  std::vector<Metric> metrics(2);
  std::vector<Vec3> points{ Vec3(0, 0, 0), Vec3(1, 0, 0) };
  EXPECT_THROW(applyGradation(metrics, points, { { 0, 2 } }, 1.3), std::invalid_argument);
  EXPECT_THROW(applyGradation(metrics, points, { { 0, 1 } }, 0.9), std::invalid_argument);
  points.pop_back();
  EXPECT_THROW(applyGradation(metrics, points, {}, 1.3), std::invalid_argument);
}
