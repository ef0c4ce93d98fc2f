/// \file Smoothing.h
/// \brief Metric-space vertex smoothing: move a vertex towards the point from which its edges
/// would have unit metric length and its tets be regular; accept if the worst quality of its
/// ball improves (or, for a ball already above a floor, if its mean improves above the floor).
///
/// Target: the mean of two points. (1) x_u = (1/n) sum_j (x_j + (x - x_j) / l_j) over the
/// neighbours j, l_j the metric length of edge (x, x_j): each neighbour proposes the point at
/// unit length along the current edge. (2) x_r = the mean over the ball's tets of the ideal
/// apex over the face opposite x (the apex of the unit regular tet in the metric at x).
/// Trials x + w (x* - x) for w = 1, 1/2, 1/4; surface vertices are projected back onto their
/// input patch, ridge vertices onto the ridge; corners never move.
#pragma once

#include "adapt/AdaptContext.h"
#include "adapt/EdgeLengthLimits.h"

namespace metricalign
{

struct SmoothingRules
{
  /// A ball whose worst quality is >= meanAbove may move for a better mean quality as long as
  /// its worst stays above meanAbove (> 1: never).
  double meanAbove = 2.0;
  /// No move takes an edge of the vertex out of these (or further out than it was).
  EdgeLengthLimits lengths;
};

/// Tries to move vertex v by the rules; true if it moved.
bool smoothVertex(AdaptContext& ctx, int v, const SmoothingRules& rules);

/// Moves v away from `other` (within its constraint: patch, ridge run) so that edge (v, other)
/// reaches metric length `target`, for a short edge no collapse could remove (its collapse
/// would make a tet below the floor). Trials at the full, half and quarter move; accepted
/// when no tet of the ball drops below min(its worst, minQuality) and no other edge of v
/// ends shorter than `target` unless it already was, and then no shorter than it was. True
/// if v moved.
bool lengthenEdge(AdaptContext& ctx, int v, int other, double target, double minQuality);

/// One sweep over the vertices of tets below qualityBelow (in id order) whose ball changed
/// since the previous sweep. Returns the number moved.
std::size_t smoothingSweep(AdaptContext& ctx, double qualityBelow, const SmoothingRules& rules);

} // namespace metricalign
