/// \file MetricField.h
/// \brief A metric defined at every point of a domain (analytic, or interpolated on a background mesh).
#pragma once

#include "metric/Metric.h"

namespace metricalign
{

/// \brief Read-only metric field; implementations must be safe to query from many threads.
class MetricField
{
public:
  virtual ~MetricField() = default;
  /// Metric at point p. `hint` is the caller's own cache (e.g. the last containing cell of a
  /// background mesh; start it at -1), or nullptr. Implementations may ignore it.
  virtual Metric evaluate(const Vec3& p, int* hint) const = 0;
};

} // namespace metricalign
