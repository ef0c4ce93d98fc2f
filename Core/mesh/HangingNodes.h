/// \file HangingNodes.h
/// \brief Hanging nodes of a non-conforming input: boundary points of a tet mesh that lie on a
/// boundary triangle they are not a vertex of.
///
/// A cell whose face does not carry the points of its finer neighbours' faces (a hanging-node
/// hexahedral grid, an adaptive solver's refinement interface written without polyhedra)
/// leaves both sides of that face on the boundary of the tetrahedralised input: an internal
/// crack, which a mesher keeps as boundary. The finer side's extra points then lie on the
/// coarser side's triangles, which is what is looked for.
#pragma once

#include "mesh/TetMesh.h"

#include <cstddef>

namespace metricalign
{

struct HangingNodes
{
  std::size_t count = 0; ///< boundary points on a boundary triangle not their own
  int example = -1;      ///< the smallest such point id (-1: none)
};

/// Points within `relative` x (bounding-box diagonal) of a boundary triangle they are not a
/// vertex of, and farther than that from its vertices.
HangingNodes findHangingNodes(const TetMesh& mesh, double relative = 1e-9);

} // namespace metricalign
