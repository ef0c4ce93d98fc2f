/// \file MeshOptimization.h
/// \brief Optimisation cycle: split long edges, collapse short ones, swap, smooth.
///
/// Bands are in metric length: edges above `splitAbove` are split at their metric midpoint
/// (longest first), edges below `collapseBelow` collapsed (shortest first; an interior edge at
/// its metric midpoint if it can, else onto either end) when no new edge
/// exceeds `maxCollapsedLength` and no new tet falls below the local quality floor; then
/// reconnection sweeps on tets below `swapBelow` and smoothing of vertices of tets below
/// `smoothBelow`. Returns the number of topological changes (0: converged).
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include "adapt/AdaptContext.h"
#include "adapt/EdgeLengthLimits.h"

namespace metricalign
{

struct OptimizationBands
{
  double splitAbove = 1.4142135623730951;
  double collapseBelow = 0.7071067811865476;
  double maxCollapsedLength = 1.4142135623730951;
  /// Reconnection of tets below this quality. 0.8 rather than 0.6: mean quality +0.013 on
  /// cube-linear h0=0.001 (0.890 -> 0.903) for ~40% more optimisation time.
  double swapBelow = 0.8;
  /// Smoothing of the vertices of tets below this quality (1: every vertex whose ball changed).
  double smoothBelow = 1.0;
  /// Balls whose worst tet is at least this good are smoothed for mean quality (Smoothing.h).
  double smoothMeanAbove = 0.5;
  /// Smoothing and swaps keep edges within these. No limit by default: after a re-placement
  /// limits blocked repairs (polar-1 min Q 0.21 -> 0.006); optimizationBandsFor() sets them
  /// for inputs adapted in place.
  EdgeLengthLimits keepLengths;
  /// Smoothing sweeps per cycle. One: with the work queues a second sweep only re-moved the
  /// first one's vertices by tiny steps (cube-linear h0=0.001: same mean quality, 20% less time).
  int smoothSweeps = 1;
  /// Short edges with a boundary end that no collapse can remove are lengthened instead
  /// (Smoothing.h lengthenEdge): the orthogonal lattice's bands, whose [0.4, 2.5] is a hard
  /// target. The standard bands leave them: on standard meshes it only moved the worst tet
  /// (a Hessian metric on a twisted box: min Q 0.21 -> 0.12) for +0.2-0.6% in band.
  bool lengthenShort = false;
};

/// One cycle. After the first, each operator only revisits candidates whose surroundings
/// changed since its previous sweep (AdaptContext::sweeps, MutableTetMesh::vertexChange).
/// `stepDone`, when set, is called after each operator with the share of the cycle done
/// (by typical time: splits, collapses, swaps, smoothing), so that a progress bar moves within
/// a long cycle (90 s each on a 10M-tet mesh).
std::size_t optimizationCycle(AdaptContext& ctx, const OptimizationBands& bands,
  const std::function<void(double)>& stepDone = {});

/// Unique edges (a < b, sorted) with an end changed after clock value `since` (0: all edges).
void touchedEdges(
  const MutableTetMesh& mesh, std::uint64_t since, std::vector<std::array<int, 2>>& out);

/// (quality, tet) of the live tets below `qualityBelow`, worst first (ties by tet id).
std::vector<std::pair<double, int>> tetsBelow(AdaptContext& ctx, double qualityBelow);

/// Removes an interior vertex of each tet below `qualityBelow` (worst first) by a collapse onto
/// a neighbour (nearest first) whose new tets are all at least twice as good, at any edge
/// length. Returns the number removed.
std::size_t removeSliverVertices(AdaptContext& ctx, double qualityBelow);

/// Last resort for edges still shorter than `limits.shortest` after the cycles: a collapse
/// (midpoint, then either end) or a lengthening of a boundary end whose new tets keep quality
/// `floorQuality` and whose new edges stay within `limits.longest`. Returns the edges fixed.
std::size_t removeEdgesShorterThan(
  AdaptContext& ctx, const EdgeLengthLimits& limits, double floorQuality);

/// Last resort for edges still longer than `limits.longest` after the cycles (longest first,
/// up to three rounds): a split whose point keeps `limits.shortest` from the shell vertices
/// (the cycles keep 0.5) and whose new tets keep quality `floorQuality`, else, for an interior
/// edge, an edge swap removing it whose new tets keep that quality. Returns the edges removed.
std::size_t removeEdgesLongerThan(
  AdaptContext& ctx, const EdgeLengthLimits& limits, double floorQuality);

/// Removes the given interior vertices by collapsing each onto a neighbour (nearest first)
/// when the new tets have quality > minQuality and edges <= maxLength.
std::size_t removeVertices(
  AdaptContext& ctx, const std::vector<int>& vertices, double minQuality, double maxLength);

/// Worst tet that removing the coarse input's interior points may leave before and during the
/// front placement; the rest go after it (floor 1e-4). The placement's cavities are built on
/// the tets the removals leave, and on near-flat ones they stay local while the points they
/// would have measured lie beyond. A slab 1.3 units thick whose input has a mid-plane of
/// points (20 x 20 x 2 hexes, h = 0.015), emptied at any valid quality (mean Q 0.05 before
/// placement), got 24k points where 4.6k belong: 25 s through the CLI (one layer of hexes, no
/// interior point: 1.7 s). With the floor, and the front retrying the removals as its points
/// arrive (FrontPlacement.cxx), 5.9 s, 99.3% in band, min Q 0.50. Core benchmark (h0 =
/// 0.001, from the 10^3 box, direct, pass 1): polar-1 standard 94.0 -> 94.6% in band, min Q
/// 0.292 -> 0.297, 4.9 -> 3.5 s; orthogonal 90.0 -> 90.9%, aligned 24.7 -> 26.4%, 9.5 ->
/// 6.5 s; cube-linear orthogonal 93.3 -> 93.8%; cube-linear standard the same band and mean,
/// min Q 0.596 -> 0.561 (the sensitive figure: 0.52-0.60 for floors of 0.02-0.1).
constexpr double kCoarseRemovalFloorQuality = 0.05;

/// Removes the coarse input's interior points still in the mesh (AdaptContext::transient) as
/// removeVertices does, in up to `rounds` rounds (each on what the previous one left);
/// returns the number removed.
std::size_t removeCoarseInputPoints(AdaptContext& ctx, double minQuality, int rounds);

} // namespace metricalign
