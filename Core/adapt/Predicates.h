/// \file Predicates.h
/// \brief Filtered orientation predicate: a sign is returned only when double arithmetic
/// certifies it.
///
/// orient3d(a, b, c, d) = (b - a) . ((c - a) x (d - a)) (6 x the signed volume, positive for a
/// positive tet). The error bound is Shewchuk's static-filter bound for the 3x3 determinant,
///   |err| <= (7 + 56 eps) eps * permanent,
/// where the permanent sums the absolute values of the expanded products. When |det| is below
/// the bound the sign is not certified and 0 is returned: callers treat 0 as "not strictly
/// positive" and reject the operation, so an accepted tet is always truly positive (the
/// conservative fallback of the brief; it may refuse a few valid but nearly flat tets).
#pragma once

#include "metric/Metric.h"

namespace metricalign
{

/// Static error bound of orient3d for the given permanent (|det| above it certifies the sign).
inline double orient3dErrorBound(double permanent)
{
  // The differences b - a etc. are themselves rounded: widen the static bound by a safety
  // factor so the subtraction error (relative eps on each coordinate) is covered too.
  constexpr double eps = 1.1102230246251565e-16; // 2^-53
  return 16.0 * (7.0 + 56.0 * eps) * eps * permanent;
}

/// +1 certainly positive, -1 certainly negative, 0 undecided (treat as flat).
int orient3dSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// True only when the tet (a, b, c, d) is certainly strictly positive.
inline bool isPositiveTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return orient3dSign(a, b, c, d) > 0;
}

/// Relative volume below which a new tet counts as flat: |V| < kFlatTetRatio * L^3 (L its
/// longest edge). Such tets are certainly positive yet numerically degenerate (coincident or
/// collinear points); operations refuse them like inverted tets.
constexpr double kFlatTetRatio = 1e-12;

/// True when the tet is certainly positive and not flat (V >= kFlatTetRatio L^3).
bool isSoundTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

} // namespace metricalign
