// Background mesh figures: tetrahedralisation, face adjacency and construction on a
// ~1M-tet mesh, then metric queries per second with and without hints.
// Usage: bench_background_mesh [cells per axis = 55] [queries = 1000000] [repeats = 5]
// Query figures are the best of the repeats, from the calling thread's CPU time
// (CLOCK_THREAD_CPUTIME_ID: the single-core cost on a shared machine) and from wall time.
#include "mesh/BackgroundMesh.h"
#include "mesh/CellTetrahedralizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <thread>
#include <time.h>
#include <vector>

using namespace metricalign;

namespace
{

double seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Process CPU time: on a shared machine it is closer to the single-core cost than wall time.
double cpuSeconds()
{
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

double threadCpuSeconds()
{
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Metric field(const Vec3& p)
{
  const Mat3 R = Eigen::AngleAxisd(3.0 * p.x(), Vec3(0, 0, 1)).toRotationMatrix();
  return Metric::fromSizes(Vec3(0.002 + 0.05 * p.y(), 0.05, 0.1 + p.z()), R);
}

} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 55;
  const std::size_t queries = argc > 2 ? static_cast<std::size_t>(std::atoll(argv[2])) : 1000000;
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const double h = 1.0 / n;
  std::vector<Vec3> points;
  const auto id = [&](int i, int j, int k)
  { return static_cast<std::int64_t>(i + (n + 1) * (j + (n + 1) * k)); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        points.emplace_back(i * h, j * h, k * h);
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> conn;
  std::vector<unsigned char> types;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        for (auto v : { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
               id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) })
        {
          conn.push_back(v);
        }
        offsets.push_back(static_cast<std::int64_t>(conn.size()));
        types.push_back(kVtkHexahedron);
      }

  auto t0 = std::chrono::steady_clock::now();
  double c0 = cpuSeconds();
  TetrahedralizeResult split = tetrahedralizeCells(
    points, CellArrays{ offsets.data(), conn.data(), types.data(), types.size() });
  std::printf("tetrahedralize %d^3 hexes -> %zu tets: %.3f s (CPU %.3f s)\n", n,
    split.mesh.tets.size(), seconds(t0), cpuSeconds() - c0);

  t0 = std::chrono::steady_clock::now();
  c0 = cpuSeconds();
  FaceAdjacencyStats stats;
  const auto nb = buildFaceAdjacency(split.mesh, stats);
  std::printf("face adjacency: %.3f s (CPU %.3f s; %zu interior, %zu boundary faces)\n",
    seconds(t0), cpuSeconds() - c0, stats.interiorFaces, stats.boundaryFaces);

  std::vector<Metric> metrics;
  for (const Vec3& p : split.mesh.points)
  {
    metrics.push_back(field(p));
  }
  t0 = std::chrono::steady_clock::now();
  c0 = cpuSeconds();
  const BackgroundMesh bg(std::move(split.mesh), std::move(metrics));
  std::printf("BackgroundMesh build (logs, adjacency, trees, seed grid): %.3f s (CPU %.3f s)\n",
    seconds(t0), cpuSeconds() - c0);

  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> random(queries);
  for (Vec3& p : random)
  {
    p = Vec3(u(rng), u(rng), u(rng));
  }
  // Coherent points: a random walk with steps of a fraction of a cell.
  std::vector<Vec3> coherent(queries);
  Vec3 x(0.5, 0.5, 0.5);
  std::normal_distribution<double> step(0.0, 0.3 * h);
  for (Vec3& p : coherent)
  {
    x = (x + Vec3(step(rng), step(rng), step(rng))).cwiseMax(Vec3::Zero()).cwiseMin(Vec3::Ones());
    p = x;
  }
  std::vector<Vec3> outside(queries / 10);
  for (Vec3& p : outside)
  {
    p = Vec3(u(rng), u(rng), u(rng)) * 3.0 - Vec3::Ones();
  }

  double checksum = 0;
  const auto run = [&](const char* what, const std::vector<Vec3>& pts, bool hinted, bool metric)
  {
    double bestWall = 1e300;
    double bestCpu = 1e300;
    for (int rep = 0; rep < repeats; ++rep)
    {
      int hint = -1;
      const auto start = std::chrono::steady_clock::now();
      const double cpuStart = threadCpuSeconds();
      for (const Vec3& p : pts)
      {
        if (metric)
        {
          checksum += bg.evaluate(p, hinted ? &hint : nullptr)[0];
        }
        else
        {
          checksum += bg.locate(p, hinted ? &hint : nullptr).bary[0];
        }
      }
      bestWall = std::min(bestWall, seconds(start));
      bestCpu = std::min(bestCpu, threadCpuSeconds() - cpuStart);
    }
    std::printf("%-44s %10.0f queries/s thread-CPU (%.0f ns each; wall %10.0f /s, %.0f ns)\n",
      what, pts.size() / bestCpu, 1e9 * bestCpu / pts.size(), pts.size() / bestWall,
      1e9 * bestWall / pts.size());
  };
  run("locate, random points, no hint", random, false, false);
  run("metric, random points, no hint", random, false, true);
  run("locate, coherent points, hint", coherent, true, false);
  run("metric, coherent points, hint", coherent, true, true);
  run("locate, random points, hint = previous", random, true, false);
  run("metric, points in [-1,2]^3 (mostly outside)", outside, false, true);

  // Queries are const and thread-safe: the same random metric queries on 2 threads (wall time).
  {
    const int threads = 2;
    double best = 1e300;
    for (int rep = 0; rep < repeats; ++rep)
    {
      std::vector<double> sums(threads, 0.0);
      const auto start = std::chrono::steady_clock::now();
      std::vector<std::thread> pool;
      for (int k = 0; k < threads; ++k)
      {
        pool.emplace_back([&, k]() {
          for (std::size_t i = k; i < random.size(); i += threads)
          {
            sums[k] += bg.evaluate(random[i], nullptr)[0];
          }
        });
      }
      for (auto& t : pool)
      {
        t.join();
      }
      best = std::min(best, seconds(start));
      checksum += sums[0] + sums[1];
    }
    std::printf("%-44s %10.0f queries/s wall (%d threads, best of %d)\n",
      "metric, random points, no hint", random.size() / best, threads, repeats);
  }
  std::printf("(checksum %.17g)\n", checksum);
  return 0;
}
