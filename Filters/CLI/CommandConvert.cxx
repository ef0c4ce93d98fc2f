// `metricalign convert IN OUT`: between .vtu/.vtk and Gamma .mesh/.meshb (+ .sol/.solb beside).
#include "CliCommands.h"

#include "CliSupport.h"
#include "vtkGammaMeshReader.h"
#include "vtkGammaMeshWriter.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace metricalign
{
namespace cli
{
namespace
{
bool isGammaPath(const std::string& path)
{
  return endsWith(path, ".mesh") || endsWith(path, ".meshb");
}

vtkSmartPointer<vtkUnstructuredGrid> readAny(
  const std::string& path, const Arguments& args, CollectingOutputWindow* log)
{
  if (!isGammaPath(path))
  {
    return readGrid(path);
  }
  vtkNew<vtkGammaMeshReader> reader;
  reader->SetFileName(path.c_str());
  if (args.has("--solution"))
  {
    reader->SetSolutionFileName(args.get("--solution").c_str());
  }
  reader->SetReadSolution(!args.has("--no-solution"));
  reader->SetReadSurfaceCells(!args.has("--tets-only"));
  checkUpdate(reader, log, "reading");
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

void writeGamma(vtkUnstructuredGrid* grid, const std::string& path, const Arguments& args,
  CollectingOutputWindow* log)
{
  vtkNew<vtkGammaMeshWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  const double version = args.number("--version", 0);
  if (version != static_cast<int>(version) || version < 0 || version > 4)
  {
    throw std::runtime_error("--version must be 0 (automatic) or 1 to 4");
  }
  writer->SetVersion(static_cast<int>(version));
  writer->SetWriteSolution(!args.has("--no-solution"));
  if (args.has("--metric"))
  {
    writer->SetMetricArrayName(args.get("--metric").c_str());
  }
  writer->SetWritePointArrays(args.has("--all-point-arrays"));
  log->Errors.clear();
  if (!writer->Write() || !log->Errors.empty())
  {
    const std::string reason = log->firstError();
    throw std::runtime_error("writing failed" + (reason.empty() ? "" : ": " + reason));
  }
}
} // namespace

int runConvertCommand(const Arguments& args, CollectingOutputWindow* log)
{
  if (args.positional.size() != 2)
  {
    throw std::runtime_error("convert needs IN and OUT");
  }
  const std::string in = args.positional[0];
  const std::string out = args.positional[1];
  vtkSmartPointer<vtkUnstructuredGrid> grid = readAny(in, args, log);
  if (isGammaPath(out))
  {
    writeGamma(grid, out, args, log);
  }
  else if (endsWith(out, ".vtu") || endsWith(out, ".vtk"))
  {
    writeGrid(grid, out);
  }
  else
  {
    throw std::runtime_error("unknown output type (expected .vtu, .vtk, .mesh or .meshb): " + out);
  }
  return 0;
}

} // namespace cli
} // namespace metricalign
