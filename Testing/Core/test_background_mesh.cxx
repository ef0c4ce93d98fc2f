#include "mesh/BackgroundMesh.h"
#include "mesh/CellTetrahedralizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

using namespace metricalign;

namespace
{

/// Tetrahedralised grid of unit-spaced hexahedra scaled by h, keeping the cubes where keep(i,j,k).
template <typename Keep>
TetMesh boxMesh(int nx, int ny, int nz, double h, Keep keep)
{
  std::vector<Vec3> points;
  const auto id = [&](int i, int j, int k)
  { return static_cast<std::int64_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        points.emplace_back(i * h, j * h, k * h);
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> conn;
  std::vector<unsigned char> types;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        if (!keep(i, j, k))
        {
          continue;
        }
        for (auto v : { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
               id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) })
        {
          conn.push_back(v);
        }
        offsets.push_back(static_cast<std::int64_t>(conn.size()));
        types.push_back(kVtkHexahedron);
      }
  return tetrahedralizeCells(
    points, CellArrays{ offsets.data(), conn.data(), types.data(), types.size() })
    .mesh;
}

TetMesh unitCube(int n)
{
  return boxMesh(n, n, n, 1.0 / n, [](int, int, int) { return true; });
}

Mat3 symmetric(double a, double b, double c, double d, double e, double f)
{
  return Metric(a, b, c, d, e, f).matrix();
}

/// A log-metric linear in x: L(x) = L0 + x Lx + y Ly + z Lz.
Metric linearLogMetric(const Vec3& x)
{
  const Mat3 l = symmetric(0.5, -1.0, 2.0, 0.1, -0.2, 0.3) +
    x[0] * symmetric(1.0, 0.2, -0.5, 0.3, 0.0, 0.1) +
    x[1] * symmetric(-0.4, 0.8, 0.1, 0.0, 0.25, -0.2) +
    x[2] * symmetric(0.3, 0.1, 1.5, -0.1, 0.1, 0.0);
  return expOf(Metric::fromMatrix(l));
}

Vec3 reproduce(const TetMesh& mesh, const PointLocation& loc)
{
  Vec3 x = Vec3::Zero();
  for (int i = 0; i < 4; ++i)
  {
    x += loc.bary[static_cast<std::size_t>(i)] *
      mesh.points[static_cast<std::size_t>(
        mesh.tets[static_cast<std::size_t>(loc.tet)][static_cast<std::size_t>(i)])];
  }
  return x;
}

void expectMetricNear(const Metric& a, const Metric& b, double relative)
{
  double scale = 0;
  for (int k = 0; k < 6; ++k)
  {
    scale = std::max(scale, std::abs(b[k]));
  }
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_NEAR(a[k], b[k], relative * scale) << "component " << k;
  }
}

BackgroundMesh withMetric(const TetMesh& mesh, Metric (*field)(const Vec3&))
{
  std::vector<Metric> metrics;
  for (const Vec3& p : mesh.points)
  {
    metrics.push_back(field(p));
  }
  return BackgroundMesh(mesh, metrics);
}

} // namespace

TEST(BackgroundMesh, BarycentricReproducesPoint)
{
  const BackgroundMesh bg = withMetric(unitCube(4), linearLogMetric);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int hint = -1;
  for (int k = 0; k < 500; ++k)
  {
    const Vec3 p(u(rng), u(rng), u(rng));
    for (int* h : { static_cast<int*>(nullptr), &hint })
    {
      const PointLocation loc = bg.locate(p, h);
      ASSERT_TRUE(loc.inside);
      EXPECT_FALSE(loc.snapped);
      EXPECT_EQ(loc.distance, 0.0);
      double sum = 0;
      for (double b : loc.bary)
      {
        EXPECT_GE(b, -1e-12);
        sum += b;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      EXPECT_NEAR((reproduce(bg.mesh(), loc) - p).norm(), 0.0, 1e-14);
    }
    EXPECT_GE(hint, 0);
  }
}

TEST(BackgroundMesh, LinearFieldsInterpolateExactly)
{
  const BackgroundMesh bg = withMetric(unitCube(3), linearLogMetric);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 200; ++k)
  {
    const Vec3 p(u(rng), u(rng), u(rng));
    const PointLocation loc = bg.locate(p);
    ASSERT_TRUE(loc.inside);
    // A linear scalar function is reproduced by the weights...
    double f = 0;
    for (int i = 0; i < 4; ++i)
    {
      const Vec3& v = bg.mesh().points[static_cast<std::size_t>(
        bg.mesh().tets[static_cast<std::size_t>(loc.tet)][static_cast<std::size_t>(i)])];
      f += loc.bary[static_cast<std::size_t>(i)] * (2.0 * v.x() - 3.0 * v.y() + 0.5 * v.z() + 1.0);
    }
    EXPECT_NEAR(f, 2.0 * p.x() - 3.0 * p.y() + 0.5 * p.z() + 1.0, 1e-13);
    // ...and so is a metric whose logarithm is linear (log-Euclidean interpolation).
    expectMetricNear(bg.evaluate(p, nullptr), linearLogMetric(p), 1e-10);
  }
}

TEST(BackgroundMesh, VerticesEdgesAndFacesAreLocated)
{
  const BackgroundMesh bg = withMetric(unitCube(2), linearLogMetric);
  const TetMesh& mesh = bg.mesh();
  for (const auto& t : mesh.tets)
  {
    const Vec3& a = mesh.points[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.points[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.points[static_cast<std::size_t>(t[2])];
    for (const Vec3& p : { a, Vec3(0.5 * (a + b)), Vec3((a + b + c) / 3.0) })
    {
      const PointLocation loc = bg.locate(p);
      ASSERT_TRUE(loc.inside) << p.transpose();
      EXPECT_NEAR((reproduce(mesh, loc) - p).norm(), 0.0, 1e-14);
      expectMetricNear(bg.metricAt(loc), linearLogMetric(p), 1e-10);
    }
  }
}

TEST(BackgroundMesh, NearOutsidePointSnaps)
{
  const BackgroundMesh bg = withMetric(unitCube(3), linearLogMetric);
  const Vec3 onFace(0.3, 0.6, 1.0);
  const PointLocation loc = bg.locate(onFace + Vec3(0, 0, 1e-9));
  EXPECT_FALSE(loc.inside);
  EXPECT_TRUE(loc.snapped);
  EXPECT_NEAR(loc.distance, 1e-9, 1e-15);
  EXPECT_NEAR((reproduce(bg.mesh(), loc) - onFace).norm(), 0.0, 1e-14);
  expectMetricNear(bg.metricAt(loc), linearLogMetric(onFace), 1e-10);
  // With a zero tolerance the same point is not snapped but still gets the boundary metric.
  const PointLocation strict = bg.locate(onFace + Vec3(0, 0, 1e-9), nullptr, 0.0);
  EXPECT_FALSE(strict.snapped);
  EXPECT_EQ(strict.tet, loc.tet);
}

TEST(BackgroundMesh, FarPointGetsNearestBoundaryPoint)
{
  const BackgroundMesh bg = withMetric(unitCube(3), linearLogMetric);
  for (const auto& [p, nearest] : { std::pair<Vec3, Vec3>{ Vec3(3, 0.4, 0.7), Vec3(1, 0.4, 0.7) },
         std::pair<Vec3, Vec3>{ Vec3(-1, -2, 0.5), Vec3(0, 0, 0.5) },
         std::pair<Vec3, Vec3>{ Vec3(2, 2, 2), Vec3(1, 1, 1) } })
  {
    int hint = 5;
    const PointLocation loc = bg.locate(p, &hint);
    EXPECT_FALSE(loc.inside);
    EXPECT_FALSE(loc.snapped);
    EXPECT_NEAR(loc.distance, (p - nearest).norm(), 1e-13);
    EXPECT_NEAR((reproduce(bg.mesh(), loc) - nearest).norm(), 0.0, 1e-13);
    EXPECT_EQ(hint, loc.tet);
    expectMetricNear(bg.evaluate(p, nullptr), linearLogMetric(nearest), 1e-10);
  }
}

TEST(BackgroundMesh, ConstantMetricIsReproduced)
{
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  static const Metric constant = Metric::fromSizes(Vec3(0.01, 0.3, 2.0), R);
  const BackgroundMesh bg = withMetric(unitCube(2), [](const Vec3&) { return constant; });
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int k = 0; k < 100; ++k)
  {
    expectMetricNear(bg.evaluate(Vec3(u(rng), u(rng), u(rng)), nullptr), constant, 1e-10);
  }
}

TEST(BackgroundMesh, NonConvexLShape)
{
  // L-shape in x-y (the cube block i >= 2, j >= 2 removed), 4 x 4 x 1 blocks of size 0.25.
  const TetMesh mesh = boxMesh(4, 4, 1, 0.25, [](int i, int j, int) { return i < 2 || j < 2; });
  const BackgroundMesh bg = withMetric(mesh, linearLogMetric);
  // Start the walk in one arm; the straight line to the other arm crosses the notch.
  int start = -1;
  ASSERT_TRUE(bg.locate(Vec3(0.9, 0.1, 0.1), &start).inside);
  for (const Vec3& p : { Vec3(0.1, 0.9, 0.2), Vec3(0.3, 0.95, 0.1), Vec3(0.45, 0.7, 0.2) })
  {
    int hint = start;
    const PointLocation loc = bg.locate(p, &hint);
    ASSERT_TRUE(loc.inside) << p.transpose();
    EXPECT_NEAR((reproduce(mesh, loc) - p).norm(), 0.0, 1e-14);
  }
  // A point in the notch is outside; its nearest boundary point is on the notch walls.
  const PointLocation notch = bg.locate(Vec3(0.6, 0.9, 0.1));
  EXPECT_FALSE(notch.inside);
  EXPECT_NEAR(notch.distance, 0.1, 1e-13);
  EXPECT_NEAR((reproduce(mesh, notch) - Vec3(0.5, 0.9, 0.1)).norm(), 0.0, 1e-13);
}

TEST(BackgroundMesh, ConcurrentQueriesMatchSerial)
{
  const BackgroundMesh bg = withMetric(unitCube(5), linearLogMetric);
  std::vector<Vec3> points;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int k = 0; k < 4000; ++k)
  {
    points.emplace_back(u(rng), u(rng), u(rng));
  }
  std::vector<Metric> serial(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    serial[k] = bg.evaluate(points[k], nullptr);
  }
  std::vector<Metric> parallel(points.size());
  std::vector<std::thread> threads;
  for (int w = 0; w < 4; ++w)
  {
    threads.emplace_back(
      [&, w]
      {
        int hint = -1;
        for (std::size_t k = static_cast<std::size_t>(w); k < points.size(); k += 4)
        {
          parallel[k] = bg.evaluate(points[k], &hint);
        }
      });
  }
  for (auto& t : threads)
  {
    t.join();
  }
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    expectMetricNear(parallel[k], serial[k], 1e-12);
  }
}

TEST(BackgroundMesh, RejectsMismatchedMetrics)
{
  TetMesh mesh = unitCube(1);
  EXPECT_THROW(BackgroundMesh(mesh, std::vector<Metric>(3)), std::invalid_argument);
  const BackgroundMesh empty(TetMesh{}, {});
  EXPECT_EQ(empty.locate(Vec3(0, 0, 0)).tet, -1);
  expectMetricNear(empty.evaluate(Vec3(0, 0, 0), nullptr), Metric(), 0.0);
}

TEST(BackgroundMesh, PointNumberingIsInvisible)
{
  // Points are stored internally along a Morton curve: relabelling the input points (and the
  // tets' references) must give bit-identical locations and metrics in the caller's ids.
  const TetMesh mesh = unitCube(4);
  TetMesh shuffled = mesh;
  std::vector<int> label(mesh.points.size());
  for (std::size_t i = 0; i < label.size(); ++i)
    label[i] = static_cast<int>(i);
  std::shuffle(label.begin(), label.end(), std::mt19937(3));
  for (std::size_t i = 0; i < label.size(); ++i)
    shuffled.points[static_cast<std::size_t>(label[i])] = mesh.points[i];
  for (auto& tet : shuffled.tets)
    for (int& v : tet)
      v = label[static_cast<std::size_t>(v)];
  const BackgroundMesh a = withMetric(mesh, linearLogMetric);
  const BackgroundMesh b = withMetric(shuffled, linearLogMetric);
  EXPECT_EQ(b.mesh().tets, shuffled.tets); // the caller's mesh is kept as given
  std::mt19937 g(4);
  std::uniform_real_distribution<double> u(-0.05, 1.05);
  for (int s = 0; s < 500; ++s)
  {
    const Vec3 p(u(g), u(g), u(g));
    const PointLocation la = a.locate(p);
    const PointLocation lb = b.locate(p);
    ASSERT_EQ(la.tet, lb.tet);
    EXPECT_EQ(la.bary, lb.bary);
    EXPECT_EQ(la.inside, lb.inside);
    const Metric ma = a.evaluate(p, nullptr);
    const Metric mb = b.evaluate(p, nullptr);
    for (int k = 0; k < 6; ++k)
      EXPECT_EQ(ma[k], mb[k]) << s << " component " << k;
  }
}

TEST(BackgroundMesh, FlatTetHasNoBarycentricCoordinates)
{
  // A zero-volume tet (4 coplanar points) is marked invalid and skipped by queries.
  TetMesh mesh = unitCube(1);
  const std::size_t base = mesh.points.size();
  for (const Vec3& p : { Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0), Vec3(3, 1, 0) })
    mesh.points.push_back(p);
  const int b = static_cast<int>(base);
  mesh.tets.push_back({ { b, b + 1, b + 2, b + 3 } });
  const BackgroundMesh bg(mesh, std::vector<Metric>(mesh.points.size(), Metric()));
  std::array<double, 4> bary{};
  EXPECT_FALSE(bg.barycentric(static_cast<int>(mesh.tets.size()) - 1, Vec3(2.5, 0.5, 0), bary));
  EXPECT_TRUE(bg.barycentric(0, Vec3(0.2, 0.2, 0.2), bary));
  EXPECT_TRUE(bg.locate(Vec3(0.3, 0.4, 0.5)).inside);
}
