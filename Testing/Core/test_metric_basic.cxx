#include "metric/Metric.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace metricalign;

TEST(Metric, StorageOrderIsVtk)
{
  Metric m(1, 2, 3, 4, 5, 6);
  const Mat3 a = m.matrix();
  EXPECT_EQ(a(0, 0), 1);
  EXPECT_EQ(a(1, 1), 2);
  EXPECT_EQ(a(2, 2), 3);
  EXPECT_EQ(a(0, 1), 4);
  EXPECT_EQ(a(1, 2), 5);
  EXPECT_EQ(a(0, 2), 6);
  EXPECT_EQ(a(2, 0), 6);
}

TEST(Metric, DecomposeSortsDescendingEigenvalues)
{
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Metric m = Metric::fromSizes(Vec3(0.5, 0.01, 2.0), R);
  const MetricEigen e = decompose(m);
  EXPECT_NEAR(e.sizes()[0], 0.01, 1e-12);
  EXPECT_NEAR(e.sizes()[1], 0.5, 1e-10);
  EXPECT_NEAR(e.sizes()[2], 2.0, 1e-9);
  EXPECT_NEAR(std::abs(e.R.col(0).dot(R.col(1))), 1.0, 1e-10);
}

TEST(Metric, EdgeLengthUgawgFormula)
{
  const Metric a = Metric::isotropic(1.0);
  const Metric b = Metric::isotropic(0.5);
  const Vec3 v(1, 0, 0);
  // l_a = 1, l_b = 2: (1 - 2) / ln(1/2) = 1/ln 2
  EXPECT_NEAR(edgeLength(a, b, v), 1.0 / std::log(2.0), 1e-14);
  EXPECT_NEAR(edgeLength(a, a, v), 1.0, 1e-14);
}

TEST(Metric, LogExpRoundTrip)
{
  const Mat3 R = Eigen::AngleAxisd(1.1, Vec3(0, 1, 1).normalized()).toRotationMatrix();
  const Metric m = Metric::fromSizes(Vec3(1e-3, 0.1, 1.0), R);
  const Metric back = expOf(logOf(m));
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(back[i], m[i], 1e-8 * std::abs(m[0]));
  }
}
