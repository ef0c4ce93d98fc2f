/// \file BoundarySurface.h
/// \brief Boundary faces of a tetrahedral mesh (faces with no neighbour), oriented outward.
#pragma once

#include "mesh/TetMesh.h"

#include <array>
#include <vector>

namespace metricalign
{

/// \brief A boundary face and the tet side it comes from.
struct BoundaryFace
{
  std::array<int, 3> vertices; ///< outward for a positive tet (right-hand normal)
  int tet;                     ///< owning tet
  int localFace;               ///< face index in the tet (opposite local vertex)
};

/// Boundary triangles, in (tet, local face) order, outward-oriented for positive tets.
std::vector<std::array<int, 3>> extractBoundaryFaces(
  const TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours);

/// Same, keeping the owning tet and local face of each triangle.
std::vector<BoundaryFace> extractBoundaryFaceSides(
  const TetMesh& mesh, const std::vector<std::array<int, 4>>& neighbours);

} // namespace metricalign
