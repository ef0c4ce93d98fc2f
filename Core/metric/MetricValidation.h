/// \file MetricValidation.h
/// \brief Converting raw user tensor arrays (6 or 9 components) into validated metrics.
///
/// Layouts: 6 components are VTK's (XX, YY, ZZ, XY, YZ, XZ); 9 components are a row-major
/// 3x3 matrix (XX, XY, XZ, YX, YY, YZ, ZX, ZY, ZZ). Checks, per point, in this order:
///   1. every component finite;
///   2. (9 components) |a_ij - a_ji| <= symmetryTolerance * max_k |a_k|; within it the tensor
///      is symmetrised by averaging, beyond it the conversion fails;
///   3. positive definite: all eigenvalues > 0. With MetricRepair::ClampEigenvalues the
///      eigenvalues below floor = max(minEigenvalue, 1e-12 * lambda_max, 1e-300) are raised
///      to it (eigenvectors kept) instead; a tensor with no positive eigenvalue and no
///      explicit minEigenvalue cannot be repaired (there is no scale to repair to).
/// No scale limit is imposed: a field spanning sizes 1e-5..1e5 is valid.
#pragma once

#include "metric/Metric.h"

#include <cstddef>
#include <string>
#include <vector>

namespace metricalign
{

enum class MetricRepair
{
  Fail,            ///< a non-positive-definite tensor is an error
  ClampEigenvalues ///< raise small/negative eigenvalues to a floor and count the repair
};

struct MetricValidationOptions
{
  MetricRepair repair = MetricRepair::Fail;
  /// Allowed |a_ij - a_ji|, relative to the largest |entry| of that tensor (9 components).
  double symmetryTolerance = 1e-6;
  /// Eigenvalue floor for ClampEigenvalues; eigenvalues below
  /// max(minEigenvalue, 1e-12 * largest eigenvalue of that tensor, 1e-300) are raised to it.
  /// 0 = automatic (relative floor only).
  double minEigenvalue = 0.0;
};

struct MetricValidationResult
{
  bool ok = true;
  std::string message;              ///< empty when ok, else names the first offending point
  std::size_t repairedCount = 0;    ///< tensors whose eigenvalues were clamped
  std::size_t symmetrisedCount = 0; ///< 9-component tensors that were slightly asymmetric
};

/// Converts numPoints tensors of numComponents doubles each from `values` into `out`.
/// On failure `out` is cleared, ok = false and `message` says what and where, e.g.
/// "point 17: metric is not positive definite, eigenvalues (2, 1, -0.5)".
MetricValidationResult convertMetrics(const double* values, std::size_t numPoints,
  int numComponents, const MetricValidationOptions& options, std::vector<Metric>& out);

} // namespace metricalign
