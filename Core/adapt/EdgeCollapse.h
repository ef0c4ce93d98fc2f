/// \file EdgeCollapse.h
/// \brief Collapse of vertex a onto vertex b (a disappears), respecting the boundary model.
///
/// Allowed moves: interior a onto anything; surface a along a boundary edge of its patch;
/// ridge a along a ridge edge; corners never move. Topology: the link condition (common
/// neighbours of a and b are exactly the shell's other vertices; on the boundary, common
/// boundary neighbours are exactly the apexes of the two boundary faces of ab). Geometry:
/// every new tet certainly positive with quality > minQuality, new edges from b no longer than
/// maxLength.
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

/// Collapses a onto b; true on success.
bool collapseEdge(AdaptContext& ctx, int a, int b, double minQuality, double maxLength);
/// Same with the ball of a already walked (MutableTetMesh::ball order): callers trying
/// several b for one a walk it once (a refused collapse leaves the mesh untouched). When
/// given, `blockingTet` receives the tet of the ball that refused it by quality (else -1).
bool collapseEdge(AdaptContext& ctx, int a, int b, double minQuality, double maxLength,
  const std::vector<int>& ballA, int* blockingTet = nullptr);

/// Collapses edge (a, b) onto its metric midpoint (b moves there, a disappears) when both
/// ends are interior, or both on one surface patch with (a, b) a boundary edge of it (the
/// midpoint then projected onto the patch, b's tets keeping their volume to 1%); the same
/// geometric checks cover b's other tets. A short edge between two well-placed vertices
/// merges halfway where each end collapse would distort the far side.
bool collapseEdgeAtMidpoint(AdaptContext& ctx, int a, int b, double minQuality, double maxLength);

/// Removes edge (a, b): at its midpoint, else a onto b, else b onto a (the order the
/// optimisation's short-edge pass uses); true on success.
bool collapseShortEdge(AdaptContext& ctx, int a, int b, double minQuality, double maxLength);

/// True when a may move onto b along (a, b) by the boundary rules above (no geometry check).
bool collapseAllowedByBoundary(AdaptContext& ctx, int a, int b);

} // namespace metricalign
