/// \file LatticePlacement.h
/// \brief Metric-orthogonal (right-angle advancing point) volume placement.
///
/// One seed per connected component (the centroid of its tet of densest metric), with a
/// principal frame e0, e1, e2 (e0 the smallest size; inside a tied eigenspace a canonical
/// basis: the coordinate axis most orthogonal to the distinct direction, projected).
/// - Straight frames: a curvilinear lattice with one canonical path per node. A sheet of rows
///   along the integral curves of e1, each extended along e2, then fibres from every sheet
///   node along the integral curves of e0. Each step is s metric units (s = orthogonalSpacing)
///   by the midpoint rule, x' = x + s h(x_m) d(x_m), x_m = x + (s/2) h(x) d(x), with d the
///   principal direction nearest the carried one (PointPlacement.h principalDirectionNear).
///   Nodes are inserted coarse sub-lattice first (indices multiples of 16, 8, 4, 2, then the
///   rest; each level by lattice distance from the seed) so that every cavity stays local,
///   with a 0.2%-of-a-step deterministic jitter (general position); nodes of even index sum
///   are "heavy" in the power cavity test, so each cell splits into 4 right-corner tets and
///   1 regular tet. Nodes within half a step (metric) of the boundary are refused; the coarse
///   input's interior points are removed between levels.
/// - Frames that turn by more than 10 deg over the sheet (curved layers, e.g. polar-1): the
///   point-local flood, each point proposing x +- s h_k e_k along its own principal axes.
///   Before insertion, nodes whose row meets a wall at a right angle nearer than 0.7 steps
///   are refused, and the wall's surface points move onto the rows' traces
///   (LatticeWallTraces.h), so that the wall layer splits into right-corner tets too.
/// Then tets with an edge > 4 re-seed a point-local flood. A second fill (MeshAdapter.h,
/// "refill") grows from the first fill's seeds, so its traces are the first's. Deterministic.
#pragma once

#include "adapt/AdaptContext.h"
#include "adapt/MeshOptimization.h"

namespace metricalign
{

struct LatticeFill
{
  std::size_t inserted = 0; ///< points inserted
  /// Set (> 0) when the straight lattice stopped before its re-seeding because this share of
  /// the edges between its own nodes is longer than 10 (kMaxOwnFarEdgeShare): the metric
  /// changes too fast across a lattice step, and the caller undoes the lattice.
  double stoppedAtFarShare = 0.0;
};

/// Metric length above which an edge is a far connection: a lattice that connected leaves few.
constexpr double kFarEdgeLength = 10.0;

/// Share of the mesh's edges between two vertices for which `counted(v)` holds that are longer
/// than kFarEdgeLength.
template <class Counted>
double farEdgeShare(AdaptContext& ctx, Counted counted)
{
  std::vector<std::array<int, 2>> edges;
  ctx.mesh.edges(edges);
  std::size_t total = 0, far = 0;
  for (const auto& e : edges)
  {
    if (counted(e[0]) && counted(e[1]))
    {
      ++total;
      far += ctx.edgeLength(e[0], e[1]) > kFarEdgeLength ? 1 : 0;
    }
  }
  return total ? static_cast<double>(far) / static_cast<double>(total) : 0.0;
}

/// Share of the straight lattice's own edges (both ends lattice nodes) longer than 10 above
/// which it stops before re-seeding. On the robustness sweep's inputs connected lattices stay
/// at or below 0.34%, but one that connected after its re-seeding reached 3.6% before it (the
/// cube-linear box with its coarse points removed in another order), and a failing slab 1.3
/// units thick only 4.6%: the early stop is kept for the clear failures, such as a 10^4:1
/// layer graded over 60 steps (11.3%, whose re-seeding took 16 s of a lattice then undone;
/// it connects since the coarse points' removal keeps a floor) or a 40:1 metric jump (20%).
constexpr double kMaxOwnFarEdgeShare = 0.08;

LatticeFill placeLattice(AdaptContext& ctx);

/// Optimisation bands that keep the lattice (repair only what leaves [0.4, 2.5] or is poor).
OptimizationBands latticeOptimizationBands();

/// Optimisation bands for the point-local flood: halfway between the lattice's and the
/// standard ones (its right angles hold only locally, so the lattice's wide bands kept more
/// misfit than structure), still without mean-driven smoothing.
OptimizationBands floodOptimizationBands();

} // namespace metricalign
