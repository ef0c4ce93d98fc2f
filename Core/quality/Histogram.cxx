#include "quality/Histogram.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace metricalign
{

Histogram makeHistogram(
  std::string name, const std::vector<double>& values, double lower, double upper, int bins)
{
  const int n = std::max(1, bins);
  Histogram h;
  h.name = std::move(name);
  h.binLower.resize(n);
  h.binUpper.resize(n);
  h.counts.assign(n, 0);
  const double width = (upper - lower) / n;
  for (int i = 0; i < n; ++i)
  {
    h.binLower[i] = lower + i * width;
    h.binUpper[i] = i + 1 == n ? upper : lower + (i + 1) * width;
  }
  const double scale = width > 0.0 ? 1.0 / width : 0.0;
  for (double v : values)
  {
    if (!std::isfinite(v))
    {
      continue;
    }
    const double position = (v - lower) * scale;
    const int bin = position <= 0.0 ? 0 : position >= n ? n - 1 : static_cast<int>(position);
    ++h.counts[bin];
  }
  return h;
}

} // namespace metricalign
