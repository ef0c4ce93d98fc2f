#include "CliCommands.h"

#include "CliSupport.h"
#include "MetricAlignArrayNames.h"
#include "ProgressPrinter.h"
#include "vtkMetricAlignedMesher.h"
#include "vtkMetricMeshQuality.h"

#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace metricalign
{
namespace cli
{

namespace
{
/// --regions / --boundary-regions, by default the mesher's own names; a Gamma mesh converted
/// to .vtu (`metricalign convert`) carries its tet and triangle references as "Ref", which
/// then serves as both, so that its regions and boundary references survive the adaptation.
void selectRegionArrays(
  vtkMetricAlignedMesher* mesher, vtkUnstructuredGrid* grid, const Arguments& args)
{
  std::string regions = args.get("--regions", mesher->GetRegionArrayName());
  std::string boundary = args.get("--boundary-regions", mesher->GetBoundaryRegionArrayName());
  vtkCellData* cells = grid->GetCellData();
  const bool named = args.has("--regions") || args.has("--boundary-regions");
  if (!named && !cells->GetArray(regions.c_str()) && !cells->GetArray(boundary.c_str()) &&
    cells->GetArray(names::GammaReference))
  {
    regions = boundary = names::GammaReference;
    std::cerr << "note: the cell array '" << names::GammaReference
              << "' (Gamma mesh references) is taken as the regions and boundary regions\n";
  }
  mesher->SetRegionArrayName(regions.c_str());
  mesher->SetBoundaryRegionArrayName(boundary.c_str());
}
} // namespace

int runAdaptCommand(const Arguments& args, CollectingOutputWindow* log)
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
  const std::string inputPoints = args.get("--input-points", "auto");
  if (inputPoints == "auto")
    mesher->SetInputPoints(vtkMetricAlignedMesher::INPUT_POINTS_AUTO);
  else if (inputPoints == "replace")
    mesher->SetInputPoints(vtkMetricAlignedMesher::INPUT_POINTS_REPLACE);
  else if (inputPoints == "keep")
    mesher->SetInputPoints(vtkMetricAlignedMesher::INPUT_POINTS_KEEP);
  else
    throw std::runtime_error(
      "unknown --input-points '" + inputPoints + "' (auto, replace or keep)");
  if (args.has("--feature-angle"))
    mesher->SetFeatureAngle(args.number("--feature-angle", 30.0));
  if (args.has("--gradation"))
    mesher->SetGradation(args.number("--gradation", 0.0));
  if (args.has("--max-iterations"))
    mesher->SetMaximumIterations(static_cast<int>(args.number("--max-iterations", 30)));
  mesher->SetKeepInputBoundary(args.has("--keep-boundary"));
  selectRegionArrays(mesher, grid, args);
  mesher->SetRefillLattice(!args.has("--single-fill"));
  mesher->SetWallTraces(!args.has("--no-wall-traces"));
  mesher->SetAllowLargeOutput(args.has("--allow-large"));
  mesher->SetRepairMetric(args.has("--repair"));
  mesher->SetComputeQuality(args.has("--quality"));
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<ProgressPrinter> printer;
  if (args.has("--progress"))
  {
    printer = std::make_unique<ProgressPrinter>(mesher, "adapt");
  }
  checkUpdate(mesher, log, "adapt");
  printer.reset();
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
  extra << "\"placement\": \"" << placement << "\",\n  \"gradation\": " << mesher->GetGradation()
        << ",\n  \"seconds_total\": " << adaptSeconds << ",\n  \"peak_rss_mb\": " << peakRssMb()
        << ",\n  \"adapt\": " << (stats.empty() ? "{}" : stats);
  const std::string json = extendJson(summary, extra.str());
  std::cout << json << "\n";
  if (args.has("--json"))
  {
    writeText(args.get("--json"), json);
  }
  return 0;
}

} // namespace cli
} // namespace metricalign
