#include "adapt/PrincipalCurveStep.h"

#include "adapt/PointPlacement.h"

#include <cmath>

namespace metricalign
{

namespace
{
/// Tolerance on the chord's edge length beyond which a step is shortened, and within which
/// the bisection stops.
constexpr double kLongStepTolerance = 0.05;
constexpr double kShortenedStepTolerance = 0.02;
constexpr int kShorteningBisections = 10;
} // namespace

bool principalCurveStep(const std::function<Metric(const Vec3&)>& metricAt, const Vec3& from,
  const Vec3& direction, double spacing, double tieRatio, Vec3& end, Vec3& endDirection)
{
  const Metric startMetric = metricAt(from);
  double h1 = 0.0;
  const Vec3 d1 = principalDirectionNear(startMetric, direction, tieRatio, h1);
  if (!(h1 > 0.0))
  {
    return false;
  }
  // The end of a step of `fraction` of the spacing.
  auto stepEnd = [&](double fraction, Vec3& q, Vec3& d)
  {
    const Vec3 mid = from + 0.5 * fraction * spacing * h1 * d1;
    double h2 = 0.0;
    d = principalDirectionNear(metricAt(mid), d1, tieRatio, h2);
    q = from + fraction * spacing * h2 * d;
    return h2 > 0.0;
  };
  auto chordLength = [&](const Vec3& q) { return edgeLength(startMetric, metricAt(q), q - from); };
  if (!stepEnd(1.0, end, endDirection))
  {
    return false;
  }
  if (chordLength(end) <= (1.0 + kLongStepTolerance) * spacing)
  {
    return true;
  }
  double shorter = 0.0, longer = 1.0;
  for (int k = 0; k < kShorteningBisections; ++k)
  {
    const double fraction = 0.5 * (shorter + longer);
    Vec3 q, d;
    if (!stepEnd(fraction, q, d))
    {
      longer = fraction;
      continue;
    }
    end = q;
    endDirection = d;
    const double l = chordLength(q);
    if (std::abs(l - spacing) < kShortenedStepTolerance * spacing)
    {
      break;
    }
    (l > spacing ? longer : shorter) = fraction;
  }
  return true;
}

} // namespace metricalign
