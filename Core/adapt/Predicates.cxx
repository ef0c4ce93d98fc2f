#include "adapt/Predicates.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace metricalign
{

int orient3dSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const double bx = b[0] - a[0], by = b[1] - a[1], bz = b[2] - a[2];
  const double cx = c[0] - a[0], cy = c[1] - a[1], cz = c[2] - a[2];
  const double dx = d[0] - a[0], dy = d[1] - a[1], dz = d[2] - a[2];
  const double cydz = cy * dz, czdy = cz * dy;
  const double czdx = cz * dx, cxdz = cx * dz;
  const double cxdy = cx * dy, cydx = cy * dx;
  const double det = bx * (cydz - czdy) + by * (czdx - cxdz) + bz * (cxdy - cydx);
  const double permanent = std::abs(bx) * (std::abs(cydz) + std::abs(czdy)) +
    std::abs(by) * (std::abs(czdx) + std::abs(cxdz)) + std::abs(bz) * (std::abs(cxdy) + std::abs(cydx));
  const double bound = orient3dErrorBound(permanent);
  if (det > bound)
  {
    return 1;
  }
  if (det < -bound)
  {
    return -1;
  }
  return 0;
}

bool isSoundTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  if (!isPositiveTet(a, b, c, d))
  {
    return false;
  }
  const double l2 = std::max({ (b - a).squaredNorm(), (c - a).squaredNorm(), (d - a).squaredNorm(),
    (c - b).squaredNorm(), (d - b).squaredNorm(), (d - c).squaredNorm() });
  const double l = std::sqrt(l2);
  return tetVolume(a, b, c, d) >= kFlatTetRatio * l2 * l;
}

} // namespace metricalign
