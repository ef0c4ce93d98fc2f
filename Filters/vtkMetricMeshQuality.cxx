#include "vtkMetricMeshQuality.h"

#include "MetricAlignArrayNames.h"
#include "MetricAlignVTKConversion.h"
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

namespace
{
using namespace metricalign;

vtkSmartPointer<vtkDoubleArray> scatterCellValues(const char* name,
  const std::vector<double>& tetValues, const std::vector<vtkIdType>& tetCell, vtkIdType numCells)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(numCells);
  array->Fill(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t t = 0; t < tetValues.size(); ++t)
  {
    array->SetValue(tetCell[t], tetValues[t]);
  }
  return array;
}

void addStatistic(vtkFieldData* fieldData, const std::string& name, const Statistic& s)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name.c_str());
  const char* componentNames[9] = { "Min", "Mean", "Max", "P05", "P25", "P50", "P75", "P95",
    "Count" };
  array->SetNumberOfComponents(9);
  for (int c = 0; c < 9; ++c)
  {
    array->SetComponentName(c, componentNames[c]);
  }
  const double values[9] = { s.min, s.mean, s.max, s.p05, s.p25, s.p50, s.p75, s.p95,
    static_cast<double>(s.count) };
  array->InsertNextTuple(values);
  fieldData->AddArray(array);
}

void addScalar(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fieldData->AddArray(array);
}

/// One row per bin; each histogram contributes bin centre, lower, upper and count columns.
void fillHistogramTable(vtkTable* table, const std::vector<Histogram>& histograms)
{
  std::size_t rows = 0;
  for (const Histogram& h : histograms)
  {
    rows = std::max(rows, h.counts.size());
  }
  for (const Histogram& h : histograms)
  {
    std::string column = h.name;
    std::replace(column.begin(), column.end(), ' ', '_');
    vtkNew<vtkDoubleArray> centre;
    centre->SetName((column + "_bin").c_str());
    vtkNew<vtkDoubleArray> count;
    count->SetName((column + "_count").c_str());
    centre->SetNumberOfTuples(static_cast<vtkIdType>(rows));
    count->SetNumberOfTuples(static_cast<vtkIdType>(rows));
    for (std::size_t i = 0; i < rows; ++i)
    {
      const bool has = i < h.counts.size();
      centre->SetValue(static_cast<vtkIdType>(i),
        has ? 0.5 * (h.binLower[i] + h.binUpper[i]) : std::numeric_limits<double>::quiet_NaN());
      count->SetValue(static_cast<vtkIdType>(i), has ? static_cast<double>(h.counts[i]) : 0.0);
    }
    table->AddColumn(centre);
    table->AddColumn(count);
  }
}
} // namespace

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
  vtkDataArray* metricArray = this->GetInputArrayToProcess(0, inputVector, association);
  if (!metricArray)
  {
    vtkErrorMacro("No metric array: give the grid a point tensor array (6 or 9 components) "
                  "or select one in 'Metric'.");
    output->Initialize();
    return 0;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorMacro("The metric array '" << metricArray->GetName()
                                       << "' is cell data; the metric must be point data "
                                          "(apply Cell Data to Point Data first).");
    output->Initialize();
    return 0;
  }
  MetricValidationOptions validation;
  validation.repair = this->RepairMetric ? MetricRepair::ClampEigenvalues : MetricRepair::Fail;
  std::vector<Metric> metrics;
  std::string message;
  if (!toCoreMetrics(metricArray, validation, metrics, message))
  {
    vtkErrorMacro("Invalid metric: " << message);
    output->Initialize();
    return 0;
  }
  if (!message.empty())
  {
    vtkWarningMacro(<< message);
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

  vtkCellData* cd = output->GetCellData();
  cd->AddArray(scatterCellValues(names::Quality, result.cells.meanRatio, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::EdgeLengthMin, result.cells.edgeLengthMin, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::EdgeLengthMax, result.cells.edgeLengthMax, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::Volume, result.cells.metricVolume, tetCell, numCells));
  cd->AddArray(
    scatterCellValues(names::AlignmentMean, result.cells.alignmentMeanDeg, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::AlignmentMax, result.cells.alignmentMaxDeg, tetCell, numCells));
  cd->AddArray(
    scatterCellValues(names::Orthogonality, result.cells.orthogonalityDeviationDeg, tetCell, numCells));
  vtkNew<vtkIntArray> aligned;
  aligned->SetName(names::AlignedEdges);
  aligned->SetNumberOfTuples(numCells);
  aligned->Fill(-1);
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    aligned->SetValue(tetCell[t], result.cells.alignedEdgeCount[t]);
  }
  cd->AddArray(aligned);
  cd->SetActiveScalars(names::Quality);

  output->GetPointData()->AddArray(toVTKSizeTensors(metrics, names::SizeTensor));

  vtkFieldData* fd = output->GetFieldData();
  const QualitySummary& s = result.summary;
  addStatistic(fd, std::string(names::Quality) + "Statistics", s.meanRatio);
  addStatistic(fd, "MetricEdgeLengthStatistics", s.edgeLength);
  addStatistic(fd, "AlignmentAngleStatistics", s.alignment);
  addStatistic(fd, std::string(names::Orthogonality) + "Statistics", s.orthogonality);
  addStatistic(fd, std::string(names::Volume) + "Statistics", s.metricVolume);
  addScalar(fd, names::EdgesInBand, s.edgesInBand);
  addScalar(fd, names::AlignedEdgeFraction, s.alignedEdgeFraction);
  addScalar(fd, names::Complexity, s.complexity);
  vtkNew<vtkStringArray> json;
  json->SetName(names::SummaryJson);
  json->InsertNextValue(toJson(s));
  fd->AddArray(json);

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
