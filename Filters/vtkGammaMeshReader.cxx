#include "vtkGammaMeshReader.h"

#include "MetricAlignArrayNames.h"
#include "io/GammaMesh.h"
#include "io/GammaSolution.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <fstream>
#include <string>

vtkStandardNewMacro(vtkGammaMeshReader);

namespace
{
constexpr const char* kRef = metricalign::names::GammaReference;
constexpr const char* kCorner = "Corner";
constexpr const char* kRidge = "Ridge";

std::string stemOf(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return path;
  }
  return path.substr(0, dot);
}

bool exists(const std::string& path)
{
  return std::ifstream(path).good();
}

/// Points, cells (tets, then triangles, then edges) and their Ref/Ridge/Corner arrays.
void fillGrid(const metricalign::GammaMesh& mesh, bool surfaceCells, vtkUnstructuredGrid* grid)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
  {
    const auto& p = mesh.vertices[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);

  const std::size_t nt = mesh.tets.size();
  const std::size_t nf = surfaceCells ? mesh.triangles.size() : 0;
  const std::size_t ne = surfaceCells ? mesh.edges.size() : 0;
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkUnsignedCharArray> types;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(nt + nf + ne + 1));
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(4 * nt + 3 * nf + 2 * ne));
  types->SetNumberOfTuples(static_cast<vtkIdType>(nt + nf + ne));
  vtkNew<vtkIntArray> refs;
  refs->SetName(kRef);
  refs->SetNumberOfTuples(static_cast<vtkIdType>(nt + nf + ne));
  vtkIdType cell = 0;
  vtkIdType at = 0;
  auto add = [&](const int* ids, int n, int type, int ref)
  {
    offsets->SetValue(cell, at);
    for (int k = 0; k < n; ++k)
    {
      connectivity->SetValue(at++, ids[k]);
    }
    types->SetValue(cell, static_cast<unsigned char>(type));
    refs->SetValue(cell, ref);
    ++cell;
  };
  for (std::size_t i = 0; i < nt; ++i)
  {
    add(mesh.tets[i].data(), 4, VTK_TETRA, mesh.tetRefs[i]);
  }
  for (std::size_t i = 0; i < nf; ++i)
  {
    add(mesh.triangles[i].data(), 3, VTK_TRIANGLE, mesh.triangleRefs[i]);
  }
  for (std::size_t i = 0; i < ne; ++i)
  {
    add(mesh.edges[i].data(), 2, VTK_LINE, mesh.edgeRefs[i]);
  }
  offsets->SetValue(cell, at);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(types, cells);
  grid->GetCellData()->AddArray(refs);
  if (ne > 0)
  {
    vtkNew<vtkUnsignedCharArray> ridge;
    ridge->SetName(kRidge);
    ridge->SetNumberOfTuples(static_cast<vtkIdType>(nt + nf + ne));
    ridge->FillValue(0);
    for (int e : mesh.ridges)
    {
      ridge->SetValue(static_cast<vtkIdType>(nt + nf) + e, 1);
    }
    grid->GetCellData()->AddArray(ridge);
  }

  vtkNew<vtkIntArray> vertexRefs;
  vertexRefs->SetName(kRef);
  vertexRefs->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertexRefs.size(); ++i)
  {
    vertexRefs->SetValue(static_cast<vtkIdType>(i), mesh.vertexRefs[i]);
  }
  grid->GetPointData()->AddArray(vertexRefs);
  vtkNew<vtkUnsignedCharArray> corner;
  corner->SetName(kCorner);
  corner->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
  corner->FillValue(0);
  for (int v : mesh.corners)
  {
    corner->SetValue(v, 1);
  }
  grid->GetPointData()->AddArray(corner);
}

void addSolution(const metricalign::GammaSolution& sol, vtkUnstructuredGrid* grid)
{
  int tensors = 0;
  for (int type : sol.types)
  {
    tensors += type == metricalign::GammaSymmetricTensor ? 1 : 0;
  }
  const std::size_t stride = sol.stride();
  for (std::size_t f = 0; f < sol.types.size(); ++f)
  {
    const int type = sol.types[f];
    const auto components = static_cast<int>(metricalign::gammaSolutionComponents(type));
    const std::size_t offset = metricalign::gammaSolutionOffset(sol, f);
    vtkNew<vtkDoubleArray> array;
    const bool isMetric = type == metricalign::GammaSymmetricTensor && tensors == 1;
    const std::string name = isMetric ? metricalign::names::Metric : "Sol" + std::to_string(f + 1);
    array->SetName(name.c_str());
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(sol.numVertices));
    if (type == metricalign::GammaSymmetricTensor)
    {
      const char* componentNames[6] = { "XX", "YY", "ZZ", "XY", "YZ", "XZ" };
      for (int c = 0; c < 6; ++c)
      {
        array->SetComponentName(c, componentNames[c]);
      }
    }
    double* out = array->GetPointer(0);
    for (std::size_t i = 0; i < sol.numVertices; ++i)
    {
      for (int c = 0; c < components; ++c)
      {
        out[i * components + static_cast<std::size_t>(c)] = sol.values[i * stride + offset + c];
      }
    }
    grid->GetPointData()->AddArray(array);
    if (isMetric)
    {
      grid->GetPointData()->SetActiveTensors(name.c_str());
    }
  }
}
} // namespace

vtkGammaMeshReader::vtkGammaMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkGammaMeshReader::~vtkGammaMeshReader()
{
  this->SetFileName(nullptr);
  this->SetSolutionFileName(nullptr);
}

int vtkGammaMeshReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::ifstream file(fileName, std::ios::binary);
  char head[20] = {};
  file.read(head, sizeof head);
  const std::string text(head, static_cast<std::size_t>(file.gcount()));
  const bool binary = text.size() >= 4 &&
    ((text[0] == 1 && text[1] == 0 && text[2] == 0 && text[3] == 0) ||
      (text[0] == 0 && text[1] == 0 && text[2] == 0 && text[3] == 1));
  return binary || text.find("MeshVersion") != std::string::npos ? 1 : 0;
}

int vtkGammaMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name was set.");
    return 0;
  }
  metricalign::GammaMesh mesh;
  metricalign::GammaFileInfo info;
  std::string error;
  if (!metricalign::readGammaMesh(this->FileName, mesh, error, &info))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  for (const std::string& skipped : info.skippedKeywords)
  {
    if (skipped == "Hexahedra" || skipped == "Prisms" || skipped == "Pyramids" ||
      skipped == "Quadrilaterals")
    {
      vtkWarningMacro("The file's " << skipped << " are not read (tetrahedral meshes only).");
    }
  }
  this->UpdateProgress(0.5);
  fillGrid(mesh, this->ReadSurfaceCells, output);

  if (!this->ReadSolution)
  {
    return 1;
  }
  std::string solPath = this->SolutionFileName ? this->SolutionFileName : "";
  if (solPath.empty())
  {
    const std::string stem = stemOf(this->FileName);
    solPath =
      exists(stem + ".solb") ? stem + ".solb" : (exists(stem + ".sol") ? stem + ".sol" : "");
    if (solPath.empty())
    {
      return 1;
    }
  }
  metricalign::GammaSolution sol;
  if (!metricalign::readGammaSolution(solPath, sol, error))
  {
    vtkErrorMacro(<< error);
    output->Initialize();
    return 0;
  }
  if (sol.numVertices != mesh.vertices.size())
  {
    vtkErrorMacro(<< solPath << ": the solution has " << sol.numVertices
                  << " vertices but the mesh has " << mesh.vertices.size() << ".");
    output->Initialize();
    return 0;
  }
  addSolution(sol, output);
  return 1;
}

void vtkGammaMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent
     << "SolutionFileName: " << (this->SolutionFileName ? this->SolutionFileName : "(auto)")
     << "\n";
  os << indent << "ReadSolution: " << this->ReadSolution << "\n";
  os << indent << "ReadSurfaceCells: " << this->ReadSurfaceCells << "\n";
}
