// Throughput of computeMeshQuality on a ~1M-tet grid (55^3 hexes, 6 tets each) carrying the
// polar-1 metric (UGAWG, h0 = 0.001), for 1 and 2 threads. Prints figures; asserts nothing
// about speed, only that the 1- and 2-thread results agree.
// Usage: bench_quality [hexes per axis = 55] [repeats = 5] [dump file]
// The dump file (optional) receives the 1-thread per-cell and per-edge arrays as raw doubles,
// for comparing two builds' outputs.
// Figures per thread count, best of the repeats: wall time, process CPU time and the calling
// thread's CPU time (CLOCK_THREAD_CPUTIME_ID). On a shared machine wall time includes other
// processes' slices; for threads=1 the thread CPU time is the single-core cost.
#include "quality/MeshQuality.h"
#include "quality/QualityJson.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <ctime>
#include <time.h>

using namespace metricalign;

namespace
{

double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Metric polar1(const Vec3& p)
{
  const double h0 = 0.001;
  const double r = std::hypot(p.x(), p.y());
  const double t = std::atan2(p.y(), p.x());
  const double hr = h0 + 2.0 * (0.1 - h0) * std::abs(r - 0.5);
  Mat3 R;
  R << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
  return Metric::fromSizes(Vec3(hr, 0.1, 0.1), R);
}

void buildGrid(int n, std::vector<Vec3>& points, std::vector<std::array<int, 4>>& tets)
{
  const int np = n + 1;
  const auto id = [np](int i, int j, int k) { return i + np * (j + np * k); };
  for (int k = 0; k < np; ++k)
    for (int j = 0; j < np; ++j)
      for (int i = 0; i < np; ++i)
        points.emplace_back(double(i) / n, double(j) / n, double(k) / n);
  // Kuhn split: the 6 monotone paths from corner 000 to 111.
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms)
        {
          int c[3] = { i, j, k };
          std::array<int, 4> tet;
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[perm[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          if (tetVolume(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]]) < 0)
            std::swap(tet[2], tet[3]);
          tets.push_back(tet);
        }
}

/// Raw doubles: every per-cell array, then every per-edge array (counts as doubles).
void dump(const MeshQualityResult& r, const char* path)
{
  std::ofstream out(path, std::ios::binary);
  const auto write = [&](const std::vector<double>& v)
  { out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double))); };
  const CellQuality& c = r.cells;
  for (const auto* a : { &c.meanRatio, &c.edgeLengthMin, &c.edgeLengthMax, &c.metricVolume,
         &c.alignmentMeanDeg, &c.alignmentMaxDeg, &c.orthogonalityDeviationDeg, &r.edges.length,
         &r.edges.alignmentDeg })
  {
    write(*a);
  }
  write(std::vector<double>(c.alignedEdgeCount.begin(), c.alignedEdgeCount.end()));
}

} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 55;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  buildGrid(n, points, tets);
  std::vector<Metric> metrics;
  metrics.reserve(points.size());
  for (const Vec3& p : points)
    metrics.push_back(polar1(p));
  std::printf("bench_quality: %d^3 hexes, %zu points, %zu tets, polar-1 (h0=0.001)\n", n,
    points.size(), tets.size());

  MeshQualityResult reference;
  for (int threads : { 1, 2 })
  {
    MeshQualityOptions options;
    options.threads = threads;
    double best = 1e300;
    double bestCpu = 1e300;
    double bestThread = 1e300;
    MeshQualityResult r;
    for (int rep = 0; rep < repeats; ++rep)
    {
      NullProgress progress;
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpuStart = std::clock();
      const double threadStart = threadCpuSeconds();
      r = computeMeshQuality(points, tets, metrics, options, progress);
      bestThread = std::min(bestThread, threadCpuSeconds() - threadStart);
      bestCpu = std::min(bestCpu, double(std::clock() - cpuStart) / CLOCKS_PER_SEC);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    // CPU time is printed too: on a shared machine wall time includes other processes' slices.
    std::printf("threads=%d: best of %d: wall %.3f s = %.2f M tets/s, process CPU %.3f s "
                "(%.2f M tets/CPU-s), calling thread CPU %.3f s (%.2f M tets/thread-CPU-s)\n"
                "  last run stages (wall): points %.3f, edge extraction %.3f, "
                "edges %.3f, cells %.3f, summary %.3f s; %zu edges\n",
      threads, repeats, best, tets.size() / best * 1e-6, bestCpu, tets.size() / bestCpu * 1e-6,
      bestThread, tets.size() / bestThread * 1e-6,
      r.timings.points, r.timings.edgeExtraction,
      r.timings.edges, r.timings.cells, r.timings.summary, r.summary.edges);
    if (threads == 1)
    {
      reference = r;
      if (argc > 3)
      {
        dump(r, argv[3]);
      }
      std::printf("%s", toJson(r.summary).c_str());
    }
    else
    {
      const bool same = r.cells.meanRatio == reference.cells.meanRatio &&
        r.cells.orthogonalityDeviationDeg == reference.cells.orthogonalityDeviationDeg &&
        r.edges.alignmentDeg == reference.edges.alignmentDeg && r.edges.length == reference.edges.length &&
        toJson(r.summary) == toJson(reference.summary);
      std::printf("threads=%d identical to threads=1: %s\n", threads, same ? "yes" : "NO");
      if (!same)
        return 1;
    }
  }
  return 0;
}
