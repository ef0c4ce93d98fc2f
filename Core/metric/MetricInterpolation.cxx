#include "metric/MetricInterpolation.h"

#include <cmath>

namespace metricalign
{

namespace
{

/// Normalisation factor for the weights, falling back to equal weights when the sum is
/// unusable (all zero, negative, or non-finite): interpolation must never fail.
double weightScale(const double* weights, int count, bool& equal)
{
  equal = (weights == nullptr);
  if (!equal)
  {
    double sum = 0.0;
    for (int i = 0; i < count; ++i)
    {
      sum += weights[i];
    }
    if (sum > 0.0 && std::isfinite(sum))
    {
      return 1.0 / sum;
    }
    equal = true;
  }
  return 1.0 / count;
}

bool allIdentical(const Metric* metrics, int count)
{
  for (int i = 1; i < count; ++i)
  {
    if (metrics[i].m != metrics[0].m)
    {
      return false;
    }
  }
  return true;
}

} // namespace

Metric weightedLogMean(const Metric* logMetrics, const double* weights, int count)
{
  Metric sum(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  if (count < 1)
  {
    return sum;
  }
  bool equal = false;
  const double scale = weightScale(weights, count, equal);
  for (int i = 0; i < count; ++i)
  {
    const double w = equal ? scale : weights[i] * scale;
    for (int k = 0; k < 6; ++k)
    {
      sum.m[k] += w * logMetrics[i].m[k];
    }
  }
  return sum;
}

Metric interpolateLogs(const Metric* logMetrics, const double* weights, int count)
{
  if (count < 1)
  {
    return Metric();
  }
  return expOf(weightedLogMean(logMetrics, weights, count));
}

Metric interpolateLogEuclidean(const Metric* metrics, const double* weights, int count)
{
  if (count < 1)
  {
    return Metric();
  }
  if (allIdentical(metrics, count))
  {
    return metrics[0];
  }
  Metric sum(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  bool equal = false;
  const double scale = weightScale(weights, count, equal);
  for (int i = 0; i < count; ++i)
  {
    const Metric logMetric = logOf(metrics[i]);
    const double w = equal ? scale : weights[i] * scale;
    for (int k = 0; k < 6; ++k)
    {
      sum.m[k] += w * logMetric.m[k];
    }
  }
  return expOf(sum);
}

} // namespace metricalign
