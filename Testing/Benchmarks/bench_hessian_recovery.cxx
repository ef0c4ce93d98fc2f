// Hessian recovery and multiscale metric speed on a perturbed Kuhn lattice (~0.27M points):
// microseconds per point for the cubic and quadratic fits at 1 and all threads, and the
// complexity iteration. Prints figures.
#include "metric/HessianRecovery.h"
#include "metric/MultiscaleMetric.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <thread>

using namespace metricalign;

namespace
{
TetMesh kuhn(int n, double perturbation)
{
  TetMesh mesh;
  const double h = 1.0 / n;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        Vec3 p(i * h, j * h, k * h);
        const int idx[3] = { i, j, k };
        for (int a = 0; a < 3; ++a)
        {
          const double d = u(rng) * perturbation * h;
          p[a] += idx[a] > 0 && idx[a] < n ? d : 0.0;
        }
        mesh.points.push_back(p);
      }
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        auto c = [&](int b) { return id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)); };
        for (const auto& p : paths)
        {
          mesh.tets.push_back({ { c(0), c(p[0]), c(p[1]), c(7) } });
          if (signedVolume(mesh, static_cast<int>(mesh.tets.size()) - 1) < 0)
            std::swap(mesh.tets.back()[1], mesh.tets.back()[2]);
        }
      }
  return mesh;
}
} // namespace

int main(int argc, char** argv)
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 64;
  const TetMesh mesh = kuhn(n, 0.2);
  std::vector<double> values;
  const Vec3 nrm = Vec3(1, 2, 0.5).normalized();
  for (const Vec3& p : mesh.points)
    values.push_back(std::tanh(40 * (nrm.dot(p) - 0.5)));
  std::printf("mesh: %zu points, %zu tets\n", mesh.points.size(), mesh.tets.size());
  const int all = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  HessianRecoveryResult last;
  for (int degree : { 3, 2 })
  {
    for (int threads : { 1, all })
    {
      HessianRecoveryOptions o;
      o.degree = degree;
      o.threads = threads;
      const auto t0 = std::chrono::steady_clock::now();
      last = recoverHessians(mesh, values.data(), o);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("Hessian recovery degree %d, %d thread(s): %.3f s (%.2f us/point), grown %zu, "
                  "fallback %zu, degenerate %zu\n",
        degree, threads, s, 1e6 * s / mesh.points.size(), last.grownPoints,
        last.quadraticFallbackPoints, last.degeneratePoints);
    }
  }
  for (double beta : { 0.0, 1.5 })
  {
    MultiscaleOptions o;
    o.targetComplexity = 1e5;
    o.hMin = 1e-3;
    o.gradation = beta;
    const auto t0 = std::chrono::steady_clock::now();
    const MultiscaleResult r = computeMultiscaleMetric(mesh, { last.hessians }, { 2.0 }, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("multiscale metric (target 1e5, beta %.1f): %.3f s, %d iterations, complexity "
                "%.6g (%+.3f%%)\n",
      beta, s, r.iterations, r.complexity, 100 * (r.complexity / 1e5 - 1));
  }
  return 0;
}
