// Multiscale Lp metric: closed-form metric of a quadratic, complexity within 2% with and without
// binding bounds and gradation, the effect of p, intersection of two fields, bad input.
#include "metric/HessianRecovery.h"
#include "metric/MultiscaleMetric.h"
#include "test_field_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace metricalign;

namespace
{

SymmetricTensor tensorOf(const Mat3& m)
{
  return { { m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(1, 2), m(0, 2) } };
}

Mat3 rotationXYZ(double a, double b, double c)
{
  return (Eigen::AngleAxisd(a, Vec3::UnitX()) * Eigen::AngleAxisd(b, Vec3::UnitY()) *
    Eigen::AngleAxisd(c, Vec3::UnitZ()))
    .toRotationMatrix();
}

std::vector<std::vector<SymmetricTensor>> constantField(const TetMesh& mesh, const Mat3& h)
{
  return { std::vector<SymmetricTensor>(mesh.points.size(), tensorOf(h)) };
}

} // namespace

TEST(MultiscaleMetric, QuadraticFieldGivesTheClosedFormMetric)
{
  // f = 1/2 x^T H x, H = R diag(400, -25, 1) R^T: recovered Hessian exact, so the metric is
  // M = D det(|H|)^(-1/7) |H| at every point with D fixed by C = D^(3/2) det(|H|)^(2/7) V.
  const TetMesh mesh = fieldtest::kuhnBox(6, 0.2);
  const Mat3 R = rotationXYZ(0.3, -0.5, 0.8);
  const Mat3 H = R * Vec3(400, -25, 1).asDiagonal() * R.transpose();
  const Mat3 absH = R * Vec3(400, 25, 1).asDiagonal() * R.transpose();
  std::vector<double> values;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(0.5 * p.dot(H * p));
  }
  const HessianRecoveryResult rec = recoverHessians(mesh, values.data());
  ASSERT_TRUE(rec.ok);
  MultiscaleOptions options;
  options.targetComplexity = 5000;
  options.hMax = 10; // not binding
  const MultiscaleResult r = computeMultiscaleMetric(mesh, { rec.hessians }, {}, options);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_TRUE(r.reached);
  const double detAbs = 400.0 * 25.0;
  const double D = std::pow(5000.0 / (std::pow(detAbs, 2.0 / 7.0) * 1.0), 2.0 / 3.0);
  const Mat3 expected = D * std::pow(detAbs, -1.0 / 7.0) * absH;
  double err = 0.0;
  for (const Metric& m : r.metrics)
  {
    err =
      std::max(err, (m.matrix() - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
  }
  std::printf(
    "[ figures ] quadratic -> metric: rel. max error %.3g, complexity %.6g (target 5000)\n", err,
    r.complexity);
  EXPECT_LT(err, 2e-3); // the complexity tolerance (1e-3) bounds D, hence the metric
  EXPECT_NEAR(r.complexity / 5000.0, 1.0, 1e-3);
  EXPECT_NEAR(r.predictedVertices, kVerticesPerComplexity * r.complexity, 1e-9 * r.complexity);
}

TEST(MultiscaleMetric, ComplexityWithinTwoPercentWithBindingBoundsAndGradation)
{
  const TetMesh mesh = fieldtest::kuhnBox(10, 0.2);
  // A thin tanh layer on an oblique plane: f = tanh(40 (n.x - 0.5)).
  const Vec3 nrm = Vec3(1, 2, 0.5).normalized();
  std::vector<double> values;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(std::tanh(40 * (nrm.dot(p) - 0.5)));
  }
  const HessianRecoveryResult rec = recoverHessians(mesh, values.data());
  ASSERT_TRUE(rec.ok);
  for (double target : { 1e3, 1e4, 1e5 })
  {
    MultiscaleOptions options;
    options.targetComplexity = target;
    options.hMin = 0.002;
    options.hMax = 0.2;
    options.maxAnisotropy = 50;
    for (double beta : { 0.0, 1.5 })
    {
      options.gradation = beta;
      const MultiscaleResult r = computeMultiscaleMetric(mesh, { rec.hessians }, { 2.0 }, options);
      ASSERT_TRUE(r.ok) << r.message;
      const double achieved = metricComplexity(mesh, r.metrics);
      std::printf("[ figures ] tanh layer target %.0e beta %.1f: complexity %.6g (error %+.3f%%), "
                  "%d iterations, floored %zu\n",
        target, beta, achieved, 100 * (achieved / target - 1), r.iterations, r.flooredPoints);
      EXPECT_TRUE(r.reached) << r.message;
      EXPECT_NEAR(achieved / target, 1.0, 0.02);
      EXPECT_NEAR(achieved, r.complexity, 1e-9 * achieved);
      for (const Metric& m : r.metrics)
      {
        const Vec3 h = decompose(m).sizes();
        EXPECT_GE(h[0], 0.002 * (1 - 1e-6));
        EXPECT_LE(h[2], 0.2 * (1 + 1e-6));
        EXPECT_LE(h[2] / h[0], 50 * (1 + 1e-6));
      }
    }
  }
}

TEST(MultiscaleMetric, LargerPConcentratesTheComplexity)
{
  // Hessian s_i I with s varying 1..1e4 across points: det M ratio between two points equals
  // (det|H_1| / det|H_2|)^(2p / (2p + 3)) exactly (no bounds binding).
  const TetMesh mesh = fieldtest::kuhnBox(4);
  std::vector<SymmetricTensor> h(mesh.points.size());
  for (std::size_t i = 0; i < h.size(); ++i)
  {
    const double s = std::pow(10.0, 4.0 * mesh.points[i].x());
    h[i] = { { s, s, s, 0, 0, 0 } };
  }
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i < h.size(); ++i)
  {
    a = mesh.points[i].x() < mesh.points[a].x() ? i : a;
    b = mesh.points[i].x() > mesh.points[b].x() ? i : b;
  }
  for (double p : { 1.0, 2.0, 4.0, 100.0 })
  {
    MultiscaleOptions options;
    options.p = p;
    options.targetComplexity = 2000;
    options.hMax = 100;
    const MultiscaleResult r = computeMultiscaleMetric(mesh, { h }, {}, options);
    ASSERT_TRUE(r.ok) << r.message;
    const double ratio = r.metrics[b].determinant() / r.metrics[a].determinant();
    const double expected = std::pow(1e12, 2 * p / (2 * p + 3));
    EXPECT_NEAR(std::log(ratio), std::log(expected), 1e-6) << "p = " << p;
    EXPECT_NEAR(r.complexity / 2000, 1.0, 1e-3);
  }
}

TEST(MultiscaleMetric, IntersectionOfTwoFields)
{
  // Field 1 curves along x, field 2 along y, each alone scaled to the target; the intersection
  // is diagonal with the larger eigenvalue of each, then rescaled to the target.
  const TetMesh mesh = fieldtest::kuhnBox(5, 0.1);
  const auto f1 = constantField(mesh, Vec3(100, 1, 1).asDiagonal());
  const auto f2 = constantField(mesh, Vec3(1, 100, 1).asDiagonal());
  MultiscaleOptions options;
  options.targetComplexity = 3000;
  options.hMax = 10;
  const MultiscaleResult r = computeMultiscaleMetric(mesh, { f1[0], f2[0] }, {}, options);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(r.complexity / 3000, 1.0, 1e-3);
  const Mat3 m = r.metrics[10].matrix();
  EXPECT_NEAR(m(0, 0) / m(2, 2), 100.0, 1e-6);
  EXPECT_NEAR(m(1, 1) / m(2, 2), 100.0, 1e-6);
  EXPECT_NEAR(m(0, 1), 0.0, 1e-9 * m(0, 0));
  // Alone, field 1 gives the same total with a different shape.
  const MultiscaleResult one = computeMultiscaleMetric(mesh, { f1[0] }, {}, options);
  EXPECT_NEAR(one.metrics[10].matrix()(1, 1) / one.metrics[10].matrix()(2, 2), 1.0, 1e-9);
}

TEST(MultiscaleMetric, ZeroHessianGivesHMaxAndSaysSo)
{
  const TetMesh mesh = fieldtest::kuhnBox(3);
  const auto zero = constantField(mesh, Mat3::Zero());
  MultiscaleOptions options;
  options.hMax = 0.25;
  const MultiscaleResult r = computeMultiscaleMetric(mesh, zero, { 0.0 }, options);
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.message.find("zero"), std::string::npos) << r.message;
  EXPECT_EQ(r.flatFields, 1u);
  for (const Metric& m : r.metrics)
  {
    EXPECT_NEAR(decompose(m).sizes()[0], 0.25, 1e-12);
    EXPECT_NEAR(decompose(m).sizes()[2], 0.25, 1e-12);
  }
  // Automatic h_max: the uniform size that meets the target.
  options.hMax = 0.0;
  options.targetComplexity = 512;
  const MultiscaleResult u = computeMultiscaleMetric(mesh, zero, { 0.0 }, options);
  EXPECT_NEAR(decompose(u.metrics[0]).sizes()[0], 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(u.complexity, 512, 1e-6);
}

TEST(MultiscaleMetric, RankOneHessianIsFlooredByHMax)
{
  // A planar layer: H = 1000 n n^T. The two flat directions get exactly h_max; the layer
  // direction stays finite and the complexity still meets the target.
  const TetMesh mesh = fieldtest::kuhnBox(4);
  const Vec3 n = Vec3(1, 1, 0).normalized();
  const auto f = constantField(mesh, 1000.0 * n * n.transpose());
  MultiscaleOptions options;
  options.hMax = 0.5;
  options.targetComplexity = 1000;
  const MultiscaleResult r = computeMultiscaleMetric(mesh, f, {}, options);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.reached) << r.message;
  const MetricEigen e = decompose(r.metrics[3]);
  EXPECT_NEAR(e.sizes()[1], 0.5, 1e-9);
  EXPECT_NEAR(e.sizes()[2], 0.5, 1e-9);
  EXPECT_NEAR(std::abs(e.R.col(0).dot(n)), 1.0, 1e-9);
  EXPECT_NEAR(r.complexity / 1000, 1.0, 1e-3);
  EXPECT_EQ(r.flooredPoints, mesh.points.size());
}

TEST(MultiscaleMetric, BadTargets)
{
  const TetMesh mesh = fieldtest::kuhnBox(3);
  const auto f = constantField(mesh, Mat3::Identity());
  MultiscaleOptions options;
  options.targetComplexity = 0;
  MultiscaleResult r = computeMultiscaleMetric(mesh, f, {}, options);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("positive"), std::string::npos) << r.message;
  options.targetComplexity = 1e12;
  r = computeMultiscaleMetric(mesh, f, {}, options);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("1.41421e+12 vertices"), std::string::npos) << r.message;
  // Unreachable with the bounds: h_max = 0.5 on the unit cube allows C >= 8.
  options.targetComplexity = 2;
  options.hMax = 0.5;
  r = computeMultiscaleMetric(mesh, f, {}, options);
  EXPECT_TRUE(r.ok);
  EXPECT_FALSE(r.reached);
  EXPECT_NE(r.message.find("not reachable"), std::string::npos) << r.message;
  EXPECT_NEAR(r.complexity, 8.0, 1e-6);
  options.p = 0.5;
  options.targetComplexity = 100;
  EXPECT_FALSE(computeMultiscaleMetric(mesh, f, {}, options).ok);
}

TEST(MultiscaleMetric, Deterministic)
{
  const TetMesh mesh = fieldtest::kuhnBox(5, 0.2);
  std::vector<double> values;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(std::sin(3 * p.x()) * std::exp(p.y() * p.z()));
  }
  const auto rec = recoverHessians(mesh, values.data());
  MultiscaleOptions options;
  options.targetComplexity = 800;
  options.gradation = 1.3;
  const auto a = computeMultiscaleMetric(mesh, { rec.hessians }, {}, options);
  const auto b = computeMultiscaleMetric(mesh, { rec.hessians }, {}, options);
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  for (std::size_t i = 0; i < a.metrics.size(); ++i)
  {
    EXPECT_EQ(a.metrics[i].m, b.metrics[i].m);
  }
}
