/// \file CoincidentPoints.h
/// \brief Welding of coincident points, so that cells given with their own copies of shared
/// points (blocks appended without merging, per-zone solver export) form one conforming mesh
/// instead of meshes glued along an internal crack.
///
/// Two points are coincident when |p - q|_inf <= tolerance. Each point maps to the
/// smallest id of its coincidence group (found by splitting the points, axis by axis, into
/// runs of coordinates chained within `tolerance`, so the cost is O(n log n)); tets are rewritten through that map and tets that then repeat a
/// vertex are dropped. Points themselves are kept (unused copies are simply unreferenced).
#pragma once

#include "mesh/TetMesh.h"

#include <cstddef>
#include <vector>

namespace metricalign
{

struct WeldResult
{
  std::vector<int> canonical;     ///< per point: the id it was welded to (itself if none)
  std::size_t weldedPoints = 0;   ///< points mapped to another one
  std::size_t droppedTets = 0;    ///< tets that collapsed (repeated vertex) after welding
};

/// Map of each point to the smallest id within `tolerance` of it (transitively). tolerance
/// <= 0 welds exact duplicates only.
WeldResult findCoincidentPoints(const std::vector<Vec3>& points, double tolerance);

/// Rewrites mesh.tets through findCoincidentPoints and drops collapsed tets; `keptTets`
/// (optional) receives the old index of each remaining tet.
WeldResult weldCoincidentPoints(TetMesh& mesh, double tolerance, std::vector<std::size_t>* keptTets = nullptr);

/// A tolerance relative to the size of the points' bounding box (diagonal x relative).
double relativeWeldTolerance(const std::vector<Vec3>& points, double relative);

} // namespace metricalign
