#include "quality/Statistic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace metricalign
{

std::size_t nearestRank(double percent, std::size_t n)
{
  const double r = std::ceil(percent / 100.0 * static_cast<double>(n));
  return std::min(n, std::max<std::size_t>(1, static_cast<std::size_t>(std::max(0.0, r))));
}

Statistic computeStatistic(const std::vector<double>& values)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Statistic s{ nan, nan, nan, nan, nan, nan, nan, nan, 0 };
  std::vector<double> x;
  x.reserve(values.size());
  double sum = 0.0;
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      x.push_back(v);
      sum += v;
    }
  }
  const std::size_t n = x.size();
  s.count = n;
  if (n == 0)
  {
    return s;
  }
  s.mean = sum / static_cast<double>(n);
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  s.min = *lo;
  s.max = *hi;
  // Select the ranks from the median outwards: each selection only needs to look at the
  // part left unsorted by the previous one.
  const std::size_t k05 = nearestRank(5, n) - 1;
  const std::size_t k25 = nearestRank(25, n) - 1;
  const std::size_t k50 = nearestRank(50, n) - 1;
  const std::size_t k75 = nearestRank(75, n) - 1;
  const std::size_t k95 = nearestRank(95, n) - 1;
  const auto at = [&x](std::size_t k) { return x.begin() + static_cast<std::ptrdiff_t>(k); };
  const auto select = [&](std::size_t lo, std::size_t k, std::size_t hi) {
    if (k >= lo && k < hi)
    {
      std::nth_element(at(lo), at(k), at(hi));
    }
    return x[k];
  };
  s.p50 = select(0, k50, n);
  s.p25 = select(0, k25, k50);
  s.p05 = select(0, k05, k25);
  s.p75 = select(k50 + 1, k75, n);
  s.p95 = select(k75 + 1, k95, n);
  return s;
}

} // namespace metricalign
