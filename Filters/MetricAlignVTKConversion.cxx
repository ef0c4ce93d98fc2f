#include "MetricAlignVTKConversion.h"

#include "MetricAlignArrayNames.h"
#include "quality/SizeTensor.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdint>

namespace metricalign
{

vtkDataArray* resolveMetricArray(vtkDataSet* input, vtkDataArray* selected, int association,
  const char* selectedName, std::string& message, bool& cellData)
{
  const bool named = selectedName && *selectedName;
  cellData = false;
  if (selected && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    if (association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
    {
      cellData = true;
      return selected;
    }
    message = std::string("the metric array '") + (selected->GetName() ? selected->GetName() : "") +
      "' is not point data; the metric must be point (or cell) data";
    return nullptr;
  }
  if (selected)
  {
    return selected;
  }
  if (named && input->GetCellData()->GetArray(selectedName))
  {
    cellData = true;
    return input->GetCellData()->GetArray(selectedName);
  }
  if (named)
  {
    message = std::string("no point or cell array named '") + selectedName + "' (the metric)";
    return nullptr;
  }
  vtkDataArray* fallback = input->GetPointData()->GetTensors();
  if (!fallback)
  {
    fallback = input->GetPointData()->GetArray(names::Metric);
  }
  if (!fallback)
  {
    message = "no metric array: give the grid a point tensor array (6 or 9 components) or "
              "select one in 'Metric'";
  }
  return fallback;
}

bool readInputMetrics(vtkDataSet* input, vtkDataArray* selected, int association,
  vtkInformation* selection, bool repair, std::vector<Metric>& metrics, std::string& error,
  std::string& warning)
{
  const char* selectedName = selection && selection->Has(vtkDataObject::FIELD_NAME())
    ? selection->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  std::string message;
  bool cellData = false;
  vtkDataArray* metricArray =
    resolveMetricArray(input, selected, association, selectedName, message, cellData);
  if (!metricArray)
  {
    error = message + ".";
    return false;
  }
  MetricValidationOptions validation;
  validation.repair = repair ? MetricRepair::ClampEigenvalues : MetricRepair::Fail;
  if (!toCoreMetrics(metricArray, validation, metrics, message))
  {
    error = "Invalid metric: " + message;
    return false;
  }
  warning = message;
  if (cellData)
  {
    metrics = cellMetricsAtPoints(input, metrics);
    warning += std::string(warning.empty() ? "" : "; ") + "the metric '" +
      (metricArray->GetName() ? metricArray->GetName() : "") +
      "' is cell data: each point takes the log-Euclidean mean of its cells' metrics";
  }
  return true;
}

std::vector<Metric> cellMetricsAtPoints(vtkDataSet* input, const std::vector<Metric>& cellMetrics)
{
  const vtkIdType numPoints = input->GetNumberOfPoints();
  std::vector<Metric> logSum(static_cast<std::size_t>(numPoints), Metric(0, 0, 0, 0, 0, 0));
  std::vector<int> count(static_cast<std::size_t>(numPoints), 0);
  Metric globalLog(0, 0, 0, 0, 0, 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const Metric logM = logOf(cellMetrics[static_cast<std::size_t>(c)]);
    for (int k = 0; k < 6; ++k)
    {
      globalLog[k] += logM[k] / static_cast<double>(input->GetNumberOfCells());
    }
    input->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      const auto p = static_cast<std::size_t>(ids->GetId(i));
      for (int k = 0; k < 6; ++k)
      {
        logSum[p][k] += logM[k];
      }
      ++count[p];
    }
  }
  // Points of no cell are never meshed; they take the domain's mean so that no check reads a
  // stray size from them.
  std::vector<Metric> metrics(static_cast<std::size_t>(numPoints));
  for (std::size_t p = 0; p < metrics.size(); ++p)
  {
    Metric mean = globalLog;
    if (count[p] > 0)
    {
      for (int k = 0; k < 6; ++k)
      {
        mean[k] = logSum[p][k] / count[p];
      }
    }
    metrics[p] = expOf(mean);
  }
  return metrics;
}

bool toCoreMetrics(vtkDataArray* array, const MetricValidationOptions& options,
  std::vector<Metric>& metrics, std::string& message)
{
  metrics.clear();
  if (!array)
  {
    message = "no metric array";
    return false;
  }
  const int numComponents = array->GetNumberOfComponents();
  if (numComponents != 6 && numComponents != 9)
  {
    message = std::string("metric array '") + (array->GetName() ? array->GetName() : "") +
      "' must have 6 (XX,YY,ZZ,XY,YZ,XZ) or 9 components, it has " + std::to_string(numComponents);
    return false;
  }
  const vtkIdType numTuples = array->GetNumberOfTuples();
  std::vector<double> values(static_cast<std::size_t>(numTuples) * numComponents);
  if (auto* doubles = vtkDoubleArray::FastDownCast(array))
  {
    std::copy_n(doubles->GetPointer(0), values.size(), values.begin());
  }
  else
  {
    const auto range = vtk::DataArrayValueRange(array);
    std::copy(range.begin(), range.end(), values.begin());
  }
  const MetricValidationResult result = convertMetrics(
    values.data(), static_cast<std::size_t>(numTuples), numComponents, options, metrics);
  message = result.message;
  if (result.ok && result.repairedCount > 0 && message.empty())
  {
    message = std::to_string(result.repairedCount) +
      " metric tensors were not positive definite and were repaired (eigenvalues clamped)";
  }
  return result.ok;
}

vtkSmartPointer<vtkDoubleArray> toVTKMetrics(const std::vector<Metric>& metrics, const char* name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(6);
  array->SetNumberOfTuples(static_cast<vtkIdType>(metrics.size()));
  const char* componentNames[6] = { "XX", "YY", "ZZ", "XY", "YZ", "XZ" };
  for (int c = 0; c < 6; ++c)
  {
    array->SetComponentName(c, componentNames[c]);
  }
  double* out = array->GetPointer(0);
  for (std::size_t i = 0; i < metrics.size(); ++i)
  {
    std::copy(metrics[i].m.begin(), metrics[i].m.end(), out + 6 * i);
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> toVTKSizeTensors(
  const std::vector<Metric>& metrics, const char* name)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(9);
  array->SetNumberOfTuples(static_cast<vtkIdType>(metrics.size()));
  double* out = array->GetPointer(0);
  for (std::size_t i = 0; i < metrics.size(); ++i)
  {
    const Mat3 s = sizeTensor(metrics[i]).matrix();
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        out[9 * i + 3 * r + c] = s(r, c);
      }
    }
  }
  return array;
}

std::vector<Vec3> toCorePoints(vtkPoints* points)
{
  std::vector<Vec3> result;
  if (!points)
  {
    return result;
  }
  result.resize(static_cast<std::size_t>(points->GetNumberOfPoints()));
  // The usual case, double coordinates in one block: a plain copy (Vec3 is 3 packed doubles).
  auto* doubles = vtkDoubleArray::FastDownCast(points->GetData());
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be 3 packed doubles");
  if (doubles && doubles->GetNumberOfComponents() == 3)
  {
    std::copy_n(doubles->GetPointer(0), 3 * result.size(), result.data()->data());
    return result;
  }
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    result[static_cast<std::size_t>(i)] = Vec3(p[0], p[1], p[2]);
  }
  return result;
}

WeldResult findInputCopies(const std::vector<Vec3>& points)
{
  return findCoincidentPoints(points, relativeWeldTolerance(points, 1e-10));
}

TetrahedralizeResult toCoreTetrahedra(vtkUnstructuredGrid* grid, const std::vector<int>* canonical)
{
  const std::vector<Vec3> points = toCorePoints(grid->GetPoints());
  vtkCellArray* cells = grid->GetCells();
  const vtkIdType numCells = grid->GetNumberOfCells();
  // VTK may store offsets/connectivity as 32- or 64-bit: copy into int64 for Core.
  std::vector<std::int64_t> offsets(static_cast<std::size_t>(numCells) + 1, 0);
  std::vector<std::int64_t> connectivity;
  std::vector<unsigned char> types(static_cast<std::size_t>(numCells), 0);
  if (cells && numCells > 0)
  {
    if (cells->IsStorage64Bit())
    {
      // Typed arrays: copied without a virtual call per value.
      const auto offsetRange = vtk::DataArrayValueRange<1>(cells->GetOffsetsArray64());
      std::copy(offsetRange.begin(), offsetRange.end(), offsets.begin());
      const auto connRange = vtk::DataArrayValueRange<1>(cells->GetConnectivityArray64());
      connectivity.assign(connRange.begin(), connRange.end());
    }
    else
    {
      const auto offsetRange = vtk::DataArrayValueRange<1>(cells->GetOffsetsArray32());
      std::copy(offsetRange.begin(), offsetRange.end(), offsets.begin());
      const auto connRange = vtk::DataArrayValueRange<1>(cells->GetConnectivityArray32());
      connectivity.assign(connRange.begin(), connRange.end());
    }
    if (canonical)
    {
      for (std::int64_t& id : connectivity)
      {
        id = (id >= 0 && id < static_cast<std::int64_t>(canonical->size())) ? (*canonical)[id] : id;
      }
    }
    vtkUnsignedCharArray* typeArray = grid->GetCellTypesArray();
    if (typeArray && typeArray->GetNumberOfValues() == numCells)
    {
      std::copy_n(typeArray->GetPointer(0), types.size(), types.begin());
    }
    else
    {
      for (vtkIdType c = 0; c < numCells; ++c)
      {
        types[static_cast<std::size_t>(c)] = static_cast<unsigned char>(grid->GetCellType(c));
      }
    }
  }
  CellArrays arrays{ offsets.data(), connectivity.data(), types.data(),
    static_cast<std::size_t>(numCells) };
  // Ghost cells (another piece's, or blanked) are not part of this grid's domain.
  std::vector<unsigned char> otherPieces;
  vtkUnsignedCharArray* ghosts = grid->GetCellGhostArray();
  if (ghosts && ghosts->GetNumberOfValues() == numCells)
  {
    otherPieces.resize(static_cast<std::size_t>(numCells));
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      otherPieces[static_cast<std::size_t>(c)] =
        (ghosts->GetValue(c) &
          (vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL)) != 0;
    }
    arrays.otherPieces = otherPieces.data();
  }
  // Polyhedra: their faces (VTK's face stream, ids mapped like the connectivity's).
  std::vector<std::int64_t> faceStream, faceLocations;
  vtkIdTypeArray* faces = grid->GetFaces();
  vtkIdTypeArray* locations = grid->GetFaceLocations();
  if (faces && locations && locations->GetNumberOfValues() == numCells)
  {
    faceStream.assign(faces->GetPointer(0), faces->GetPointer(0) + faces->GetNumberOfValues());
    faceLocations.assign(locations->GetPointer(0), locations->GetPointer(0) + numCells);
    if (canonical)
    {
      for (vtkIdType c = 0; c < numCells; ++c)
      {
        std::int64_t at = faceLocations[static_cast<std::size_t>(c)];
        if (at < 0 || at >= static_cast<std::int64_t>(faceStream.size()))
        {
          continue;
        }
        const std::int64_t count = faceStream[static_cast<std::size_t>(at++)];
        for (std::int64_t f = 0; f < count && at < static_cast<std::int64_t>(faceStream.size());
             ++f)
        {
          const std::int64_t n = faceStream[static_cast<std::size_t>(at++)];
          for (std::int64_t k = 0; k < n && at < static_cast<std::int64_t>(faceStream.size());
               ++k, ++at)
          {
            std::int64_t& id = faceStream[static_cast<std::size_t>(at)];
            id = (id >= 0 && id < static_cast<std::int64_t>(canonical->size())) ? (*canonical)[id]
                                                                                : id;
          }
        }
      }
    }
    arrays.faceStream = faceStream.data();
    arrays.faceLocations = faceLocations.data();
    arrays.faceStreamSize = faceStream.size();
  }
  return tetrahedralizeCells(points, arrays);
}

vtkSmartPointer<vtkUnstructuredGrid> toVTKTetGrid(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetDataTypeToDouble();
  vtkpoints->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    vtkpoints->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  grid->SetPoints(vtkpoints);

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(tets.size()) + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(4 * tets.size()));
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    offsets->SetValue(static_cast<vtkIdType>(t), static_cast<vtkIdType>(4 * t));
    for (int k = 0; k < 4; ++k)
    {
      connectivity->SetValue(static_cast<vtkIdType>(4 * t + k), tets[t][k]);
    }
  }
  offsets->SetValue(static_cast<vtkIdType>(tets.size()), static_cast<vtkIdType>(4 * tets.size()));
  vtkNew<vtkCellArray> cellArray;
  cellArray->SetData(offsets, connectivity);
  grid->SetCells(VTK_TETRA, cellArray);
  return grid;
}

AlgorithmProgress::AlgorithmProgress(vtkAlgorithm* algorithm, double begin, double end)
  : Algorithm(algorithm)
  , Begin(begin)
  , End(end)
{
}

void AlgorithmProgress::progress(double fraction, const char* stage)
{
  this->Algorithm->SetProgressText(stage);
  this->Algorithm->UpdateProgress(this->Begin + (this->End - this->Begin) * fraction);
}

bool AlgorithmProgress::shouldAbort()
{
  return this->Algorithm->CheckAbort();
}

} // namespace metricalign
