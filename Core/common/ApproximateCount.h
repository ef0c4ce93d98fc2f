/// \file ApproximateCount.h
/// \brief A predicted count (a double from a metric integral) as text for messages.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace metricalign
{

/// "12345" below 10^15, "3.2e+20" above it, "an unbounded number" when not finite. Converting
/// a metric scaled by 10^12 to an integer type overflowed: the message read
/// "-9223372036854775808 tets".
inline std::string approximateCount(double n)
{
  if (!std::isfinite(n))
  {
    return "an unbounded number of";
  }
  std::ostringstream o;
  if (std::abs(n) < 1e15)
  {
    o << std::llround(n);
  }
  else
  {
    o.precision(2);
    o << n;
  }
  return o.str();
}

} // namespace metricalign
