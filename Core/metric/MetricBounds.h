/// \file MetricBounds.h
/// \brief Clamping a metric's sizes and anisotropy, and measuring the range of a field.
///
/// With M = R diag(lambda) R^T and sizes h_i = lambda_i^(-1/2):
///   1. h_i <- min(max(h_i, hMin), hMax)   (hMax wins if hMin > hMax);
///   2. lambda_i <- max(lambda_i, lambda_max / maxAnisotropy^2), so that the size ratio
///      h_max / h_min = sqrt(lambda_max / lambda_min) <= maxAnisotropy. The small size is
///      kept and the large sizes shrink (a bound never coarsens the mesh).
/// Eigenvectors are kept.
#pragma once

#include "metric/Metric.h"

#include <cstddef>
#include <limits>

namespace metricalign
{

struct MetricBounds
{
  double hMin = 0.0;                                              ///< smallest size (0: none)
  double hMax = std::numeric_limits<double>::infinity();          ///< largest size
  double maxAnisotropy = std::numeric_limits<double>::infinity(); ///< largest size ratio, >= 1
};

/// Applies the size bounds, then the anisotropy bound (see the file comment).
/// maxAnisotropy < 1 is treated as 1 (isotropic).
Metric applyBounds(const Metric& m, const MetricBounds& b);

/// Range of a field: smallest and largest size over all metrics, and the largest
/// per-metric size ratio h_max / h_min. For count == 0: hMin = hMax = 0, maxAnisotropy = 1.
struct MetricRange
{
  double hMin = 0.0;
  double hMax = 0.0;
  double maxAnisotropy = 1.0;
};

MetricRange measureRange(const Metric* metrics, std::size_t count);

} // namespace metricalign
