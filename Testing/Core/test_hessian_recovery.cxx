// Hessian recovery: exact on quadratics on perturbed meshes (boundary points included), measured
// convergence order on a smooth field, bad input.
#include "metric/HessianRecovery.h"
#include "test_field_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace metricalign;

namespace
{

Mat3 toMat(const SymmetricTensor& h)
{
  Mat3 m;
  m << h[0], h[3], h[5], h[3], h[1], h[4], h[5], h[4], h[2];
  return m;
}

/// f = 3 + g.x + 1/2 x^T A x with a full (non-diagonal, indefinite) A.
struct Quadratic
{
  Mat3 A;
  Vec3 g{ 0.7, -1.1, 2.3 };
  Quadratic() { A << 4.0, 1.5, -0.7, 1.5, -2.0, 0.9, -0.7, 0.9, 0.5; }
  double operator()(const Vec3& x) const { return 3.0 + g.dot(x) + 0.5 * x.dot(A * x); }
};

/// f = sin(2x) cos(3y) exp(z), its Hessian in closed form.
double smooth(const Vec3& p)
{
  return std::sin(2 * p.x()) * std::cos(3 * p.y()) * std::exp(p.z());
}
Mat3 smoothHessian(const Vec3& p)
{
  const double s = std::sin(2 * p.x()), c = std::cos(2 * p.x());
  const double sy = std::sin(3 * p.y()), cy = std::cos(3 * p.y());
  const double e = std::exp(p.z());
  Mat3 h;
  h(0, 0) = -4 * s * cy * e;
  h(1, 1) = -9 * s * cy * e;
  h(2, 2) = s * cy * e;
  h(0, 1) = h(1, 0) = -6 * c * sy * e;
  h(0, 2) = h(2, 0) = 2 * c * cy * e;
  h(1, 2) = h(2, 1) = -3 * s * sy * e;
  return h;
}

double maxErrorOnQuadratic(const TetMesh& mesh, const Quadratic& f, int degree)
{
  std::vector<double> values;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(f(p));
  }
  HessianRecoveryOptions options;
  options.degree = degree;
  const HessianRecoveryResult r = recoverHessians(mesh, values.data(), options);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.degeneratePoints, 0u);
  double err = 0.0;
  for (const auto& h : r.hessians)
  {
    err = std::max(err, (toMat(h) - f.A).cwiseAbs().maxCoeff());
  }
  return err / f.A.cwiseAbs().maxCoeff();
}

/// Max error over points at least `margin` from the boundary of [0,1]^3, and RMS over all.
std::pair<double, double> smoothErrors(const TetMesh& mesh, double margin, int degree)
{
  std::vector<double> values;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(smooth(p));
  }
  HessianRecoveryOptions options;
  options.degree = degree;
  const HessianRecoveryResult r = recoverHessians(mesh, values.data(), options);
  EXPECT_TRUE(r.ok) << r.message;
  double maxInterior = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
  {
    const Vec3& p = mesh.points[i];
    const double e = (toMat(r.hessians[i]) - smoothHessian(p)).norm();
    sum += e * e;
    if (p.minCoeff() > margin && p.maxCoeff() < 1 - margin)
    {
      maxInterior = std::max(maxInterior, e);
    }
  }
  return { maxInterior, std::sqrt(sum / mesh.points.size()) };
}

} // namespace

TEST(HessianRecovery, ExactOnQuadraticsOnPerturbedMesh)
{
  for (double perturbation : { 0.25, 0.0 })
  {
    const TetMesh mesh = fieldtest::kuhnBox(6, perturbation);
    ASSERT_EQ(countNonPositiveTets(mesh), 0u);
    for (int degree : { 3, 2 })
    {
      const double err = maxErrorOnQuadratic(mesh, Quadratic(), degree);
      std::printf("[ figures ] quadratic exactness, degree-%d fit, %s Kuhn 6^3 (boundary "
                  "incl.): rel. max error %.3g\n",
        degree, perturbation > 0 ? "perturbed" : "uniform", err);
      EXPECT_LT(err, 1e-9);
    }
  }
}

TEST(HessianRecovery, ExactOnQuadraticsFarFromOriginAndTiny)
{
  // Centring and scaling: a mesh of size 1e-3 placed at 1e3 from the origin.
  TetMesh mesh = fieldtest::kuhnBox(5, 0.2, 1e-3);
  for (Vec3& p : mesh.points)
  {
    p += Vec3(1e3, -2e3, 5e2);
  }
  Quadratic f;
  f.A *= 1e6; // curvature scaled with the mesh so values stay O(1) in the variation
  std::vector<double> values;
  const Vec3 c(1e3, -2e3, 5e2);
  for (const Vec3& p : mesh.points)
  {
    const Vec3 x = p - c;
    values.push_back(3.0 + f.g.dot(x) + 0.5 * x.dot(f.A * x));
  }
  const HessianRecoveryResult r = recoverHessians(mesh, values.data());
  ASSERT_TRUE(r.ok) << r.message;
  double err = 0.0;
  for (const auto& h : r.hessians)
  {
    err = std::max(err, (toMat(h) - f.A).cwiseAbs().maxCoeff() / f.A.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(err, 1e-5);
}

TEST(HessianRecovery, BoundaryPointsGrowTheirNeighbourhood)
{
  const TetMesh mesh = fieldtest::kuhnBox(4, 0.2);
  std::vector<double> values(mesh.points.size(), 1.0);
  const HessianRecoveryResult r = recoverHessians(mesh, values.data());
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.grownPoints, 0u);
  EXPECT_EQ(r.degeneratePoints, 0u);
  for (const auto& h : r.hessians)
  {
    EXPECT_LT(toMat(h).cwiseAbs().maxCoeff(), 1e-9); // constant field: zero Hessian
  }
}

// Max interior error (0.1 from the boundary) and RMS error over all points on n = 8, 16, 32;
// rates are log2 of successive error ratios (the finest pair is checked).
TEST(HessianRecovery, ConvergenceOrderOnSmoothField)
{
  for (int degree : { 3, 2 })
  {
    for (double perturbation : { 0.0, 0.2 })
    {
      double prevMax = 0, prevRms = 0, rateMax = 0, rateRms = 0;
      for (int n : { 8, 16, 32 })
      {
        const auto e = smoothErrors(fieldtest::kuhnBox(n, perturbation), 0.1, degree);
        if (prevMax > 0)
        {
          rateMax = std::log2(prevMax / e.first);
          rateRms = std::log2(prevRms / e.second);
        }
        std::printf(
          "[ figures ] degree %d, %s, n=%2d: interior max %.4g rms %.4g (rates %.2f %.2f)\n",
          degree, perturbation > 0 ? "perturbed" : "uniform  ", n, e.first, e.second, rateMax,
          rateRms);
        prevMax = e.first;
        prevRms = e.second;
      }
      if (degree == 3)
      {
        EXPECT_GT(rateMax, 1.7) << "cubic fit, perturbation " << perturbation;
        EXPECT_GT(rateRms, 1.7) << "cubic fit, perturbation " << perturbation;
      }
      else
      {
        // Quadratic fit: second order on the symmetric stencil, first order in general.
        EXPECT_GT(rateMax, perturbation > 0 ? 0.85 : 1.8);
        EXPECT_GT(rateRms, 0.85);
      }
    }
  }
}

TEST(HessianRecovery, NaNIsNamed)
{
  const TetMesh mesh = fieldtest::kuhnBox(2);
  std::vector<double> values(mesh.points.size(), 0.0);
  values[5] = std::numeric_limits<double>::quiet_NaN();
  const HessianRecoveryResult r = recoverHessians(mesh, values.data());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("point 5"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("NaN"), std::string::npos) << r.message;
}

TEST(HessianRecovery, TooFewPoints)
{
  TetMesh mesh;
  mesh.points = { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0) };
  std::vector<double> values(3, 0.0);
  EXPECT_FALSE(recoverHessians(mesh, values.data()).ok);
  // One tet: no neighbourhood can determine a quadratic.
  mesh.points.push_back(Vec3(0, 0, 1));
  mesh.tets.push_back({ { 0, 1, 2, 3 } });
  values.push_back(0.0);
  const HessianRecoveryResult r = recoverHessians(mesh, values.data());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("neighbourhood"), std::string::npos) << r.message;
}

TEST(HessianRecovery, DegenerateNeighbourhoodsBorrowFromNeighbours)
{
  // A flat sliver cloud: a tet fan whose points barely leave a plane make some fits singular;
  // a point with duplicates of its neighbours must still return finite values.
  TetMesh mesh = fieldtest::kuhnBox(3, 0.1);
  const std::size_t n = mesh.points.size();
  // Append a pendant tet hanging off one corner with three new points.
  mesh.points.push_back(Vec3(-0.1, 0, 0));
  mesh.points.push_back(Vec3(-0.1, 0.1, 0));
  mesh.points.push_back(Vec3(-0.1, 0, 0.1));
  mesh.tets.push_back(
    { { 0, static_cast<int>(n), static_cast<int>(n + 2), static_cast<int>(n + 1) } });
  std::vector<double> values;
  const Quadratic f;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(f(p));
  }
  HessianRecoveryOptions options;
  options.maxRings = 1; // the pendant points see only 3 neighbours: degenerate
  options.degree = 2;
  const HessianRecoveryResult r = recoverHessians(mesh, values.data(), options);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GE(r.degeneratePoints, 3u);
  for (const auto& h : r.hessians)
  {
    EXPECT_TRUE(toMat(h).allFinite());
  }
}

TEST(HessianRecovery, IdenticalForAnyThreadCount)
{
  const TetMesh mesh = fieldtest::kuhnBox(12, 0.2);
  std::vector<double> values;
  for (const Vec3& p : mesh.points)
  {
    values.push_back(smooth(p));
  }
  HessianRecoveryOptions one;
  one.threads = 1;
  HessianRecoveryOptions four;
  four.threads = 4;
  const auto a = recoverHessians(mesh, values.data(), one);
  const auto b = recoverHessians(mesh, values.data(), four);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.hessians, b.hessians);
  EXPECT_EQ(a.grownPoints, b.grownPoints);
}
