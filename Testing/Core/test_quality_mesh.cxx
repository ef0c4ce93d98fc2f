// Mesh quality: single tets with known measures, a structured grid built in the metric's
// principal frame, invariances, histograms, JSON, determinism across thread counts.
#include "mesh/MeshEdges.h"
#include "quality/Histogram.h"
#include "quality/MeshQuality.h"
#include "quality/QualityJson.h"
#include "quality/SizeTensor.h"
#include "quality/Statistic.h"
#include "quality/TetQuality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace metricalign;

namespace
{

const double kDeg = 180.0 / M_PI;

Mat3 frame()
{
  return Eigen::AngleAxisd(0.9, Vec3(0.3, 1.0, -0.4).normalized()).toRotationMatrix();
}

MeshQualityResult run(const std::vector<Vec3>& p, const std::vector<std::array<int, 4>>& t,
  const std::vector<Metric>& m, int threads = 1)
{
  MeshQualityOptions options;
  options.threads = threads;
  NullProgress progress;
  return computeMeshQuality(p, t, m, options, progress);
}

/// Regular tet with unit edges (positive orientation).
std::vector<Vec3> regularUnitTet()
{
  const double s = 1.0 / std::sqrt(8.0);
  return { Vec3(s, s, s), Vec3(-s, s, -s), Vec3(s, -s, -s), Vec3(-s, -s, s) };
}

/// n^3 cubes with side `side` in the metric space of m (frame R, sizes h), 6 Kuhn tets each.
void frameGrid(int n, double side, const Vec3& h, const Mat3& R, std::vector<Vec3>& points,
  std::vector<std::array<int, 4>>& tets)
{
  const int np = n + 1;
  const auto id = [np](int i, int j, int k) { return i + np * (j + np * k); };
  for (int k = 0; k < np; ++k)
    for (int j = 0; j < np; ++j)
      for (int i = 0; i < np; ++i)
        points.push_back(R * (side * Vec3(i * h[0], j * h[1], k * h[2])));
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms)
        {
          int c[3] = { i, j, k };
          std::array<int, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[perm[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (tetVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
            std::swap(t[2], t[3]);
          tets.push_back(t);
        }
}

/// A jittered grid with a smoothly varying anisotropic metric (for invariance / determinism).
void variedMesh(int n, std::vector<Vec3>& points, std::vector<std::array<int, 4>>& tets,
  std::vector<Metric>& metrics)
{
  frameGrid(n, 1.0, Vec3(1.0 / n, 1.0 / n, 1.0 / n), Mat3::Identity(), points, tets);
  std::mt19937 g(3);
  std::uniform_real_distribution<double> jitter(-0.15 / n, 0.15 / n);
  for (Vec3& p : points)
  {
    p += Vec3(jitter(g), jitter(g), jitter(g));
    const double t = 2.0 * p.x() + p.z();
    const Mat3 R = Eigen::AngleAxisd(t, Vec3(0, 0, 1)).toRotationMatrix();
    metrics.push_back(Metric::fromSizes(Vec3(0.02 + 0.1 * p.y(), 0.1, 0.2 + 0.05 * p.z()), R));
  }
}

bool jsonBalanced(const std::string& s)
{
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < s.size(); ++i)
  {
    const char c = s[i];
    if (inString)
    {
      inString = !(c == '"' && s[i - 1] != '\\');
      continue;
    }
    if (c == '"')
      inString = true;
    else if (c == '{' || c == '[')
      ++depth;
    else if (c == '}' || c == ']')
      --depth;
    if (depth < 0)
      return false;
  }
  return depth == 0 && !inString;
}

} // namespace

TEST(MeshEdges, UniqueSortedEdgesAndTetIncidence)
{
  // Two tets sharing face (1, 2, 3): 9 unique edges.
  const std::vector<std::array<int, 4>> tets{ { { 3, 1, 2, 0 } }, { { 1, 2, 3, 4 } } };
  const MeshEdges e = extractEdges(tets, 5);
  ASSERT_EQ(e.edges.size(), 9u);
  EXPECT_TRUE(std::is_sorted(e.edges.begin(), e.edges.end()));
  for (const auto& ed : e.edges)
    EXPECT_LT(ed[0], ed[1]);
  for (std::size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 6; ++k)
    {
      const int a = tets[t][kTetEdgeVertices[k][0]];
      const int b = tets[t][kTetEdgeVertices[k][1]];
      const auto& ed = e.edges[e.tetEdges[t][k]];
      EXPECT_EQ(ed[0], std::min(a, b));
      EXPECT_EQ(ed[1], std::max(a, b));
    }
  EXPECT_THROW(extractEdges(tets, 4), std::invalid_argument);
}

TEST(MeshEdges, GridEdgeCount)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  const int n = 5;
  frameGrid(n, 1.0, Vec3(1, 1, 1), Mat3::Identity(), p, t);
  // axis + face diagonals + body diagonals
  const std::size_t expected = 3 * n * (n + 1) * (n + 1) + 3 * n * n * (n + 1) + n * n * n;
  EXPECT_EQ(extractEdges(t, p.size()).edges.size(), expected);
}

TEST(MeshQuality, RegularUnitTetInAnisotropicMetric)
{
  const Mat3 R = frame();
  const Metric m = Metric::fromSizes(Vec3(0.01, 0.3, 2.0), R);
  const Metric s = sizeTensor(m); // M^(-1/2)
  std::vector<Vec3> p;
  for (const Vec3& q : regularUnitTet())
    p.push_back(s.matrix() * q);
  const auto r = run(p, { { { 0, 1, 2, 3 } } }, std::vector<Metric>(4, m));
  EXPECT_NEAR(r.cells.meanRatio[0], 1.0, 1e-9);
  EXPECT_NEAR(r.cells.edgeLengthMin[0], 1.0, 1e-9);
  EXPECT_NEAR(r.cells.edgeLengthMax[0], 1.0, 1e-9);
  EXPECT_NEAR(r.cells.orthogonalityDeviationDeg[0], 30.0, 1e-6);
  EXPECT_NEAR(r.cells.metricVolume[0], kRegularUnitTetVolume, 1e-12);
  EXPECT_NEAR(r.summary.tetsPerComplexity, 6.0 * std::sqrt(2.0), 1e-8);
  EXPECT_NEAR(r.summary.tetsPerComplexity, 8.49, 0.01);
  EXPECT_EQ(r.summary.edges, 6u);
  EXPECT_EQ(r.summary.edgesInBand, 1.0);
  EXPECT_EQ(r.summary.invertedTets, 0u);
}

TEST(MeshQuality, RightCornerTetAlongPrincipalAxes)
{
  const Mat3 R = frame();
  const Vec3 h(0.05, 0.4, 1.5);
  const Metric m = Metric::fromSizes(h, R);
  const std::vector<Vec3> p{ Vec3(1, 2, 3), Vec3(1, 2, 3) + h[0] * R.col(0),
    Vec3(1, 2, 3) + h[1] * R.col(1), Vec3(1, 2, 3) + h[2] * R.col(2) };
  const auto r = run(p, { { { 0, 1, 2, 3 } } }, std::vector<Metric>(4, m));
  EXPECT_NEAR(r.cells.orthogonalityDeviationDeg[0], 0.0, 1e-6);
  EXPECT_EQ(r.cells.alignedEdgeCount[0], 3);
  for (int k = 0; k < 3; ++k) // local edges 01, 02, 03 are the axes
  {
    const int e = r.topology.tetEdges[0][k];
    EXPECT_NEAR(r.edges.alignmentDeg[e], 0.0, 1e-4);
    EXPECT_NEAR(r.edges.length[e], 1.0, 1e-12);
  }
  for (int k = 3; k < 6; ++k) // face diagonals of the unit corner: 45 degrees
    EXPECT_NEAR(r.edges.alignmentDeg[r.topology.tetEdges[0][k]], 45.0, 1e-6);
  // Q of the unit right corner: (sqrt2 * 6 V)^(2/3) / mean l^2 = 2^(1/3) / 1.5
  EXPECT_NEAR(r.cells.meanRatio[0], std::cbrt(2.0) / 1.5, 1e-9);
}

TEST(MeshQuality, InvertedTetIsCountedAndScoresZero)
{
  const Metric m = Metric::isotropic(1.0);
  std::vector<Vec3> p = regularUnitTet();
  const auto r = run(p, { { { 0, 1, 2, 3 } }, { { 0, 2, 1, 3 } } }, std::vector<Metric>(4, m));
  EXPECT_EQ(r.summary.invertedTets, 1u);
  EXPECT_NEAR(r.cells.meanRatio[0], 1.0, 1e-12);
  EXPECT_EQ(r.cells.meanRatio[1], 0.0);
  EXPECT_LT(r.cells.metricVolume[1], 0.0);
  EXPECT_NEAR(r.summary.complexity, 2.0 * kRegularUnitTetVolume, 1e-12);
  EXPECT_EQ(r.summary.edges, 6u);
}

TEST(MeshQuality, StructuredGridInPrincipalFrame)
{
  // Cubes of side 0.9 in metric space, built along the rotated principal axes (distinct sizes).
  const Mat3 R = frame();
  const Vec3 h(0.02, 0.1, 0.7);
  const int n = 4;
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  frameGrid(n, 0.9, h, R, p, t);
  const auto r = run(p, t, std::vector<Metric>(p.size(), Metric::fromSizes(h, R)));
  const double axis = 3.0 * n * (n + 1) * (n + 1);
  const double face = 3.0 * n * n * (n + 1);
  const double body = 1.0 * n * n * n;
  ASSERT_EQ(r.summary.edges, std::size_t(axis + face + body));
  // Axis edges aligned (0 deg); face diagonals at 45 deg, body diagonals at 54.7 deg.
  EXPECT_NEAR(r.summary.alignedEdgeFraction, axis / (axis + face + body), 1e-12);
  // Lengths 0.9 (axis), 0.9 sqrt2 = 1.27 (face) in band; 0.9 sqrt3 = 1.56 (body) not.
  EXPECT_NEAR(r.summary.edgesInBand, (axis + face) / (axis + face + body), 1e-12);
  EXPECT_NEAR(r.summary.edgeLength.min, 0.9, 1e-9);
  EXPECT_NEAR(r.summary.edgeLength.max, 0.9 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(r.summary.alignment.max, std::acos(1.0 / std::sqrt(3.0)) * kDeg, 1e-6);
  // Kuhn tet: 3 axis edges; orthogonality 45 deg; Q = 2^(1/3) s^2 / (10/6 s^2).
  for (std::size_t c = 0; c < t.size(); ++c)
  {
    ASSERT_EQ(r.cells.alignedEdgeCount[c], 3);
    ASSERT_NEAR(r.cells.orthogonalityDeviationDeg[c], 45.0, 1e-6);
    ASSERT_NEAR(r.cells.meanRatio[c], std::cbrt(2.0) * 0.6, 1e-9);
    ASSERT_NEAR(r.cells.alignmentMeanDeg[c], (2 * 45.0 + std::acos(1 / std::sqrt(3.0)) * kDeg) / 6, 1e-5);
  }
  // Complexity: n^3 cubes of metric volume 0.9^3.
  EXPECT_NEAR(r.summary.complexity, n * n * n * 0.729, 1e-9);
  EXPECT_EQ(r.summary.invertedTets, 0u);
  EXPECT_EQ(r.summary.qualityBelow01Fraction, 0.0);
}

TEST(MeshQuality, StructuredGridWithTwoEqualSizes)
{
  // hx = hy: face diagonals of the xy faces lie in the tied eigenplane, so they are aligned too.
  const Mat3 R = frame();
  const Vec3 h(0.1, 0.1, 0.5);
  const int n = 3;
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  frameGrid(n, 1.0, h, R, p, t);
  const auto r = run(p, t, std::vector<Metric>(p.size(), Metric::fromSizes(h, R)));
  const double axis = 3.0 * n * (n + 1) * (n + 1);
  const double xyFace = 1.0 * n * n * (n + 1);
  const double total = axis + 3.0 * n * n * (n + 1) + n * n * n;
  EXPECT_NEAR(r.summary.alignedEdgeFraction, (axis + xyFace) / total, 1e-12);
}

TEST(MeshQuality, InvariantUnderRotationOfMeshAndMetric)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  std::vector<Metric> m;
  variedMesh(4, p, t, m);
  const Mat3 Q = Eigen::AngleAxisd(2.1, Vec3(-1, 0.5, 2).normalized()).toRotationMatrix();
  std::vector<Vec3> pr;
  std::vector<Metric> mr;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    pr.push_back(Q * p[i]);
    mr.push_back(Metric::fromMatrix(Q * m[i].matrix() * Q.transpose()));
  }
  const auto a = run(p, t, m);
  const auto b = run(pr, t, mr);
  for (std::size_t c = 0; c < t.size(); ++c)
  {
    ASSERT_NEAR(a.cells.meanRatio[c], b.cells.meanRatio[c], 1e-9);
    ASSERT_NEAR(a.cells.orthogonalityDeviationDeg[c], b.cells.orthogonalityDeviationDeg[c], 1e-6);
    ASSERT_NEAR(a.cells.metricVolume[c], b.cells.metricVolume[c], 1e-9 * std::abs(a.cells.metricVolume[c]));
    ASSERT_NEAR(a.cells.alignmentMaxDeg[c], b.cells.alignmentMaxDeg[c], 1e-5);
  }
  for (std::size_t e = 0; e < a.edges.length.size(); ++e)
  {
    ASSERT_NEAR(a.edges.length[e], b.edges.length[e], 1e-9 * a.edges.length[e]);
    ASSERT_NEAR(a.edges.alignmentDeg[e], b.edges.alignmentDeg[e], 1e-5);
  }
}

TEST(MeshQuality, HistogramsCountEveryItem)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  std::vector<Metric> m;
  variedMesh(4, p, t, m);
  const auto r = run(p, t, m);
  ASSERT_EQ(r.histograms.size(), 4u);
  const std::size_t expected[4] = { r.summary.edges, r.summary.tets, r.summary.edges, r.summary.tets };
  for (int i = 0; i < 4; ++i)
  {
    const auto& h = r.histograms[i];
    EXPECT_EQ(h.counts.size(), 40u);
    std::int64_t sum = 0;
    for (auto c : h.counts)
      sum += c;
    EXPECT_EQ(sum, std::int64_t(expected[i])) << h.name;
  }
  EXPECT_EQ(r.histograms[0].name, "metric edge length");
  // Band edges are bin edges: bins 10..19 of [0, 2 sqrt2] hold the in-band lengths.
  EXPECT_NEAR(r.histograms[0].binLower[10], 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(r.histograms[0].binLower[20], std::sqrt(2.0), 1e-15);
  // Out-of-range values land in the end bins; NaN is skipped.
  const Histogram h = makeHistogram("x", { -5.0, 0.5, 7.0, std::nan("") }, 0.0, 1.0, 4);
  EXPECT_EQ(h.counts, (std::vector<std::int64_t>{ 1, 0, 1, 1 }));
}

TEST(MeshQuality, JsonIsValidAndHasTheKeys)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  std::vector<Metric> m;
  variedMesh(3, p, t, m);
  auto r = run(p, t, m);
  r.summary.orthogonality.p95 = std::nan(""); // must become null
  const std::string json = toJson(r.summary);
  EXPECT_TRUE(jsonBalanced(json));
  for (const char* key : { "vertices", "tets", "edges", "edges_in_band", "edge_length_min",
         "edge_length_max", "quality_mean", "quality_min", "aligned_edge_fraction",
         "alignment_median_deg", "complexity", "tets_per_complexity", "orthogonality_median_deg",
         "quality_below_0.1", "inverted_tets", "edge_length_p95" })
    EXPECT_NE(json.find(std::string("\"") + key + "\": "), std::string::npos) << key;
  EXPECT_EQ(json.find("nan"), std::string::npos);
  EXPECT_EQ(json.find("inf"), std::string::npos);
  EXPECT_NE(json.find("\"orthogonality_p95\": null"), std::string::npos);
  EXPECT_NE(json.find("\"tets\": " + std::to_string(t.size())), std::string::npos);
  const std::string full = toJson(r.summary, r.histograms);
  EXPECT_TRUE(jsonBalanced(full));
  EXPECT_NE(full.find("\"histograms\": ["), std::string::npos);
  EXPECT_NE(full.find("\"name\": \"mean ratio quality\""), std::string::npos);
}

TEST(MeshQuality, ThreadCountDoesNotChangeAnyOutput)
{
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  std::vector<Metric> m;
  variedMesh(12, p, t, m); // 10368 tets: several chunks per stage
  const auto a = run(p, t, m, 1);
  for (int threads : { 2, 3 })
  {
    const auto b = run(p, t, m, threads);
    EXPECT_EQ(a.cells.meanRatio, b.cells.meanRatio);
    EXPECT_EQ(a.cells.orthogonalityDeviationDeg, b.cells.orthogonalityDeviationDeg);
    EXPECT_EQ(a.cells.alignmentMeanDeg, b.cells.alignmentMeanDeg);
    EXPECT_EQ(a.cells.alignedEdgeCount, b.cells.alignedEdgeCount);
    EXPECT_EQ(a.cells.metricVolume, b.cells.metricVolume);
    EXPECT_EQ(a.edges.length, b.edges.length);
    EXPECT_EQ(a.edges.alignmentDeg, b.edges.alignmentDeg);
    EXPECT_EQ(a.topology.edges, b.topology.edges);
    EXPECT_EQ(toJson(a.summary, a.histograms), toJson(b.summary, b.histograms));
  }
}

TEST(MeshQuality, AbortThrows)
{
  struct Abort : ProgressObserver
  {
    bool shouldAbort() override { return true; }
  } abort;
  std::vector<Vec3> p;
  std::vector<std::array<int, 4>> t;
  std::vector<Metric> m;
  variedMesh(3, p, t, m);
  EXPECT_THROW(computeMeshQuality(p, t, m, MeshQualityOptions{}, abort), AbortedError);
  m.pop_back();
  NullProgress none;
  EXPECT_THROW(computeMeshQuality(p, t, m, MeshQualityOptions{}, none), std::invalid_argument);
}

TEST(Statistic, NearestRankPercentiles)
{
  std::vector<double> v;
  for (int i = 100; i >= 1; --i)
    v.push_back(i);
  v.push_back(std::nan(""));
  const Statistic s = computeStatistic(v);
  EXPECT_EQ(s.count, 100u);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 100);
  EXPECT_EQ(s.mean, 50.5);
  EXPECT_EQ(s.p05, 5);
  EXPECT_EQ(s.p25, 25);
  EXPECT_EQ(s.p50, 50);
  EXPECT_EQ(s.p75, 75);
  EXPECT_EQ(s.p95, 95);
  const Statistic few = computeStatistic({ 3.0, -1.0, 2.0 });
  EXPECT_EQ(few.p05, -1.0); // rank max(1, ceil(0.15)) = 1
  EXPECT_EQ(few.p50, 2.0);  // rank 2
  EXPECT_EQ(few.p95, 3.0);
  EXPECT_EQ(computeStatistic({}).count, 0u);
  // Against a full sort on wide-ranged data with duplicates and negatives.
  std::mt19937 g(5);
  std::lognormal_distribution<double> d(0.0, 3.0);
  std::vector<double> w;
  for (int i = 0; i < 50001; ++i)
    w.push_back(i % 7 == 0 ? 0.0 : (i % 3 ? d(g) : -d(g)));
  const Statistic sw = computeStatistic(w);
  std::sort(w.begin(), w.end());
  const auto at = [&](double pct) { return w[nearestRank(pct, w.size()) - 1]; };
  EXPECT_EQ(sw.p05, at(5));
  EXPECT_EQ(sw.p25, at(25));
  EXPECT_EQ(sw.p50, at(50));
  EXPECT_EQ(sw.p75, at(75));
  EXPECT_EQ(sw.p95, at(95));
}

TEST(SizeTensor, IsInverseSquareRootOfMetric)
{
  const Metric m = Metric::fromSizes(Vec3(0.001, 0.2, 5.0), frame());
  const Mat3 s = sizeTensor(m).matrix();
  EXPECT_LT((s * m.matrix() * s - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(s.determinant(), 0.001 * 0.2 * 5.0, 1e-12);
}
