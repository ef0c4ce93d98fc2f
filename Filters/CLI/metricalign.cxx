// metricalign: command line front end to MetricAlign (quality, analytic metric, box, adapt).
#include "MetricAlignArrayNames.h"
#include "vtkAnalyticMetric.h"
#include "vtkMetricAlignedMesher.h"
#include "vtkMetricMeshQuality.h"

#include "vtkCellData.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <sys/resource.h>

#include <cctype>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{

/// Collects VTK errors and warnings so that a failure prints one clear line.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override { this->Errors.emplace_back(text); }
  void DisplayWarningText(const char* text) override { std::cerr << "warning: " << clean(text) << "\n"; }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override { std::cerr << text; }
  static std::string clean(const std::string& text)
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
  std::string firstError() const { return this->Errors.empty() ? "" : clean(this->Errors.front()); }
  std::vector<std::string> Errors;
};
vtkStandardNewMacro(CollectingOutputWindow);

struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool has(const std::string& key) const { return options.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const
  {
    auto it = options.find(key);
    return it == options.end() ? fallback : it->second;
  }
};

const char* const kUsage =
  "usage:\n"
  "  metricalign quality MESH [--metric ARRAY] [--json FILE]\n"
  "  metricalign adapt IN [--metric ARRAY] -o OUT.vtu [--placement standard|aligned|orthogonal]\n"
  "              [--json FILE] [--feature-angle DEG] [--keep-boundary] [--max-iterations N]\n"
  "              [--allow-large] [--quality] [--repair]\n"
  "  metricalign analytic IN --kind uniform|cube-linear|polar-1 [--h0 H0] [--h H] -o OUT.vtu\n"
  "  metricalign box N -o OUT.vtu     (unit box, N^3 hexahedra split into 6 tetrahedra each)\n"
  "MESH/IN: .vtu or legacy .vtk unstructured grid. Exit status 0 on success, 1 on bad input.\n";

bool isFlag(const std::string& key)
{
  return key == "--keep-boundary" || key == "--allow-large" || key == "--quality" ||
    key == "--repair" || key == "--help";
}

Arguments parse(int argc, char** argv, int first)
{
  Arguments args;
  for (int i = first; i < argc; ++i)
  {
    std::string a = argv[i];
    if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.')))
    {
      if (isFlag(a))
      {
        args.options[a] = "1";
      }
      else if (i + 1 < argc)
      {
        args.options[a] = argv[++i];
      }
      else
      {
        throw std::runtime_error("option " + a + " needs a value");
      }
    }
    else
    {
      args.positional.push_back(a);
    }
  }
  return args;
}

bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    throw std::runtime_error("cannot open " + path);
  }
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (endsWith(path, ".vtu"))
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    grid = reader->GetOutput();
  }
  else if (endsWith(path, ".vtk"))
  {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    grid = reader->GetOutput();
  }
  else
  {
    throw std::runtime_error("unknown file type (expected .vtu or .vtk): " + path);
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
        filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
          metricalign::names::Metric);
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

int runQuality(const Arguments& args, CollectingOutputWindow* log)
{
  if (args.positional.size() != 1)
  {
    throw std::runtime_error("quality needs exactly one MESH");
  }
  auto grid = readGrid(args.positional[0]);
  vtkNew<vtkMetricMeshQuality> quality;
  quality->SetInputData(grid);
  selectMetric(quality, grid, args.get("--metric"));
  checkUpdate(quality, log, "quality");
  const std::string json = fieldString(quality->GetOutput(), metricalign::names::SummaryJson);
  std::cout << json << "\n";
  if (args.has("--json"))
  {
    writeText(args.get("--json"), json);
  }
  return 0;
}

int runAnalytic(const Arguments& args, CollectingOutputWindow* log)
{
  if (args.positional.size() != 1 || !args.has("-o"))
  {
    throw std::runtime_error("analytic needs IN and -o OUT");
  }
  auto grid = readGrid(args.positional[0]);
  vtkNew<vtkAnalyticMetric> metric;
  const std::string kind = args.get("--kind", "cube-linear");
  if (kind == "uniform")
    metric->SetMetricKind(vtkAnalyticMetric::UNIFORM);
  else if (kind == "cube-linear")
    metric->SetMetricKind(vtkAnalyticMetric::CUBE_LINEAR);
  else if (kind == "polar-1")
    metric->SetMetricKind(vtkAnalyticMetric::POLAR_1);
  else
    throw std::runtime_error("unknown --kind '" + kind + "' (uniform, cube-linear, polar-1)");
  metric->SetH0(std::stod(args.get("--h0", "0.001")));
  metric->SetH(std::stod(args.get("--h", "0.1")));
  metric->SetInputData(grid);
  checkUpdate(metric, log, "analytic metric");
  writeGrid(vtkUnstructuredGrid::SafeDownCast(metric->GetOutputDataObject(0)), args.get("-o"));
  return 0;
}

/// The UGAWG start mesh: the unit box as N^3 hexahedra, each split into 6 tetrahedra that
/// share the main diagonal (conforming across hexahedra since every hex is split alike).
int runBox(const Arguments& args, CollectingOutputWindow*)
{
  if (args.positional.size() != 1 || !args.has("-o"))
  {
    throw std::runtime_error("box needs N and -o OUT");
  }
  const int n = std::stoi(args.positional[0]);
  if (n < 1 || n > 400)
  {
    throw std::runtime_error("box N must be in [1, 400]");
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto id = [n](int i, int j, int k) { return static_cast<vtkIdType>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        points->InsertNextPoint(double(i) / n, double(j) / n, double(k) / n);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->Allocate(6 * n * n * n);
  // Kuhn split of the cube [0,1]^3 along the diagonal v0-v7 (corner bits: x=1, y=2, z=4).
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        auto corner = [&](int bits) { return id(i + (bits & 1), j + ((bits >> 1) & 1), k + ((bits >> 2) & 1)); };
        for (const auto& p : paths)
        {
          vtkIdType tet[4] = { corner(0), corner(p[0]), corner(p[1]), corner(7) };
          // Orient positively: the path x->xy (bits 1,3) is right-handed; others alternate.
          double a[3], b[3], c[3], d[3];
          points->GetPoint(tet[0], a);
          points->GetPoint(tet[1], b);
          points->GetPoint(tet[2], c);
          points->GetPoint(tet[3], d);
          const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
          const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
          const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
          const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0]);
          if (det < 0)
            std::swap(tet[1], tet[2]);
          grid->InsertNextCell(VTK_TETRA, 4, tet);
        }
      }
  writeGrid(grid, args.get("-o"));
  return 0;
}

int runAdapt(const Arguments& args, CollectingOutputWindow* log)
{
  if (args.positional.size() != 1 || !args.has("-o"))
  {
    throw std::runtime_error("adapt needs IN and -o OUT.vtu");
  }
  auto grid = readGrid(args.positional[0]);
  vtkNew<vtkMetricAlignedMesher> mesher;
  mesher->SetInputData(grid);
  selectMetric(mesher, grid, args.get("--metric"));
  const std::string placement = args.get("--placement", "orthogonal");
  if (placement == "standard")
    mesher->SetPlacement(vtkMetricAlignedMesher::STANDARD);
  else if (placement == "aligned")
    mesher->SetPlacement(vtkMetricAlignedMesher::ALIGNED);
  else if (placement == "orthogonal")
    mesher->SetPlacement(vtkMetricAlignedMesher::ORTHOGONAL);
  else
    throw std::runtime_error("unknown --placement '" + placement + "'");
  if (args.has("--feature-angle"))
    mesher->SetFeatureAngle(std::stod(args.get("--feature-angle")));
  if (args.has("--max-iterations"))
    mesher->SetMaximumIterations(std::stoi(args.get("--max-iterations")));
  mesher->SetKeepInputBoundary(args.has("--keep-boundary"));
  mesher->SetAllowLargeOutput(args.has("--allow-large"));
  mesher->SetRepairMetric(args.has("--repair"));
  mesher->SetComputeQuality(args.has("--quality"));
  const auto start = std::chrono::steady_clock::now();
  checkUpdate(mesher, log, "adapt");
  const double adaptSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto* adapted = vtkUnstructuredGrid::SafeDownCast(mesher->GetOutputDataObject(0));
  writeGrid(adapted, args.get("-o"));

  vtkNew<vtkMetricMeshQuality> quality;
  quality->SetInputData(adapted);
  quality->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, metricalign::names::Metric);
  checkUpdate(quality, log, "quality of the adapted mesh");
  const std::string summary = fieldString(quality->GetOutput(), metricalign::names::SummaryJson);
  const std::string stats = fieldString(adapted, metricalign::names::AdaptSummaryJson);
  std::ostringstream extra;
  extra << "\"placement\": \"" << placement << "\",\n  \"seconds_total\": " << adaptSeconds
        << ",\n  \"peak_rss_mb\": " << peakRssMb() << ",\n  \"adapt\": " << (stats.empty() ? "{}" : stats);
  const std::string json = extendJson(summary, extra.str());
  std::cout << json << "\n";
  if (args.has("--json"))
  {
    writeText(args.get("--json"), json);
  }
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  // Errors reach the user as one line; VTK's own logger would print each one with a banner.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<CollectingOutputWindow> log;
  vtkOutputWindow::SetInstance(log);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    std::cout << kUsage;
    return argc < 2 ? 1 : 0;
  }
  const std::string command = argv[1];
  try
  {
    const Arguments args = parse(argc, argv, 2);
    if (command == "quality")
      return runQuality(args, log);
    if (command == "adapt")
      return runAdapt(args, log);
    if (command == "analytic")
      return runAnalytic(args, log);
    if (command == "box")
      return runBox(args, log);
    std::cerr << "metricalign: unknown command '" << command << "'\n" << kUsage;
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "metricalign: " << e.what() << "\n";
    return 1;
  }
}
