// Edge alignment angle: known angles, eigenspace ties, Monte Carlo shares of random
// directions, and the eigenvalue-only fast path against the eigenvector reference.
#include "quality/EdgeAlignment.h"
#include "quality/SymmetricSpectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>
#include <string>
#include <random>

using namespace metricalign;

namespace
{

const double kDeg = 180.0 / M_PI;

Mat3 someRotation()
{
  return Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
}

/// Reference path: eigenvectors of the log.
double referenceAngle(const Metric& m, const Vec3& v, double tie = 1.01)
{
  return alignmentAngleDeg(logFrame(logOf(m)), v, tie);
}

Vec3 randomUnit(std::mt19937& g)
{
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(g), n(g), n(g)).normalized();
}

/// Share of uniformly random metric-space directions e (v = M^(-1/2) e) below 10 degrees.
double alignedShare(const Vec3& sizes, int samples)
{
  const Mat3 R = someRotation();
  const Metric logM = logOf(Metric::fromSizes(sizes, R));
  std::mt19937 g(42);
  int aligned = 0;
  for (int s = 0; s < samples; ++s)
  {
    const Vec3 e = randomUnit(g);
    const Vec3 v = R * sizes.cwiseProduct(e);
    aligned += alignmentAngleDegFromLog(logM, v) < 10.0 ? 1 : 0;
  }
  return double(aligned) / samples;
}

} // namespace

TEST(EdgeAlignment, PrincipalAxesHaveZeroAngle)
{
  const Mat3 R = someRotation();
  const Vec3 h(0.01, 0.2, 3.0);
  const Metric m = Metric::fromSizes(h, R);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(alignmentAngleDeg(m, 5.0 * R.col(i)), 0.0, 1e-4) << i;
    EXPECT_NEAR(referenceAngle(m, 5.0 * R.col(i)), 0.0, 1e-6) << i;
  }
}

TEST(EdgeAlignment, KnownAnglesInMetricSpace)
{
  const Mat3 R = someRotation();
  const Vec3 h(0.01, 0.2, 3.0);
  const Metric m = Metric::fromSizes(h, R);
  // e = (1, 1, 0) in metric space: 45 degrees; (1, 1, 1): acos(1/sqrt3).
  const Vec3 diagonal = R * Vec3(h[0], h[1], 0.0);
  const Vec3 body = R * h;
  EXPECT_NEAR(alignmentAngleDeg(m, diagonal), 45.0, 1e-8);
  EXPECT_NEAR(alignmentAngleDeg(m, body), std::acos(1.0 / std::sqrt(3.0)) * kDeg, 1e-8);
  // e = (cos 20, sin 20, 0): 20 degrees to axis 0.
  const double a = 20.0 / kDeg;
  EXPECT_NEAR(alignmentAngleDeg(m, R * Vec3(h[0] * std::cos(a), h[1] * std::sin(a), 0)), 20.0, 1e-8);
}

TEST(EdgeAlignment, TiedEigenvaluesMeasureToTheEigenspace)
{
  const Mat3 R = someRotation();
  // Sizes 0.1, 0.1005 (eigenvalue ratio 1.01 - ish, a tie) and 1.
  const Vec3 h(0.1, 0.1 * std::sqrt(1.009), 1.0);
  const Metric m = Metric::fromSizes(h, R);
  // Any direction in the tied plane: 0.
  EXPECT_NEAR(alignmentAngleDeg(m, R * Vec3(h[0], h[1], 0.0)), 0.0, 1e-6);
  EXPECT_NEAR(referenceAngle(m, R * Vec3(h[0], h[1], 0.0)), 0.0, 1e-6);
  // 30 degrees out of the plane (in metric space): min(30, 60) = 30.
  const double a = 30.0 / kDeg;
  const Vec3 v = R * Vec3(h[0] * std::cos(a), 0.0, h[2] * std::sin(a));
  EXPECT_NEAR(alignmentAngleDeg(m, v), 30.0, 1e-6);
  // 70 degrees out of the plane: 20 degrees from the lone axis.
  const double b = 70.0 / kDeg;
  EXPECT_NEAR(alignmentAngleDeg(m, R * Vec3(0.0, h[1] * std::cos(b), h[2] * std::sin(b))), 20.0, 1e-6);
  // Without the tie tolerance the same plane direction is 45 degrees from both axes.
  EXPECT_NEAR(alignmentAngleDeg(m, R * Vec3(h[0], h[1], 0.0), 1.0), 45.0, 1e-3);
  // Isotropic: every direction is in the eigenspace.
  EXPECT_EQ(alignmentAngleDeg(Metric::isotropic(0.3), Vec3(1, 2, 3)), 0.0);
}

TEST(EdgeAlignment, RandomDirectionsMonteCarlo)
{
  // Three distinct sizes: 3 (1 - cos 10deg) = 4.56%; two equal: sin 10deg + 1 - cos 10deg = 18.9%.
  EXPECT_NEAR(alignedShare(Vec3(0.1, 0.3, 1.0), 200000), 3.0 * (1.0 - std::cos(10.0 / kDeg)), 0.01);
  EXPECT_NEAR(alignedShare(Vec3(0.1, 0.1, 1.0), 200000),
    std::sin(10.0 / kDeg) + 1.0 - std::cos(10.0 / kDeg), 0.01);
  EXPECT_NEAR(alignedShare(Vec3(0.1, 0.3, 1.0), 200000), 0.046, 0.01);
  EXPECT_NEAR(alignedShare(Vec3(0.1, 1.0, 1.0), 200000), 0.19, 0.01);
}

TEST(EdgeAlignment, FastPathMatchesEigenvectorReference)
{
  std::mt19937 g(7);
  std::uniform_real_distribution<double> logSize(std::log(1e-3), std::log(1.0));
  std::uniform_int_distribution<int> tieKind(0, 3);
  double worst = 0.0;
  for (int s = 0; s < 20000; ++s)
  {
    Vec3 h(std::exp(logSize(g)), std::exp(logSize(g)), std::exp(logSize(g)));
    const int kind = tieKind(g);
    if (kind == 1)
    {
      h[1] = h[0];
    }
    else if (kind == 2)
    {
      h[2] = h[1] * 1.001;
    }
    const Mat3 R = Eigen::AngleAxisd(6.0 * logSize(g), randomUnit(g)).toRotationMatrix();
    const Metric m = Metric::fromSizes(h, R);
    const Vec3 v = randomUnit(g);
    const double fast = alignmentAngleDegFromLog(logOf(m), v);
    const double reference = referenceAngle(m, v);
    worst = std::max(worst, std::abs(fast - reference));
  }
  EXPECT_LT(worst, 1e-4);
  RecordProperty("worstDifferenceDeg", std::to_string(worst));
  std::printf("fast vs reference alignment: worst difference %.3g deg\n", worst);
}

TEST(EdgeAlignment, EdgeUsesLogEuclideanMean)
{
  // Two metrics with the same frame: the mean has sizes sqrt(h_a h_b); an edge along an
  // axis stays aligned; a metric-space diagonal of the mean is at 45 degrees.
  const Mat3 R = someRotation();
  const Vec3 ha(0.01, 0.1, 1.0);
  const Vec3 hb(0.04, 0.1, 0.25);
  const Metric la = logOf(Metric::fromSizes(ha, R));
  const Metric lb = logOf(Metric::fromSizes(hb, R));
  const Vec3 hm = ha.cwiseProduct(hb).cwiseSqrt();
  EXPECT_NEAR(edgeAlignmentDeg(la, lb, R.col(2)), 0.0, 1e-5);
  EXPECT_NEAR(edgeAlignmentDeg(la, lb, R * Vec3(hm[0], 0.0, hm[2])), 45.0, 1e-6);
}

TEST(SymmetricSpectrum, EigenvaluesMatchIterativeSolver)
{
  std::mt19937 g(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  double worst = 0.0;
  for (int s = 0; s < 20000; ++s)
  {
    Vec3 ev(u(g), u(g), u(g));
    if (s % 3 == 0)
      ev[1] = ev[0]; // exact double eigenvalue (largest or middle after sorting)
    else if (s % 3 == 1)
      ev[2] = ev[1] + 1e-7;
    const Mat3 R = Eigen::AngleAxisd(u(g), randomUnit(g)).toRotationMatrix();
    const Metric m = Metric::fromEigen(ev, R);
    Eigen::SelfAdjointEigenSolver<Mat3> solver(m.matrix());
    const Vec3 mu = symmetricEigenvalues(m);
    for (int i = 0; i < 3; ++i)
      worst = std::max(worst, std::abs(mu[i] - solver.eigenvalues()[2 - i]));
    ASSERT_GE(mu[0], mu[1]);
    ASSERT_GE(mu[1], mu[2]);
  }
  // Near-double roots are resolved to ~sqrt(eps) |S| (they are ties for the alignment anyway).
  EXPECT_LT(worst, 1e-6);
}

TEST(SymmetricSpectrum, EigenvaluesAndExpForm)
{
  const Mat3 R = someRotation();
  const Metric s = Metric::fromEigen(Vec3(2.5, -1.0, -3.0), R);
  const Vec3 mu = symmetricEigenvalues(s);
  EXPECT_NEAR(mu[0], 2.5, 1e-12);
  EXPECT_NEAR(mu[1], -1.0, 1e-12);
  EXPECT_NEAR(mu[2], -3.0, 1e-12);
  // v^T exp(B) v with B = S - tr(S)/3 I.
  const ExpQuadraticForm q = expQuadraticForm(s);
  const double tau = (2.5 - 1.0 - 3.0) / 3.0;
  const Metric e = Metric::fromEigen(Vec3(std::exp(2.5 - tau), std::exp(-1.0 - tau), std::exp(-3.0 - tau)), R);
  const Vec3 v(0.3, -1.2, 0.7);
  EXPECT_NEAR(q(v), e.lengthSquared(v), 1e-12 * e.lengthSquared(v));
  const Metric ex = expOfShifted(q);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(ex[i], e[i], 1e-12 * std::abs(e[0])) << i;
  EXPECT_NEAR(quadraticForm(ex, v), e.lengthSquared(v), 1e-12 * e.lengthSquared(v));
  // Repeated eigenvalues use the confluent divided differences.
  const Metric t = Metric::fromEigen(Vec3(1.0, 1.0, 1.0), R);
  EXPECT_NEAR(expQuadraticForm(t)(v), v.squaredNorm(), 1e-12);
}

TEST(SymmetricSpectrum, BatchEqualsScalarBitForBit)
{
  // shiftedSpectra() must reproduce shiftedSpectrum() exactly (the quality results are
  // compared bit for bit across versions), for every batch size and special tensors.
  std::mt19937 g(5);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Metric> tensors;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  tensors.push_back(Metric(0, 0, 0, 0, 0, 0));                // zero: p2 = 0
  tensors.push_back(Metric(2, 2, 2, 0, 0, 0));                // multiple of I: B = 0
  tensors.push_back(Metric(nan, 1, 1, 0, 0, 0));              // non-finite
  tensors.push_back(Metric::fromEigen(Vec3(1, 1, -3), someRotation())); // double root, r < 0
  tensors.push_back(Metric::fromEigen(Vec3(3, -1, -1), someRotation())); // double root, r > 0
  for (int s = 0; s < 2000; ++s)
  {
    Vec3 ev(u(g), u(g), u(g));
    if (s % 4 == 0)
      ev[1] = ev[0];
    const Mat3 R = Eigen::AngleAxisd(u(g), randomUnit(g)).toRotationMatrix();
    tensors.push_back(Metric::fromEigen(ev, R));
  }
  const auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
  for (int n = 1; n <= kSpectrumBatch; ++n)
  {
    for (std::size_t first = 0; first + n <= tensors.size(); first += n)
    {
      ShiftedSpectrum batch[kSpectrumBatch];
      shiftedSpectra(&tensors[first], n, batch);
      for (int l = 0; l < n; ++l)
      {
        const ShiftedSpectrum one = shiftedSpectrum(tensors[first + l]);
        ASSERT_TRUE(same(batch[l].tau, one.tau)) << first + l;
        for (int i = 0; i < 3; ++i)
          ASSERT_TRUE(same(batch[l].mu[i], one.mu[i])) << first + l << " mu " << i;
        for (int i = 0; i < 6; ++i)
          ASSERT_TRUE(same(batch[l].b[i], one.b[i])) << first + l << " b " << i;
      }
    }
  }
  ShiftedSpectrum out[kSpectrumBatch + 1];
  std::vector<Metric> many(kSpectrumBatch + 1);
  EXPECT_THROW(shiftedSpectra(many.data(), kSpectrumBatch + 1, out), std::invalid_argument);
}
