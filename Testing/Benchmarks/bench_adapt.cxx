// Benchmark of the metric-aligned mesher (prints figures; not a timed test).
// UGAWG protocol: unit box, 10x10x10 hexes split into 6 tets each, analytic metric at the
// vertices; each pass's output with the analytic metric re-evaluated at its points is the next
// pass's input; up to --passes passes (stops early once the tet count changes < 2%).
// Usage: bench_adapt [--case cube-linear|polar-1|all] [--h0 X|all] [--placement
//   standard|aligned|orthogonal|all] [--passes N] [--iters N] [--input-points auto|replace|keep]
//   [--background] [--scaling] [--write PREFIX] [--box N]
// --no-refill: orthogonal placement grows its lattice once (AdaptOptions::refillLattice).
// --no-wall-traces: the lattice leaves the surface as adapted (AdaptOptions::wallTraces).
// --box: the first input is an N^3 box (default 10, the UGAWG protocol's), to measure how the
// result depends on the input's resolution.
// --scaling: one standard pass from the 10^3 box with a uniform and with a scaled cube-linear
// metric, each from about 1e4 to 1e6 output tets, and the fitted log-log slope of user CPU time
// against tets for each.
// --write: each pass's output as PREFIX_passN.vtk (legacy VTK, with the point kind), for
// inspection in ParaView.
// Default: cube-linear and polar-1 at h0 = 0.01, every placement, 3 passes (about 1-2 min).
#include "../Core/test_adapt_meshes.h"

#include "adapt/MeshAdapter.h"
#include "mesh/BackgroundMesh.h"
#include "metric/AnalyticMetric.h"
#include "quality/MeshQuality.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

using namespace metricalign;

namespace
{
/// Legacy-VTK unstructured grid of the tets, with the point kind (0 interior ... 3 corner).
void writeLegacyVtk(const std::string& path, const AdaptResult& r)
{
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f)
  {
    std::printf("cannot write %s\n", path.c_str());
    return;
  }
  std::fprintf(
    f, "# vtk DataFile Version 3.0\nbench_adapt output\nASCII\nDATASET UNSTRUCTURED_GRID\n");
  std::fprintf(f, "POINTS %zu double\n", r.points.size());
  for (const Vec3& p : r.points)
    std::fprintf(f, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
  std::fprintf(f, "CELLS %zu %zu\n", r.tets.size(), 5 * r.tets.size());
  for (const auto& t : r.tets)
    std::fprintf(f, "4 %d %d %d %d\n", t[0], t[1], t[2], t[3]);
  std::fprintf(f, "CELL_TYPES %zu\n", r.tets.size());
  for (std::size_t i = 0; i < r.tets.size(); ++i)
    std::fprintf(f, "10\n");
  std::fprintf(
    f, "POINT_DATA %zu\nSCALARS point_kind int 1\nLOOKUP_TABLE default\n", r.points.size());
  for (int k : r.pointKind)
    std::fprintf(f, "%d\n", k);
  std::fclose(f);
}

double peakRssMb()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

/// User CPU seconds of this process (the machine is shared: wall time is noisy).
double userCpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec;
}

const char* placementName(PointPlacement p)
{
  switch (p)
  {
    case PointPlacement::Standard:
      return "standard";
    case PointPlacement::Aligned:
      return "aligned";
    default:
      return "orthogonal";
  }
}

struct PassFigures
{
  double seconds = 0;
  std::size_t tets = 0;
};

void runCase(const std::string& caseName, AnalyticMetricKind kind, double h0,
  PointPlacement placement, int passes, bool background, int iters, InputPoints inputPoints,
  const std::string& writePrefix, int boxCells, bool refill, bool wallTraces)
{
  const AnalyticMetric analytic(kind, h0, 0.1);
  testmesh::Mesh box = testmesh::box(boxCells, boxCells, boxCells);
  std::vector<Vec3> points = box.points;
  std::vector<std::array<int, 4>> tets = box.tets;
  std::unique_ptr<BackgroundMesh> bg;
  if (background)
  {
    testmesh::Mesh fine = testmesh::box(40, 40, 40);
    std::vector<Metric> fm;
    for (const Vec3& p : fine.points)
      fm.push_back(analytic.at(p));
    TetMesh tm;
    tm.points = fine.points;
    tm.tets = fine.tets;
    bg = std::make_unique<BackgroundMesh>(tm, fm);
  }
  const MetricField& field = background ? static_cast<const MetricField&>(*bg) : analytic;
  std::printf("\n== %s h0=%g placement=%s metric=%s\n", caseName.c_str(), h0,
    placementName(placement),
    background ? "40^3 BackgroundMesh (interpolated)" : "AnalyticMetric (direct)");
  AdaptOptions opt;
  opt.placement = placement;
  opt.inputPoints = inputPoints;
  opt.refillLattice = refill;
  opt.wallTraces = wallTraces;
  if (iters >= 0)
    opt.maxIterations = iters;
  std::size_t lastTets = 0;
  for (int pass = 1; pass <= passes; ++pass)
  {
    AdaptInput in;
    in.points = &points;
    in.tets = &tets;
    in.metric = &field;
    NullProgress np;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = userCpuSeconds();
    AdaptResult r = adaptMesh(in, opt, np);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = userCpuSeconds() - c0;
    if (!r.ok)
    {
      std::printf("pass %d FAILED: %s\n", pass, r.message.c_str());
      return;
    }
    std::vector<Metric> metrics;
    for (const Vec3& p : r.points)
      metrics.push_back(analytic.at(p));
    MeshQualityOptions qo;
    qo.threads = 1;
    const MeshQualityResult q = computeMeshQuality(r.points, r.tets, metrics, qo, np);
    const auto& s = q.summary;
    const testmesh::Validity v = testmesh::checkValidity(r.points, r.tets);
    // Share of right-corner tets (orthogonality deviation < 10 deg): the median is on a knife
    // edge near half, this share is what moves it.
    const auto& dev = q.cells.orthogonalityDeviationDeg;
    const double rightCorner = dev.empty() ? 0.0
                                           : static_cast<double>(std::count_if(dev.begin(),
                                               dev.end(), [](double d) { return d < 10.0; })) /
        dev.size();
    std::printf(
      "pass %d: %.2fs (%.0f tets/s) cpu %.2fs (%.0f tets/cpu-s) rss %.0f MB (%.0f B/tet) | V %zu T "
      "%zu | band %.2f%% | Q mean %.3f min %.3f |"
      " aligned %.1f%% | ortho med %.1f deg right %.1f%% | len %.3f-%.3f | bad %zu nonmanifold %zu "
      "vol %.6f\n",
      pass, sec, r.tets.size() / sec, cpu, r.tets.size() / cpu, peakRssMb(),
      peakRssMb() * 1048576.0 / r.tets.size(), s.vertices, s.tets, 100 * s.edgesInBand,
      s.meanRatio.mean, s.meanRatio.min, 100 * s.alignedEdgeFraction, s.orthogonality.p50,
      100 * rightCorner, s.edgeLength.min, s.edgeLength.max, v.nonPositive, v.nonManifold,
      v.volume);
    std::printf("   %s | stages:",
      r.stats.inputPointsKept ? "input points kept" : ("placed: " + r.stats.placementUsed).c_str());
    for (const auto& [name, t] : r.stats.stageSeconds)
      std::printf(" %s %.2f", name.c_str(), t);
    std::printf(" | split %.2f collapse %.2f swap %.2f smooth %.2f", r.stats.splitSeconds,
      r.stats.collapseSeconds, r.stats.swapSeconds, r.stats.smoothSeconds);
    std::printf(
      " | rejected close %zu other %zu", r.stats.rejectedTooClose, r.stats.rejectedOutside);
    std::printf(" | changes/iteration");
    for (std::size_t c : r.stats.changesPerIteration)
      std::printf(" %zu", c);
    std::printf(" | s/iteration");
    for (double c : r.stats.secondsPerIteration)
      std::printf(" %.2f", c);
    std::printf(" | inserted %zu split %zu collapsed %zu swapped %zu smoothed %zu\n",
      r.stats.inserted, r.stats.split, r.stats.collapsed, r.stats.swapped, r.stats.smoothed);
    std::fflush(stdout);
    if (!writePrefix.empty())
      writeLegacyVtk(writePrefix + "_pass" + std::to_string(pass) + ".vtk", r);
    const bool converged =
      lastTets && std::abs(double(r.tets.size()) - double(lastTets)) < 0.02 * lastTets;
    lastTets = r.tets.size();
    points = r.points;
    tets = r.tets;
    if (converged)
    {
      std::printf("   converged (tet count within 2%%)\n");
      break;
    }
  }
}

/// One scaling series: `metrics` (analytic metrics of growing density), standard placement,
/// one pass from a 10^3 box each; prints time, rate and memory per run and the fitted
/// log-log slope of user CPU time against output tets.
void runScalingSeries(const char* title, const std::vector<AnalyticMetric>& metrics,
  const std::vector<std::string>& labels)
{
  std::printf("\n== scaling: %s, standard placement, 1 pass from a 10^3 box\n", title);
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < metrics.size(); ++k)
  {
    testmesh::Mesh box = testmesh::box(10, 10, 10);
    AdaptInput in;
    in.points = &box.points;
    in.tets = &box.tets;
    in.metric = &metrics[k];
    AdaptOptions opt;
    opt.placement = PointPlacement::Standard;
    NullProgress np;
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = userCpuSeconds();
    AdaptResult r = adaptMesh(in, opt, np);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = userCpuSeconds() - c0;
    std::printf("%s: %zu tets in %.2fs (%.0f tets/s), cpu %.2fs (%.0f tets/cpu-s), process peak "
                "rss so far %.0f MB\n",
      labels[k].c_str(), r.tets.size(), sec, r.tets.size() / sec, cpu, r.tets.size() / cpu,
      peakRssMb());
    std::fflush(stdout);
    lx.push_back(std::log(double(r.tets.size())));
    ly.push_back(std::log(cpu));
  }
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i)
  {
    mx += lx[i] / lx.size();
    my += ly[i] / lx.size();
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < lx.size(); ++i)
  {
    sxy += (lx[i] - mx) * (ly[i] - my);
    sxx += (lx[i] - mx) * (lx[i] - mx);
  }
  std::printf("fitted log-log slope of user CPU time vs tets: %.3f\n", sxy / sxx);
}

void runScaling()
{
  // Uniform: 8.49 / h^3 tets, about 1e4, 3e4, 1e5, 3e5, 1e6.
  std::vector<AnalyticMetric> uniform;
  std::vector<std::string> uniformLabels;
  for (double h : { 0.095, 0.064, 0.044, 0.03, 0.0204 })
  {
    uniform.emplace_back(AnalyticMetricKind::Uniform, h, h);
    char label[32];
    std::snprintf(label, sizeof label, "h %.3f", h);
    uniformLabels.push_back(label);
  }
  runScalingSeries("uniform metric", uniform, uniformLabels);
  // Cube-linear (h0 = 0.001, 100:1) with every size scaled by s: about 42k / s^3 tets, so
  // s = 1.62 ... 0.349 gives about 1e4 ... 1e6.
  std::vector<AnalyticMetric> cubeLinear;
  std::vector<std::string> cubeLabels;
  for (double scale : { 1.62, 1.12, 0.75, 0.52, 0.349 })
  {
    cubeLinear.emplace_back(AnalyticMetricKind::CubeLinear, 0.001 * scale, 0.1 * scale);
    char label[48];
    std::snprintf(label, sizeof label, "sizes x %.3f", scale);
    cubeLabels.push_back(label);
  }
  runScalingSeries("cube-linear metric (h0 = 0.001) scaled", cubeLinear, cubeLabels);
}
} // namespace

int main(int argc, char** argv)
{
  std::string caseArg = "all", placementArg = "all", h0Arg = "0.01";
  int passes = 3;
  int iters = -1;
  bool background = false, scaling = false;
  std::string writePrefix;
  int boxCells = 10;
  bool refill = true;
  bool wallTraces = true;
  InputPoints inputPoints = InputPoints::Auto;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--case")
      caseArg = next();
    else if (a == "--placement")
      placementArg = next();
    else if (a == "--h0")
      h0Arg = next();
    else if (a == "--passes")
      passes = std::stoi(next());
    else if (a == "--iters")
      iters = std::stoi(next());
    else if (a == "--input-points")
    {
      const std::string v = next();
      inputPoints = v == "keep" ? InputPoints::Keep
        : v == "replace"        ? InputPoints::Replace
                                : InputPoints::Auto;
    }
    else if (a == "--background")
      background = true;
    else if (a == "--scaling")
      scaling = true;
    else if (a == "--write")
      writePrefix = next();
    else if (a == "--box")
      boxCells = std::stoi(next());
    else if (a == "--no-refill")
      refill = false;
    else if (a == "--no-wall-traces")
      wallTraces = false;
    else
    {
      std::printf(
        "usage: %s [--case cube-linear|polar-1|all] [--h0 X|all] [--placement "
        "standard|aligned|orthogonal|all] [--passes N] [--iters N] [--input-points "
        "auto|replace|keep] "
        "[--background] [--scaling] [--write PREFIX] [--box N] [--no-refill] [--no-wall-traces]\n",
        argv[0]);
      return a == "--help" ? 0 : 1;
    }
  }
  if (scaling)
  {
    runScaling();
    return 0;
  }
  std::vector<std::pair<std::string, AnalyticMetricKind>> cases;
  if (caseArg == "all" || caseArg == "cube-linear")
    cases.push_back({ "cube-linear", AnalyticMetricKind::CubeLinear });
  if (caseArg == "all" || caseArg == "polar-1")
    cases.push_back({ "polar-1", AnalyticMetricKind::Polar1 });
  std::vector<double> h0s;
  if (h0Arg == "all")
    h0s = { 0.01, 0.001 };
  else
    h0s = { std::stod(h0Arg) };
  std::vector<PointPlacement> placements;
  if (placementArg == "all" || placementArg == "standard")
    placements.push_back(PointPlacement::Standard);
  if (placementArg == "all" || placementArg == "aligned")
    placements.push_back(PointPlacement::Aligned);
  if (placementArg == "all" || placementArg == "orthogonal")
    placements.push_back(PointPlacement::Orthogonal);
  for (const auto& [name, kind] : cases)
    for (double h0 : h0s)
      for (PointPlacement p : placements)
        runCase(name, kind, h0, p, passes, background, iters, inputPoints, writePrefix, boxCells,
          refill, wallTraces);
  return 0;
}
