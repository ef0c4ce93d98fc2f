/// \file Histogram.h
/// \brief Fixed-range histogram of a sample.
///
/// Bins split [lower, upper] uniformly; values below / above the range are counted in the
/// first / last bin so that the counts sum to the number of finite values (non-finite values
/// are skipped).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace metricalign
{

struct Histogram
{
  std::string name;
  std::vector<double> binLower;
  std::vector<double> binUpper;
  std::vector<std::int64_t> counts;
};

/// `bins` >= 1 (smaller values are treated as 1); upper > lower.
Histogram makeHistogram(
  std::string name, const std::vector<double>& values, double lower, double upper, int bins);

} // namespace metricalign
