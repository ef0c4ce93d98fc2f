/// \file Statistic.h
/// \brief Summary statistics of a sample: min, mean, max and nearest-rank percentiles.
///
/// Percentile p (in percent) of n sorted values x_1 <= ... <= x_n is x_r with the nearest rank
///   r = max(1, ceil(p / 100 * n)).
/// Non-finite values (NaN, inf) are skipped; `count` is the number of finite values. An empty
/// sample gives NaN everywhere and count 0.
#pragma once

#include <cstddef>
#include <vector>

namespace metricalign
{

struct Statistic
{
  double min;
  double mean;
  double max;
  double p05;
  double p25;
  double p50;
  double p75;
  double p95;
  std::size_t count;
};

/// O(n): a one-level radix select (16 key bits) then nth_element inside the few buckets holding
/// the wanted ranks; the mean is summed in input order (deterministic).
Statistic computeStatistic(const std::vector<double>& values);

/// Nearest rank (1-based) of percentile p among n values.
std::size_t nearestRank(double percent, std::size_t n);

} // namespace metricalign
