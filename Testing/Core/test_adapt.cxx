// Tests of the metric-aligned mesher (adaptMesh and its placement strategies).
#include "test_adapt_meshes.h"

#include "adapt/MeshAdapter.h"
#include "adapt/PointPlacement.h"
#include "mesh/BackgroundMesh.h"
#include "mesh/CellTetrahedralizer.h"
#include "metric/AnalyticMetric.h"
#include "quality/MeshQuality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>

using namespace metricalign;

namespace
{
/// The adapter's input for mesh m (optionally with tet regions) in metric f.
AdaptInput inputOf(
  const testmesh::Mesh& m, const MetricField& f, const std::vector<int>* regions = nullptr)
{
  AdaptInput in;
  in.points = &m.points;
  in.tets = &m.tets;
  in.tetRegion = regions;
  in.metric = &f;
  return in;
}

AdaptResult run(const testmesh::Mesh& m, const MetricField& f, PointPlacement placement,
  const std::vector<int>* regions = nullptr, int iterations = 10)
{
  const AdaptInput in = inputOf(m, f, regions);
  AdaptOptions o;
  o.placement = placement;
  o.maxIterations = iterations;
  NullProgress np;
  return adaptMesh(in, o, np);
}

/// True when p lies on the surface of the unit box.
bool onBoxSurface(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  for (int k = 0; k < 3; ++k)
  {
    if (std::abs(p[k] - lo[k]) < 1e-12 || std::abs(p[k] - hi[k]) < 1e-12)
    {
      return true;
    }
  }
  return false;
}

void expectValid(const AdaptResult& r, double volume)
{
  ASSERT_TRUE(r.ok) << r.message;
  const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
  EXPECT_EQ(v.nonPositive, 0u);
  EXPECT_EQ(v.nonManifold, 0u);
  EXPECT_NEAR(v.volume, volume, 1e-9);
  // Every point is used and every boundary face reported.
  std::vector<int> used(r.points.size(), 0);
  for (const auto& t : r.tets)
    for (int p : t)
      used[p] = 1;
  for (int u : used)
    EXPECT_EQ(u, 1);
  // Every domain boundary face is reported (interface faces come on top).
  EXPECT_LE(v.boundaryFaces, r.boundaryFaces.size());
}

bool hasPoint(const AdaptResult& r, const Vec3& p)
{
  for (const Vec3& q : r.points)
    if ((q - p).norm() < 1e-14)
      return true;
  return false;
}
} // namespace

TEST(AdaptPlacement, StandardPointIsTheIdealUnitTetApex)
{
  // Isotropic metric of size 0.1: the ideal point of a unit (in metric) equilateral face in the
  // plane z = 0 is sqrt(2/3) * 0.1 above its centroid, on the inside.
  const double h = 0.1;
  const Metric m = Metric::isotropic(h);
  const std::array<Vec3, 3> f{ { Vec3(0, 0, 0), Vec3(h, 0, 0),
    Vec3(0.5 * h, std::sqrt(0.75) * h, 0) } };
  Vec3 p;
  ASSERT_TRUE(facePlacement(f, Vec3(0, 0, 1), m, false, p));
  const Vec3 g = (f[0] + f[1] + f[2]) / 3.0;
  EXPECT_NEAR((p - g).norm(), std::sqrt(2.0 / 3.0) * h, 1e-14);
  EXPECT_GT(p[2], 0.0);
  // The four points form a regular tet: all six metric lengths are 1.
  for (const Vec3& q : f)
    EXPECT_NEAR(m.length(p - q), 1.0, 1e-12);
  // Inside on the other side flips it.
  ASSERT_TRUE(facePlacement(f, Vec3(0, 0, -1), m, false, p));
  EXPECT_LT(p[2], 0.0);
}

TEST(AdaptPlacement, StandardFollowsTheMetricNormalAlignedFollowsTheAxis)
{
  // Metric with sizes (1, 1, 0.01) rotated by 30 deg about x: for a tilted face the metric
  // normal is not a principal direction, the aligned point is exactly along one.
  const Mat3 R = Eigen::AngleAxisd(M_PI / 6, Vec3::UnitX()).toRotationMatrix();
  const Metric m = Metric::fromSizes(Vec3(0.3, 0.2, 0.1), R);
  const std::array<Vec3, 3> f{ { Vec3(0, 0, 0), Vec3(0.2, 0, 0.05), Vec3(0, 0.2, 0.02) } };
  const Vec3 inside(0.1, 0.1, 1.0);
  Vec3 ps, pa;
  ASSERT_TRUE(facePlacement(f, inside, m, false, ps));
  ASSERT_TRUE(facePlacement(f, inside, m, true, pa));
  const Vec3 g = (f[0] + f[1] + f[2]) / 3.0;
  const MetricEigen e = decompose(m);
  // Aligned: offset parallel to the smallest-size axis (col 0), metric length <= 1.
  // The chosen axis k maximises |n' . e_k| with n' the metric-space normal; since
  // n' ~ L^-1 (u x w), that is |(u x w) . e_k| h_k.
  const Vec3 uw = (f[1] - f[0]).cross(f[2] - f[0]);
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(uw.dot(e.R.col(i))) * e.sizes()[i] > std::abs(uw.dot(e.R.col(k))) * e.sizes()[k])
      k = i;
  const Vec3 da = pa - g;
  EXPECT_NEAR(std::abs(da.normalized().dot(e.R.col(k))), 1.0, 1e-12);
  EXPECT_GT(da.dot(inside - g), 0.0);
  EXPECT_LE(m.length(da), 1.0 + 1e-12);
  EXPECT_GE(m.length(da), kUnitTetHeight - 1e-12);
  // Standard: metric length exactly sqrt(2/3), orthogonal in metric space to the face.
  const Vec3 ds = ps - g;
  EXPECT_NEAR(m.length(ds), kUnitTetHeight, 1e-12);
  const Mat3 M = m.matrix();
  EXPECT_NEAR(ds.dot(M * (f[1] - f[0])), 0.0, 1e-9);
  EXPECT_NEAR(ds.dot(M * (f[2] - f[0])), 0.0, 1e-9);
  EXPECT_LT(std::abs(ds.normalized().dot(e.R.col(k))), 0.99);
}

TEST(AdaptPlacement, OrthogonalStepsAreUnitStepsAlongPrincipalAxes)
{
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Metric m = Metric::fromSizes(Vec3(0.01, 0.1, 0.5), R);
  const Vec3 x(0.3, 0.2, 0.1);
  const auto pts = orthogonalPlacement(x, m, 0.8);
  for (int k = 0; k < 6; ++k)
  {
    const Vec3 d = pts[k] - x;
    EXPECT_NEAR(m.length(d), 0.8, 1e-10);
    const MetricEigen e = decompose(m);
    EXPECT_NEAR(std::abs(d.normalized().dot(e.R.col(k / 2))), 1.0, 1e-10);
  }
}

TEST(Adapt, CubeIsValidBoundaryOnSurfaceCornersKept)
{
  const testmesh::Mesh cube = testmesh::box(3, 3, 3);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.15, 0.15);
  for (PointPlacement p :
    { PointPlacement::Standard, PointPlacement::Aligned, PointPlacement::Orthogonal })
  {
    const AdaptResult r = run(cube, metric, p);
    expectValid(r, 1.0);
    EXPECT_GT(r.tets.size(), 300u);
    for (const auto& f : r.boundaryFaces)
    {
      // The three points of a boundary face lie on one face of the cube.
      bool common = false;
      for (int k = 0; k < 3; ++k)
      {
        for (double c : { 0.0, 1.0 })
        {
          bool all = true;
          for (int v : f)
            all = all && std::abs(r.points[v][k] - c) < 1e-12;
          common = common || all;
        }
      }
      EXPECT_TRUE(common);
    }
    for (int x : { 0, 1 })
      for (int y : { 0, 1 })
        for (int z : { 0, 1 })
          EXPECT_TRUE(hasPoint(r, Vec3(x, y, z)));
    // Ridge points lie on the cube's edges (two coordinates at 0 or 1).
    for (std::size_t v = 0; v < r.points.size(); ++v)
    {
      if (r.pointKind[v] >= 2)
      {
        int onFaces = 0;
        for (int k = 0; k < 3; ++k)
          onFaces +=
            (std::abs(r.points[v][k]) < 1e-12 || std::abs(r.points[v][k] - 1) < 1e-12) ? 1 : 0;
        EXPECT_GE(onFaces, 2);
      }
      if (r.pointKind[v] >= 1)
        EXPECT_TRUE(onBoxSurface(r.points[v], Vec3(0, 0, 0), Vec3(1, 1, 1)));
    }
    EXPECT_EQ(r.stats.corners, 8u);
  }
}

TEST(Adapt, LShapeIsValidAndKeepsItsTwelveCorners)
{
  // 2x2x1 cells minus one: an L-shaped prism with 12 corners (two of them on the reflex edge).
  const testmesh::Mesh l = testmesh::box(
    2, 2, 1, Vec3(0, 0, 0), Vec3(1, 1, 0.5), [](int i, int j, int) { return !(i == 1 && j == 1); });
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.12, 0.12);
  const AdaptResult r = run(l, metric, PointPlacement::Orthogonal);
  expectValid(r, 0.375);
  EXPECT_EQ(r.stats.corners, 12u);
  for (const Vec3& c : { Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0.5, 0), Vec3(0.5, 0.5, 0),
         Vec3(0.5, 1, 0), Vec3(0, 1, 0), Vec3(0.5, 0.5, 0.5), Vec3(1, 0.5, 0.5), Vec3(0, 1, 0.5) })
    EXPECT_TRUE(hasPoint(r, c)) << c.transpose();
}

TEST(Adapt, RegionsKeepTheirInterface)
{
  const testmesh::Mesh cube = testmesh::box(4, 2, 2);
  std::vector<int> regions;
  for (const auto& t : cube.tets)
  {
    const double cx = 0.25 *
      (cube.points[t[0]][0] + cube.points[t[1]][0] + cube.points[t[2]][0] + cube.points[t[3]][0]);
    regions.push_back(cx < 0.5 ? 1 : 2);
  }
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.15, 0.15);
  const AdaptResult r = run(cube, metric, PointPlacement::Standard, &regions);
  expectValid(r, 1.0);
  double v1 = 0, v2 = 0;
  for (std::size_t t = 0; t < r.tets.size(); ++t)
  {
    const auto& v = r.tets[t];
    const double vol = tetVolume(r.points[v[0]], r.points[v[1]], r.points[v[2]], r.points[v[3]]);
    (r.tetRegion[t] == 1 ? v1 : v2) += vol;
  }
  EXPECT_NEAR(v1, 0.5, 1e-9);
  EXPECT_NEAR(v2, 0.5, 1e-9);
  // Interface faces (between the regions) all lie on the plane x = 0.5.
  std::size_t interface = 0;
  for (std::size_t f = 0; f < r.boundaryFaces.size(); ++f)
  {
    const auto& v = r.boundaryFaces[f];
    bool onPlane = true;
    for (int p : v)
      onPlane = onPlane && std::abs(r.points[p][0] - 0.5) < 1e-12;
    bool onBox = false;
    for (int c = 0; c < 3; ++c)
      for (double x : { 0.0, 1.0 })
      {
        bool all = true;
        for (int p : v)
          all = all && std::abs(r.points[p][c] - x) < 1e-12;
        onBox = onBox || all;
      }
    EXPECT_TRUE(onPlane || onBox);
    interface += onPlane ? 1 : 0;
  }
  EXPECT_GT(interface, 20u);
}

TEST(Adapt, TwoCubesSharingAnEdgeStayValid)
{
  // Non-manifold boundary: the cubes [0,1]^2x[0,1] and [1,2]^2x[0,1] share the edge x=y=1.
  const testmesh::Mesh m =
    testmesh::box(2, 2, 1, Vec3(0, 0, 0), Vec3(2, 2, 1), [](int i, int j, int) { return i == j; });
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.25, 0.25);
  const AdaptResult r = run(m, metric, PointPlacement::Standard);
  expectValid(r, 2.0);
  EXPECT_TRUE(hasPoint(r, Vec3(1, 1, 0)));
  EXPECT_TRUE(hasPoint(r, Vec3(1, 1, 1)));
}

/// Smallest |volume| / (longest edge)^3 over the tets: near 0 for flat tets.
double minRelativeVolume(const AdaptResult& r)
{
  double worst = 1e300;
  for (const auto& t : r.tets)
  {
    double longest = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        longest = std::max(longest, (r.points[t[a]] - r.points[t[b]]).norm());
    const double v = tetVolume(r.points[t[0]], r.points[t[1]], r.points[t[2]], r.points[t[3]]);
    worst = std::min(worst, std::abs(v) / (longest * longest * longest));
  }
  return worst;
}

/// Smallest distance between two output points (sorted sweep on x).
double minPointDistance(const AdaptResult& r)
{
  std::vector<Vec3> p = r.points;
  std::sort(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) { return a[0] < b[0]; });
  double best = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size() && p[j][0] - p[i][0] < best; ++j)
      best = std::min(best, (p[j] - p[i]).norm());
  return best;
}

TEST(Adapt, NonManifoldEdgeHasNoFlatTetsNorDuplicatePoints)
{
  // Two cubes sharing the edge x=y=1, on a 2-per-unit Kuhn grid (as the pvpython test).
  const testmesh::Mesh m = testmesh::box(
    4, 4, 2, Vec3(0, 0, 0), Vec3(2, 2, 1), [](int i, int j, int) { return i / 2 == j / 2; });
  for (double h : { 0.2, 0.1 })
  {
    const AnalyticMetric metric(AnalyticMetricKind::Uniform, h, h);
    const AdaptResult r = run(m, metric, PointPlacement::Standard);
    expectValid(r, 2.0);
    EXPECT_GT(minRelativeVolume(r), 1e-12) << "h = " << h;
    EXPECT_GT(minPointDistance(r), 1e-9) << "h = " << h;
    // Points on the shared edge lie exactly on its line.
    for (const Vec3& p : r.points)
      if (std::abs(p[0] - 1) < 1e-6 && std::abs(p[1] - 1) < 1e-6)
      {
        EXPECT_EQ(p[0], 1.0) << p.transpose();
        EXPECT_EQ(p[1], 1.0) << p.transpose();
      }
  }
}

/// 24-sided faceted cylinder of radius 0.5 and height 1 (3 layers of prism wedges around the
/// axis, each split into 3 tets with conforming diagonals): its rims turn by 15 degrees.
testmesh::Mesh facetedCylinder(int sides)
{
  testmesh::Mesh m;
  const int perLayer = sides + 1;
  for (int k = 0; k < 4; ++k)
  {
    for (int i = 0; i < sides; ++i)
    {
      const double a = 2.0 * M_PI * i / sides;
      m.points.push_back(Vec3(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a), k / 3.0));
    }
    m.points.push_back(Vec3(0.5, 0.5, k / 3.0));
  }
  for (int k = 0; k < 3; ++k)
  {
    for (int i = 0; i < sides; ++i)
    {
      const int c = k * perLayer + sides, a = k * perLayer + i, b = k * perLayer + (i + 1) % sides;
      const int c1 = c + perLayer, a1 = a + perLayer, b1 = b + perLayer;
      for (std::array<int, 4> t : { std::array<int, 4>{ { c, a, b, c1 } },
             std::array<int, 4>{ { a, b, c1, a1 } }, std::array<int, 4>{ { b, c1, a1, b1 } } })
      {
        if (tetVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
        {
          std::swap(t[2], t[3]);
        }
        m.tets.push_back(t);
      }
    }
  }
  return m;
}

TEST(Adapt, FacetedCylinderKeepsItsRimPolylines)
{
  const int sides = 24;
  const testmesh::Mesh m = facetedCylinder(sides);
  const double volume = sides / 2.0 * 0.25 * std::sin(2.0 * M_PI / sides);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.1, 0.1);
  for (PointPlacement placement : { PointPlacement::Standard, PointPlacement::Orthogonal })
  {
    const AdaptResult r = run(m, metric, placement);
    ASSERT_TRUE(r.ok) << r.message;
    const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
    EXPECT_EQ(v.nonPositive, 0u);
    EXPECT_EQ(v.nonManifold, 0u);
    // The side facets meet at 15 degree folds that are not ridges: chords across them may
    // lose some volume (0.23% Standard, 0.12% Orthogonal measured; 0.52% before boundary
    // collapses were refused from changing the volume); the rims are checked exactly below.
    EXPECT_NEAR(v.volume, volume, 5e-3 * volume)
      << (placement == PointPlacement::Standard ? "Standard" : "Orthogonal");
    EXPECT_GT(minRelativeVolume(r), 1e-12);
    // Every rim vertex (where the rim turns) is kept exactly.
    for (const Vec3& p : m.points)
    {
      if ((p[2] == 0.0 || p[2] == 1.0) && (p - Vec3(0.5, 0.5, p[2])).norm() > 0.25)
      {
        EXPECT_TRUE(hasPoint(r, p)) << p.transpose();
      }
    }
    // Rim points lie on the rim polygon: no output point on a cap lies outside it.
    for (const Vec3& p : r.points)
    {
      if (p[2] != 0.0 && p[2] != 1.0)
      {
        continue;
      }
      const double angle = std::atan2(p[1] - 0.5, p[0] - 0.5);
      const double sector = std::floor(angle / (2.0 * M_PI / sides));
      const double mid = (sector + 0.5) * 2.0 * M_PI / sides;
      // Distance of the polygon's edge line from the axis along the sector's bisector.
      const double apothem = 0.5 * std::cos(M_PI / sides);
      const double radial = (p[0] - 0.5) * std::cos(mid) + (p[1] - 0.5) * std::sin(mid);
      EXPECT_LE(radial, apothem + 1e-12) << p.transpose();
    }
  }
}

TEST(Adapt, SaysWhenTheShortestEdgeJoinsTwoKeptCorners)
{
  // A metric much coarser than the rims' spacing (0.13 units): the rim vertices are corners (every
  // turn of a ridge is one), which no operator removes, so the shortest edges are rim segments.
  const testmesh::Mesh m = facetedCylinder(24);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 1.0, 1.0);
  const AdaptResult r = run(m, metric, PointPlacement::Standard);
  ASSERT_TRUE(r.ok) << r.message;
  const auto named = std::find_if(r.stats.targetsNotMet.begin(), r.stats.targetsNotMet.end(),
    [](const std::string& s)
    { return s.find("(between two kept input corners)") != std::string::npos; });
  EXPECT_NE(named, r.stats.targetsNotMet.end()) << ::testing::PrintToString(r.stats.targetsNotMet);
  // Where the metric fits the rims, no edge is blamed on them.
  const AdaptResult fine =
    run(m, AnalyticMetric(AnalyticMetricKind::Uniform, 0.1, 0.1), PointPlacement::Standard);
  for (const std::string& s : fine.stats.targetsNotMet)
  {
    EXPECT_EQ(s.find("kept input corners"), std::string::npos) << s;
  }
}

TEST(Adapt, OrthogonalAlignsMoreThanStandard)
{
  const testmesh::Mesh box = testmesh::box(5, 5, 5);
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.02, 0.1);
  auto aligned = [&](PointPlacement p)
  {
    const AdaptResult r = run(box, metric, p);
    EXPECT_TRUE(r.ok);
    std::vector<Metric> m;
    for (const Vec3& x : r.points)
      m.push_back(metric.at(x));
    NullProgress np;
    MeshQualityOptions qo;
    qo.threads = 1;
    return computeMeshQuality(r.points, r.tets, m, qo, np).summary.alignedEdgeFraction;
  };
  const double s = aligned(PointPlacement::Standard);
  const double o = aligned(PointPlacement::Orthogonal);
  EXPECT_GT(o, s + 0.05) << "orthogonal " << o << " standard " << s;
}

TEST(Adapt, Deterministic)
{
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AnalyticMetric metric(AnalyticMetricKind::Polar1, 0.02, 0.15);
  for (PointPlacement p : { PointPlacement::Standard, PointPlacement::Orthogonal })
  {
    const AdaptResult a = run(box, metric, p);
    const AdaptResult b = run(box, metric, p);
    ASSERT_TRUE(a.ok && b.ok);
    ASSERT_EQ(a.points.size(), b.points.size());
    ASSERT_EQ(a.tets, b.tets);
    for (std::size_t i = 0; i < a.points.size(); ++i)
      ASSERT_EQ(a.points[i], b.points[i]);
  }
}

namespace
{
class AbortAfter final : public ProgressObserver
{
public:
  explicit AbortAfter(int n)
    : left(n)
  {
  }
  bool shouldAbort() override { return --left < 0; }
  int left;
};
} // namespace

namespace
{
/// Records every progress report.
class ProgressRecord final : public ProgressObserver
{
public:
  void progress(double fraction, const char* stage) override
  {
    reports.push_back({ fraction, stage });
  }
  std::vector<std::pair<double, std::string>> reports;
};

/// A standard run on a 4^3 box in a uniform metric (h = 0.1), with its progress reports.
struct RecordedRun
{
  AdaptResult result;
  ProgressRecord record;
};
RecordedRun recordUniformBoxRun(int maxIterations)
{
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.1, 0.1);
  const AdaptInput in = inputOf(box, metric);
  AdaptOptions o;
  o.placement = PointPlacement::Standard;
  o.maxIterations = maxIterations;
  RecordedRun run;
  run.result = adaptMesh(in, o, run.record);
  return run;
}
} // namespace

TEST(Adapt, OptimisationProgressFollowsConvergenceNotTheCycleCap)
{
  // The run converges long before the 30-cycle cap: its optimisation reports must still reach
  // the end of their share, with no jump to the next stage (against the cap alone, 3 cycles
  // of 30 left the bar at a tenth of the stage).
  const int cap = AdaptOptions().maxIterations;
  const RecordedRun run = recordUniformBoxRun(cap);
  const AdaptResult& r = run.result;
  const ProgressRecord& record = run.record;
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_LT(r.stats.iterations, cap / 2);
  std::size_t last = record.reports.size();
  for (std::size_t k = 0; k < record.reports.size(); ++k)
  {
    if (record.reports[k].second == "optimisation")
    {
      last = k;
    }
  }
  ASSERT_LT(last + 1, record.reports.size()) << "no optimisation report, or nothing after it";
  double previous = 0.0;
  for (const auto& [fraction, stage] : record.reports)
  {
    EXPECT_GE(fraction, previous) << stage;
    previous = fraction;
  }
  EXPECT_LT(record.reports[last + 1].first - record.reports[last].first, 0.05)
    << "optimisation ended at " << record.reports[last].first << ", then "
    << record.reports[last + 1].second << " at " << record.reports[last + 1].first;
}

TEST(Adapt, OptimisationProgressMovesWithinACycle)
{
  // One cycle of a 10M-tet mesh takes about 90 s: the bar must move within it, not only
  // between cycles. With a single cycle, the stage must report several increasing fractions.
  const RecordedRun run = recordUniformBoxRun(1);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  std::vector<double> fractions;
  for (const auto& [fraction, stage] : run.record.reports)
  {
    if (stage == "optimisation" && (fractions.empty() || fraction > fractions.back()))
    {
      fractions.push_back(fraction);
    }
  }
  EXPECT_GE(fractions.size(), 4u);
}

namespace
{
/// The increasing fractions reported in `stage`.
std::vector<double> risingFractionsOf(const ProgressRecord& record, const std::string& stage)
{
  std::vector<double> fractions;
  for (const auto& [fraction, name] : record.reports)
  {
    if (name == stage && (fractions.empty() || fraction > fractions.back()))
    {
      fractions.push_back(fraction);
    }
  }
  return fractions;
}
} // namespace

TEST(Adapt, StandardPlacementReportsProgressWithinItsStage)
{
  // The 10M-tet run's placement took 95 s without a report: the front reports as it goes.
  const RecordedRun run = recordUniformBoxRun(0);
  ASSERT_TRUE(run.result.ok) << run.result.message;
  ASSERT_GT(run.result.stats.inserted, 1024u);
  const std::vector<double> fractions = risingFractionsOf(run.record, "placement");
  ASSERT_GE(fractions.size(), 3u);
  EXPECT_LT(fractions.back(), 0.4) << "past the next stage's start";
}

TEST(Adapt, LatticeAndFloodPlacementsReportProgressWithinTheirStage)
{
  // The orthogonal placement grows a straight lattice (uniform metric) or the point-local
  // flood (polar-1's turning frame); both report as their points go in, within the stage.
  struct Case
  {
    AnalyticMetric metric;
    bool flood;
  };
  const Case cases[] = { { AnalyticMetric(AnalyticMetricKind::Uniform, 0.07, 0.07), false },
    { AnalyticMetric(AnalyticMetricKind::Polar1, 0.01, 0.06), true } };
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  for (const Case& c : cases)
  {
    const AdaptInput in = inputOf(box, c.metric);
    AdaptOptions o;
    o.placement = PointPlacement::Orthogonal;
    o.maxIterations = 0;
    ProgressRecord record;
    const AdaptResult r = adaptMesh(in, o, record);
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_EQ(r.stats.placementUsed, "orthogonal");
    ASSERT_EQ(r.stats.pointLocalFlood, c.flood);
    ASSERT_GT(r.stats.inserted, 1024u);
    const std::vector<double> fractions = risingFractionsOf(record, "placement");
    EXPECT_GE(fractions.size(), 3u) << (c.flood ? "flood" : "lattice");
    EXPECT_LT(fractions.back(), 0.4) << "past the next stage's start";
  }
}

TEST(Adapt, ProgressNeverGoesBackThroughARefilledLattice)
{
  // An orthogonal run from a coarse input grows its lattice twice; the second optimisation's
  // share must end before the worst-tet repair's stage starts.
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AnalyticMetric metric(AnalyticMetricKind::CubeLinear, 0.01, 0.1);
  const AdaptInput in = inputOf(box, metric);
  AdaptOptions o;
  o.placement = PointPlacement::Orthogonal;
  ProgressRecord record;
  const AdaptResult r = adaptMesh(in, o, record);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_TRUE(r.stats.latticeRefilled);
  double previous = 0.0;
  std::string previousStage;
  for (const auto& [fraction, stage] : record.reports)
  {
    EXPECT_GE(fraction, previous) << previousStage << " then " << stage;
    previous = fraction;
    previousStage = stage;
  }
}

TEST(Adapt, AbortIsHonoured)
{
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.05, 0.05);
  for (int n : { 0, 3, 50 })
  {
    const AdaptInput in = inputOf(box, metric);
    AbortAfter observer(n);
    const AdaptResult r = adaptMesh(in, AdaptOptions(), observer);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.message, "aborted");
  }
}

TEST(Adapt, RefusesHugePredictedOutput)
{
  const testmesh::Mesh box = testmesh::box(2, 2, 2);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 1e-3, 1e-3); // ~8.5e9 tets
  const AdaptInput in = inputOf(box, metric);
  NullProgress np;
  const AdaptResult r = adaptMesh(in, AdaptOptions(), np);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("8485281"), std::string::npos) << r.message;
  EXPECT_GT(r.stats.predictedTets, 8.4e9);
}

TEST(Adapt, WritesAnAstronomicalPredictionInScientificNotation)
{
  // 10^-7 sizes on a unit box: ~8.5e21 tets, past what any integer type holds.
  const testmesh::Mesh box = testmesh::box(2, 2, 2);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 1e-7, 1e-7);
  NullProgress np;
  const AdaptResult r = adaptMesh(inputOf(box, metric), AdaptOptions(), np);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("about 8.5e+21 tets"), std::string::npos) << r.message;
}

TEST(Adapt, RefusesAPredictionBeyondTheMemoryBudgetEvenWhenLargeOutputIsAllowed)
{
  const testmesh::Mesh box = testmesh::box(2, 2, 2);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.01, 0.01); // ~8.5e6 tets, ~2.7 GB
  AdaptOptions o;
  o.allowLargeOutput = true;
  o.memoryBudgetBytes = 1e9;
  NullProgress np;
  const AdaptResult r = adaptMesh(inputOf(box, metric), o, np);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("more than the 1 GB of memory available"), std::string::npos)
    << r.message;
  // A prediction that fits runs.
  o.memoryBudgetBytes = 1e12;
  const AdaptResult fits =
    adaptMesh(inputOf(box, AnalyticMetric(AnalyticMetricKind::Uniform, 0.2, 0.2)), o, np);
  EXPECT_TRUE(fits.ok) << fits.message;
}

TEST(Adapt, TheMemoryBudgetBoundsTheVertexCapAndIsNamedWhenReached)
{
  // The prediction fits (8.5k tets at 320 B each is 2.7 MB), but the cap it allows (2.9 MB /
  // 320 B / 5 tets per vertex = 1.8k vertices) is below the mesh's ~2.7k points.
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.1, 0.1);
  AdaptOptions o;
  o.placement = PointPlacement::Standard;
  o.memoryBudgetBytes = 2.9e6;
  NullProgress np;
  const AdaptResult r = adaptMesh(inputOf(box, metric), o, np);
  expectValid(r, 1.0);
  EXPECT_TRUE(r.stats.vertexCapByMemory);
  EXPECT_LE(static_cast<double>(r.points.size()), box.points.size() + 2.9e6 / 320.0 / 5.0);
  const auto named = std::find_if(r.stats.targetsNotMet.begin(), r.stats.targetsNotMet.end(),
    [](const std::string& m) { return m.find("GB of memory holds") != std::string::npos; });
  EXPECT_NE(named, r.stats.targetsNotMet.end());
}

TEST(Adapt, RejectsInvertedInputWithAMessage)
{
  testmesh::Mesh box = testmesh::box(2, 2, 2);
  std::swap(box.tets[3][0], box.tets[3][1]);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.2, 0.2);
  const AdaptResult r = run(box, metric, PointPlacement::Orthogonal);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("tet 3"), std::string::npos) << r.message;
}

TEST(Adapt, RejectsATangledInputWhoseFoldedCellsWereReoriented)
{
  // The centre vertex of a 2^3 box pushed through a face of its ball folds that tet; swapping
  // two of its vertices makes every tet positive, but the cells now overlap.
  testmesh::Mesh box = testmesh::box(2, 2, 2);
  const int centre = 13; // (0.5, 0.5, 0.5) in the box's x-fastest numbering
  ASSERT_NEAR((box.points[centre] - Vec3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-12);
  box.points[centre] = Vec3(0.5, 0.5, 0.5) + Vec3(0.62, 0.21, 0.13);
  std::size_t folded = 0;
  for (auto& t : box.tets)
  {
    if (tetVolume(box.points[t[0]], box.points[t[1]], box.points[t[2]], box.points[t[3]]) < 0.0)
    {
      std::swap(t[0], t[1]);
      ++folded;
    }
  }
  ASSERT_GT(folded, 0u);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.2, 0.2);
  const AdaptResult r = run(box, metric, PointPlacement::Orthogonal);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("overlap"), std::string::npos) << r.message;
  // The untangled box is accepted.
  EXPECT_TRUE(run(testmesh::box(2, 2, 2), metric, PointPlacement::Orthogonal).ok);
}

TEST(Adapt, ThinDomainAndStrongAnisotropyStayValid)
{
  // A slab thinner than one metric unit, and a 1e5:1 anisotropic metric.
  const testmesh::Mesh slab = testmesh::box(3, 3, 1, Vec3(0, 0, 0), Vec3(1, 1, 0.01));
  const AnalyticMetric coarse(AnalyticMetricKind::Uniform, 0.2, 0.2);
  expectValid(run(slab, coarse, PointPlacement::Orthogonal), 0.01);
  class Aniso final : public MetricField
  {
  public:
    Metric evaluate(const Vec3&, int*) const override
    {
      return Metric(1.0 / (0.3 * 0.3), 1.0 / (0.3 * 0.3), 1.0 / (3e-6 * 3e-6), 0, 0, 0);
    }
  };
  const Aniso aniso;
  const testmesh::Mesh thin = testmesh::box(2, 2, 1, Vec3(0, 0, 0), Vec3(1, 1, 1e-5));
  expectValid(run(thin, aniso, PointPlacement::Standard), 1e-5);
}

TEST(Adapt, NamesTheVertexCapWhenItStopsTheOperators)
{
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.05, 0.05); // ~13.6k vertices
  const AdaptInput in = inputOf(box, metric);
  AdaptOptions o;
  o.placement = PointPlacement::Standard;
  o.vertexCapFactor = 0.2;
  NullProgress np;
  const AdaptResult r = adaptMesh(in, o, np);
  expectValid(r, 1.0);
  EXPECT_FALSE(r.stats.vertexCapStage.empty());
  // The cap's base counts the surface's predicted points besides the volume's.
  EXPECT_GT(r.stats.predictedVertices, 1.1 * r.stats.predictedTets / 5.0);
  const double cap = box.points.size() + 0.2 * r.stats.predictedVertices;
  EXPECT_LE(static_cast<double>(r.points.size()), cap);
  EXPECT_GT(static_cast<double>(r.points.size()), 0.8 * cap) << "the cap counts live vertices";
  const auto named = std::find_if(r.stats.targetsNotMet.begin(), r.stats.targetsNotMet.end(),
    [](const std::string& m) { return m.find("vertex cap") != std::string::npos; });
  EXPECT_NE(named, r.stats.targetsNotMet.end());
  // The default cap leaves room: nothing is named.
  const AdaptResult free =
    run(box, AnalyticMetric(AnalyticMetricKind::Uniform, 0.1, 0.1), PointPlacement::Standard);
  EXPECT_TRUE(free.stats.vertexCapStage.empty()) << free.stats.vertexCapStage;
}

namespace
{
/// A 10^4:1 layer (cube-linear, h0 = 1e-5, h = 0.3) on a 3 x 3 x 28 grid graded to it, its
/// hexahedra split by the filter's own rule, and the metric interpolated from the grid's
/// points as the filter does.
struct GradedLayer
{
  testmesh::Mesh grid;
  std::unique_ptr<BackgroundMesh> background;
};

GradedLayer gradedLayer()
{
  const double h0 = 1e-5, h = 0.3;
  auto hz = [&](double z) { return h0 + 2.0 * (h - h0) * std::abs(z - 0.5); };
  std::vector<double> upper{ 0.5 };
  while (upper.back() < 1.0)
  {
    upper.push_back(upper.back() + 2.0 * hz(upper.back()));
  }
  std::vector<double> z;
  for (double u : upper)
  {
    const double s = 0.5 + (u - 0.5) * 0.5 / (upper.back() - 0.5);
    z.push_back(s);
    z.push_back(1.0 - s);
  }
  std::sort(z.begin(), z.end());
  z.erase(std::unique(z.begin(), z.end()), z.end());
  // Hexahedra split by the filter's own rule (the lattice's outcome depends on the split).
  const int n = 3, nz = static_cast<int>(z.size()) - 1;
  auto id = [&](int i, int j, int k) { return (i * (n + 1) + j) * (nz + 1) + k; };
  std::vector<Vec3> points;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= nz; ++k)
        points.push_back(Vec3(i / double(n), j / double(n), z[static_cast<std::size_t>(k)]));
  std::vector<std::int64_t> offsets{ 0 }, connectivity;
  std::vector<unsigned char> types;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < nz; ++k)
      {
        for (int v : { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
               id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) })
          connectivity.push_back(v);
        offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
        types.push_back(kVtkHexahedron);
      }
  const TetrahedralizeResult split = tetrahedralizeCells(
    points, CellArrays{ offsets.data(), connectivity.data(), types.data(), types.size() });
  EXPECT_TRUE(split.ok) << split.message;
  testmesh::Mesh grid{ split.mesh.points, split.mesh.tets };
  const AnalyticMetric analytic(AnalyticMetricKind::CubeLinear, h0, h);
  std::vector<Metric> metrics;
  for (const Vec3& p : grid.points)
  {
    metrics.push_back(analytic.at(p));
  }
  return { grid, std::make_unique<BackgroundMesh>(TetMesh{ grid.points, grid.tets }, metrics) };
}

/// z-sizes 0.2 below z = 0.5 and `fine` above it, 0.5 along x and y: a jump of the metric
/// between two lattice steps.
class MetricJump final : public MetricField
{
public:
  explicit MetricJump(double fine)
    : fineSize(fine)
  {
  }
  Metric evaluate(const Vec3& p, int*) const override
  {
    const double hz = p[2] < 0.5 ? 0.2 : fineSize;
    return Metric(4.0, 4.0, 1.0 / (hz * hz), 0, 0, 0);
  }

private:
  double fineSize;
};
} // namespace

TEST(Adapt, OrthogonalFallsBackToTheFrontWhereTheLatticeCannotConnect)
{
  // A 40:1 jump of the metric: the lattice leaves 20% of the edges between its nodes longer
  // than 10. (The graded 10^4:1 layer that showed it before connects since the coarse
  // points are removed only where no near-flat tet is left: MeshOptimization.h.)
  const testmesh::Mesh box = testmesh::box(4, 4, 4);
  const AdaptResult orthogonal = run(box, MetricJump(0.005), PointPlacement::Orthogonal);
  expectValid(orthogonal, 1.0);
  EXPECT_EQ(orthogonal.stats.placementUsed, "standard");
  EXPECT_NE(orthogonal.stats.placementFallback.find("longer than 10"), std::string::npos);
  EXPECT_NE(orthogonal.stats.placementFallback.find("changes too fast"), std::string::npos)
    << orthogonal.stats.placementFallback;
  // The lattice's own edges show it before the re-seeding, which is then not grown.
  EXPECT_NE(
    orthogonal.stats.placementFallback.find("of the edges between its nodes"), std::string::npos)
    << orthogonal.stats.placementFallback;
  EXPECT_TRUE(orthogonal.stats.vertexCapStage.empty()) << orthogonal.stats.vertexCapStage;
  EXPECT_EQ(orthogonal.stats.wallTraces, 0u) << "the lattice's wall traces were undone";
  EXPECT_GT(orthogonal.stats.edgesInBand, 0.95);
  EXPECT_GT(orthogonal.stats.minQuality, 0.25);
  // A lattice that connects keeps its placement: the graded layer, and a straight frame.
  const GradedLayer layer = gradedLayer();
  const AdaptResult graded = run(layer.grid, *layer.background, PointPlacement::Orthogonal);
  expectValid(graded, 1.0);
  EXPECT_EQ(graded.stats.placementUsed, "orthogonal") << graded.stats.placementFallback;
  EXPECT_GT(graded.stats.edgesInBand, 0.85);
  EXPECT_LT(static_cast<double>(graded.tets.size()), 1.5 * graded.stats.predictedTets);
  const AdaptResult straight = run(testmesh::box(4, 4, 4),
    AnalyticMetric(AnalyticMetricKind::CubeLinear, 0.01, 0.1), PointPlacement::Orthogonal);
  EXPECT_EQ(straight.stats.placementUsed, "orthogonal");
  EXPECT_TRUE(straight.stats.placementFallback.empty());
}

TEST(Adapt, OrthogonalFallbackInAThinSlabIsAmongTheTargetsNotMet)
{
  // A uniform metric on a slab 1.3 units thick: the lattice cannot grow there, and the
  // summary says so rather than silently using the front.
  const testmesh::Mesh slab = testmesh::box(8, 8, 1, Vec3(0, 0, 0), Vec3(0.3, 0.3, 0.02));
  const AnalyticMetric uniform(AnalyticMetricKind::Uniform, 0.015, 0.015);
  const AdaptResult r = run(slab, uniform, PointPlacement::Orthogonal);
  expectValid(r, 0.3 * 0.3 * 0.02);
  ASSERT_EQ(r.stats.placementUsed, "standard");
  EXPECT_NE(r.stats.placementFallback.find("the lattice grew only"), std::string::npos)
    << r.stats.placementFallback;
  EXPECT_NE(
    r.stats.placementFallback.find("thinner than about two lattice steps"), std::string::npos)
    << r.stats.placementFallback;
  EXPECT_NE(std::find(r.stats.targetsNotMet.begin(), r.stats.targetsNotMet.end(),
              r.stats.placementFallback),
    r.stats.targetsNotMet.end());
}

TEST(Adapt, CoarsePointsOfAThinSlabDoNotCrowdItsPlacement)
{
  // A slab 1.3 units thick whose input has a mid-plane of points: emptied of them at any
  // valid quality, its near-flat tets kept the placement's cavities local and the too-close
  // test blind, and the front placed several times the points the same slab gets from a
  // single layer of hexes (no interior input point), which the optimisation then churned away.
  const AnalyticMetric uniform(AnalyticMetricKind::Uniform, 0.015, 0.015);
  // 0.6 x 0.6 (12 x 12 hexes): before the floor, 2.9k points placed against 1.65k, and 27.6k
  // splits and collapses against 6.8k (a 0.4 x 0.4 slab did not show it yet).
  const Vec3 hi(0.6, 0.6, 0.02);
  const AdaptResult oneLayer =
    run(testmesh::box(12, 12, 1, Vec3(0, 0, 0), hi), uniform, PointPlacement::Standard);
  const AdaptResult twoLayers =
    run(testmesh::box(12, 12, 2, Vec3(0, 0, 0), hi), uniform, PointPlacement::Standard);
  expectValid(twoLayers, hi.prod());
  EXPECT_LT(twoLayers.stats.inserted, 1.5 * oneLayer.stats.inserted)
    << twoLayers.stats.inserted << " vs " << oneLayer.stats.inserted;
  EXPECT_LT(twoLayers.stats.split + twoLayers.stats.collapsed,
    2 * (oneLayer.stats.split + oneLayer.stats.collapsed));
  EXPECT_GT(twoLayers.stats.edgesInBand, 0.98);
}

TEST(Adapt, OptimisationGoesPastTenCyclesWhileItStillConverges)
{
  // The graded layer placed by the metric-aligned front: its changes still fall at cycle 10
  // (1287, 383, ... 64, 56, 51), and the cycles after it raise the band and the worst tet
  // (97.64 -> 97.71%, min Q 0.530 -> 0.566). (The standard front's plateau at cycle 10 is
  // the convergence rule's other stop.)
  const GradedLayer layer = gradedLayer();
  const AdaptInput in = inputOf(layer.grid, *layer.background);
  AdaptOptions o;
  o.placement = PointPlacement::Aligned;
  NullProgress np;
  const AdaptResult r = adaptMesh(in, o, np);
  expectValid(r, 1.0);
  EXPECT_GT(r.stats.iterations, 10) << "stopped at the old cap";
  EXPECT_LT(r.stats.iterations, o.maxIterations) << "no convergence or plateau stop";
  const AdaptResult capped = run(layer.grid, *layer.background, PointPlacement::Aligned);
  EXPECT_EQ(capped.stats.iterations, 10);
  EXPECT_GT(r.stats.edgesInBand, capped.stats.edgesInBand);
  EXPECT_GT(r.stats.minQuality, capped.stats.minQuality);
}

TEST(Adapt, KeepInputBoundaryFreezesTheSurface)
{
  const testmesh::Mesh cube = testmesh::box(3, 3, 3);
  const AnalyticMetric metric(AnalyticMetricKind::Uniform, 0.1, 0.1);
  const AdaptInput in = inputOf(cube, metric);
  AdaptOptions o;
  o.keepInputBoundary = true;
  o.placement = PointPlacement::Standard;
  NullProgress np;
  const AdaptResult r = adaptMesh(in, o, np);
  expectValid(r, 1.0);
  // The boundary is exactly the input's: 6 faces x 3 x 3 quads x 2 triangles, input points only.
  EXPECT_EQ(r.boundaryFaces.size(), 108u);
  for (const auto& f : r.boundaryFaces)
    for (int v : f)
    {
      const Vec3 g = r.points[v] * 3.0;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(g[k], std::round(g[k]), 1e-12);
    }
  // ...while the interior was refined.
  EXPECT_GT(r.tets.size(), 3u * cube.tets.size());
  // Its edges are 1/3 long, 3.3 units in the metric: the unmet targets say why.
  auto namesTheFrozenSurface = [](const AdaptResult& result)
  {
    return std::any_of(result.stats.targetsNotMet.begin(), result.stats.targetsNotMet.end(),
      [](const std::string& m)
      {
        return m.find("frozen input boundary") != std::string::npos &&
          m.find("100%") != std::string::npos;
      });
  };
  EXPECT_TRUE(namesTheFrozenSurface(r));
  o.keepInputBoundary = false;
  EXPECT_FALSE(namesTheFrozenSurface(adaptMesh(in, o, np)));
}

TEST(AdaptMesh, NamesAMetricLargerThanTheDomain)
{
  const std::vector<Vec3> points{ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1) };
  // Sizes 20, 20, 0.002 in a domain of diagonal sqrt(2): no tet can be unit along x or y.
  const std::vector<Metric> tooLarge(4, Metric::fromSizes(Vec3(20, 20, 0.002), Mat3::Identity()));
  const std::string message = metricLargerThanDomain(points, tooLarge);
  EXPECT_NE(message.find("largest size 20"), std::string::npos) << message;
  const std::vector<Metric> fits(4, Metric::fromSizes(Vec3(1, 1, 0.002), Mat3::Identity()));
  EXPECT_TRUE(metricLargerThanDomain(points, fits).empty());
}
