/// \file Smoothing.h
/// \brief Metric-space vertex smoothing: move a vertex towards the point from which its edges
/// would have unit metric length, accept only if the worst quality of its ball improves.
///
/// Target: x* = (1/n) sum_j (x_j + (x - x_j) / l_j) over the neighbours j, l_j the metric length
/// of edge (x, x_j) - each neighbour proposes the point at unit length along the current edge.
/// Trials x + w (x* - x) for w = 1, 1/2, 1/4; surface vertices are projected back onto their
/// input patch, ridge vertices onto the ridge; corners never move.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Tries to move vertex v; true if it moved.
bool smoothVertex(AdaptContext& ctx, int v);

/// One sweep over all live vertices (in id order). Returns the number moved.
std::size_t smoothingSweep(AdaptContext& ctx, double qualityBelow);

} // namespace metricalign
