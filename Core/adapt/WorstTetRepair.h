/// \file WorstTetRepair.h
/// \brief Last resort for the few tets the optimisation cycles leave poor: their vertices
/// move to raise the worst quality of their balls, by a pattern search.
///
/// The smoothing (Smoothing.h) tries one target (unit edges and ideal apexes) at three step
/// lengths; where that target does not raise the ball's worst tet, nothing moves, and the
/// worst tets of a mesh are exactly those (e.g. points left 0.2 metric units from a wall
/// inside polar-1's layer). The search tries each principal axis of the vertex's metric,
/// both ways, at 0.3, 0.1 and 0.03 metric units, keeping every step that raises the ball's
/// worst quality, on the vertex's patch or ridge run (corners and a frozen boundary stay).
#pragma once

#include "adapt/AdaptContext.h"
#include "adapt/EdgeLengthLimits.h"

#include <cstddef>
#include <cstdint>

namespace metricalign
{

/// Pattern search for vertex v, every edge of v kept within `lengths` (or no further out
/// than it was): true if it moved (its ball's worst quality then rose).
bool raiseWorstQuality(AdaptContext& ctx, int v, const EdgeLengthLimits& lengths);

/// The vertices of tets below `qualityBelow`, worst tet first; returns the number moved.
/// With `changedSince` > 0 only tets with a vertex whose ball changed after that clock
/// (MutableTetMesh::changeClock): the search on the others would fail again.
std::size_t repairWorstTets(AdaptContext& ctx, double qualityBelow, const EdgeLengthLimits& lengths,
  std::uint64_t changedSince = 0);

/// Last resort for the tets below `qualityBelow` that moving one vertex at a time cannot
/// lift, as where the mesh folds: two vertices a few hundredths of a unit apart that share no
/// edge, every tet between them near-flat (polar-1's layer after a first pass from a coarse
/// box, Q 0.001). Each poor tet, worst first, tries its edge swaps and its face swaps (taken
/// when they raise the worst of the tets they replace), then the collapses of its edges
/// (taken when every new tet beats it); then the pattern search (repairWorstTets) on what is
/// left. In rounds, until no tet is left below or a round
/// changes nothing. New edges and moves keep within `lengths`. Returns the number of changes.
std::size_t mendPoorTets(AdaptContext& ctx, double qualityBelow, const EdgeLengthLimits& lengths);

} // namespace metricalign
