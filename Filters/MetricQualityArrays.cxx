#include "MetricQualityArrays.h"

#include "MetricAlignArrayNames.h"
#include "quality/QualityJson.h"

#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <limits>
#include <string>

namespace metricalign
{

namespace
{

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

} // namespace

void addQualityArrays(vtkDataSet* output, const MeshQualityResult& result,
  const std::vector<vtkIdType>& tetCell, vtkIdType numCells)
{
  const CellQuality& c = result.cells;
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(scatterCellValues(names::Quality, c.meanRatio, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::EdgeLengthMin, c.edgeLengthMin, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::EdgeLengthMax, c.edgeLengthMax, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::Volume, c.metricVolume, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::AlignmentMean, c.alignmentMeanDeg, tetCell, numCells));
  cd->AddArray(scatterCellValues(names::AlignmentMax, c.alignmentMaxDeg, tetCell, numCells));
  cd->AddArray(
    scatterCellValues(names::Orthogonality, c.orthogonalityDeviationDeg, tetCell, numCells));
  vtkNew<vtkIntArray> aligned;
  aligned->SetName(names::AlignedEdges);
  aligned->SetNumberOfTuples(numCells);
  aligned->Fill(-1);
  for (std::size_t t = 0; t < c.alignedEdgeCount.size(); ++t)
  {
    aligned->SetValue(tetCell[t], c.alignedEdgeCount[t]);
  }
  cd->AddArray(aligned);
  cd->SetActiveScalars(names::Quality);
}

void addQualitySummary(vtkFieldData* fd, const QualitySummary& s)
{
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
}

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

} // namespace metricalign
