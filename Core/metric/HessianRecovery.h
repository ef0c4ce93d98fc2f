/// \file HessianRecovery.h
/// \brief Hessian of a point scalar at every point of a tetrahedral mesh, by a weighted
/// least-squares polynomial fit (cubic by default, or quadratic) over each point's neighbourhood.
///
/// At point v with neighbours j (rings of points sharing edges), with s = max_j |x_j - x_v|
/// and scaled offsets u_j = (x_j - x_v) / s, the fit solves
///   min sum_j w_j^2 ( g.u_j + 1/2 u_j^T H u_j + [cubic terms c.u_j^(3)] - (f_j - f_v) )^2,
///   w_j = 1 / |u_j|,
/// for the 3 gradient, 6 Hessian (and 10 cubic) unknowns in scaled coordinates; the Hessian
/// in world units is H / s^2. The fit interpolates f at v (it works on differences), so it
/// needs at least 9 (19) neighbours in general position. Centring and scaling keep the
/// columns of order one; the system is solved by column-pivoted Householder QR (no normal
/// equations), and its condition is estimated from the diagonal of R. A point whose largest
/// neighbourhood cannot determine a cubic falls back to the quadratic fit.
///
/// Neighbourhood growth: when the ring has fewer than `minNeighbours` points or the fit's
/// condition estimate exceeds `maxCondition`, the neighbourhood grows by one ring (2-ring,
/// then up to `maxRings`). A point whose largest neighbourhood still cannot determine a
/// quadratic is "degenerate": it takes the mean Hessian of its recovered 1-ring neighbours
/// (zero if none) and is counted.
///
/// Accuracy: a quadratic field is reproduced exactly (to round-off) at every point of any tet
/// mesh, boundary points included, because the residual of either fit is then zero. On smooth
/// fields the cubic fit's Hessian error is O(h^2) on any mesh (the first neglected Taylor
/// terms are quartic). The quadratic fit is O(h^2) only where the stencil is point-symmetric
/// (the interior of a uniform Kuhn lattice) and O(h) on general unstructured stencils (the
/// cubic Taylor terms no longer cancel). The rates are measured in the tests.
#pragma once

#include "common/Progress.h"
#include "mesh/TetMesh.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace metricalign
{

/// Symmetric 3x3 tensor in VTK order (XX, YY, ZZ, XY, YZ, XZ), not necessarily definite.
using SymmetricTensor = std::array<double, 6>;

struct HessianRecoveryOptions
{
  /// Polynomial degree of the fit: 3 (cubic, second-order Hessian on any mesh) or 2.
  int degree = 3;
  /// Grow the neighbourhood while it has fewer points than this (0: automatic, 30 for the
  /// cubic fit and 12 for the quadratic one; never below the number of unknowns).
  int minNeighbours = 0;
  /// Grow the neighbourhood while the fit's condition estimate exceeds this.
  double maxCondition = 1e6;
  /// Largest neighbourhood, in rings (>= 1).
  int maxRings = 4;
  /// Worker threads (0: all hardware threads). The result is identical for any count.
  int threads = 0;
};

struct HessianRecoveryResult
{
  bool ok = true;
  std::string message;                     ///< the error when !ok (names the point)
  std::vector<SymmetricTensor> hessians;   ///< one per mesh point
  std::size_t grownPoints = 0;             ///< points that needed more than the 1-ring
  std::size_t degeneratePoints = 0;        ///< points no neighbourhood could fit (see file comment)
  std::size_t isolatedPoints = 0;          ///< points in no tet (Hessian 0)
  std::size_t quadraticFallbackPoints = 0; ///< cubic fit impossible, quadratic used
};

/// Recovers the Hessian of `values` (one per mesh point) at every point. Errors (ok = false):
/// fewer than 4 points or no tet, a non-finite value ("point 17: value is NaN"), a tet
/// referring to a point out of range, or no point with a large enough neighbourhood
/// (a quadratic needs 9 neighbours). Throws AbortedError when the observer asks to abort.
HessianRecoveryResult recoverHessians(const TetMesh& mesh, const double* values,
  const HessianRecoveryOptions& options = {}, ProgressObserver* progress = nullptr);

/// Point-to-point adjacency (CSR): the neighbours of point i are
/// ids[offsets[i] .. offsets[i+1]), sorted ascending.
struct PointAdjacency
{
  std::vector<int> offsets;
  std::vector<int> ids;
};

/// Neighbours through tet edges. Tets must refer to points in [0, numPoints).
PointAdjacency buildPointAdjacency(const TetMesh& mesh);

} // namespace metricalign
