/// \file PrincipalCurveStep.h
/// \brief One lattice step along the integral curve of a principal direction of the metric.
#pragma once

#include "metric/Metric.h"

#include <functional>

namespace metricalign
{

/// End of a step of `spacing` metric units from `from` along the integral curve of the
/// principal direction nearest `direction` (midpoint rule: x' = x + s h(x_m) d(x_m), x_m = x +
/// (s/2) h(x) d(x), so rows follow curved layers to second order). Where the frame turns the
/// step is then shortened until its chord is `spacing` long as an edge (within 5%): the edge
/// length sees the chord in the end metrics, where it leaves the curve's tangent by half the
/// turn. On polar-1's layer (r = 0.5, radial size 0.001) an unshortened tangential step of 0.08
/// is 6.4 units long as an edge. `endDirection` receives the principal direction the chord
/// follows (at its last midpoint). False when a metric has no such direction.
bool principalCurveStep(const std::function<Metric(const Vec3&)>& metricAt, const Vec3& from,
  const Vec3& direction, double spacing, double tieRatio, Vec3& end, Vec3& endDirection);

} // namespace metricalign
