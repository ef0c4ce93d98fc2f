#include "vtkMetricTransferFields.h"

#include "MetricAlignFieldTransfer.h"
#include "MetricAlignGatherPieces.h"
#include "MetricAlignMergeBlocks.h"
#include "MetricAlignVTKConversion.h"

#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkUnstructuredGrid.h"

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

int vtkMetricTransferFields::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  if (port == 1)
  {
    // A multiblock source (multi-zone solver output) is one field: its 3D blocks, appended.
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  }
  return 1;
}

int vtkMetricTransferFields::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* target = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* sourcePiece = vtkUnstructuredGrid::GetData(inputVector[1], 0);
  metricalign::MergedBlocks sourceBlocks;
  if (auto* composite = vtkCompositeDataSet::GetData(inputVector[1], 0))
  {
    sourceBlocks = metricalign::mergeVolumeBlocks(composite, nullptr);
    sourcePiece = sourceBlocks.grid;
  }
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  // Each target point interpolates from the whole source, wherever its piece is: under MPI
  // every rank gets all of it (collective, so before any early return).
  const vtkSmartPointer<vtkUnstructuredGrid> wholeSource =
    metricalign::gatherPieces(sourcePiece, metricalign::GatherTo::EveryRank);
  vtkUnstructuredGrid* source = sourcePiece ? wholeSource.GetPointer() : nullptr;
  if (!target || !output)
  {
    vtkErrorMacro("Metric Transfer Fields needs an unstructured grid on its input (port 0).");
    return 0;
  }
  if (!source)
  {
    vtkErrorMacro("Metric Transfer Fields needs the source grid on port 1 (Source).");
    return 0;
  }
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
  metricalign::AlgorithmProgress progress(this);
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
    return 1;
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
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMetricTransferFields::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
