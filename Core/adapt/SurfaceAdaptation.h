/// \file SurfaceAdaptation.h
/// \brief Adapts the boundary surface to the metric restricted to it, as volume operations.
///
/// Boundary edges longer than sqrt 2 (metric) are split at their metric midpoint, the point
/// projected onto the input patch or ridge (longest first, repeated until none is left); then
/// boundary edges shorter than 1/sqrt 2 are collapsed along the surface (never through a
/// corner, ridge points only along their ridge), each making no tet worse than mean ratio 1e-3
/// or than the worst tet it replaces, whichever is lower (the tets behind a refined surface
/// are the coarse input's, often needles in the metric). Once the splits have made twice the
/// predicted surface points, each split pass follows a collapse pass. Every step keeps all
/// tets certainly positive.
/// Nothing happens with keepInputBoundary.
/// The splits stop after AdaptOptions::surfaceVertexCapFactor times the surface's predicted
/// points (at least 1000; its metric area over that of a unit equilateral triangle, halved):
/// midpoint splits refine isotropically, so a metric far finer across the surface than along
/// it (10^4:1 over a coarse triangulation) would otherwise make points without end (2.3M
/// points and counting on a 10^3 box). The stats then say so (a target not met).
#include <cstddef>
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

void adaptSurface(AdaptContext& ctx);

/// Predicted point count of the adapted boundary surface: the metric area of the boundary
/// triangles (each in the mean of its vertices' metrics) over the area of a unit equilateral
/// triangle, halved (a triangulation has about twice as many triangles as points).
double predictSurfaceVertexCount(const MutableTetMesh& mesh);

/// Boundary edges (edges of tagged faces), sorted.
void boundaryEdges(const MutableTetMesh& mesh, std::vector<std::array<int, 2>>& out);

} // namespace metricalign
