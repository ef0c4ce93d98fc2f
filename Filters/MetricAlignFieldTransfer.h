/// \file MetricAlignFieldTransfer.h
/// \brief Carrying every point and cell array of a source grid over to a target grid (the VTK
/// side of Core/transfer/FieldTransfer.h), keeping array names, types and component names.
///
/// Point arrays: linear (barycentric) interpolation in the source tet containing the target
/// point (nearest boundary point outside); integer and char arrays take the value of the
/// source vertex of largest weight instead (ids and labels must not be averaged).
/// Cell arrays: the value of the source cell containing the target cell's vertex centroid.
/// Non-numeric arrays (strings) are skipped. Active attributes (scalars, vectors, tensors...)
/// of the source stay active on the target unless the target already has one.
#pragma once

#include "common/Progress.h"
#include "mesh/BackgroundMesh.h"
#include "mesh/CellTetrahedralizer.h"

#include <string>
#include <vector>

class vtkUnstructuredGrid;

namespace metricalign
{

struct FieldTransferOptions
{
  /// Replace target arrays of the same name (otherwise the target's own arrays win and the
  /// shadowed source arrays are not interpolated at all; with nothing left to carry, target
  /// points or cells are not even located, so the report then counts no outside points).
  bool overwrite = false;
  /// Array names never transferred (point and cell).
  std::vector<std::string> skip;
};

/// What was transferred (for messages and tests).
struct FieldTransferReport
{
  int pointArrays = 0;
  int cellArrays = 0;
  std::size_t outsidePoints = 0; ///< target points outside the source (nearest value used)
  double maxDistance = 0.0;
};

/// `cells` is the tetrahedralisation of `source` (toCoreTetrahedra) and `sourceMesh` the
/// background mesh built on cells.mesh (its metrics are not used). Throws AbortedError.
FieldTransferReport transferFields(vtkUnstructuredGrid* source, const TetrahedralizeResult& cells,
  const BackgroundMesh& sourceMesh, vtkUnstructuredGrid* target,
  const FieldTransferOptions& options = {}, ProgressObserver* progress = nullptr);

/// Same, building the tetrahedralisation and the background mesh of `source` itself.
/// Returns false with a message when the source has no 3D cells.
bool transferFields(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target,
  const FieldTransferOptions& options, FieldTransferReport& report, std::string& message,
  ProgressObserver* progress = nullptr);

} // namespace metricalign
