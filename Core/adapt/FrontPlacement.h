/// \file FrontPlacement.h
/// \brief Advancing-front volume point placement in metric space (standard and aligned).
///
/// The front starts as the (adapted) boundary faces, seen from inside; each front face
/// proposes its point (PointPlacement.h: the ideal point along the face's metric normal, or
/// along the principal direction nearest it); an accepted point is inserted with a metric
/// Delaunay cavity, and the new point's faces, seen from its new tets, join the front.
/// Candidates outside the domain or closer than the minimum distance to a point are refused.
/// FIFO order: deterministic.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Returns the number of points inserted.
std::size_t placeFromFrontFaces(AdaptContext& ctx, bool aligned);

} // namespace metricalign
