#include "MetricAlignMergeBlocks.h"

#include "vtkAppendFilter.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <vector>

namespace metricalign
{

namespace
{
bool hasVolumeCells(vtkDataSet* block)
{
  for (vtkIdType c = 0; c < block->GetNumberOfCells(); ++c)
  {
    if (vtkCellTypes::GetDimension(static_cast<unsigned char>(block->GetCellType(c))) == 3)
    {
      return true;
    }
  }
  return false;
}

/// The block as an unstructured grid with its own attribute containers (arrays shared).
vtkSmartPointer<vtkUnstructuredGrid> asGrid(vtkDataSet* block)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (auto* ug = vtkUnstructuredGrid::SafeDownCast(block))
  {
    grid->ShallowCopy(ug);
    return grid;
  }
  vtkNew<vtkAppendFilter> convert; // image, rectilinear, structured blocks
  // Implicit points (an image's) are computed in double: kept so, not rounded to float.
  convert->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  convert->AddInputData(block);
  convert->Update();
  grid->ShallowCopy(convert->GetOutput());
  return grid;
}
/// Blocks of faces only (triangles, quads, 3- and 4-gons): boundary patches.
bool hasFaceCells(vtkDataSet* block)
{
  for (vtkIdType c = 0; c < block->GetNumberOfCells(); ++c)
  {
    const int type = block->GetCellType(c);
    if (type == VTK_TRIANGLE || type == VTK_QUAD ||
      (type == VTK_POLYGON && block->GetCell(c)->GetNumberOfPoints() <= 4))
    {
      return true;
    }
  }
  return false;
}

/// A patch face on the volume's points.
struct PatchFace
{
  int type; ///< VTK_TRIANGLE or VTK_QUAD
  std::array<vtkIdType, 4> ids;
  int tag;
};

/// The patches' triangles and quads on the volume's points (found within 1e-10 of the
/// bounding-box diagonal; a face with a point not found is left out and counted), each tagged
/// with the patch's own `boundaryArray` value when every patch has that array, else with the
/// patch's ordinal.
std::vector<PatchFace> matchPatchFaces(vtkUnstructuredGrid* volume,
  const std::vector<vtkDataSet*>& patches, const char* boundaryArray, std::size_t& unmatched)
{
  bool allTagged = true;
  for (vtkDataSet* patch : patches)
  {
    allTagged = allTagged && patch->GetCellData()->GetArray(boundaryArray) != nullptr;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(volume);
  locator->BuildLocator();
  const double tolerance = 1e-10 * std::sqrt(volume->GetLength2());
  std::vector<PatchFace> faces;
  vtkNew<vtkIdList> pointIds;
  for (std::size_t k = 0; k < patches.size(); ++k)
  {
    vtkDataSet* patch = patches[k];
    vtkDataArray* tags = allTagged ? patch->GetCellData()->GetArray(boundaryArray) : nullptr;
    for (vtkIdType c = 0; c < patch->GetNumberOfCells(); ++c)
    {
      patch->GetCellPoints(c, pointIds);
      const vtkIdType n = pointIds->GetNumberOfIds();
      const int type = patch->GetCellType(c);
      if (!(type == VTK_TRIANGLE || type == VTK_QUAD || type == VTK_POLYGON) || n < 3 || n > 4)
      {
        continue;
      }
      PatchFace f{ n == 3 ? VTK_TRIANGLE : VTK_QUAD, {},
        tags ? static_cast<int>(tags->GetComponent(c, 0)) : static_cast<int>(k) };
      bool found = true;
      for (vtkIdType i = 0; i < n && found; ++i)
      {
        double x[3];
        patch->GetPoint(pointIds->GetId(i), x);
        double d2 = 0.0;
        f.ids[static_cast<std::size_t>(i)] =
          locator->FindClosestPointWithinRadius(tolerance, x, d2);
        found = f.ids[static_cast<std::size_t>(i)] >= 0;
      }
      if (found)
      {
        faces.push_back(f);
      }
      else
      {
        ++unmatched;
      }
    }
  }
  return faces;
}

/// A copy of the volume grid (polyhedra keep their faces) with the faces appended as cells:
/// `boundaryArray` is -1 on the volume cells and each face's tag on the faces; every other
/// cell array gets -1 on the faces (never read: only 3D cells are meshed and transferred).
vtkSmartPointer<vtkUnstructuredGrid> withFaces(
  vtkUnstructuredGrid* volume, const std::vector<PatchFace>& faces, const char* boundaryArray)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->DeepCopy(volume);
  grid->GetCellData()->RemoveArray(boundaryArray);
  const vtkIdType numVolume = volume->GetNumberOfCells();
  for (const PatchFace& f : faces)
  {
    grid->InsertNextCell(f.type, f.type == VTK_TRIANGLE ? 3 : 4, f.ids.data());
  }
  vtkCellData* cellData = grid->GetCellData();
  for (int a = 0; a < cellData->GetNumberOfArrays(); ++a)
  {
    if (vtkDataArray* array = cellData->GetArray(a))
    {
      for (std::size_t k = 0; k < faces.size(); ++k)
      {
        for (int j = 0; j < array->GetNumberOfComponents(); ++j)
        {
          array->InsertComponent(numVolume + static_cast<vtkIdType>(k), j, -1.0);
        }
      }
    }
  }
  vtkNew<vtkIntArray> boundary;
  boundary->SetName(boundaryArray);
  boundary->SetNumberOfTuples(numVolume + static_cast<vtkIdType>(faces.size()));
  boundary->FillValue(-1);
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    boundary->SetValue(numVolume + static_cast<vtkIdType>(k), faces[k].tag);
  }
  cellData->AddArray(boundary);
  return grid;
}

} // namespace

MergedBlocks mergeVolumeBlocks(
  vtkCompositeDataSet* input, const char* regionArray, const char* boundaryArray)
{
  MergedBlocks merged;
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> blocks;
  std::vector<vtkDataSet*> patches;
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(input->NewIterator());
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* block = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!block || block->GetNumberOfCells() == 0)
    {
      continue;
    }
    if (hasVolumeCells(block))
    {
      blocks.push_back(asGrid(block));
    }
    else if (boundaryArray && hasFaceCells(block))
    {
      patches.push_back(block);
    }
    else
    {
      ++merged.skippedBlocks;
    }
  }
  merged.volumeBlocks = static_cast<int>(blocks.size());
  merged.grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (blocks.empty())
  {
    for (vtkDataSet* patch : patches)
    {
      merged.unmatchedFaces += static_cast<std::size_t>(patch->GetNumberOfCells());
    }
    return merged;
  }
  bool allTagged = regionArray != nullptr;
  for (const auto& b : blocks)
  {
    allTagged = allTagged && b->GetCellData()->GetArray(regionArray) != nullptr;
  }
  merged.blockRegions = regionArray && blocks.size() > 1 && !allTagged;
  vtkNew<vtkAppendFilter> append;
  // Zones of one domain repeat their shared points exactly: merged, the zones join.
  append->MergePointsOn();
  append->SetTolerance(0.0);
  for (std::size_t k = 0; k < blocks.size(); ++k)
  {
    if (merged.blockRegions)
    {
      vtkNew<vtkIntArray> region;
      region->SetName(regionArray);
      region->SetNumberOfTuples(blocks[k]->GetNumberOfCells());
      region->FillValue(static_cast<int>(k));
      blocks[k]->GetCellData()->RemoveArray(regionArray);
      blocks[k]->GetCellData()->AddArray(region);
    }
    append->AddInputData(blocks[k]);
  }
  append->Update();
  merged.grid->ShallowCopy(append->GetOutput());
  if (!patches.empty())
  {
    merged.patchBlocks = static_cast<int>(patches.size());
    const std::vector<PatchFace> faces =
      matchPatchFaces(merged.grid, patches, boundaryArray, merged.unmatchedFaces);
    merged.grid = withFaces(merged.grid, faces, boundaryArray);
  }
  return merged;
}

} // namespace metricalign
