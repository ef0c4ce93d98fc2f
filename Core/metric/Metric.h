/// \file Metric.h
/// \brief Symmetric positive-definite 3x3 metric tensor and its basic algebra.
///
/// Storage order (the only one used in Core): VTK/ParaView tensor order
///   m = (XX, YY, ZZ, XY, YZ, XZ).
/// Sizes: an eigenvalue lambda of M corresponds to the size h = lambda^(-1/2).
#pragma once

#include <Eigen/Dense>

#include <array>

namespace metricalign
{

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Eigen-decomposition of a metric: M = R diag(lambda) R^T.
/// Eigenvalues are sorted in descending order (so sizes ascend: the first axis is
/// the direction of the smallest size); columns of R are unit eigenvectors.
struct MetricEigen
{
  Vec3 lambda;
  Mat3 R;
  /// Sizes h_i = lambda_i^(-1/2), ascending.
  Vec3 sizes() const { return lambda.cwiseSqrt().cwiseInverse(); }
};

/// \brief SPD metric tensor in VTK storage order (XX, YY, ZZ, XY, YZ, XZ).
struct Metric
{
  std::array<double, 6> m{ { 1.0, 1.0, 1.0, 0.0, 0.0, 0.0 } };

  Metric() = default;
  explicit Metric(const std::array<double, 6>& values)
    : m(values)
  {
  }
  Metric(double xx, double yy, double zz, double xy, double yz, double xz)
    : m{ { xx, yy, zz, xy, yz, xz } }
  {
  }

  static Metric fromMatrix(const Mat3& a);
  /// M = h^-2 I.
  static Metric isotropic(double h);
  /// M = R diag(h^-2) R^T for sizes h along the columns of R.
  static Metric fromSizes(const Vec3& h, const Mat3& R);
  /// M = R diag(lambda) R^T.
  static Metric fromEigen(const Vec3& lambda, const Mat3& R);

  Mat3 matrix() const;
  double determinant() const;
  /// v^T M v (squared length of v in this constant metric).
  double lengthSquared(const Vec3& v) const;
  double length(const Vec3& v) const;

  double operator[](int i) const { return m[i]; }
  double& operator[](int i) { return m[i]; }
};

/// Sorted eigen-decomposition (descending eigenvalues). Closed-form solver: fast,
/// accurate to ~1e-12 relative for well-scaled input.
MetricEigen decompose(const Metric& metric);

/// Matrix logarithm and exponential of a symmetric tensor via its eigen-decomposition.
/// log is defined for SPD input only; exp returns an SPD metric.
Metric logOf(const Metric& metric);
Metric expOf(const Metric& logMetric);

/// UGAWG edge length between points a and b carrying metrics Ma, Mb:
/// l_a = sqrt(v^T Ma v), l_b = sqrt(v^T Mb v), v = b - a,
/// l = (l_a - l_b) / ln(l_a / l_b), or (l_a + l_b)/2 when |l_a - l_b| <= 1e-3 * max(l_a,l_b).
double edgeLength(const Metric& ma, const Metric& mb, const Vec3& v);
/// Same formula from the two end lengths.
double edgeLengthFromEnds(double la, double lb);

/// Volume of tetrahedron (p0..p3) in the constant metric M: V_M = V * sqrt(det M),
/// with V the signed Euclidean volume (positive for right-handed p1-p0, p2-p0, p3-p0).
double metricVolume(const Metric& metric, const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3);

/// Signed Euclidean volume of a tetrahedron.
double tetVolume(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3);

} // namespace metricalign
