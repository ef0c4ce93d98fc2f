/// \file CliSupport.h
/// \brief Shared pieces of the `metricalign` commands: arguments, VTK I/O, error collection.
#pragma once

#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkUnstructuredGrid;

namespace metricalign
{
namespace cli
{

/// Collects VTK errors so that a failure prints one clear line; warnings go to stderr.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  void DisplayText(const char* text) override;
  /// The first collected error without VTK's "vtkClass (0x...):" prefix.
  std::string firstError() const;
  std::vector<std::string> Errors;
};

/// Positional arguments and "--key value" options; an option not followed by a value (end,
/// or another option) is a flag with value "1".
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  bool has(const std::string& key) const { return options.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback = "") const;
  double number(const std::string& key, double fallback) const;
};
Arguments parseArguments(int argc, char** argv, int first);

bool endsWith(const std::string& s, const std::string& suffix);
/// Reads a .vtu or legacy .vtk unstructured grid; throws std::runtime_error with the reason.
vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& path);
/// Writes .vtu (inline binary, zlib level 1) or legacy binary .vtk by extension.
void writeGrid(vtkUnstructuredGrid* grid, const std::string& path);
/// Selects the metric array by name, or the active point tensors / "Metric" when name is empty.
void selectMetric(vtkAlgorithm* filter, vtkUnstructuredGrid* grid, const std::string& name);
std::string fieldString(vtkDataObject* data, const char* name);
void writeText(const std::string& path, const std::string& text);
/// Runs the filter; throws with the first VTK error when it fails.
void checkUpdate(vtkAlgorithm* filter, CollectingOutputWindow* log, const char* what);
double peakRssMb();
/// Inserts extra "key": value text before the final brace of a JSON object.
std::string extendJson(const std::string& object, const std::string& extra);

/// One sub-command: `metricalign NAME ...`.
struct Command
{
  const char* name;
  const char* usage;
  int (*run)(const Arguments& args, CollectingOutputWindow* log);
};

} // namespace cli
} // namespace metricalign
