#include "CliSupport.h"

#include "MetricAlignArrayNames.h"
#include "MetricAlignMergeBlocks.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLMultiBlockDataReader.h"
#include "vtkXMLPUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <sys/resource.h>

#include <fstream>
#include <iostream>

namespace metricalign
{
namespace cli
{

vtkStandardNewMacro(CollectingOutputWindow);

namespace
{
std::string cleanMessage(const std::string& text)
{
  // VTK prefixes messages with "ERROR: In file, line N\nvtkClass (0x...): message".
  std::string s = text;
  const std::size_t colon = s.find("): ");
  if (colon != std::string::npos)
  {
    s = s.substr(colon + 3);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
  {
    s.pop_back();
  }
  return s;
}
} // namespace

void CollectingOutputWindow::DisplayErrorText(const char* text)
{
  this->Errors.emplace_back(text);
}

void CollectingOutputWindow::DisplayWarningText(const char* text)
{
  std::cerr << "warning: " << cleanMessage(text) << "\n";
}

void CollectingOutputWindow::DisplayGenericWarningText(const char* text)
{
  this->DisplayWarningText(text);
}

void CollectingOutputWindow::DisplayText(const char* text)
{
  std::cerr << text;
}

std::string CollectingOutputWindow::firstError() const
{
  return this->Errors.empty() ? "" : cleanMessage(this->Errors.front());
}

std::string Arguments::get(const std::string& key, const std::string& fallback) const
{
  auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}

double Arguments::number(const std::string& key, double fallback) const
{
  if (!has(key))
  {
    return fallback;
  }
  const std::string text = get(key);
  try
  {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size())
    {
      return value;
    }
  }
  catch (const std::exception&)
  {
  }
  throw std::runtime_error("option " + key + " needs a number, got '" + text + "'");
}

Arguments parseArguments(int argc, char** argv, int first)
{
  // "-x" but not a negative number such as "-1" or "-.5".
  auto isOption = [](const std::string& a)
  {
    return a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) &&
      a[1] != '.';
  };
  Arguments args;
  for (int i = first; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (!isOption(a))
    {
      args.positional.push_back(a);
      continue;
    }
    // A flag followed by another option has no value: "--keep-boundary -o out.vtu" took "-o"
    // as the flag's value and out.vtu as a second input.
    const bool hasValue = i + 1 < argc && !isOption(argv[i + 1]);
    args.options[a] = hasValue ? argv[++i] : "1";
  }
  return args;
}

bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

namespace
{
/// The output of a file reader of type Reader, updated.
template <class Reader>
vtkSmartPointer<vtkDataObject> readWith(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutputDataObject(0);
}
} // namespace

vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    throw std::runtime_error("cannot open " + path);
  }
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (endsWith(path, ".vtu"))
  {
    grid = vtkUnstructuredGrid::SafeDownCast(readWith<vtkXMLUnstructuredGridReader>(path));
  }
  else if (endsWith(path, ".vtk"))
  {
    grid = vtkUnstructuredGrid::SafeDownCast(readWith<vtkUnstructuredGridReader>(path));
  }
  else if (endsWith(path, ".pvtu"))
  {
    // A parallel solver's pieces, all of them: their shared points are merged later, as for
    // any cells carrying their own copies of shared points.
    grid = vtkUnstructuredGrid::SafeDownCast(readWith<vtkXMLPUnstructuredGridReader>(path));
  }
  else if (endsWith(path, ".vtm"))
  {
    // Zones and boundary patches, as one domain (MetricAlignMergeBlocks.h; the mesher's default
    // region and boundary-region array names).
    const vtkSmartPointer<vtkDataObject> read = readWith<vtkXMLMultiBlockDataReader>(path);
    auto* blocks = vtkCompositeDataSet::SafeDownCast(read);
    if (!blocks)
    {
      throw std::runtime_error("no multiblock data could be read from " + path);
    }
    const MergedBlocks merged = mergeVolumeBlocks(blocks, names::RegionId, names::BoundaryRegion);
    if (merged.volumeBlocks == 0)
    {
      throw std::runtime_error(path + " has no block with 3D cells");
    }
    grid = merged.grid;
  }
  else
  {
    throw std::runtime_error("unknown file type (expected .vtu, .pvtu, .vtm or .vtk): " + path);
  }
  if (!grid || grid->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("no unstructured grid could be read from " + path);
  }
  return grid;
}

void writeGrid(vtkUnstructuredGrid* grid, const std::string& path)
{
  int ok = 0;
  if (endsWith(path, ".vtk"))
  {
    vtkNew<vtkUnstructuredGridWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(grid);
    writer->SetFileTypeToBinary();
    ok = writer->Write();
  }
  else
  {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToZLib();
    // Fastest deflate: about 2x less compression time than VTK's default level 5 for ~2%
    // larger files; any zlib reader decodes it (the data is the same).
    writer->SetCompressionLevel(1);
    ok = writer->Write();
  }
  if (!ok)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

/// Selects the metric array by name, or the active point tensors when no name is given.
void selectMetric(vtkAlgorithm* filter, vtkUnstructuredGrid* grid, const std::string& name)
{
  if (name.empty())
  {
    if (!grid->GetPointData()->GetTensors())
    {
      if (grid->GetPointData()->GetArray(metricalign::names::Metric))
      {
        filter->SetInputArrayToProcess(
          0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, metricalign::names::Metric);
        return;
      }
      throw std::runtime_error(
        "the mesh has no active point tensors and no 'Metric' array: pass --metric ARRAY");
    }
    return;
  }
  const bool onPoints = grid->GetPointData()->GetAbstractArray(name.c_str()) != nullptr;
  const bool onCells = grid->GetCellData()->GetAbstractArray(name.c_str()) != nullptr;
  if (!onPoints && !onCells)
  {
    throw std::runtime_error("no array named '" + name + "' in the mesh");
  }
  filter->SetInputArrayToProcess(0, 0, 0,
    onPoints ? vtkDataObject::FIELD_ASSOCIATION_POINTS : vtkDataObject::FIELD_ASSOCIATION_CELLS,
    name.c_str());
}

std::string fieldString(vtkDataObject* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : std::string();
}

void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text << "\n";
  if (!out)
  {
    throw std::runtime_error("cannot write " + path);
  }
}

void checkUpdate(vtkAlgorithm* filter, CollectingOutputWindow* log, const char* what)
{
  log->Errors.clear();
  const int ok = filter->GetExecutive()->Update();
  if (!ok || !log->Errors.empty())
  {
    const std::string reason = log->firstError();
    throw std::runtime_error(std::string(what) + " failed" + (reason.empty() ? "" : ": " + reason));
  }
}

double peakRssMb()
{
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // ru_maxrss is in KiB on Linux
}

/// Inserts extra key/value text before the final brace of a JSON object.
std::string extendJson(const std::string& object, const std::string& extra)
{
  const std::size_t close = object.rfind('}');
  if (close == std::string::npos)
  {
    return "{" + extra + "}";
  }
  std::string head = object.substr(0, close);
  while (!head.empty() && (head.back() == ' ' || head.back() == '\n'))
  {
    head.pop_back();
  }
  return head + (head.back() == '{' ? "" : ",") + "\n  " + extra + "\n}";
}

} // namespace cli
} // namespace metricalign
