/// \file AnalyticMetric.h
/// \brief The analytic benchmark metrics of the UGAWG adaptation benchmarks (unit box).
///
/// Sizes h are eigenvalues lambda = h^-2:
///  - uniform:     M = h^-2 I.
///  - cube-linear: M = diag(hx^-2, hy^-2, hz^-2), hx = hy = h, hz = h0 + 2 (h - h0) |z - 0.5|.
///  - polar-1:     r = sqrt(x^2 + y^2), t = atan2(y, x),
///                 M = R diag(hr^-2, ht^-2, hz^-2) R^T, R the rotation about z by t (first column
///                 (cos t, sin t, 0): radial), hr = h0 + 2 (h - h0) |r - 0.5|, ht = hz = h.
///                 On the axis r = 0 we take t = 0; the metric there is isotropic anyway
///                 (hr(0) = h = ht), so the choice does not matter.
/// The benchmark values are h0 = 0.001, h = 0.1. Outside the unit box the formulas are
/// evaluated as written (sizes keep growing linearly).
#pragma once

#include "metric/MetricField.h"

#include <string>

namespace metricalign
{

enum class AnalyticMetricKind
{
  Uniform,
  CubeLinear,
  Polar1
};

/// \brief One of the benchmark metrics as a MetricField (stateless, thread-safe).
class AnalyticMetric final : public MetricField
{
public:
  /// Throws std::invalid_argument unless h0 > 0 and h > 0 (both finite).
  AnalyticMetric(AnalyticMetricKind kind, double h0 = 0.001, double h = 0.1);

  /// Metric at p, from the closed-form entries (no eigen-decomposition).
  Metric at(const Vec3& p) const;
  /// Same as at(); the hint is ignored.
  Metric evaluate(const Vec3& p, int* hint) const override;

  AnalyticMetricKind kind() const { return Kind; }
  double h0() const { return H0; }
  double h() const { return H; }

private:
  AnalyticMetricKind Kind;
  double H0;
  double H;
};

/// "uniform", "cube-linear", "polar-1" (exact, lower case). Returns false (kind untouched)
/// for any other name.
bool parseAnalyticMetricKind(const std::string& name, AnalyticMetricKind& kind);

/// The name parseAnalyticMetricKind accepts for `kind`.
const char* analyticMetricName(AnalyticMetricKind kind);

} // namespace metricalign
