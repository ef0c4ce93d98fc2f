#include "quality/SymmetricSpectrum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace metricalign
{

namespace
{

/// Eigenvalues of a trace-free symmetric tensor, descending.
Vec3 traceFreeEigenvalues(const Metric& b)
{
  const double offDiagonal = b[3] * b[3] + b[4] * b[4] + b[5] * b[5];
  const double p2 = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + 2.0 * offDiagonal) / 6.0;
  if (!(p2 > 0.0))
  {
    return Vec3::Zero();
  }
  const double p = std::sqrt(p2);
  // det(B / p) / 2 is the cosine of 3 phi; clamp the round-off outside [-1, 1].
  const double det = b[0] * (b[1] * b[2] - b[4] * b[4]) - b[3] * (b[3] * b[2] - b[4] * b[5]) +
    b[5] * (b[3] * b[4] - b[1] * b[5]);
  const double r = std::clamp(det / (2.0 * p2 * p), -1.0, 1.0);
  // B / p has the eigenvalues x = 2 cos(phi + 2 pi k / 3), the roots of x^3 - 3x - 2r = 0.
  // Solve the extreme root that is simple (largest for r >= 0, else the smallest, by symmetry
  // x -> -x) by Newton from a quadratic first guess (error < 1.5e-3; 3 steps reach round-off,
  // the root is in [sqrt3, 2] where the cubic is convex and f' >= 6), then deflate to
  // y^2 + x y + x^2 - 3 = 0. About 1.5x faster than acos + cos, same accuracy.
  const double ra = std::abs(r);
  double x = 1.7320508075688772 + ra * (0.3263 - 0.0591 * ra);
  for (int i = 0; i < 3; ++i)
  {
    const double x2 = x * x;
    x -= (x * (x2 - 3.0) - 2.0 * ra) / (3.0 * (x2 - 1.0));
  }
  const double root = std::sqrt(std::max(0.0, 12.0 - 3.0 * x * x));
  const double low = -0.5 * (x + root);
  const double mid = 0.5 * (root - x);
  const bool flip = r < 0.0;
  const double largest = p * (flip ? -low : x);
  const double smallest = p * (flip ? -x : low);
  const double middle = p * (flip ? -mid : mid);
  return Vec3(largest, std::clamp(middle, smallest, largest), smallest);
}

/// traceFreeEigenvalues() of kSpectrumBatch tensors, lane by lane with the same operations in
/// the same order (so the same roundings); lanes whose p2 is not positive give 0 at the end
/// instead of returning early.
void traceFreeEigenvaluesBatch(const double (&b)[6][kSpectrumBatch], Vec3* out, int n)
{
  constexpr int L = kSpectrumBatch;
  double p2[L], p[L], r[L], ra[L], x[L];
  for (int l = 0; l < L; ++l)
  {
    const double offDiagonal = b[3][l] * b[3][l] + b[4][l] * b[4][l] + b[5][l] * b[5][l];
    p2[l] = (b[0][l] * b[0][l] + b[1][l] * b[1][l] + b[2][l] * b[2][l] + 2.0 * offDiagonal) / 6.0;
  }
  for (int l = 0; l < L; ++l)
  {
    p[l] = std::sqrt(p2[l] > 0.0 ? p2[l] : 1.0);
  }
  for (int l = 0; l < L; ++l)
  {
    const double det = b[0][l] * (b[1][l] * b[2][l] - b[4][l] * b[4][l]) -
      b[3][l] * (b[3][l] * b[2][l] - b[4][l] * b[5][l]) + b[5][l] * (b[3][l] * b[4][l] - b[1][l] * b[5][l]);
    r[l] = std::clamp(det / (2.0 * p2[l] * p[l]), -1.0, 1.0);
    ra[l] = std::abs(r[l]);
    x[l] = 1.7320508075688772 + ra[l] * (0.3263 - 0.0591 * ra[l]);
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int l = 0; l < L; ++l)
    {
      const double x2 = x[l] * x[l];
      x[l] -= (x[l] * (x2 - 3.0) - 2.0 * ra[l]) / (3.0 * (x2 - 1.0));
    }
  }
  for (int l = 0; l < n; ++l)
  {
    if (!(p2[l] > 0.0))
    {
      out[l] = Vec3::Zero();
      continue;
    }
    const double root = std::sqrt(std::max(0.0, 12.0 - 3.0 * x[l] * x[l]));
    const double low = -0.5 * (x[l] + root);
    const double mid = 0.5 * (root - x[l]);
    const bool flip = r[l] < 0.0;
    const double largest = p[l] * (flip ? -low : x[l]);
    const double smallest = p[l] * (flip ? -x[l] : low);
    const double middle = p[l] * (flip ? -mid : mid);
    out[l] = Vec3(largest, std::clamp(middle, smallest, largest), smallest);
  }
}

} // namespace

void shiftedSpectra(const Metric* s, int n, ShiftedSpectrum* out)
{
  if (n < 0 || n > kSpectrumBatch)
  {
    throw std::invalid_argument("shiftedSpectra: batch size outside [0, kSpectrumBatch]");
  }
  double b[6][kSpectrumBatch] = {};
  for (int l = 0; l < n; ++l)
  {
    ShiftedSpectrum& sp = out[l];
    sp.tau = (s[l][0] + s[l][1] + s[l][2]) / 3.0;
    sp.b = s[l];
    for (int i = 0; i < 3; ++i)
    {
      sp.b[i] -= sp.tau;
    }
    for (int k = 0; k < 6; ++k)
    {
      b[k][l] = sp.b[k];
    }
  }
  Vec3 mu[kSpectrumBatch];
  traceFreeEigenvaluesBatch(b, mu, n);
  for (int l = 0; l < n; ++l)
  {
    out[l].mu = mu[l];
  }
}

Vec3 symmetricEigenvalues(const Metric& s)
{
  const ShiftedSpectrum sp = shiftedSpectrum(s);
  return sp.mu + Vec3::Constant(sp.tau);
}

ShiftedSpectrum shiftedSpectrum(const Metric& s)
{
  ShiftedSpectrum sp;
  sp.tau = (s[0] + s[1] + s[2]) / 3.0;
  sp.b = s;
  for (int i = 0; i < 3; ++i)
  {
    sp.b[i] -= sp.tau;
  }
  sp.mu = traceFreeEigenvalues(sp.b);
  return sp;
}

namespace
{

/// e[a, b] from e^a and e^b: the plain quotient when |a - b| is large enough not to cancel.
double expDividedDifference(double a, double b, double ea, double eb)
{
  const double d = a - b;
  if (std::abs(d) > 0.5)
  {
    return (ea - eb) / d;
  }
  return d == 0.0 ? eb : eb * (std::expm1(d) / d);
}

} // namespace

double expDividedDifference(double a, double b)
{
  return expDividedDifference(a, b, std::exp(a), std::exp(b));
}

ExpQuadraticForm expQuadraticForm(const Metric& s)
{
  return expQuadraticForm(shiftedSpectrum(s));
}

ExpQuadraticForm expQuadraticForm(const ShiftedSpectrum& spectrum)
{
  ExpQuadraticForm q;
  q.spectrum = spectrum;
  const Vec3& mu = q.spectrum.mu;
  const double e0 = std::exp(mu[0]);
  const double e1 = std::exp(mu[1]);
  q.f0 = e0;
  q.f01 = expDividedDifference(mu[0], mu[1], e0, e1);
  const double spread = mu[0] - mu[2];
  if (spread > 1e-6)
  {
    // mu sums to 0 (B is trace-free), so e^mu_2 needs no exp.
    q.f012 = (q.f01 - expDividedDifference(mu[1], mu[2], e1, 1.0 / (e0 * e1))) / spread;
  }
  else
  {
    // All three nearly equal: e[a,b,c] -> e^m / 2; the error multiplies a term O(spread^2).
    q.f012 = 0.5 * std::exp((mu[0] + mu[1] + mu[2]) / 3.0);
  }
  return q;
}

double ExpQuadraticForm::operator()(const Vec3& v) const
{
  const Vec3 s = spectrum.forms(v);
  const Vec3& mu = spectrum.mu;
  return f0 * s[0] + f01 * (s[1] - mu[0] * s[0]) +
    f012 * (s[2] - (mu[0] + mu[1]) * s[1] + mu[0] * mu[1] * s[0]);
}

} // namespace metricalign

namespace metricalign
{

Metric expOfShifted(const ExpQuadraticForm& q)
{
  const Vec3& mu = q.spectrum.mu;
  const Metric& b = q.spectrum.b;
  const double c2 = q.f012;
  const double c1 = q.f01 - c2 * (mu[0] + mu[1]);
  const double c0 = q.f0 - q.f01 * mu[0] + c2 * mu[0] * mu[1];
  // B^2 of a symmetric B, VTK order (XX, YY, ZZ, XY, YZ, XZ).
  const double b2[6] = { b[0] * b[0] + b[3] * b[3] + b[5] * b[5],
    b[3] * b[3] + b[1] * b[1] + b[4] * b[4], b[5] * b[5] + b[4] * b[4] + b[2] * b[2],
    b[0] * b[3] + b[3] * b[1] + b[5] * b[4], b[3] * b[5] + b[1] * b[4] + b[4] * b[2],
    b[0] * b[5] + b[3] * b[4] + b[5] * b[2] };
  Metric e;
  for (int i = 0; i < 6; ++i)
  {
    e[i] = c1 * b[i] + c2 * b2[i] + (i < 3 ? c0 : 0.0);
  }
  return e;
}

} // namespace metricalign
