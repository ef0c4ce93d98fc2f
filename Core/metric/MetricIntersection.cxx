#include "metric/MetricIntersection.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

namespace
{

double anisotropyRatio(const MetricEigen& e)
{
  return e.lambda[0] / std::max(e.lambda[2], 1e-300);
}

/// C = D^(-1/2) R^T B R D^(-1/2), i.e. A^(-1/2) B A^(-1/2) expressed in A's eigenframe.
/// Working in that frame turns A^(+-1/2) into a diagonal scaling: no extra round-off
/// from forming the square-root matrices.
Mat3 reducedMatrix(const MetricEigen& aEigen, const Metric& b)
{
  const Vec3 invSqrt = aEigen.lambda.cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Mat3 bFrame = aEigen.R.transpose() * b.matrix() * aEigen.R;
  return invSqrt.asDiagonal() * bFrame * invSqrt.asDiagonal();
}

Metric intersectInFrame(const MetricEigen& aEigen, const Metric& b)
{
  const MetricEigen c = decompose(Metric::fromMatrix(reducedMatrix(aEigen, b)));
  const Vec3 lambda = c.lambda.cwiseMax(1.0);
  const Mat3 reduced = c.R * lambda.asDiagonal() * c.R.transpose();
  const Vec3 sqrtA = aEigen.lambda.cwiseMax(0.0).cwiseSqrt();
  const Mat3 frame = sqrtA.asDiagonal() * reduced * sqrtA.asDiagonal();
  return Metric::fromMatrix(aEigen.R * frame * aEigen.R.transpose());
}

} // namespace

Metric intersect(const Metric& a, const Metric& b)
{
  if (a.m == b.m)
  {
    return a;
  }
  const MetricEigen ea = decompose(a);
  const MetricEigen eb = decompose(b);
  // The reduction frame is scaled by A^(-1/2): the closer A is to isotropic, the less
  // that scaling amplifies round-off (an isotropic A makes it an exact scalar).
  if (anisotropyRatio(eb) < anisotropyRatio(ea))
  {
    return intersectInFrame(eb, a);
  }
  return intersectInFrame(ea, b);
}

double maxLengthRatioSquared(const MetricEigen& aEigen, const Metric& b)
{
  return decompose(Metric::fromMatrix(reducedMatrix(aEigen, b))).lambda[0];
}

} // namespace metricalign
