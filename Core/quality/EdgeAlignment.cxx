#include "quality/EdgeAlignment.h"

#include "quality/SymmetricSpectrum.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace metricalign
{

namespace
{

constexpr double kRadToDeg = 57.29577951308232;

/// Angle between e and the eigenspace with squared projection `proj2` >= complement `comp2`.
double angleDeg(double proj2, double comp2)
{
  return proj2 > 0.0 ? std::atan(std::sqrt(comp2 / proj2)) * kRadToDeg : 0.0;
}

} // namespace

LogFrame logFrame(const Metric& logTensor)
{
  const Mat3 a = logTensor.matrix();
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(a);
  Mat3 vecs = solver.eigenvectors();
  Vec3 ev = solver.eigenvalues();
  // The closed form can lose orthonormality for nearly repeated eigenvalues.
  if ((vecs.transpose() * vecs - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-8 ||
    !std::isfinite(ev.sum()))
  {
    solver.compute(a);
    vecs = solver.eigenvectors();
    ev = solver.eigenvalues();
  }
  // Eigen sorts ascending; we store descending like MetricEigen.
  LogFrame f;
  for (int i = 0; i < 3; ++i)
  {
    f.mu[i] = ev[2 - i];
    f.R.col(i) = vecs.col(2 - i);
  }
  return f;
}

Metric metricOf(const LogFrame& frame)
{
  return Metric::fromEigen(frame.mu.array().exp(), frame.R);
}

double alignmentAngleDeg(const LogFrame& frame, const Vec3& v, double tieRatio)
{
  const Vec3 w = frame.R.transpose() * v;
  double e2[3];
  for (int i = 0; i < 3; ++i)
  {
    // (exp(mu/2) w)^2 = exp(mu) w^2
    e2[i] = std::exp(frame.mu[i]) * w[i] * w[i];
  }
  const double norm2 = e2[0] + e2[1] + e2[2];
  if (!(norm2 > 0.0) || !std::isfinite(norm2))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double logTie = std::log(tieRatio);
  const bool tie01 = frame.mu[0] - frame.mu[1] <= logTie;
  const bool tie12 = frame.mu[1] - frame.mu[2] <= logTie;
  if (tie01 && tie12)
  {
    return 0.0;
  }
  if (tie01)
  {
    const double plane = e2[0] + e2[1];
    return plane >= e2[2] ? angleDeg(plane, e2[2]) : angleDeg(e2[2], plane);
  }
  if (tie12)
  {
    const double plane = e2[1] + e2[2];
    return plane >= e2[0] ? angleDeg(plane, e2[0]) : angleDeg(e2[0], plane);
  }
  int best = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (e2[i] > e2[best])
    {
      best = i;
    }
  }
  return angleDeg(e2[best], e2[(best + 1) % 3] + e2[(best + 2) % 3]);
}

double alignmentAngleDegFromLog(const Metric& logTensor, const Vec3& v, double tieRatio)
{
  return alignmentAngleDegFromSpectrum(shiftedSpectrum(logTensor), v, std::log(tieRatio));
}

double alignmentAngleDegFromSpectrum(const ShiftedSpectrum& sp, const Vec3& v, double logTie)
{
  const Vec3& mu = sp.mu;
  const Vec3 s = sp.forms(v);
  if (!(s[0] > 0.0) || !std::isfinite(s[0] + s[1] + s[2]))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const bool tie01 = mu[0] - mu[1] <= logTie;
  const bool tie12 = mu[1] - mu[2] <= logTie;
  if (tie01 && tie12)
  {
    return 0.0;
  }
  // (r_i.v)^2 for a simple eigenvalue mu_i.
  const auto projection = [&](int i) {
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    const double q = (s[2] - (mu[j] + mu[k]) * s[1] + mu[j] * mu[k] * s[0]) /
      ((mu[i] - mu[j]) * (mu[i] - mu[k]));
    return std::clamp(q, 0.0, s[0]);
  };
  if (tie01 || tie12)
  {
    // Axis a alone; plane {p, p'} holds the two tied eigenvalues (p the smaller index).
    const int a = tie01 ? 2 : 0;
    const int p = tie01 ? 0 : 1;
    const double qa = projection(a);
    // On the plane, exp is the linear interpolant through (mu_p, mu_q), q = p + 1:
    // |P e|^2 = e^mu_q (s0 - qa) + e[mu_p, mu_q] (v.B(I - P_a)v - mu_q (s0 - qa)).
    // mu sums to 0, so e^mu_a = 1 / (e^mu_p e^mu_q): one exp and one expm1 in all.
    const double gap = mu[p] - mu[p + 1];
    const double eq = std::exp(mu[p + 1]);
    const double em = std::expm1(gap);
    const double divided = gap > 0.0 ? eq * (em / gap) : eq;
    const double axis = qa / (eq * eq * (1.0 + em));
    const double rest = s[0] - qa;
    const double plane =
      std::max(0.0, eq * rest + divided * (s[1] - mu[a] * qa - mu[p + 1] * rest));
    return plane >= axis ? angleDeg(plane, axis) : angleDeg(axis, plane);
  }
  // mu sums to 0 (the spectrum is of the trace-free part): e^mu_2 = 1 / (e^mu_0 e^mu_1).
  const double w0 = std::exp(mu[0]);
  const double w1 = std::exp(mu[1]);
  const double e2[3] = { w0 * projection(0), w1 * projection(1), projection(2) / (w0 * w1) };
  int best = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (e2[i] > e2[best])
    {
      best = i;
    }
  }
  return angleDeg(e2[best], e2[(best + 1) % 3] + e2[(best + 2) % 3]);
}

double alignmentAngleDeg(const Metric& metric, const Vec3& v, double tieRatio)
{
  return alignmentAngleDeg(logFrame(logOf(metric)), v, tieRatio);
}

double edgeAlignmentDeg(const Metric& logA, const Metric& logB, const Vec3& v, double tieRatio)
{
  Metric mean;
  for (int i = 0; i < 6; ++i)
  {
    mean[i] = 0.5 * (logA[i] + logB[i]);
  }
  return alignmentAngleDegFromLog(mean, v, tieRatio);
}

} // namespace metricalign
