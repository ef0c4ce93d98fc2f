#include "MetricAlignGatherPieces.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtractCells.h"
#include "vtkIdList.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <vector>

namespace metricalign
{

namespace
{
/// The piece without the cells another piece owns (ghost cells marked DUPLICATECELL).
vtkSmartPointer<vtkUnstructuredGrid> ownedCells(vtkUnstructuredGrid* piece)
{
  auto owned = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (!piece)
  {
    return owned;
  }
  vtkUnsignedCharArray* ghosts = piece->GetCellGhostArray();
  if (!ghosts)
  {
    owned->ShallowCopy(piece);
    return owned;
  }
  vtkNew<vtkIdList> keep;
  for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
  {
    if ((ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) == 0)
    {
      keep->InsertNextId(c);
    }
  }
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(piece);
  extract->SetCellList(keep);
  extract->Update();
  owned->ShallowCopy(extract->GetOutput());
  owned->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  owned->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  return owned;
}
/// Gives every grid the data arrays (of `attributesOf(grid)`) that some grid has, filled with
/// -1 where missing (the ids' "none"), so that appending them keeps every array.
template <class Attributes>
void padMissingArrays(const std::vector<vtkUnstructuredGrid*>& grids, Attributes attributesOf)
{
  for (vtkUnstructuredGrid* from : grids)
  {
    vtkDataSetAttributes* source = attributesOf(from);
    for (int a = 0; a < source->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = source->GetArray(a);
      if (!array || !array->GetName())
      {
        continue;
      }
      for (vtkUnstructuredGrid* to : grids)
      {
        vtkDataSetAttributes* target = attributesOf(to);
        if (target->GetArray(array->GetName()))
        {
          continue;
        }
        vtkSmartPointer<vtkDataArray> filled;
        filled.TakeReference(array->NewInstance());
        filled->SetName(array->GetName());
        filled->SetNumberOfComponents(array->GetNumberOfComponents());
        filled->SetNumberOfTuples(
          target == to->GetCellData() ? to->GetNumberOfCells() : to->GetNumberOfPoints());
        for (int j = 0; j < filled->GetNumberOfComponents(); ++j)
        {
          filled->FillComponent(j, -1.0);
        }
        target->AddArray(filled);
      }
    }
  }
}
} // namespace

vtkSmartPointer<vtkUnstructuredGrid> gatherPieces(vtkUnstructuredGrid* piece, GatherTo to)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return piece;
  }
  vtkSmartPointer<vtkUnstructuredGrid> owned = ownedCells(piece);
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  const bool here = to == GatherTo::EveryRank || controller->GetLocalProcessId() == 0;
  if (to == GatherTo::EveryRank)
  {
    controller->AllGather(owned, pieces);
  }
  else
  {
    controller->Gather(owned, pieces, 0);
  }
  if (!here)
  {
    return nullptr;
  }
  std::vector<vtkUnstructuredGrid*> grids;
  for (const auto& p : pieces)
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(p);
    if (grid && grid->GetNumberOfCells() > 0)
    {
      grids.push_back(grid);
    }
  }
  // The append keeps only the arrays that every piece has: a piece without boundary patches
  // (no BoundaryRegion) would drop them for all.
  padMissingArrays(grids, [](vtkUnstructuredGrid* g) { return g->GetCellData(); });
  padMissingArrays(grids, [](vtkUnstructuredGrid* g) { return g->GetPointData(); });
  vtkNew<vtkAppendFilter> append;
  // Pieces of one grid repeat their shared points exactly: merged, they join the pieces.
  append->MergePointsOn();
  append->SetTolerance(0.0);
  for (vtkUnstructuredGrid* grid : grids)
  {
    append->AddInputData(grid);
  }
  auto whole = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    whole->ShallowCopy(append->GetOutput());
  }
  return whole;
}

} // namespace metricalign
