// Throughput of the metric operators (decompose, log-Euclidean interpolation, intersection,
// validation) and of gradation on a 41^3 grid carrying polar-1 (UGAWG, h0 = 0.001).
// Prints figures; asserts nothing about speed.
#include "metric/AnalyticMetric.h"
#include "metric/MetricGradation.h"
#include "metric/MetricInterpolation.h"
#include "metric/MetricIntersection.h"
#include "metric/MetricValidation.h"

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

using namespace metricalign;

namespace
{

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Metric> randomMetrics(std::size_t n)
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> logSize(std::log(1e-4), std::log(1.0));
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Metric> ms;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3 h(std::exp(logSize(rng)), std::exp(logSize(rng)), std::exp(logSize(rng)));
    const Vec3 axis = Vec3(g(rng), g(rng), g(rng)).normalized();
    ms.push_back(Metric::fromSizes(h, Eigen::AngleAxisd(g(rng), axis).toRotationMatrix()));
  }
  return ms;
}

void grid(int n, const AnalyticMetric& field, std::vector<Vec3>& points,
  std::vector<Metric>& metrics, std::vector<std::array<int, 2>>& edges)
{
  auto id = [n](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        points.emplace_back(i / double(n - 1), j / double(n - 1), k / double(n - 1));
        metrics.push_back(field.at(points.back()));
        if (i + 1 < n)
          edges.push_back({ id(i, j, k), id(i + 1, j, k) });
        if (j + 1 < n)
          edges.push_back({ id(i, j, k), id(i, j + 1, k) });
        if (k + 1 < n)
          edges.push_back({ id(i, j, k), id(i, j, k + 1) });
      }
}

} // namespace

int main()
{
  const std::size_t n = 400000;
  const std::vector<Metric> ms = randomMetrics(n);
  double sink = 0.0;

  auto t = std::chrono::steady_clock::now();
  for (const Metric& m : ms)
    sink += decompose(m).lambda[0];
  std::printf("decompose:              %7.1f ns/op\n", 1e9 * seconds(t) / n);

  t = std::chrono::steady_clock::now();
  const double w[4] = { 0.1, 0.2, 0.3, 0.4 };
  for (std::size_t i = 0; i + 4 <= n; i += 4)
    sink += interpolateLogEuclidean(&ms[i], w, 4)[0];
  std::printf("interpolate (4 metrics): %7.1f ns/op\n", 1e9 * seconds(t) / (n / 4));

  std::vector<Metric> logs(n);
  for (std::size_t i = 0; i < n; ++i)
    logs[i] = logOf(ms[i]);
  t = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i + 4 <= n; i += 4)
    sink += interpolateLogs(&logs[i], w, 4)[0];
  std::printf("interpolateLogs (4):     %7.1f ns/op\n", 1e9 * seconds(t) / (n / 4));

  t = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i + 1 < n; i += 2)
    sink += intersect(ms[i], ms[i + 1])[0];
  std::printf("intersect:               %7.1f ns/op\n", 1e9 * seconds(t) / (n / 2));

  std::vector<double> raw;
  for (const Metric& m : ms)
    raw.insert(raw.end(), m.m.begin(), m.m.end());
  std::vector<Metric> out;
  t = std::chrono::steady_clock::now();
  const MetricValidationResult vr =
    convertMetrics(raw.data(), n, 6, MetricValidationOptions(), out);
  std::printf(
    "convertMetrics (6):      %7.1f ns/point (ok=%d)\n", 1e9 * seconds(t) / n, vr.ok ? 1 : 0);

  for (double beta : { 1.3, 2.0 })
  {
    std::vector<Vec3> points;
    std::vector<Metric> metrics;
    std::vector<std::array<int, 2>> edges;
    grid(41, AnalyticMetric(AnalyticMetricKind::Polar1), points, metrics, edges);
    t = std::chrono::steady_clock::now();
    const GradationResult gr = applyGradation(metrics, points, edges, beta);
    std::printf(
      "gradation polar-1 41^3 beta %.1f: %.3f s, %zu edges, %d sweeps, %zu/%zu points modified, "
      "converged %d\n",
      beta, seconds(t), edges.size(), gr.iterations, gr.modifiedPoints, points.size(),
      gr.converged ? 1 : 0);
  }
  std::printf("(checksum %g)\n", sink);
  return 0;
}
