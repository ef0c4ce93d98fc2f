#include "quality/Statistic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace metricalign
{

namespace
{

constexpr int kBucketBits = 16;
constexpr std::size_t kNumBuckets = std::size_t(1) << kBucketBits;
constexpr int kNumPercentiles = 5;
constexpr double kPercentiles[kNumPercentiles] = { 5, 25, 50, 75, 95 };

/// Monotone map of doubles to unsigned integers (IEEE order), so buckets of the top bits
/// partition the values in order.
std::uint64_t orderedKey(double v)
{
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (bits >> 63) ? ~bits : bits | (std::uint64_t(1) << 63);
}

std::size_t bucketOf(double v)
{
  return static_cast<std::size_t>(orderedKey(v) >> (64 - kBucketBits));
}

} // namespace

std::size_t nearestRank(double percent, std::size_t n)
{
  const double r = std::ceil(percent / 100.0 * static_cast<double>(n));
  return std::min(n, std::max<std::size_t>(1, static_cast<std::size_t>(std::max(0.0, r))));
}

Statistic computeStatistic(const std::vector<double>& values)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Statistic s{ nan, nan, nan, nan, nan, nan, nan, nan, 0 };
  // Pass 1: moments and a histogram of the top key bits (a one-level radix select).
  std::vector<std::uint32_t> bucketCount(kNumBuckets, 0);
  double sum = 0.0;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  std::size_t n = 0;
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      ++bucketCount[bucketOf(v)];
      ++n;
    }
  }
  s.count = n;
  if (n == 0)
  {
    return s;
  }
  s.mean = sum / static_cast<double>(n);
  s.min = lo;
  s.max = hi;

  // Bucket and in-bucket offset of every wanted rank; the gathered buckets get scratch slots.
  std::array<std::size_t, kNumPercentiles> rank{};
  std::array<std::size_t, kNumPercentiles> bucket{};
  std::array<std::size_t, kNumPercentiles> bucketStart{};
  for (int i = 0; i < kNumPercentiles; ++i)
  {
    rank[i] = nearestRank(kPercentiles[i], n) - 1;
  }
  std::size_t below = 0;
  int next = 0;
  for (std::size_t b = 0; b < kNumBuckets && next < kNumPercentiles; ++b)
  {
    while (next < kNumPercentiles && rank[next] < below + bucketCount[b])
    {
      bucket[next] = b;
      bucketStart[next] = below;
      ++next;
    }
    below += bucketCount[b];
  }
  std::vector<std::int8_t> slot(kNumBuckets, -1);
  std::array<std::size_t, kNumPercentiles> slotOffset{};
  std::size_t gathered = 0;
  int numSlots = 0;
  for (int i = 0; i < kNumPercentiles; ++i)
  {
    if (slot[bucket[i]] < 0)
    {
      slot[bucket[i]] = static_cast<std::int8_t>(numSlots);
      slotOffset[numSlots++] = gathered;
      gathered += bucketCount[bucket[i]];
    }
  }
  // Pass 2: gather the wanted buckets, then select inside each.
  std::vector<double> scratch(gathered);
  std::array<std::size_t, kNumPercentiles> fill = slotOffset;
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      const int k = slot[bucketOf(v)];
      if (k >= 0)
      {
        scratch[fill[k]++] = v;
      }
    }
  }
  double* result[kNumPercentiles] = { &s.p05, &s.p25, &s.p50, &s.p75, &s.p95 };
  for (int i = 0; i < kNumPercentiles; ++i)
  {
    const int k = slot[bucket[i]];
    const auto first = scratch.begin() + static_cast<std::ptrdiff_t>(slotOffset[k]);
    const auto last = first + static_cast<std::ptrdiff_t>(bucketCount[bucket[i]]);
    const auto nth = first + static_cast<std::ptrdiff_t>(rank[i] - bucketStart[i]);
    std::nth_element(first, nth, last);
    *result[i] = *nth;
  }
  return s;
}

} // namespace metricalign
