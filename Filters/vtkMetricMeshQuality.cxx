#include "vtkMetricMeshQuality.h"

#include "MetricAlignArrayNames.h"
#include "MetricAlignVTKConversion.h"
#include "MetricQualityArrays.h"
#include "quality/MeshQuality.h"
#include "quality/QualityJson.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

vtkStandardNewMacro(vtkMetricMeshQuality);

using namespace metricalign;

vtkMetricMeshQuality::vtkMetricMeshQuality()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

int vtkMetricMeshQuality::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkMetricMeshQuality::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* histogramTable = vtkTable::GetData(outputVector, 1);
  if (!input || !output || !histogramTable)
  {
    vtkErrorMacro("Metric Mesh Quality needs an unstructured grid on its input.");
    return 0;
  }
  output->ShallowCopy(input);
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    return 1; // empty in, empty out
  }

  int association = -1;
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  std::vector<Metric> metrics;
  std::string error;
  std::string warning;
  if (!readInputMetrics(input, selected, association, this->GetInputArrayInformation(0),
        this->RepairMetric, metrics, error, warning))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }

  // Only tetrahedra are measured; other cells keep NaN measures.
  const vtkIdType numCells = input->GetNumberOfCells();
  std::vector<std::array<int, 4>> tets;
  std::vector<vtkIdType> tetCell;
  tets.reserve(static_cast<std::size_t>(numCells));
  tetCell.reserve(static_cast<std::size_t>(numCells));
  vtkIdType skipped = 0;
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    if (input->GetCellType(c) != VTK_TETRA)
    {
      ++skipped;
      continue;
    }
    const vtkIdType* ids = nullptr;
    vtkIdType npts = 0;
    input->GetCellPoints(c, npts, ids);
    tets.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]),
      static_cast<int>(ids[3]) });
    tetCell.push_back(c);
  }
  if (tets.empty())
  {
    vtkErrorMacro("The grid has no tetrahedra (" << numCells
                                                 << " cells of other types): nothing to measure. "
                                                    "Apply Tetrahedralize first.");
    output->Initialize();
    return 0;
  }
  if (skipped > 0)
  {
    vtkWarningMacro(<< skipped << " non-tetrahedral cells skipped: their measures are NaN.");
  }

  MeshQualityOptions options;
  options.alignedAngleDeg = this->AlignedAngle;
  options.histogramBins = this->HistogramBins;
  options.threads = this->NumberOfThreads;
  AlgorithmProgress progress(this);
  MeshQualityResult result;
  try
  {
    result = computeMeshQuality(toCorePoints(input->GetPoints()), tets, metrics, options, progress);
  }
  catch (const AbortedError&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot measure the mesh: " << e.what());
    output->Initialize();
    return 0;
  }
  if (result.summary.invertedTets > 0)
  {
    vtkWarningMacro(<< result.summary.invertedTets
                    << " tetrahedra are inverted or degenerate (quality <= 0).");
  }

  addQualityArrays(output, result, tetCell, numCells);
  output->GetPointData()->AddArray(toVTKSizeTensors(metrics, names::SizeTensor));
  addQualitySummary(output->GetFieldData(), result.summary);
  fillHistogramTable(histogramTable, result.histograms);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMetricMeshQuality::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AlignedAngle: " << this->AlignedAngle << "\n";
  os << indent << "HistogramBins: " << this->HistogramBins << "\n";
  os << indent << "RepairMetric: " << this->RepairMetric << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
