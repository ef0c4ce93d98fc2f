/// \file SpatialOrder.h
/// \brief Renumbers a large mesh along a space-filling (Morton) curve before optimisation.
///
/// Vertices are sorted by the Morton key of their position (10 bits per axis over the
/// bounding box), tets by their smallest new vertex id: neighbours in space become neighbours
/// in memory. The placement numbers points in insertion order, a front sweeping the whole
/// boundary layer by layer, so a vertex's neighbours sat tens of thousands of ids apart.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Renumbers ctx.mesh, its boundary model and the vertex weights; returns false (and does
/// nothing) below `minTets` live tets, where the mesh fits in cache anyway.
bool reorderSpatially(AdaptContext& ctx, std::size_t minTets);

} // namespace metricalign
