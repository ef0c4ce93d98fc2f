/// \file MultiscaleMetric.h
/// \brief Multiscale Lp metric of the continuous-mesh framework (Loseille & Alauzet), scaled to
/// a target complexity, with size/anisotropy bounds, gradation and several fields.
///
/// Per field and point, with |H| = R diag(|lambda_i|) R^T the absolute Hessian and
/// a = 1/(2p + 3):
///   M = D det(|H|)^(-a) |H|,
/// the metric minimising the Lp norm of the P1 interpolation error at a given complexity
///   C(M) = integral of sqrt(det M)  ~  sum over tets of |V| * mean of sqrt(det M_i) at its
/// vertices (the same approximation as Core/quality).
///
/// Floor by h_max: an eigenvalue of |H| too small to be resolved (that would give a size larger
/// than h_max, in particular 0) is replaced by the value t for which that direction gets exactly
/// the size h_max once det(|H|) includes t: with F the floored directions and
/// K = D prod_{i not in F} |lambda_i|^(-a), t = (h_max^-2 / K)^(1 / (1 - a |F|)); F grows until no
/// other direction falls below h_max^-2. A zero Hessian therefore gives M = h_max^-2 I, and a
/// rank-1 Hessian (a planar layer) stays finite. Such points are counted.
///
/// Scaling: D is found by a safeguarded secant iteration on log D (C is non-decreasing in D,
/// and C ~ D^(3/2) away from the bounds) with the bounds (h_min, h_max, maximum anisotropy,
/// MetricBounds.h), the intersection of the fields and, last, the gradation (MetricGradation.h)
/// applied at every step, until |C / C_target - 1| <= tolerance. Several fields: each field is
/// first scaled alone to the target (D_k), then M = bounds(intersection of D D_k M_k) and the
/// common D is iterated. When the bounds make the target unreachable (C_target below
/// volume / h_max^3 or above volume / h_min^3) the nearest reachable metric is returned with
/// reached = false and a message.
///
/// Vertices: a target vertex count N is converted with kVerticesPerComplexity = sqrt(2):
/// a unit mesh of regular tetrahedra has 6 sqrt(2) = 8.49 tets per unit of complexity and
/// tetrahedral meshes have about 6 tets per vertex, so N ~ sqrt(2) C.
#pragma once

#include "common/Progress.h"
#include "mesh/TetMesh.h"
#include "metric/HessianRecovery.h"
#include "metric/Metric.h"

#include <cstddef>
#include <string>
#include <vector>

namespace metricalign
{

/// Vertices of a unit mesh per unit of complexity (see the file comment).
constexpr double kVerticesPerComplexity = 1.4142135623730951;
/// Tetrahedra of a unit mesh per unit of complexity (regular unit tets: 6 sqrt(2)).
constexpr double kTetsPerComplexity = 8.485281374238570;

struct MultiscaleOptions
{
  double p = 2.0;                 ///< Lp norm, in [1, 1e3] (large p tends to L-infinity)
  double targetComplexity = 1000; ///< > 0
  double hMin = 0.0;              ///< smallest size (0: none)
  double hMax = 0.0;              ///< largest size (0: automatic, the bounding-box diagonal)
  double maxAnisotropy = 0.0;     ///< largest size ratio (0: none), else >= 1
  double gradation = 0.0;         ///< beta > 1 for gradation, 0: none
  double tolerance = 1e-3;        ///< relative complexity tolerance of the iteration
  int maxIterations = 100;
  /// Refuse targets whose predicted tet count kTetsPerComplexity * C exceeds this...
  double maxPredictedTets = 1e8;
  bool allowLarge = false; ///< ...unless this is set
};

struct MultiscaleResult
{
  bool ok = true;      ///< false on invalid options or input (metrics empty, see message)
  bool reached = true; ///< complexity within tolerance of the target
  std::string message; ///< error, or notes (zero Hessian, unreachable target)
  std::vector<Metric> metrics;
  double complexity = 0.0; ///< achieved C
  double targetComplexity = 0.0;
  double predictedVertices = 0.0; ///< kVerticesPerComplexity * C
  double scale = 0.0;             ///< final D
  double hMaxUsed = 0.0;          ///< the h_max applied (automatic value when 0 was given)
  int iterations = 0;
  std::size_t flooredPoints = 0;     ///< (point, field) pairs with an eigenvalue floored by h_max
  std::size_t zeroHessianPoints = 0; ///< (point, field) pairs with a zero Hessian (size h_max)
  std::size_t flatFields = 0;        ///< fields whose Hessian is zero everywhere (ignored)
};

/// Complexity of a metric field given at the points: sum_t |V_t| mean_i sqrt(det M_i).
double metricComplexity(const TetMesh& mesh, const std::vector<Metric>& metrics);

/// The multiscale metric of one or more Hessian fields (one tensor per mesh point each).
/// `fieldRanges[k]` = max - min of field k's values (to decide that a recovered Hessian is
/// round-off of a linear or constant field: |H| diag^2 <= 1e-8 range); may be empty (then every
/// field with a non-zero Hessian counts). When every field is flat the result is the uniform
/// metric h_max^-2 I (h_max as given, or the size that meets the target when h_max is
/// automatic), with a message saying so.
MultiscaleResult computeMultiscaleMetric(const TetMesh& mesh,
  const std::vector<std::vector<SymmetricTensor>>& hessians, const std::vector<double>& fieldRanges,
  const MultiscaleOptions& options, ProgressObserver* progress = nullptr);

} // namespace metricalign
