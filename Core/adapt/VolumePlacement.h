/// \file VolumePlacement.h
/// \brief Advancing-front / advancing-point volume point placement in metric space.
///
/// Standard and aligned: the front starts as the (adapted) boundary faces, seen from inside;
/// each front face proposes its point (PointPlacement.h); an accepted point is inserted with a
/// metric Delaunay cavity, and the cavity's outer faces, seen from beyond, join the front.
/// Orthogonal (right-angle advancing point): the front is a queue of points, starting with the
/// boundary points; each proposes its six unit steps along the local principal directions and
/// every accepted point joins the queue, so points grow as a lattice in metric space.
/// Candidates outside the domain or closer than the minimum distance to a point are refused.
/// FIFO order everywhere: deterministic.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Runs the placement of ctx.options.placement; returns the number of points inserted.
std::size_t placeVolumePoints(AdaptContext& ctx);

} // namespace metricalign
