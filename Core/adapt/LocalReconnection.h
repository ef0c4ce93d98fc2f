/// \file LocalReconnection.h
/// \brief Local reconnection: edge swaps (n tets around an edge -> 2n - 4, n = 3..7; n = 3 is
/// the 3-2 swap) and face swaps (2-3).
///
/// Criterion: a reconnection is accepted when it raises the worst mean ratio of the tets it
/// replaces (max-min quality, which penalises both large and small dihedral angles), and, on
/// ties within 1%, when it lowers the summed metric Delaunay defect (sum over the new tets of
/// the squared deviation of edge lengths from 1) - the combined Delaunay-in-metric and
/// min-max-angle rule of AFLR, expressed in the measure the output is judged by. The best
/// triangulation of the ring around an edge is found by dynamic programming over the ring
/// polygon (max over triangulations of the min quality). Tagged (boundary / interface) faces
/// are never swapped by the volume swaps (surface flips are separate, within planar patches).
#pragma once

#include "adapt/AdaptContext.h"
#include "adapt/EdgeLengthLimits.h"

namespace metricalign
{

/// Best triangulation (max-min quality of the two tets on each triangle (i, k, j): (a, ri, rk,
/// rj) and (b, ri, rj, rk)) of the polygon ring[0..n-1], n <= 8, closed or open, for apexes a
/// and b; fills `added` (region `region`) when its worst tet beats oldMin * (1 + minGain).
bool bestRingTriangulation(AdaptContext& ctx, int a, int b, const std::vector<int>& ring,
  int region, double oldMin, double minGain, std::vector<NewTet>& added);

/// Replaces the open shell of boundary edge (a, b) - ring r0..rk between its two boundary faces
/// of tag `tag` - by the best triangulation of the ring when it beats the shell's worst quality
/// by `minGain` and its new edges are within `limits`; the new boundary faces (a, r0, rk) and
/// (b, r0, rk) carry `tag`. The caller has checked that the geometry allows the new edge r0-rk.
/// With `floorQuality` >= 0 the new tets need only beat that floor (a last resort).
bool replaceOpenShell(AdaptContext& ctx, int a, int b, const std::vector<int>& shell,
  const std::vector<int>& ring, int tag, double minGain,
  const EdgeLengthLimits& limits = EdgeLengthLimits{}, double floorQuality = -1.0);

/// Tries to remove edge (a, b) by an edge swap whose new edges are within `limits`; true if
/// done.
bool swapEdge(AdaptContext& ctx, int a, int b, double minGain, int startTet = -1,
  const EdgeLengthLimits& limits = EdgeLengthLimits{});

/// Removes edge (a, b) by an edge swap (or, for a boundary edge inside a planar patch, a
/// surface flip) whose new tets all beat `floorQuality`, even when they are worse than the
/// shell's (a last resort for edges the hard length range forbids), and whose new edges are
/// within `limits`; true if done.
bool removeEdgeBySwap(
  AdaptContext& ctx, int a, int b, double floorQuality, const EdgeLengthLimits& limits);

/// Surface flip as a volume operation: boundary edge (a, b) inside one planar patch (its two
/// boundary faces coplanar within 2 degrees) is replaced by the edge joining the faces' apexes;
/// the open shell is re-triangulated by the same dynamic programme. True if done.
bool swapBoundaryEdge(AdaptContext& ctx, int a, int b, double minGain, int startTet = -1);

/// Tries the 2-3 swap of face i of tet t; true if done. The new edge must be within `limits`.
bool swapFace(AdaptContext& ctx, int t, int i, double minGain,
  const EdgeLengthLimits& limits = EdgeLengthLimits{});

/// One sweep over tets with quality below `threshold`: edge swaps on their edges, then face
/// swaps on their faces, each refused if it makes an edge outside `limits`. Returns the
/// number of swaps done.
std::size_t reconnectionSweep(AdaptContext& ctx, double threshold, double minGain,
  const EdgeLengthLimits& limits = EdgeLengthLimits{});

} // namespace metricalign
