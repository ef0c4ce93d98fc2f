/// \file EdgeLengthLimits.h
/// \brief Metric edge-length limits that a local operation may not push an edge beyond.
///
/// Used when a conforming input is adapted in place: smoothing and swaps then keep edges
/// within the collapse / split bands instead of creating work (or damage) those operators
/// cannot undo later in the cycle. Default: no limit.
#pragma once

#include <algorithm>

namespace metricalign
{

struct EdgeLengthLimits
{
  double shortest = 0.0;
  double longest = 1e300;

  bool active() const { return shortest > 0.0 || longest < 1e300; }
  /// A new edge of length l is allowed.
  bool allows(double l) const { return l >= shortest && l <= longest; }
  /// An existing edge of length `before` may become `after`: within the limits, or no
  /// further outside them than it was.
  bool allowsChange(double before, double after) const
  {
    return after >= std::min(shortest, before) && after <= std::max(longest, before);
  }
};

} // namespace metricalign
