#include "MetricAlignMergeBlocks.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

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
} // namespace

MergedBlocks mergeVolumeBlocks(vtkCompositeDataSet* input, const char* regionArray)
{
  MergedBlocks merged;
  std::vector<vtkSmartPointer<vtkUnstructuredGrid>> blocks;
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
  return merged;
}

} // namespace metricalign
