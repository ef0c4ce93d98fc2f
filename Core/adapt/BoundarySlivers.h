/// \file BoundarySlivers.h
/// \brief Removal of flat tets whose vertices all lie on a curved boundary (ridge slivers).
///
/// Kept ridges force such tets: a ridge that turns at every input vertex keeps all its
/// vertices, so three consecutive ridge vertices (nearly collinear) and one surface vertex
/// form a tet with a nearly degenerate boundary triangle (a, v, b) (v the middle vertex).
/// Volume swaps cannot touch it (its faces are tagged) and the surface flip of
/// LocalReconnection refuses it: that flip asks both boundary faces to be coplanar within
/// 2 degrees, and the normal of a degenerate triangle is arbitrary. Two surface operations
/// that keep every ridge edge and corner remove it here:
///  - a curved-surface flip of a non-ridge boundary edge (a, b) into the edge (r0, rk) joining
///    its two boundary faces' apexes, the open shell re-triangulated for max-min quality;
///  - a peel of a tet with two boundary faces of one patch meeting at a non-ridge edge: the
///    tet is removed and its two other faces become the boundary.
/// Both replace the surface pair by the other pair of faces of the tet T = (a, b, r0, rk), and
/// only where the surface barely moves, by either measure (relative to maxDeviation):
///   d = 6 |V(T)| / |(b - a) x (rk - r0)| <= maxDeviation * min(|ab|, |r0 rk|)
/// (T is thin: a sliver's pair is nearly flat), or the new edge's midpoint is no farther from
/// the input surface than max(the farthest edge midpoint of the old pair, maxDeviation *
/// |r0 rk|) (strongly curved patches, where every chord is off the surface). Pairs coplanar within 2 degrees are left to
/// swapBoundaryEdge (LocalReconnection.h).
#pragma once

#include "adapt/AdaptContext.h"

namespace metricalign
{

struct BoundarySliverRules
{
  /// Surface deviation allowed, relative to the edges (see above). 0.01: on the twisted box
  /// (complexity 6000, standard) 0.02 gave no better min Q and a farther surface (max 0.017).
  double maxDeviation = 0.01;
  /// Smallest angle (degrees) kept between a new boundary face's normal and the old pair's.
  double maxNormalTurnDeg = 30.0;
  /// A flip must raise the worst tet of the shell by this fraction.
  double minGain = 1e-3;
};

/// Curved-surface flip of boundary edge (a, b) (not a ridge, two domain-boundary faces of one
/// tag, shell of 2..7 tets); true if done.
bool flipBoundaryEdge(AdaptContext& ctx, int a, int b, const BoundarySliverRules& rules);

/// Peels tet t if two of its faces are domain-boundary faces of one tag sharing a non-ridge
/// edge and its two other faces are interior; true if done.
bool peelBoundaryTet(AdaptContext& ctx, int t, const BoundarySliverRules& rules);

/// One sweep over tets below quality `below` with at least three boundary vertices, worst
/// first: peel, else flip one of their boundary edges. Returns the number of operations done.
std::size_t boundarySliverSweep(AdaptContext& ctx, double below, const BoundarySliverRules& rules = {});

} // namespace metricalign
