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
#include "vtkPointData.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cmath>
#include <string>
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
  vtkNew<vtkAppendFilter> convert; // image, structured, polyhedral ... blocks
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

/// The volume grid with the patches' triangles and quads added as cells on its own points
/// (found within 1e-10 of the bounding-box diagonal; faces with a point not found are left
/// out), `boundaryArray` giving each its patch: the block's own array when every patch has one,
/// else the patch's ordinal. The volume cells get -1 there, the faces -1 in every other cell
/// array (their values are never read: only 3D cells are meshed and transferred).
vtkSmartPointer<vtkUnstructuredGrid> withPatchFaces(vtkUnstructuredGrid* volume,
  const std::vector<vtkDataSet*>& patches, const char* boundaryArray, MergedBlocks& merged)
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
  struct Face
  {
    int type;
    std::array<vtkIdType, 4> ids;
    int tag;
  };
  std::vector<Face> faces;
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
      Face f{ n == 3 ? VTK_TRIANGLE : VTK_QUAD, {},
        tags ? static_cast<int>(tags->GetComponent(c, 0)) : static_cast<int>(k) };
      bool found = true;
      for (vtkIdType i = 0; i < n && found; ++i)
      {
        double x[3];
        patch->GetPoint(pointIds->GetId(i), x);
        double d2 = 0.0;
        const vtkIdType id = locator->FindClosestPointWithinRadius(tolerance, x, d2);
        found = id >= 0;
        f.ids[static_cast<std::size_t>(i)] = id;
      }
      if (found)
      {
        faces.push_back(f);
      }
      else
      {
        ++merged.unmatchedFaces;
      }
    }
  }
  merged.patchBlocks = static_cast<int>(patches.size());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(volume->GetPoints());
  grid->GetPointData()->ShallowCopy(volume->GetPointData());
  const vtkIdType numVolume = volume->GetNumberOfCells();
  grid->Allocate(numVolume + static_cast<vtkIdType>(faces.size()));
  for (vtkIdType c = 0; c < numVolume; ++c)
  {
    volume->GetCellPoints(c, pointIds);
    grid->InsertNextCell(volume->GetCellType(c), pointIds);
  }
  for (const Face& f : faces)
  {
    grid->InsertNextCell(f.type, f.type == VTK_TRIANGLE ? 3 : 4, f.ids.data());
  }
  // Cell arrays: the volume's, padded with -1 for the faces; then the patch ids.
  vtkCellData* from = volume->GetCellData();
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = from->GetArray(a);
    if (!array || (array->GetName() && std::string(array->GetName()) == boundaryArray))
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> padded;
    padded.TakeReference(array->NewInstance());
    padded->DeepCopy(array);
    padded->Resize(numVolume + static_cast<vtkIdType>(faces.size()));
    for (std::size_t k = 0; k < faces.size(); ++k)
    {
      for (int j = 0; j < padded->GetNumberOfComponents(); ++j)
      {
        padded->InsertComponent(numVolume + static_cast<vtkIdType>(k), j, -1.0);
      }
    }
    grid->GetCellData()->AddArray(padded);
  }
  vtkNew<vtkIntArray> boundary;
  boundary->SetName(boundaryArray);
  boundary->SetNumberOfTuples(numVolume + static_cast<vtkIdType>(faces.size()));
  for (vtkIdType c = 0; c < numVolume; ++c)
  {
    boundary->SetValue(c, -1);
  }
  for (std::size_t k = 0; k < faces.size(); ++k)
  {
    boundary->SetValue(numVolume + static_cast<vtkIdType>(k), faces[k].tag);
  }
  grid->GetCellData()->AddArray(boundary);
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
    merged.grid = withPatchFaces(merged.grid, patches, boundaryArray, merged);
  }
  return merged;
}

} // namespace metricalign
