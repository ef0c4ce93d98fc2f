/// \file MetricGradation.h
/// \brief Size-gradation control of an anisotropic metric field on a graph of points
///        (after Alauzet, "Size gradation control of anisotropic meshes", 2010).
///
/// Growth law (metric-space, exponential form): the metric M_p of point p, grown to a
/// neighbour q, is
///   M_p(q) = eta^-2 M_p,   eta = 1 + l_Mp(pq) ln(beta),
/// with l_Mp(pq) = sqrt((q-p)^T M_p (q-p)) the length of the edge in M_p. Every size of
/// M_p grows by the same factor eta (so for an isotropic size h the growth is additive:
/// h(q) = h(p) + |pq| ln(beta)); beta > 1 is the allowed growth per unit metric length
/// (to first order sizes grow at most by a factor beta per unit length).
///
/// Propagation: M_q <- M_q ∩ M_p(q) (intersection, see MetricIntersection.h), in both
/// directions of every edge. The intersection keeps M_q's directions wherever M_q is
/// already the binding constraint and blends in M_p's directions only where M_p's grown
/// ellipsoid cuts into M_q's; metrics only ever shrink (sizes never increase).
///
/// Iteration: Gauss-Seidel sweeps over the edges (alternating forward and backward order,
/// deterministic), an update being applied only when M_p(q) cuts into M_q's unit ball by
/// more than a relative 1e-3 in size, i.e. max_v sqrt(v^T M_p(q) v / v^T M_q v) > 1 + 1e-3.
/// Converged when a full sweep applies no update. On return every edge satisfies the law
/// within that tolerance: v^T M_q v >= (1 + 1e-3)^-2 v^T M_p(q) v for all v.
#pragma once

#include "common/Progress.h"
#include "metric/Metric.h"

#include <array>
#include <cstddef>
#include <vector>

namespace metricalign
{

struct GradationResult
{
  int iterations = 0;             ///< sweeps performed
  std::size_t modifiedPoints = 0; ///< points whose metric changed at least once
  bool converged = false;         ///< the last sweep changed nothing
};

/// Relative size tolerance of an update (see the file comment).
constexpr double kGradationTolerance = 1e-3;

/// Applies the growth law above in place. `points[i]` carries `metrics[i]`; `edges` are
/// pairs of point ids. Throws std::invalid_argument if beta < 1 or is not finite, if the
/// two vectors differ in size, or if an edge refers to a point out of range.
/// beta == 1 makes every connected component uniform (the intersection of its metrics).
/// With `progress`, each sweep reports its share of the sweeps (stage "gradation"; the count is
/// unknown in advance, so the share approaches 1 as they go) and the abort request is polled
/// every 64k edges: AbortedError is thrown, the metrics then graded in part.
GradationResult applyGradation(std::vector<Metric>& metrics, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 2>>& edges, double beta, int maxIterations = 100,
  ProgressObserver* progress = nullptr);

/// applyGradation over the edges of a tetrahedral mesh (`tets` index `points`).
GradationResult applyGradationOnTets(std::vector<Metric>& metrics, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 4>>& tets, double beta, ProgressObserver* progress = nullptr);

} // namespace metricalign
