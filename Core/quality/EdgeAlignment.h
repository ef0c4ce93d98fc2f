/// \file EdgeAlignment.h
/// \brief Angle between an edge and the principal frame of a metric, measured in metric space.
///
/// With M = R diag(lambda) R^T, the edge vector v maps to e = diag(lambda)^(1/2) R^T v, so
/// |e| is the metric length and e's components are along the principal axes scaled by the sizes.
/// The angle is that between e and the nearest eigenspace of M:
///   angle = arccos( max_S |P_S e| / |e| ),
/// S ranging over the eigenspaces. Eigenvalues whose ratio is <= tieRatio (consecutive in the
/// sorted order) form one eigenspace: three distinct -> three axes (angle <= 54.74 deg); two tied
/// -> a plane and an axis; all tied -> the whole space (angle 0). The angle is evaluated as
/// atan2(|e - P_S e|, |P_S e|) for accuracy near 0. A zero-length edge has no angle (NaN).
///
/// For an edge between two vertex metrics, M is their log-Euclidean mean
///   M_e = exp((log M_a + log M_b) / 2),
/// whose eigenvalues are exp(mu) for the eigenvalues mu of the mean logarithm (same frame),
/// so one symmetric eigen-decomposition of the mean log gives both.
#pragma once

#include "metric/Metric.h"
#include "quality/SymmetricSpectrum.h"

namespace metricalign
{

/// Principal frame of a metric given through its logarithm: M = R diag(exp(mu)) R^T,
/// mu descending (so the first axis carries the largest eigenvalue / smallest size).
struct LogFrame
{
  Vec3 mu;
  Mat3 R;
};

/// Eigen-decomposition of a symmetric (log) tensor in VTK order. Closed form, with a fallback
/// to the iterative solver when the closed form's basis is not orthonormal to 1e-8.
LogFrame logFrame(const Metric& logTensor);

/// M = R diag(exp(mu)) R^T of a frame.
Metric metricOf(const LogFrame& frame);

/// Alignment angle (degrees) of v with the frame; see the file comment.
double alignmentAngleDeg(const LogFrame& frame, const Vec3& v, double tieRatio = 1.01);

/// Same angle for the metric exp(logTensor), computed from eigenvalues and spectral projections
/// only (SymmetricSpectrum.h): several times cheaper than logFrame() + alignmentAngleDeg(),
/// equal up to round-off (~1e-5 deg near 0 for eigenvalue ratios of 1e4).
double alignmentAngleDegFromLog(const Metric& logTensor, const Vec3& v, double tieRatio = 1.01);

/// Fast path core: the metric is exp(tau I + B) for the shifted spectrum `sp`; logTie =
/// ln(tieRatio) (callers measuring many edges compute it once).
double alignmentAngleDegFromSpectrum(const ShiftedSpectrum& sp, const Vec3& v, double logTie);

/// Alignment angle (degrees) of v in a constant metric.
double alignmentAngleDeg(const Metric& metric, const Vec3& v, double tieRatio = 1.01);

/// Alignment angle (degrees) of the edge v = b - a with the log-Euclidean mean of the end
/// metrics, given by their logarithms (logOf(M_a), logOf(M_b)). Uses the fast path.
double edgeAlignmentDeg(const Metric& logA, const Metric& logB, const Vec3& v, double tieRatio = 1.01);

} // namespace metricalign
