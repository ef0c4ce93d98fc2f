#include "metric/Metric.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace metricalign
{

Metric Metric::fromMatrix(const Mat3& a)
{
  // Symmetrise on the way in: callers may pass round-off asymmetric products.
  return Metric(a(0, 0), a(1, 1), a(2, 2), 0.5 * (a(0, 1) + a(1, 0)), 0.5 * (a(1, 2) + a(2, 1)),
    0.5 * (a(0, 2) + a(2, 0)));
}

Metric Metric::isotropic(double h)
{
  const double l = 1.0 / (h * h);
  return Metric(l, l, l, 0.0, 0.0, 0.0);
}

Metric Metric::fromSizes(const Vec3& h, const Mat3& R)
{
  return fromEigen(h.cwiseProduct(h).cwiseInverse(), R);
}

Metric Metric::fromEigen(const Vec3& lambda, const Mat3& R)
{
  return fromMatrix(R * lambda.asDiagonal() * R.transpose());
}

Mat3 Metric::matrix() const
{
  Mat3 a;
  a << m[0], m[3], m[5], m[3], m[1], m[4], m[5], m[4], m[2];
  return a;
}

double Metric::determinant() const
{
  // Symmetric elimination with diagonal pivoting (largest diagonal first). The cofactor
  // expansion cancels catastrophically on strongly anisotropic tensors (terms ~ lambda_max^3
  // against det ~ lambda_max * lambda_mid * lambda_min: 1% error at a 1e5 size ratio);
  // pivoted elimination is backward stable for SPD input.
  Mat3 a = matrix();
  int order[3] = { 0, 1, 2 };
  if (a(order[1], order[1]) > a(order[0], order[0]))
  {
    std::swap(order[0], order[1]);
  }
  if (a(order[2], order[2]) > a(order[0], order[0]))
  {
    std::swap(order[0], order[2]);
  }
  const int p = order[0];
  const double pivot = a(p, p);
  if (!(pivot > 0.0))
  {
    // Not SPD (no positive diagonal): the plain expansion is as good as anything here.
    return m[0] * (m[1] * m[2] - m[4] * m[4]) - m[3] * (m[3] * m[2] - m[4] * m[5]) +
      m[5] * (m[3] * m[4] - m[1] * m[5]);
  }
  const int i = order[1];
  const int j = order[2];
  const double sii = a(i, i) - a(i, p) * a(p, i) / pivot;
  const double sjj = a(j, j) - a(j, p) * a(p, j) / pivot;
  const double sij = a(i, j) - a(i, p) * a(p, j) / pivot;
  // 2x2 Schur complement, again pivoting on its larger diagonal.
  const double big = std::max(sii, sjj);
  const double small = std::min(sii, sjj);
  if (!(big > 0.0))
  {
    return pivot * (sii * sjj - sij * sij);
  }
  return pivot * big * (small - sij * sij / big);
}

double Metric::lengthSquared(const Vec3& v) const
{
  return m[0] * v[0] * v[0] + m[1] * v[1] * v[1] + m[2] * v[2] * v[2] +
    2.0 * (m[3] * v[0] * v[1] + m[4] * v[1] * v[2] + m[5] * v[0] * v[2]);
}

double Metric::length(const Vec3& v) const
{
  return std::sqrt(std::max(0.0, lengthSquared(v)));
}

MetricEigen decompose(const Metric& metric)
{
  // Scale to unit magnitude first: computeDirect loses relative accuracy on tensors
  // whose entries are far from 1 (metrics routinely span 1e-4..1e8).
  const Mat3 a = metric.matrix();
  const double scale = a.cwiseAbs().maxCoeff();
  MetricEigen result;
  if (!(scale > 0.0) || !std::isfinite(scale))
  {
    result.lambda = Vec3::Zero();
    result.R = Mat3::Identity();
    return result;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(a / scale);
  // Eigen returns ascending eigenvalues; we store descending (ascending sizes).
  const Vec3 ev = solver.eigenvalues();
  const Mat3 vecs = solver.eigenvectors();
  for (int i = 0; i < 3; ++i)
  {
    result.lambda[i] = ev[2 - i] * scale;
    result.R.col(i) = vecs.col(2 - i);
  }
  // The closed-form solver loses relative accuracy on the small eigenvalues of strongly
  // anisotropic tensors and on nearly repeated ones (non-orthonormal basis); the iterative
  // QL solver is accurate there, at a few times the cost.
  const double orthoError =
    (result.R.transpose() * result.R - Mat3::Identity()).cwiseAbs().maxCoeff();
  const bool illConditioned = result.lambda[2] < 1e-3 * result.lambda[0];
  // (A basis 3e-9 off orthonormal was seen to carry eigenvalue errors of 4e-7 relative on a
  // repeated pair, hence the tight threshold.)
  if (orthoError > 1e-10 || illConditioned)
  {
    solver.compute(a / scale);
    const Mat3 vecs2 = solver.eigenvectors();
    for (int i = 0; i < 3; ++i)
    {
      result.R.col(i) = vecs2.col(2 - i);
    }
  }
  // Rayleigh quotients: accurate to the eigenvector error squared, and exact inside a
  // repeated eigenspace whatever basis the solver chose there.
  for (int i = 0; i < 3; ++i)
  {
    result.lambda[i] = result.R.col(i).dot(a * result.R.col(i));
  }
  // Keep the documented descending order (quotients of a near-repeated pair may swap).
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int i = 0; i + 1 < 3; ++i)
    {
      if (result.lambda[i] < result.lambda[i + 1])
      {
        std::swap(result.lambda[i], result.lambda[i + 1]);
        result.R.col(i).swap(result.R.col(i + 1));
      }
    }
  }
  return result;
}

Metric logOf(const Metric& metric)
{
  MetricEigen e = decompose(metric);
  Vec3 l;
  for (int i = 0; i < 3; ++i)
  {
    l[i] = std::log(std::max(e.lambda[i], 1e-300));
  }
  return Metric::fromEigen(l, e.R);
}

Metric expOf(const Metric& logMetric)
{
  // A log tensor's eigenvalues are O(1..50) of either sign: the closed-form solver's absolute
  // accuracy is what exp() needs, so decompose()'s relative-accuracy fallback is not wanted here.
  // Only a non-orthonormal basis (nearly repeated eigenvalues) falls back to the iterative solver.
  const Mat3 a = logMetric.matrix();
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(a);
  Mat3 R = solver.eigenvectors();
  Vec3 lambda = solver.eigenvalues();
  const double orthoError = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(orthoError <= 1e-10))
  {
    solver.compute(a);
    R = solver.eigenvectors();
    lambda = solver.eigenvalues();
  }
  return Metric::fromEigen(lambda.array().exp(), R);
}

double edgeLengthFromEnds(double la, double lb)
{
  const double diff = la - lb;
  const double largest = std::max(la, lb);
  if (!(largest > 0.0))
  {
    return 0.0;
  }
  if (std::abs(diff) <= 1e-3 * largest)
  {
    return 0.5 * (la + lb);
  }
  return diff / std::log(la / lb);
}

double edgeLength(const Metric& ma, const Metric& mb, const Vec3& v)
{
  return edgeLengthFromEnds(ma.length(v), mb.length(v));
}

double tetVolume(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3)
{
  return (p1 - p0).dot((p2 - p0).cross(p3 - p0)) / 6.0;
}

double metricVolume(
  const Metric& metric, const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3)
{
  return tetVolume(p0, p1, p2, p3) * std::sqrt(std::max(0.0, metric.determinant()));
}

} // namespace metricalign
