/// \file CellTetrahedralizer.h
/// \brief Conforming split of linear VTK 3D cells (given as plain vtkCellArray-style arrays)
/// into positively oriented tetrahedra.
///
/// Rule (after Dompierre et al., "How to subdivide pyramids, prisms and hexahedra into
/// tetrahedra"): every polygonal face is fanned from its smallest global vertex id (for a quad:
/// the diagonal through the smallest id), or, when that fan has a flat triangle (a polyhedron's
/// face with a hanging node on an edge: a collinear run), from the next smallest id whose fan
/// has none. Two cells sharing a face therefore split it the same way. A cell is then coned
/// from its own smallest vertex v over the triangles of the faces that do not contain v; the
/// faces that contain v are fanned from v, which is their smallest vertex too, so the rule
/// holds on every face. For convex cells this never needs a Steiner point: tet 1, pyramid 2,
/// wedge 3, hexahedron/voxel 6, n-gonal prism 3(n-2) tets. Cells that are not strictly
/// star-shaped from v (warped or non-convex, or v in the plane of faces it is not on, or on a
/// collinear run) are instead coned from their vertex centroid, which is appended to the
/// points (a Steiner point).
///
/// VTK vertex orderings used (VTK's own, positive cells):
///   tetra   0..3, (p1-p0)x(p2-p0) points towards p3;
///   voxel   0(0,0,0) 1(1,0,0) 2(0,1,0) 3(1,1,0) 4(0,0,1) 5(1,0,1) 6(0,1,1) 7(1,1,1);
///   hexahedron 0(0,0,0) 1(1,0,0) 2(1,1,0) 3(0,1,0) then 4..7 above them;
///   wedge   base (0,1,2) with normal pointing away from (3,4,5); 3,4,5 above 0,1,2;
///   pyramid base (0,1,2,3) with normal towards the apex 4;
///   pentagonal/hexagonal prism: base 0..n-1 with normal towards the top n..2n-1.
/// Cells given with the mirrored ordering produce negative tets: they are re-oriented and
/// counted in invertedCells.
#pragma once

#include "mesh/TetMesh.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace metricalign
{

/// VTK cell type ids handled here (same values as vtkCellType.h).
enum VtkLinearCellType : unsigned char
{
  kVtkTetra = 10,
  kVtkVoxel = 11,
  kVtkHexahedron = 12,
  kVtkWedge = 13,
  kVtkPyramid = 14,
  kVtkPentagonalPrism = 15,
  kVtkHexagonalPrism = 16,
  kVtkPolyhedron = 42
};

/// \brief Cells in vtkCellArray layout: the ids of cell c are connectivity[offsets[c] ..
/// offsets[c+1]); offsets has numCells + 1 entries.
struct CellArrays
{
  const std::int64_t* offsets;
  const std::int64_t* connectivity;
  const unsigned char* types;
  std::size_t numCells;
  /// Polyhedra (type 42), VTK's face-stream layout: for a cell c with faceLocations[c] >= 0,
  /// faceStream[faceLocations[c]] is its face count, then each face as its point count and
  /// ids. Null when the cells have no polyhedra.
  const std::int64_t* faceStream = nullptr;
  const std::int64_t* faceLocations = nullptr;
  std::size_t faceStreamSize = 0;
  /// Cells another piece owns (nonzero: skipped), e.g. a parallel solver's ghost layer; null:
  /// none. Meshed as well they would overlap their owners' cells.
  const unsigned char* otherPieces = nullptr;
};

/// \brief Output tets plus what happened to the input cells.
struct TetrahedralizeResult
{
  /// Input points first (same ids, unused ones kept), then one Steiner point per cell that
  /// needed one; tets are positive.
  TetMesh mesh;
  std::vector<std::int64_t> parentCell; ///< input cell of each tet
  std::size_t skippedCells = 0;         ///< non-3D cells (vertices, lines, triangles, quads, ...)
  std::size_t otherPiecesCells = 0;     ///< cells flagged in CellArrays::otherPieces: skipped
  std::size_t unsupportedCells = 0;     ///< 3D of no known kind (a polyhedron without its faces)
  std::size_t linearisedCells = 0; ///< higher-order cells (quadratic, Lagrange, Bezier) used by
                                   ///< their corner points: curved edges and faces made straight
  std::size_t degenerateTets = 0;  ///< zero-volume or repeated-vertex tets: dropped
  std::size_t degenerateCells = 0; ///< cells with no volume at all (flat or collapsed): no tets
  std::size_t invertedCells = 0;   ///< cells whose tets came out negative: re-oriented
  std::size_t steinerPoints = 0;   ///< centroids added for non-star-shaped cells
  std::size_t badCells = 0; ///< cells that even with a centroid gave tets of both signs (their
                            ///< non-positive tets are dropped)
  std::size_t numInputPoints = 0; ///< points.size() of the input
  /// Input cell whose vertex centroid is point numInputPoints + k.
  std::vector<std::int64_t> steinerPointCells;
  std::string message; ///< human-readable summary of non-zero counts and errors
  bool ok = true;      ///< false on invalid input (point id out of range, bad offsets)
};

/// Tetrahedralises every linear 3D cell; see the file comment for the rule and orderings.
/// Tets whose volume is below 1e-12 * (cell bounding-box diagonal)^3 count as degenerate.
TetrahedralizeResult tetrahedralizeCells(const std::vector<Vec3>& points, const CellArrays& cells);

/// Number of tets the rule gives a convex, non-degenerate cell of this type (0 if unsupported).
int expectedTetCount(unsigned char vtkType);

} // namespace metricalign
