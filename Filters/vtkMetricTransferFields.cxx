#include "vtkMetricTransferFields.h"

#include "MetricAlignFieldTransfer.h"
#include "MetricAlignGatherPieces.h"
#include "MetricAlignMergeBlocks.h"
#include "MetricAlignVTKConversion.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkMetricTransferFields);

vtkMetricTransferFields::vtkMetricTransferFields()
{
  this->SetNumberOfInputPorts(2);
}

void vtkMetricTransferFields::SetSourceConnection(vtkAlgorithmOutput* source)
{
  this->SetInputConnection(1, source);
}

void vtkMetricTransferFields::SetSourceData(vtkDataObject* source)
{
  this->SetInputData(1, source);
}

int vtkMetricTransferFields::FillInputPortInformation(int, vtkInformation* info)
{
  // Multiblocks are taken whole, not block by block: a source is one field (its 3D blocks,
  // appended), a target is transferred block by block here, after a single gather.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkMetricTransferFields::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* sourcePiece = vtkUnstructuredGrid::GetData(inputVector[1], 0);
  metricalign::MergedBlocks sourceBlocks;
  if (auto* composite = vtkCompositeDataSet::GetData(inputVector[1], 0))
  {
    sourceBlocks = metricalign::mergeVolumeBlocks(composite, nullptr);
    sourcePiece = sourceBlocks.grid;
  }
  // Each target point interpolates from the whole source, wherever its piece is: under MPI
  // every rank gets all of it (collective, so once and before any early return).
  const vtkSmartPointer<vtkUnstructuredGrid> wholeSource =
    metricalign::gatherPieces(sourcePiece, metricalign::GatherTo::EveryRank);
  vtkUnstructuredGrid* source = sourcePiece ? wholeSource.GetPointer() : nullptr;
  if (!source)
  {
    vtkErrorMacro("Metric Transfer Fields needs the source grid on port 1 (Source).");
    return 0;
  }
  if (auto* target = vtkUnstructuredGrid::GetData(inputVector[0], 0))
  {
    vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
    return output && this->TransferOnto(source, target, output, 0.0, 1.0) != 0 ? 1 : 0;
  }
  auto* targets = vtkCompositeDataSet::GetData(inputVector[0], 0);
  auto* outputs = vtkCompositeDataSet::GetData(outputVector, 0);
  if (!targets || !outputs)
  {
    vtkErrorMacro("Metric Transfer Fields needs an unstructured grid (or a multiblock of them) "
                  "on its input (port 0).");
    return 0;
  }
  outputs->CopyStructure(targets);
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(targets->NewIterator());
  const double blocks = static_cast<double>(std::max<vtkIdType>(1, targets->GetNumberOfCells()));
  double done = 0.0;
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* block = it->GetCurrentDataObject();
    auto* grid = vtkUnstructuredGrid::SafeDownCast(block);
    if (!grid)
    {
      outputs->SetDataSet(it, block); // other kinds of blocks pass through
      continue;
    }
    vtkNew<vtkUnstructuredGrid> moved;
    const double share = static_cast<double>(grid->GetNumberOfCells()) / blocks;
    const int status = this->TransferOnto(source, grid, moved, done, done + share);
    done += share;
    if (status == 0)
    {
      outputs->Initialize();
      return 0;
    }
    if (status < 0)
    {
      outputs->Initialize();
      return 1;
    }
    outputs->SetDataSet(it, moved);
  }
  this->UpdateProgress(1.0);
  return 1;
}

int vtkMetricTransferFields::TransferOnto(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target,
  vtkUnstructuredGrid* output, double progressFrom, double progressTo)
{
  output->ShallowCopy(target);
  if (target->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  // ShallowCopy gives the output its own attribute containers: adding arrays leaves the input
  // alone.
  metricalign::FieldTransferOptions options;
  options.overwrite = true;
  metricalign::FieldTransferReport report;
  std::string message;
  metricalign::AlgorithmProgress progress(this, progressFrom, progressTo);
  try
  {
    if (!metricalign::transferFields(source, output, options, report, message, &progress))
    {
      vtkErrorMacro("Cannot transfer the fields: " << message << ".");
      output->Initialize();
      return 0;
    }
  }
  catch (const metricalign::AbortedError&)
  {
    output->Initialize();
    return -1;
  }
  if (report.outsidePoints > 0)
  {
    vtkWarningMacro(<< report.outsidePoints << " target point(s) lie outside the source (up to "
                    << report.maxDistance << " away): they take the nearest boundary value.");
  }
  vtkNew<vtkIntArray> outside;
  outside->SetName("TransferOutsidePoints");
  outside->InsertNextValue(static_cast<int>(report.outsidePoints));
  output->GetFieldData()->AddArray(outside);
  this->UpdateProgress(progressTo);
  return 1;
}

void vtkMetricTransferFields::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
