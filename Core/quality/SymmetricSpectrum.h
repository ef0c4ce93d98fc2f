/// \file SymmetricSpectrum.h
/// \brief Eigenvalue-only algebra of symmetric 3x3 tensors: closed-form eigenvalues, spectral
/// projections and quadratic forms of exp(S), without eigenvectors.
///
/// For a symmetric S (VTK order) shifted to B = S - tau I, tau = tr(S)/3, with eigenvalues
/// mu_0 >= mu_1 >= mu_2 (trigonometric closed form) and a vector v, everything below is a
/// combination of the three scalars s0 = v.v, s1 = v.Bv, s2 = Bv.Bv:
/// - squared projection on the eigenvector of mu_i (mu_i simple):
///     (r_i.v)^2 = (s2 - (mu_j + mu_k) s1 + mu_j mu_k s0) / ((mu_i - mu_j)(mu_i - mu_k));
/// - v^T exp(B) v by Newton interpolation of exp on the eigenvalues (stable for close ones):
///     f0 s0 + f01 (s1 - mu_0 s0) + f012 (s2 - (mu_0 + mu_1) s1 + mu_0 mu_1 s0),
///   f0 = e^mu_0, f01 = e[mu_0, mu_1], f012 = e[mu_0, mu_1, mu_2] (divided differences).
/// This costs a fraction of an eigen-decomposition. Accuracy: absolute errors of order
/// eps |B|^2 / gap^2 |v|^2 on projections (gap between mu_i and the others) and
/// eps |B|^2 e^(mu_0) |v|^2 on the quadratic form; enough for angles and lengths unless the
/// eigenvalue ratio of exp(S) exceeds ~1e8.
#pragma once

#include "metric/Metric.h"

namespace metricalign
{

/// Eigenvalues of a symmetric tensor, descending.
Vec3 symmetricEigenvalues(const Metric& s);

/// S = tau I + B with tau = tr(S)/3; mu = eigenvalues of B (descending).
struct ShiftedSpectrum
{
  Metric b;
  double tau = 0.0;
  Vec3 mu = Vec3::Zero();
  /// s0 = v.v, s1 = v.Bv, s2 = Bv.Bv.
  Vec3 forms(const Vec3& v) const
  {
    const Vec3 bv(b[0] * v[0] + b[3] * v[1] + b[5] * v[2], b[3] * v[0] + b[1] * v[1] + b[4] * v[2],
      b[5] * v[0] + b[4] * v[1] + b[2] * v[2]);
    return Vec3(v.squaredNorm(), v.dot(bv), bv.squaredNorm());
  }
};

ShiftedSpectrum shiftedSpectrum(const Metric& s);

/// Largest batch of shiftedSpectra().
constexpr int kSpectrumBatch = 4;

/// out[i] = shiftedSpectrum(s[i]) for i < n <= kSpectrumBatch, bit for bit. The spectrum is a
/// long chain of dependent divisions and square roots; a batch runs its chains side by side
/// (interleaved, vectorised where the CPU allows), which is several times faster per tensor.
/// Throws std::invalid_argument for n outside [0, kSpectrumBatch].
void shiftedSpectra(const Metric* s, int n, ShiftedSpectrum* out);

/// v -> v^T exp(B) v (= e^-tau v^T exp(S) v) for the tensor given to expQuadraticForm().
struct ExpQuadraticForm
{
  ShiftedSpectrum spectrum;
  double f0 = 1.0;
  double f01 = 1.0;
  double f012 = 0.5;
  double operator()(const Vec3& v) const;
};

ExpQuadraticForm expQuadraticForm(const Metric& s);

/// expQuadraticForm() of the tensor whose shifted spectrum is given (same result).
ExpQuadraticForm expQuadraticForm(const ShiftedSpectrum& spectrum);

/// exp(B) = c0 I + c1 B + c2 B^2 as a tensor (the Newton form expanded; same round-off order as
/// ExpQuadraticForm, cheaper when many vectors are measured).
Metric expOfShifted(const ExpQuadraticForm& form);

/// v^T S v for a symmetric tensor in VTK order (inline: hot in the quality loops).
inline double quadraticForm(const Metric& s, const Vec3& v)
{
  return s[0] * v[0] * v[0] + s[1] * v[1] * v[1] + s[2] * v[2] * v[2] +
    2.0 * (s[3] * v[0] * v[1] + s[4] * v[1] * v[2] + s[5] * v[0] * v[2]);
}

/// e[a, b] = (e^a - e^b) / (a - b), stable for a close to b.
double expDividedDifference(double a, double b);

} // namespace metricalign
