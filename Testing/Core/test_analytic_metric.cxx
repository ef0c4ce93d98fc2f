// The UGAWG benchmark metrics: values from the formulas, polar-1 axes radial/tangential.
#include "metric/AnalyticMetric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace metricalign;

TEST(AnalyticMetric, Uniform)
{
  const AnalyticMetric f(AnalyticMetricKind::Uniform, 0.001, 0.25);
  const Metric m = f.at(Vec3(0.3, 0.9, 0.1));
  EXPECT_EQ(m.m, Metric(16.0, 16.0, 16.0, 0, 0, 0).m);
  int hint = -1;
  EXPECT_EQ(f.evaluate(Vec3(5, -1, 2), &hint).m, m.m);
  EXPECT_EQ(f.evaluate(Vec3(5, -1, 2), nullptr).m, m.m);
}

TEST(AnalyticMetric, CubeLinearMatchesFormula)
{
  const AnalyticMetric f(AnalyticMetricKind::CubeLinear); // h0 = 0.001, h = 0.1
  // z = 0.5: hz = h0; z = 0 or 1: hz = h; z = 0.25: hz = h0 + 0.5 (h - h0) = 0.0505.
  const double hzs[3][2] = { { 0.5, 0.001 }, { 0.0, 0.1 }, { 0.25, 0.0505 } };
  for (const auto& zh : hzs)
  {
    const Metric m = f.at(Vec3(0.7, 0.2, zh[0]));
    EXPECT_NEAR(m[0], 100.0, 1e-12);
    EXPECT_NEAR(m[1], 100.0, 1e-12);
    EXPECT_NEAR(m[2], 1.0 / (zh[1] * zh[1]), 1e-12 / (zh[1] * zh[1])) << zh[0];
    EXPECT_EQ(m[3], 0.0);
    EXPECT_EQ(m[4], 0.0);
    EXPECT_EQ(m[5], 0.0);
  }
  // Symmetric about the layer.
  const Metric below = f.at(Vec3(0, 0, 0.3));
  const Metric above = f.at(Vec3(1, 1, 0.7));
  EXPECT_NEAR(below[2], above[2], 1e-12 * above[2]);
}

TEST(AnalyticMetric, Polar1MatchesFormulaAndAxes)
{
  const double h0 = 0.001;
  const double h = 0.1;
  const AnalyticMetric f(AnalyticMetricKind::Polar1, h0, h);
  const Vec3 points[4] = { Vec3(0.3, 0.4, 0.2), Vec3(0.5, 0.0, 0.9), Vec3(0.1, 0.8, 0.5),
    Vec3(0.9, 0.9, 0.0) };
  for (const Vec3& p : points)
  {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    const double t = std::atan2(p[1], p[0]);
    const double hr = h0 + 2.0 * (h - h0) * std::abs(r - 0.5);
    Mat3 R;
    R << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
    const Mat3 expected =
      R * Vec3(1 / (hr * hr), 1 / (h * h), 1 / (h * h)).asDiagonal() * R.transpose();
    const Metric m = f.at(p);
    const double scale = expected.cwiseAbs().maxCoeff();
    EXPECT_LT((m.matrix() - expected).cwiseAbs().maxCoeff(), 1e-13 * scale);
    // Radial and tangential directions carry the sizes hr and h.
    const Vec3 radial(p[0] / r, p[1] / r, 0.0);
    const Vec3 tangential(-radial[1], radial[0], 0.0);
    EXPECT_NEAR(m.length(radial), 1.0 / hr, 1e-12 / hr);
    EXPECT_NEAR(m.length(tangential), 1.0 / h, 1e-12 / h);
    EXPECT_NEAR(m.length(Vec3(0, 0, 1)), 1.0 / h, 1e-12 / h);
    const Vec3 mr = m.matrix() * radial;
    EXPECT_LT((mr - radial * (1.0 / (hr * hr))).norm(), 1e-12 * mr.norm()); // eigenvector
    if (std::abs(hr - h) > 1e-3)
    {
      const MetricEigen e = decompose(m);
      // Radial is the axis of the smallest size inside the band hr < h, of the largest beyond.
      const int axisIndex = hr < h ? 0 : 2;
      EXPECT_NEAR(std::abs(e.R.col(axisIndex).dot(radial)), 1.0, 1e-10);
    }
  }
  // On the layer r = 0.5, hr = h0; on the axis the metric is isotropic h^-2 I.
  EXPECT_NEAR(f.at(Vec3(0.3, 0.4, 0.0)).length(Vec3(0.6, 0.8, 0.0)), 1.0 / h0, 1e-9 / h0);
  const Metric axis = f.at(Vec3(0.0, 0.0, 0.3));
  EXPECT_NEAR(axis[0], 100.0, 1e-10);
  EXPECT_NEAR(axis[1], 100.0, 1e-10);
  EXPECT_NEAR(axis[3], 0.0, 1e-10);
}

TEST(AnalyticMetric, Names)
{
  AnalyticMetricKind k = AnalyticMetricKind::Uniform;
  EXPECT_TRUE(parseAnalyticMetricKind("polar-1", k));
  EXPECT_EQ(k, AnalyticMetricKind::Polar1);
  EXPECT_TRUE(parseAnalyticMetricKind("cube-linear", k));
  EXPECT_EQ(k, AnalyticMetricKind::CubeLinear);
  EXPECT_TRUE(parseAnalyticMetricKind("uniform", k));
  EXPECT_EQ(k, AnalyticMetricKind::Uniform);
  EXPECT_FALSE(parseAnalyticMetricKind("polar-2", k));
  EXPECT_EQ(k, AnalyticMetricKind::Uniform);
  for (AnalyticMetricKind kind :
    { AnalyticMetricKind::Uniform, AnalyticMetricKind::CubeLinear, AnalyticMetricKind::Polar1 })
  {
    AnalyticMetricKind back = AnalyticMetricKind::Uniform;
    EXPECT_TRUE(parseAnalyticMetricKind(analyticMetricName(kind), back));
    EXPECT_EQ(back, kind);
  }
  EXPECT_THROW(AnalyticMetric(AnalyticMetricKind::Uniform, 0.0, 0.1), std::invalid_argument);
}
