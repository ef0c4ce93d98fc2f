#include "metric/AnalyticMetric.h"

#include <cmath>
#include <stdexcept>

namespace metricalign
{

namespace
{

double inverseSquare(double h)
{
  return 1.0 / (h * h);
}

} // namespace

AnalyticMetric::AnalyticMetric(AnalyticMetricKind kind, double h0, double h)
  : Kind(kind)
  , H0(h0)
  , H(h)
{
  if (!(h0 > 0.0) || !(h > 0.0) || !std::isfinite(h0) || !std::isfinite(h))
  {
    throw std::invalid_argument("analytic metric: sizes h0 and h must be positive and finite");
  }
}

Metric AnalyticMetric::at(const Vec3& p) const
{
  const double lambdaH = inverseSquare(H);
  switch (Kind)
  {
    case AnalyticMetricKind::Uniform:
      return Metric(lambdaH, lambdaH, lambdaH, 0.0, 0.0, 0.0);
    case AnalyticMetricKind::CubeLinear:
    {
      const double hz = H0 + 2.0 * (H - H0) * std::abs(p[2] - 0.5);
      return Metric(lambdaH, lambdaH, inverseSquare(hz), 0.0, 0.0, 0.0);
    }
    case AnalyticMetricKind::Polar1:
    {
      const double r = std::hypot(p[0], p[1]);
      const double t = (r > 0.0) ? std::atan2(p[1], p[0]) : 0.0;
      const double c = std::cos(t);
      const double s = std::sin(t);
      const double lr = inverseSquare(H0 + 2.0 * (H - H0) * std::abs(r - 0.5));
      const double lt = lambdaH;
      // R diag(lr, lt, lz) R^T written out for a rotation about z.
      return Metric(
        c * c * lr + s * s * lt, s * s * lr + c * c * lt, lambdaH, c * s * (lr - lt), 0.0, 0.0);
    }
  }
  return Metric(lambdaH, lambdaH, lambdaH, 0.0, 0.0, 0.0);
}

Metric AnalyticMetric::evaluate(const Vec3& p, int* /*hint*/) const
{
  return at(p);
}

bool parseAnalyticMetricKind(const std::string& name, AnalyticMetricKind& kind)
{
  for (AnalyticMetricKind k :
    { AnalyticMetricKind::Uniform, AnalyticMetricKind::CubeLinear, AnalyticMetricKind::Polar1 })
  {
    if (name == analyticMetricName(k))
    {
      kind = k;
      return true;
    }
  }
  return false;
}

const char* analyticMetricName(AnalyticMetricKind kind)
{
  switch (kind)
  {
    case AnalyticMetricKind::Uniform:
      return "uniform";
    case AnalyticMetricKind::CubeLinear:
      return "cube-linear";
    case AnalyticMetricKind::Polar1:
      return "polar-1";
  }
  return "unknown";
}

} // namespace metricalign
