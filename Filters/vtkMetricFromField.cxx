#include "vtkMetricFromField.h"

#include "MetricAlignArrayNames.h"
#include "MetricAlignVTKConversion.h"
#include "metric/HessianRecovery.h"
#include "metric/MetricInterpolation.h"
#include "metric/MultiscaleMetric.h"

#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkMetricFromField);

namespace
{
using namespace metricalign;

struct FieldChoice
{
  std::string name;
  int component = -1; ///< -1: magnitude
};

std::vector<FieldChoice> parseFieldList(const char* text)
{
  std::vector<FieldChoice> fields;
  std::string s = text ? text : "";
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  std::string token;
  while (in >> token)
  {
    FieldChoice f;
    const auto colon = token.rfind(':');
    if (colon != std::string::npos && colon + 1 < token.size() &&
      token.find_first_not_of("0123456789", colon + 1) == std::string::npos)
    {
      f.component = std::stoi(token.substr(colon + 1));
      token = token.substr(0, colon);
    }
    f.name = token;
    fields.push_back(f);
  }
  return fields;
}

/// One value per point: the component, or the magnitude of a multi-component array.
bool fieldValues(vtkDataArray* a, int component, std::vector<double>& values, std::string& message)
{
  const int nc = a->GetNumberOfComponents();
  if (component >= nc)
  {
    message = std::string("field '") + a->GetName() + "' has " + std::to_string(nc) +
      " component(s); component " + std::to_string(component) + " does not exist";
    return false;
  }
  values.resize(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    if (nc == 1 || component >= 0)
    {
      values[static_cast<std::size_t>(i)] = a->GetComponent(i, nc == 1 ? 0 : component);
      continue;
    }
    double s = 0.0;
    for (int c = 0; c < nc; ++c)
    {
      const double v = a->GetComponent(i, c);
      s += v * v;
    }
    values[static_cast<std::size_t>(i)] = std::sqrt(s);
  }
  return true;
}

/// Values at the Steiner points: the mean over the vertices of their cell.
void extendToSteinerPoints(
  vtkUnstructuredGrid* input, const TetrahedralizeResult& cells, std::vector<double>& values)
{
  values.resize(cells.mesh.points.size(), 0.0);
  for (std::size_t k = 0; k < cells.steinerPointCells.size(); ++k)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    input->GetCellPoints(cells.steinerPointCells[k], count, ids);
    double s = 0.0;
    for (vtkIdType j = 0; j < count; ++j)
    {
      s += values[static_cast<std::size_t>(ids[j])];
    }
    values[cells.numInputPoints + k] = count > 0 ? s / static_cast<double>(count) : 0.0;
  }
}

/// Points no tet uses but a cell has (a higher-order cell's mid-edge and face nodes) take the
/// log-Euclidean mean of the metrics of that cell's points that tets use (the first such cell
/// in order), not the h_max of their zero Hessian.
void giveUnusedCellPointsTheirCellsMetric(
  vtkUnstructuredGrid* input, const TetrahedralizeResult& cells, std::vector<Metric>& metrics)
{
  std::vector<char> used(cells.mesh.points.size(), 0); // input points, then Steiner points
  for (const auto& t : cells.mesh.tets)
  {
    for (int v : t)
    {
      used[static_cast<std::size_t>(v)] = 1;
    }
  }
  std::vector<char> assigned(metrics.size(), 0);
  std::vector<Metric> corners;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    input->GetCellPoints(c, count, ids);
    corners.clear();
    bool anyUnused = false;
    for (vtkIdType k = 0; k < count; ++k)
    {
      const std::size_t v = static_cast<std::size_t>(ids[k]);
      if (v < used.size() && used[v])
      {
        corners.push_back(metrics[v]);
      }
      anyUnused = anyUnused || (v < used.size() && !used[v] && !assigned[v]);
    }
    if (!anyUnused || corners.empty())
    {
      continue;
    }
    const std::vector<double> weights(corners.size(), 1.0 / static_cast<double>(corners.size()));
    const Metric mean =
      interpolateLogEuclidean(corners.data(), weights.data(), static_cast<int>(corners.size()));
    for (vtkIdType k = 0; k < count; ++k)
    {
      const std::size_t v = static_cast<std::size_t>(ids[k]);
      if (v < used.size() && !used[v] && !assigned[v])
      {
        metrics[v] = mean;
        assigned[v] = 1;
      }
    }
  }
}

void addFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace

vtkMetricFromField::vtkMetricFromField()
{
  this->SetArrayName(metricalign::names::Metric);
  this->SetAdditionalFields("");
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkMetricFromField::~vtkMetricFromField()
{
  this->SetArrayName(nullptr);
  this->SetAdditionalFields(nullptr);
}

int vtkMetricFromField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Metric From Field needs an unstructured grid on its input.");
    return 0;
  }
  if (input->GetNumberOfPoints() == 0)
  {
    output->Initialize();
    return 1;
  }
  if (!this->ArrayName || !*this->ArrayName)
  {
    vtkErrorMacro("The output array name is empty.");
    return 0;
  }

  // The fields: input array 0 (+ component), then the additional list.
  std::vector<FieldChoice> choices;
  {
    int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    vtkDataArray* selected = this->GetInputArrayToProcess(0, input, association);
    vtkInformation* info = this->GetInputArrayInformation(0);
    const char* selectedName = info && info->Has(vtkDataObject::FIELD_NAME())
      ? info->Get(vtkDataObject::FIELD_NAME())
      : nullptr;
    const char* name = selected ? selected->GetName() : selectedName;
    if (!name || !*name)
    {
      vtkErrorMacro("No field selected: choose a point or cell scalar or vector array.");
      return 0;
    }
    choices.push_back({ name, this->Component });
  }
  for (const FieldChoice& f : parseFieldList(this->AdditionalFields))
  {
    choices.push_back(f);
  }
  // Finite-volume solvers store their fields per cell: those are averaged to the points first
  // (Cell Data to Point Data), the recovery needing point values.
  vtkNew<vtkUnstructuredGrid> fields;
  fields->ShallowCopy(input);
  std::vector<std::string> cellFields;
  for (const FieldChoice& f : choices)
  {
    const char* n = f.name.c_str();
    if (!input->GetPointData()->GetArray(n) && input->GetCellData()->GetArray(n) &&
      std::find(cellFields.begin(), cellFields.end(), f.name) == cellFields.end())
    {
      cellFields.push_back(f.name);
    }
  }
  if (!cellFields.empty())
  {
    vtkNew<vtkCellDataToPointData> toPoints;
    toPoints->SetInputData(input);
    toPoints->ProcessAllArraysOff();
    std::string list;
    for (const std::string& n : cellFields)
    {
      toPoints->AddCellDataArray(n.c_str());
      list += (list.empty() ? "'" : ", '") + n + "'";
    }
    toPoints->Update();
    for (const std::string& n : cellFields)
    {
      fields->GetPointData()->AddArray(
        vtkDataSet::SafeDownCast(toPoints->GetOutput())->GetPointData()->GetArray(n.c_str()));
    }
    vtkWarningMacro("Cell field(s) " << list
                                     << " averaged to the points (Cell Data to Point Data) for "
                                        "the Hessian recovery.");
  }
  std::vector<std::vector<double>> values(choices.size());
  std::vector<double> ranges(choices.size());
  for (std::size_t k = 0; k < choices.size(); ++k)
  {
    vtkDataArray* a = fields->GetPointData()->GetArray(choices[k].name.c_str());
    if (!a)
    {
      vtkErrorMacro("No point or cell array named '" << choices[k].name << "'.");
      return 0;
    }
    std::string message;
    if (!fieldValues(a, choices[k].component, values[k], message))
    {
      vtkErrorMacro(<< message << ".");
      return 0;
    }
    const auto mm = std::minmax_element(values[k].begin(), values[k].end());
    ranges[k] = std::isfinite(*mm.second - *mm.first) ? *mm.second - *mm.first : 0.0;
  }

  this->SetProgressText("tetrahedralising the input");
  // Copies of shared points (blocks appended without merging, a parallel solver's pieces) are
  // read as one point, as the mesher does: apart, each copy saw a one-sided patch (H_xx = +-53
  // across the seam of two blocks for a field whose merged Hessian is +-0.2 there).
  const std::vector<Vec3> inputPoints = toCorePoints(input->GetPoints());
  const WeldResult weld = findInputCopies(inputPoints);
  const TetrahedralizeResult cells = toCoreTetrahedra(input, &weld.canonical);
  if (!cells.ok)
  {
    vtkErrorMacro("Cannot use the input cells: " << cells.message);
    return 0;
  }
  if (cells.mesh.tets.empty())
  {
    vtkErrorMacro("Metric From Field needs a 3D grid: the input has no volumetric cells ("
      << input->GetNumberOfCells() << " cells; 2D grids and surfaces are not supported).");
    return 0;
  }

  AlgorithmProgress progress(this, 0.0, 1.0);
  std::vector<std::vector<SymmetricTensor>> hessians(choices.size());
  HessianRecoveryOptions recovery;
  recovery.degree = this->FitDegree;
  try
  {
    for (std::size_t k = 0; k < choices.size(); ++k)
    {
      extendToSteinerPoints(input, cells, values[k]);
      ProgressRange range(progress, 0.7 * k / choices.size(), 0.7 * (k + 1) / choices.size());
      HessianRecoveryResult r = recoverHessians(cells.mesh, values[k].data(), recovery, &range);
      if (!r.ok)
      {
        vtkErrorMacro("Field '" << choices[k].name << "': " << r.message << ".");
        return 0;
      }
      hessians[k] = std::move(r.hessians);
      copyToCopies(weld.canonical, hessians[k]);
    }
    MultiscaleOptions options;
    options.p = this->P;
    options.targetComplexity = this->TargetMode == TARGET_VERTICES
      ? this->TargetVertices / kVerticesPerComplexity
      : this->TargetComplexity;
    options.hMin = this->HMin;
    options.hMax = this->HMax;
    options.maxAnisotropy = this->MaxAnisotropy;
    options.gradation = this->Gradation;
    options.allowLarge = this->AllowLargeOutput;
    if (this->TargetMode == TARGET_VERTICES && !(this->TargetVertices > 0))
    {
      vtkErrorMacro(
        "The target vertex count must be positive (got " << this->TargetVertices << ").");
      return 0;
    }
    ProgressRange range(progress, 0.7, 1.0);
    MultiscaleResult m = computeMultiscaleMetric(cells.mesh, hessians, ranges, options, &range);
    if (!m.ok)
    {
      vtkErrorMacro("Cannot build the metric: " << m.message << ".");
      return 0;
    }
    if (!m.message.empty())
    {
      vtkWarningMacro(<< m.message << ".");
    }
    output->ShallowCopy(input);
    giveUnusedCellPointsTheirCellsMetric(input, cells, m.metrics);
    m.metrics.resize(cells.numInputPoints);
    copyToCopies(weld.canonical, m.metrics); // graded copies too
    if (weld.weldedPoints > 0)
    {
      vtkWarningMacro(<< weld.weldedPoints
                      << " input points coincide with other points (cells carrying their own "
                         "copies of shared points): each copy has the metric recovered from "
                         "the cells around all of them.");
    }
    output->GetPointData()->AddArray(toVTKMetrics(m.metrics, this->ArrayName));
    output->GetPointData()->SetActiveTensors(this->ArrayName);
    vtkNew<vtkDoubleArray> hessian;
    hessian->SetName("Hessian");
    hessian->SetNumberOfComponents(6);
    hessian->SetNumberOfTuples(static_cast<vtkIdType>(cells.numInputPoints));
    for (std::size_t i = 0; i < cells.numInputPoints; ++i)
    {
      hessian->SetTypedTuple(static_cast<vtkIdType>(i), hessians[0][i].data());
    }
    output->GetPointData()->AddArray(hessian);
    vtkFieldData* fd = output->GetFieldData();
    addFieldValue(fd, names::Complexity, m.complexity);
    addFieldValue(fd, "MetricTargetComplexity", m.targetComplexity);
    addFieldValue(fd, "MetricPredictedVertices", m.predictedVertices);
    vtkNew<vtkStringArray> note;
    note->SetName("MetricFromFieldMessage");
    note->InsertNextValue(m.message);
    fd->AddArray(note);
  }
  catch (const AbortedError&)
  {
    output->Initialize();
    return 1;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMetricFromField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "AdditionalFields: " << (this->AdditionalFields ? this->AdditionalFields : "")
     << "\n";
  os << indent << "TargetMode: " << this->TargetMode << "\n";
  os << indent << "TargetComplexity: " << this->TargetComplexity << "\n";
  os << indent << "TargetVertices: " << this->TargetVertices << "\n";
  os << indent << "P: " << this->P << "\n";
  os << indent << "HMin: " << this->HMin << "\n";
  os << indent << "HMax: " << this->HMax << "\n";
  os << indent << "MaxAnisotropy: " << this->MaxAnisotropy << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "FitDegree: " << this->FitDegree << "\n";
  os << indent << "AllowLargeOutput: " << this->AllowLargeOutput << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(none)") << "\n";
}
