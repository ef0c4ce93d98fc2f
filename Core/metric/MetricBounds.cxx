#include "metric/MetricBounds.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

Metric applyBounds(const Metric& m, const MetricBounds& b)
{
  const MetricEigen e = decompose(m);
  Vec3 lambda = e.lambda;
  // Size bounds as eigenvalue bounds: h <= hMax <=> lambda >= hMax^-2.
  const double lambdaMin =
    (b.hMax < std::numeric_limits<double>::infinity()) ? 1.0 / (b.hMax * b.hMax) : 0.0;
  const double lambdaMax =
    (b.hMin > 0.0) ? 1.0 / (b.hMin * b.hMin) : std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i)
  {
    lambda[i] = std::max(std::min(lambda[i], lambdaMax), lambdaMin);
  }
  const double largest = lambda.maxCoeff();
  const double ratio = std::max(b.maxAnisotropy, 1.0);
  if (ratio < std::numeric_limits<double>::infinity())
  {
    const double floor = largest / (ratio * ratio);
    lambda = lambda.cwiseMax(floor);
  }
  if (lambda == e.lambda)
  {
    return m; // untouched: avoid the round-off of recomposition
  }
  return Metric::fromEigen(lambda, e.R);
}

MetricRange measureRange(const Metric* metrics, std::size_t count)
{
  MetricRange range;
  if (count == 0)
  {
    return range;
  }
  range.hMin = std::numeric_limits<double>::infinity();
  range.hMax = 0.0;
  range.maxAnisotropy = 1.0;
  for (std::size_t i = 0; i < count; ++i)
  {
    const Vec3 h = decompose(metrics[i]).sizes(); // ascending
    range.hMin = std::min(range.hMin, h[0]);
    range.hMax = std::max(range.hMax, h[2]);
    range.maxAnisotropy = std::max(range.maxAnisotropy, h[2] / h[0]);
  }
  return range;
}

} // namespace metricalign
