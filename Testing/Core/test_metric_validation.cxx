// Conversion of raw 6/9-component arrays into metrics: errors name the point, repair works.
#include "metric/MetricValidation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace metricalign;

namespace
{

/// VTK 6-component tuple of m.
void append6(std::vector<double>& v, const Metric& m)
{
  v.insert(v.end(), m.m.begin(), m.m.end());
}

/// Row-major 9-component tuple of m.
void append9(std::vector<double>& v, const Metric& m)
{
  const Mat3 a = m.matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      v.push_back(a(i, j));
}

std::vector<Metric> samples()
{
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Metric> ms;
  for (int i = 0; i < 20; ++i)
  {
    ms.push_back(Metric::fromSizes(Vec3(0.01 * (i + 1), 0.1, 1.0 + i), R));
  }
  return ms;
}

bool contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}

} // namespace

TEST(MetricValidation, SixAndNineComponentsGiveTheSameMetrics)
{
  std::vector<double> v6;
  std::vector<double> v9;
  const std::vector<Metric> ms = samples();
  for (const Metric& m : ms)
  {
    append6(v6, m);
    append9(v9, m);
  }
  std::vector<Metric> out6;
  std::vector<Metric> out9;
  const MetricValidationOptions opt;
  const MetricValidationResult r6 = convertMetrics(v6.data(), ms.size(), 6, opt, out6);
  const MetricValidationResult r9 = convertMetrics(v9.data(), ms.size(), 9, opt, out9);
  ASSERT_TRUE(r6.ok) << r6.message;
  ASSERT_TRUE(r9.ok) << r9.message;
  ASSERT_EQ(out6.size(), ms.size());
  ASSERT_EQ(out9.size(), ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i)
  {
    EXPECT_EQ(out6[i].m, ms[i].m) << i;
    EXPECT_EQ(out9[i].m, ms[i].m) << i;
  }
  EXPECT_EQ(r9.symmetrisedCount, 0u);
  EXPECT_EQ(r6.repairedCount, 0u);
}

TEST(MetricValidation, WrongComponentCount)
{
  std::vector<Metric> out(3);
  const double v[4] = { 1, 1, 1, 0 };
  const MetricValidationResult r = convertMetrics(v, 1, 4, MetricValidationOptions(), out);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "metric array must have 6 or 9 components, got 4");
  EXPECT_TRUE(out.empty());
}

TEST(MetricValidation, EmptyInputIsOk)
{
  std::vector<Metric> out(3);
  const MetricValidationResult r = convertMetrics(nullptr, 0, 6, MetricValidationOptions(), out);
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(out.empty());
}

TEST(MetricValidation, NonFiniteNamesPointAndComponents)
{
  const std::vector<Metric> ms = samples();
  std::vector<double> v;
  for (const Metric& m : ms)
  {
    append6(v, m);
  }
  v[17 * 6 + 3] = std::numeric_limits<double>::quiet_NaN();
  v[17 * 6 + 2] = std::numeric_limits<double>::infinity();
  v[18 * 6 + 0] = std::numeric_limits<double>::quiet_NaN(); // later point: not reported
  std::vector<Metric> out;
  const MetricValidationResult r =
    convertMetrics(v.data(), ms.size(), 6, MetricValidationOptions(), out);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(contains(r.message, "point 17:")) << r.message;
  EXPECT_TRUE(contains(r.message, "ZZ = inf")) << r.message;
  EXPECT_TRUE(contains(r.message, "XY = nan")) << r.message;
  // Repair mode does not hide non-finite input.
  MetricValidationOptions repair;
  repair.repair = MetricRepair::ClampEigenvalues;
  EXPECT_FALSE(convertMetrics(v.data(), ms.size(), 6, repair, out).ok);
  // Same in 9 components, with -inf in YX.
  std::vector<double> v9;
  for (const Metric& m : ms)
  {
    append9(v9, m);
  }
  v9[5 * 9 + 3] = -std::numeric_limits<double>::infinity();
  const MetricValidationResult r9 =
    convertMetrics(v9.data(), ms.size(), 9, MetricValidationOptions(), out);
  EXPECT_FALSE(r9.ok);
  EXPECT_TRUE(contains(r9.message, "point 5:")) << r9.message;
  EXPECT_TRUE(contains(r9.message, "YX = -inf")) << r9.message;
}

TEST(MetricValidation, AsymmetryBeyondToleranceFailsWithinIsSymmetrised)
{
  const std::vector<Metric> ms = samples();
  std::vector<double> v;
  for (const Metric& m : ms)
  {
    append9(v, m);
  }
  std::vector<double> slightly = v;
  slightly[3 * 9 + 1] *= 1.0 + 1e-9; // XY of point 3
  std::vector<Metric> out;
  MetricValidationResult r =
    convertMetrics(slightly.data(), ms.size(), 9, MetricValidationOptions(), out);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.symmetrisedCount, 1u);
  EXPECT_DOUBLE_EQ(out[3][3], 0.5 * (slightly[3 * 9 + 1] + slightly[3 * 9 + 3]));

  v[17 * 9 + 5] += 0.5; // YZ of point 17
  r = convertMetrics(v.data(), ms.size(), 9, MetricValidationOptions(), out);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(contains(r.message, "point 17: tensor is not symmetric (|YZ-ZY| = 0.5 > "))
    << r.message;
}

TEST(MetricValidation, IndefiniteFailsOrIsRepaired)
{
  std::vector<double> v;
  append6(v, Metric::isotropic(0.1));
  append6(v, Metric(2.0, 1.0, -0.5, 0, 0, 0)); // point 1: indefinite
  append6(v, Metric(4.0, 1.0, 0.0, 0, 0, 0));  // point 2: semi-definite
  std::vector<Metric> out;
  MetricValidationResult r = convertMetrics(v.data(), 3, 6, MetricValidationOptions(), out);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(r.message, "point 1: metric is not positive definite, eigenvalues (2, 1, -0.5)");

  MetricValidationOptions repair;
  repair.repair = MetricRepair::ClampEigenvalues;
  r = convertMetrics(v.data(), 3, 6, repair, out);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.repairedCount, 2u);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].m, Metric::isotropic(0.1).m);
  EXPECT_NEAR(out[1][0], 2.0, 1e-14);
  EXPECT_NEAR(out[1][1], 1.0, 1e-14);
  EXPECT_NEAR(out[1][2], 2e-12, 1e-20); // floor 1e-12 * largest eigenvalue
  EXPECT_NEAR(out[2][2], 4e-12, 1e-20);
  EXPECT_GT(decompose(out[1]).lambda[2], 0.0);

  repair.minEigenvalue = 0.01;
  r = convertMetrics(v.data(), 3, 6, repair, out);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NEAR(out[1][2], 0.01, 1e-15);
  EXPECT_NEAR(out[2][2], 0.01, 1e-15);

  // Nothing to scale a repair by: negative definite without an explicit floor.
  const double neg[6] = { -1, -2, -3, 0, 0, 0 };
  repair.minEigenvalue = 0.0;
  r = convertMetrics(neg, 1, 6, repair, out);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "point 0:")) << r.message;
}

TEST(MetricValidation, HugeSizeRangeIsAccepted)
{
  // Sizes from 1e-5 to 1e5 (eigenvalues 1e10 .. 1e-10), across points and within one tensor.
  std::vector<double> v;
  append6(v, Metric::isotropic(1e-5));
  append6(v, Metric::isotropic(1e5));
  append6(v, Metric::fromSizes(Vec3(1e-5, 1.0, 1e5), Mat3::Identity()));
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized()).toRotationMatrix();
  append6(v, Metric::fromSizes(Vec3(1e-3, 1.0, 1e2), R)); // rotated: 1e5 size range
  std::vector<Metric> out;
  const MetricValidationResult r = convertMetrics(v.data(), 4, 6, MetricValidationOptions(), out);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(out.size(), 4u);
  EXPECT_NEAR(decompose(out[3]).sizes()[2], 1e2, 1e-3);
}
