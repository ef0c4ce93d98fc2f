/// \file SurfaceAdaptation.h
/// \brief Adapts the boundary surface to the metric restricted to it, as volume operations.
///
/// Boundary edges longer than sqrt 2 (metric) are split at their metric midpoint, the point
/// projected onto the input patch or ridge (longest first, repeated until none is left); then
/// boundary edges shorter than 1/sqrt 2 are collapsed along the surface (never through a
/// corner, ridge points only along their ridge). Every step keeps all tets certainly positive.
/// Nothing happens with keepInputBoundary.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

void adaptSurface(AdaptContext& ctx);

/// Boundary edges (edges of tagged faces), sorted.
void boundaryEdges(const MutableTetMesh& mesh, std::vector<std::array<int, 2>>& out);

} // namespace metricalign
