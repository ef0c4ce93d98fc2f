#include "MetricAlignGatherPieces.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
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
  vtkNew<vtkAppendFilter> append;
  // Pieces of one grid repeat their shared points exactly: merged, they join the pieces.
  append->MergePointsOn();
  append->SetTolerance(0.0);
  for (const auto& p : pieces)
  {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(p);
    if (grid && grid->GetNumberOfCells() > 0)
    {
      append->AddInputData(grid);
    }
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
