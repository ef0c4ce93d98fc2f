#include "vtkGammaMeshWriter.h"

#include "MetricAlignArrayNames.h"
#include "io/GammaMesh.h"
#include "io/GammaSolution.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkGammaMeshWriter);

namespace
{
constexpr const char* kRef = metricalign::names::GammaReference;
constexpr const char* kCorner = "Corner";
constexpr const char* kRidge = "Ridge";

int toRef(vtkDataArray* refs, vtkIdType i)
{
  if (!refs)
  {
    return 0;
  }
  const double v = refs->GetComponent(i, 0);
  if (!std::isfinite(v) || v > std::numeric_limits<int>::max() ||
    v < std::numeric_limits<int>::min())
  {
    return 0;
  }
  return static_cast<int>(v);
}

std::string cellTypeName(int type)
{
  switch (type)
  {
    case VTK_HEXAHEDRON:
      return "hexahedron";
    case VTK_WEDGE:
      return "wedge";
    case VTK_PYRAMID:
      return "pyramid";
    case VTK_QUAD:
      return "quad";
    case VTK_POLYGON:
      return "polygon";
    default:
      return "VTK cell type " + std::to_string(type);
  }
}

/// Fills the mesh; returns an empty string or the reason it cannot be written.
std::string toGammaMesh(vtkUnstructuredGrid* grid, metricalign::GammaMesh& mesh)
{
  const vtkIdType np = grid->GetNumberOfPoints();
  if (np > std::numeric_limits<int>::max())
  {
    return "more than 2^31-1 points";
  }
  mesh.vertices.resize(static_cast<std::size_t>(np));
  mesh.vertexRefs.resize(static_cast<std::size_t>(np));
  vtkDataArray* pointRefs = grid->GetPointData()->GetArray(kRef);
  vtkDataArray* corners = grid->GetPointData()->GetArray(kCorner);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    mesh.vertices[static_cast<std::size_t>(i)] = metricalign::Vec3(p[0], p[1], p[2]);
    mesh.vertexRefs[static_cast<std::size_t>(i)] = toRef(pointRefs, i);
    if (corners && corners->GetComponent(i, 0) != 0.0)
    {
      mesh.corners.push_back(static_cast<int>(i));
    }
  }
  // Without Gamma references, the mesher's regions become the tets' references and its
  // boundary ids the triangles' (an adapted .vtu converted for mmg keeps its regions).
  vtkDataArray* cellRefs = grid->GetCellData()->GetArray(kRef);
  vtkDataArray* tetRefs =
    cellRefs ? cellRefs : grid->GetCellData()->GetArray(metricalign::names::RegionId);
  vtkDataArray* triangleRefs =
    cellRefs ? cellRefs : grid->GetCellData()->GetArray(metricalign::names::BoundaryRegion);
  vtkDataArray* ridges = grid->GetCellData()->GetArray(kRidge);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const int type = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    const auto id = [&ids](int k) { return static_cast<int>(ids->GetId(k)); };
    const int ref = toRef(type == VTK_TETRA ? tetRefs
        : type == VTK_TRIANGLE              ? triangleRefs
                                            : cellRefs,
      c);
    const vtkIdType expected = type == VTK_TETRA ? 4 : type == VTK_TRIANGLE ? 3 : 2;
    if ((type == VTK_TETRA || type == VTK_TRIANGLE || type == VTK_LINE) &&
      ids->GetNumberOfIds() != expected)
    {
      return "cell " + std::to_string(c) + " has " + std::to_string(ids->GetNumberOfIds()) +
        " points for its type";
    }
    if (type == VTK_TETRA)
    {
      mesh.tets.push_back({ { id(0), id(1), id(2), id(3) } });
      mesh.tetRefs.push_back(ref);
    }
    else if (type == VTK_TRIANGLE)
    {
      mesh.triangles.push_back({ { id(0), id(1), id(2) } });
      mesh.triangleRefs.push_back(ref);
    }
    else if (type == VTK_LINE)
    {
      if (ridges && ridges->GetComponent(c, 0) != 0.0)
      {
        mesh.ridges.push_back(static_cast<int>(mesh.edges.size()));
      }
      mesh.edges.push_back({ { id(0), id(1) } });
      mesh.edgeRefs.push_back(ref);
    }
    else if (type != VTK_VERTEX && type != VTK_POLY_VERTEX && type != VTK_EMPTY_CELL)
    {
      return "cell " + std::to_string(c) + " is a " + cellTypeName(type) +
        ": only tetrahedra, triangles and lines can be written (apply Tetrahedralize first)";
    }
  }
  return "";
}

int solutionType(vtkDataArray* array, bool isMetric)
{
  const int n = array->GetNumberOfComponents();
  if (isMetric)
  {
    return n == 6 || n == 9 ? metricalign::GammaSymmetricTensor : 0;
  }
  switch (n)
  {
    case 1:
      return metricalign::GammaScalar;
    case 3:
      return metricalign::GammaVector;
    case 6:
      return metricalign::GammaSymmetricTensor;
    case 9:
      return metricalign::GammaMatrix;
    default:
      return 0;
  }
}

/// One field's values of point i, in our storage order (a 9-component metric is symmetrised).
void appendValues(vtkDataArray* array, int type, vtkIdType i, std::vector<double>& out)
{
  const int n = array->GetNumberOfComponents();
  if (type == metricalign::GammaSymmetricTensor && n == 9)
  {
    double m[9];
    array->GetTuple(i, m);
    // Row-major 3x3 -> XX, YY, ZZ, XY, YZ, XZ.
    const double v[6] = { m[0], m[4], m[8], 0.5 * (m[1] + m[3]), 0.5 * (m[5] + m[7]),
      0.5 * (m[2] + m[6]) };
    out.insert(out.end(), v, v + 6);
    return;
  }
  for (int c = 0; c < n; ++c)
  {
    out.push_back(array->GetComponent(i, c));
  }
}

std::string solutionPath(const std::string& meshPath)
{
  const bool binary = metricalign::isGammaBinaryPath(meshPath);
  const std::size_t dot = meshPath.find_last_of('.');
  const std::size_t slash = meshPath.find_last_of("/\\");
  const std::string stem = dot == std::string::npos || (slash != std::string::npos && dot < slash)
    ? meshPath
    : meshPath.substr(0, dot);
  return stem + (binary ? ".solb" : ".sol");
}
} // namespace

vtkGammaMeshWriter::vtkGammaMeshWriter()
{
  this->SetMetricArrayName(metricalign::names::Metric);
}

vtkGammaMeshWriter::~vtkGammaMeshWriter()
{
  this->SetFileName(nullptr);
  this->SetMetricArrayName(nullptr);
}

vtkUnstructuredGrid* vtkGammaMeshWriter::GetInput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->Superclass::GetInput());
}

int vtkGammaMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkGammaMeshWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkUnstructuredGrid* input = this->GetInput();
  if (!input)
  {
    vtkErrorMacro("The Gamma mesh writer needs an unstructured grid.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name was set.");
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  const std::string path = this->FileName;
  metricalign::GammaMesh mesh;
  const std::string problem = toGammaMesh(input, mesh);
  if (!problem.empty())
  {
    vtkErrorMacro(<< path << ": " << problem);
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  const metricalign::GammaWriteOptions options{ metricalign::isGammaBinaryPath(path),
    this->Version };
  std::string error;
  if (!metricalign::writeGammaMesh(path, mesh, options, error))
  {
    vtkErrorMacro(<< path << ": " << error);
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  this->UpdateProgress(0.5);
  if (!this->WriteSolution)
  {
    return;
  }

  vtkPointData* pd = input->GetPointData();
  std::vector<vtkDataArray*> arrays;
  std::vector<int> types;
  const std::string metricName = this->MetricArrayName ? this->MetricArrayName : "";
  if (vtkDataArray* metric = metricName.empty() ? nullptr : pd->GetArray(metricName.c_str()))
  {
    const int type = solutionType(metric, true);
    if (type == 0)
    {
      vtkErrorMacro(<< "The metric array '" << metricName << "' has "
                    << metric->GetNumberOfComponents() << " components (6 or 9 expected).");
      this->SetErrorCode(vtkErrorCode::UserError);
      return;
    }
    arrays.push_back(metric);
    types.push_back(type);
  }
  for (int a = 0; this->WritePointArrays && a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (!array ||
      (name && (metricName == name || std::string(kRef) == name || std::string(kCorner) == name)))
    {
      continue;
    }
    const int type = solutionType(array, false);
    if (type == 0)
    {
      vtkWarningMacro(<< "Point array '" << (name ? name : "") << "' ("
                      << array->GetNumberOfComponents()
                      << " components) is not written: the format holds 1, 3, 6 or 9.");
      continue;
    }
    arrays.push_back(array);
    types.push_back(type);
  }
  if (arrays.empty())
  {
    return;
  }
  metricalign::GammaSolution sol;
  sol.types = types;
  sol.numVertices = static_cast<std::size_t>(input->GetNumberOfPoints());
  sol.values.reserve(sol.numVertices * sol.stride());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    for (std::size_t f = 0; f < arrays.size(); ++f)
    {
      appendValues(arrays[f], types[f], i, sol.values);
    }
  }
  const std::string solPath = solutionPath(path);
  if (!metricalign::writeGammaSolution(solPath, sol, options, error))
  {
    vtkErrorMacro(<< solPath << ": " << error);
    this->SetErrorCode(vtkErrorCode::UserError);
  }
}

void vtkGammaMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Version: " << this->Version << "\n";
  os << indent << "WriteSolution: " << this->WriteSolution << "\n";
  os << indent << "MetricArrayName: " << (this->MetricArrayName ? this->MetricArrayName : "")
     << "\n";
  os << indent << "WritePointArrays: " << this->WritePointArrays << "\n";
}
