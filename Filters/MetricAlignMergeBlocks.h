/// \file MetricAlignMergeBlocks.h
/// \brief One domain from a composite input (multi-zone solver output: Exodus element blocks,
/// CGNS zones, OpenFOAM regions, Group Datasets).
///
/// ParaView would otherwise run the mesher once per block and return independently meshed
/// blocks that do not conform where they touch. The blocks with 3D cells are appended into one
/// grid, their shared points merged; each block becomes a region (its interfaces with the
/// other blocks are kept) unless all of them carry their own region array. Blocks of faces
/// (boundary patches) become boundary regions.
#pragma once

#include "vtkSmartPointer.h"

#include <string>

class vtkCompositeDataSet;
class vtkUnstructuredGrid;

namespace metricalign
{

struct MergedBlocks
{
  vtkSmartPointer<vtkUnstructuredGrid> grid; ///< empty when no block has 3D cells
  int volumeBlocks = 0;                      ///< blocks with 3D cells, appended
  int patchBlocks = 0;                       ///< blocks of faces only, added as boundary patches
  std::size_t unmatchedFaces = 0;            ///< patch faces with a point that no volume block has
  int skippedBlocks = 0;                     ///< other non-empty blocks (lines, points), left out
  bool blockRegions = false;                 ///< regionArray set to the block's ordinal
};

/// Appends the blocks of `input` that have 3D cells (any dataset type). When there are several
/// and `regionArray` (may be null: then none) is missing on one of them, every block's cells
/// get `regionArray` = the block's ordinal among them. With `boundaryArray` given, the blocks
/// of triangles and quads only (a reader's boundary patches, side sets) are added as 2D cells
/// on the volume's points carrying `boundaryArray` = the patch's own value when every patch
/// has that array, else its ordinal among them: the mesher keeps them as boundary regions.
MergedBlocks mergeVolumeBlocks(
  vtkCompositeDataSet* input, const char* regionArray, const char* boundaryArray = nullptr);

} // namespace metricalign
