#include "adapt/PointPlacement.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

bool facePlacement(const std::array<Vec3, 3>& f, const Vec3& inside, const Metric& m, bool aligned, Vec3& out)
{
  const MetricEigen e = decompose(m);
  const Vec3 sq = e.lambda.cwiseMax(0.0).cwiseSqrt();
  if (!(sq.minCoeff() > 0.0))
  {
    return false;
  }
  const Mat3 L = e.R * sq.asDiagonal() * e.R.transpose();
  const Mat3 Linv = e.R * sq.cwiseInverse().asDiagonal() * e.R.transpose();
  const Vec3 g = (f[0] + f[1] + f[2]) / 3.0;
  Vec3 n = (L * (f[1] - f[0])).cross(L * (f[2] - f[0]));
  const double len = n.norm();
  if (!(len > 0.0))
  {
    return false;
  }
  n /= len;
  if (n.dot(L * (inside - g)) < 0.0)
  {
    n = -n;
  }
  if (!aligned)
  {
    out = g + kUnitTetHeight * (Linv * n);
    return true;
  }
  // In metric space the principal directions are the eigenvectors themselves.
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(n.dot(e.R.col(i))) > std::abs(n.dot(e.R.col(k))))
    {
      k = i;
    }
  }
  const double c = n.dot(e.R.col(k));
  const double d = std::min(1.0, kUnitTetHeight / std::max(std::abs(c), 1e-12));
  out = g + (c >= 0 ? 1.0 : -1.0) * d * (e.R.col(k) / sq[k]);
  return true;
}

std::array<Vec3, 6> orthogonalPlacement(const Vec3& x, const Metric& m, double spacing)
{
  const MetricEigen e = decompose(m);
  const Vec3 h = e.lambda.cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  std::array<Vec3, 6> out;
  for (int k = 0; k < 3; ++k)
  {
    const Vec3 step = spacing * h[k] * e.R.col(k);
    out[2 * k] = x + step;
    out[2 * k + 1] = x - step;
  }
  return out;
}

Vec3 principalDirectionNear(const Metric& m, const Vec3& v, double tieRatio, double& size)
{
  const MetricEigen e = decompose(m);
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(v.dot(e.R.col(i))) > std::abs(v.dot(e.R.col(k))))
    {
      k = i;
    }
  }
  // Eigenvalues are sorted: the tied eigenspace of k is a run of consecutive indices.
  int lo = k, hi = k;
  while (lo > 0 && e.lambda[lo - 1] <= tieRatio * e.lambda[lo])
  {
    --lo;
  }
  while (hi < 2 && e.lambda[hi] <= tieRatio * e.lambda[hi + 1])
  {
    ++hi;
  }
  Vec3 d = Vec3::Zero();
  for (int i = lo; i <= hi; ++i)
  {
    d += v.dot(e.R.col(i)) * e.R.col(i);
  }
  const double n = d.norm();
  if (lo == hi || !(n > 1e-6 * v.norm()))
  {
    d = v.dot(e.R.col(k)) >= 0.0 ? Vec3(e.R.col(k)) : Vec3(-e.R.col(k));
  }
  else
  {
    d /= n;
  }
  const double q = d.dot(m.matrix() * d);
  size = q > 0.0 ? 1.0 / std::sqrt(q) : 0.0;
  return d;
}

} // namespace metricalign
