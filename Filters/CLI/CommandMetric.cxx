// `metricalign metric`: the multiscale Lp metric of a point field (vtkMetricFromField).
#include "CliCommands.h"

#include "CliSupport.h"
#include "MetricAlignArrayNames.h"
#include "vtkMetricFromField.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <stdexcept>

namespace metricalign
{
namespace cli
{

int runMetricCommand(const Arguments& args, CollectingOutputWindow* log)
{
  if (args.positional.size() != 1 || !args.has("-o") || !args.has("--field"))
  {
    throw std::runtime_error("metric needs IN, --field NAME and -o OUT");
  }
  if (args.has("--complexity") == args.has("--vertices"))
  {
    throw std::runtime_error("metric needs exactly one of --complexity C and --vertices N");
  }
  auto grid = readGrid(args.positional[0]);
  vtkNew<vtkMetricFromField> metric;
  metric->SetInputData(grid);
  metric->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, args.get("--field").c_str());
  metric->SetComponent(static_cast<int>(args.number("--component", -1)));
  metric->SetAdditionalFields(args.get("--fields").c_str());
  if (args.has("--complexity"))
  {
    metric->SetTargetMode(vtkMetricFromField::TARGET_COMPLEXITY);
    metric->SetTargetComplexity(args.number("--complexity", 0));
  }
  else
  {
    metric->SetTargetMode(vtkMetricFromField::TARGET_VERTICES);
    metric->SetTargetVertices(args.number("--vertices", 0));
  }
  metric->SetP(args.number("--p", 2));
  metric->SetHMin(args.number("--hmin", 0));
  metric->SetHMax(args.number("--hmax", 0));
  metric->SetMaxAnisotropy(args.number("--max-anisotropy", 0));
  metric->SetGradation(args.number("--gradation", 0));
  metric->SetFitDegree(static_cast<int>(args.number("--fit-degree", 3)));
  metric->SetAllowLargeOutput(args.has("--allow-large"));
  checkUpdate(metric, log, "metric");
  auto* out = vtkUnstructuredGrid::SafeDownCast(metric->GetOutputDataObject(0));
  vtkDataArray* c = out->GetFieldData()->GetArray(names::Complexity);
  vtkDataArray* t = out->GetFieldData()->GetArray("MetricTargetComplexity");
  vtkDataArray* n = out->GetFieldData()->GetArray("MetricPredictedVertices");
  if (c && t && n)
  {
    std::cout << "complexity " << c->GetTuple1(0) << " (target " << t->GetTuple1(0)
              << "), predicted vertices " << n->GetTuple1(0) << "\n";
  }
  writeGrid(out, args.get("-o"));
  return 0;
}

} // namespace cli
} // namespace metricalign
