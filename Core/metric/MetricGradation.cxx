#include "metric/MetricGradation.h"

#include "mesh/MeshEdges.h"
#include "metric/MetricIntersection.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace metricalign
{

namespace
{

void checkInput(const std::vector<Metric>& metrics, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 2>>& edges, double beta)
{
  if (!(beta >= 1.0) || !std::isfinite(beta))
  {
    throw std::invalid_argument(
      "gradation: beta must be a finite number >= 1, got " + std::to_string(beta));
  }
  if (metrics.size() != points.size())
  {
    throw std::invalid_argument("gradation: " + std::to_string(metrics.size()) + " metrics for " +
      std::to_string(points.size()) + " points");
  }
  const long long n = static_cast<long long>(points.size());
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    for (int id : edges[e])
    {
      if (id < 0 || id >= n)
      {
        throw std::invalid_argument("gradation: edge " + std::to_string(e) + " refers to point " +
          std::to_string(id) + ", out of range [0, " + std::to_string(n) + ")");
      }
    }
  }
}

/// State of one gradation run: the metrics and their cached decompositions.
class GradationSweep
{
public:
  GradationSweep(std::vector<Metric>& metrics, const std::vector<Vec3>& points, double beta)
    : Metrics(metrics)
    , Points(points)
    , LogBeta(std::log(beta))
    , Eigen(metrics.size())
    , Modified(metrics.size(), 0)
  {
    for (std::size_t i = 0; i < metrics.size(); ++i)
    {
      Eigen[i] = decompose(metrics[i]);
    }
  }

  /// Grows M_p to q and intersects it into M_q if it cuts in beyond the tolerance.
  bool relax(int p, int q)
  {
    const Vec3 v = Points[q] - Points[p];
    const double eta = 1.0 + Metrics[p].length(v) * LogBeta;
    const double shrink = 1.0 / (eta * eta);
    const double threshold = (1.0 + kGradationTolerance) * (1.0 + kGradationTolerance);
    // Cheap bound first: max ratio <= lambda_max(M_p(q)) / lambda_min(M_q).
    if (shrink * Eigen[p].lambda[0] <= threshold * Eigen[q].lambda[2])
    {
      return false;
    }
    Metric grown = Metrics[p];
    for (double& x : grown.m)
    {
      x *= shrink;
    }
    if (maxLengthRatioSquared(Eigen[q], grown) <= threshold)
    {
      return false;
    }
    Metrics[q] = intersect(Metrics[q], grown);
    Eigen[q] = decompose(Metrics[q]);
    Modified[q] = 1;
    return true;
  }

  std::size_t modifiedCount() const
  {
    std::size_t count = 0;
    for (char m : Modified)
    {
      count += m ? 1 : 0;
    }
    return count;
  }

private:
  std::vector<Metric>& Metrics;
  const std::vector<Vec3>& Points;
  double LogBeta;
  std::vector<MetricEigen> Eigen;
  std::vector<char> Modified;
};

} // namespace

GradationResult applyGradation(std::vector<Metric>& metrics, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 2>>& edges, double beta, int maxIterations,
  ProgressObserver* progress)
{
  checkInput(metrics, points, edges, beta);
  GradationResult result;
  GradationSweep sweep(metrics, points, beta);
  const std::size_t ne = edges.size();
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    bool changed = false;
    // Alternate the sweep order: a forward sweep carries a small size down a chain of
    // edges in one pass, the backward sweep does the same the other way.
    const bool forward = (iteration % 2 == 0);
    if (progress)
    {
      progress->progress(1.0 - 1.0 / (1.0 + 0.25 * iteration), "gradation");
    }
    for (std::size_t k = 0; k < ne; ++k)
    {
      if (progress && (k & 0xffffu) == 0 && progress->shouldAbort())
      {
        throw AbortedError{ "gradation" };
      }
      const std::array<int, 2>& e = edges[forward ? k : ne - 1 - k];
      changed |= sweep.relax(e[0], e[1]);
      changed |= sweep.relax(e[1], e[0]);
    }
    result.iterations = iteration + 1;
    if (!changed)
    {
      result.converged = true;
      break;
    }
  }
  result.modifiedPoints = sweep.modifiedCount();
  return result;
}

GradationResult applyGradationOnTets(std::vector<Metric>& metrics, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 4>>& tets, double beta, ProgressObserver* progress)
{
  return applyGradation(
    metrics, points, extractEdges(tets, points.size()).edges, beta, 100, progress);
}

} // namespace metricalign
