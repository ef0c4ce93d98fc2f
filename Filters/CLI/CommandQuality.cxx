#include "CliCommands.h"

#include "CliSupport.h"
#include "MetricAlignArrayNames.h"
#include "vtkAnalyticMetric.h"
#include "vtkMetricMeshQuality.h"

#include "vtkCellType.h"
#include "vtkDataObject.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cstdlib>
#include <iostream>
#include <stdexcept>

namespace metricalign
{
namespace cli
{

int runQualityCommand(const Arguments& args, CollectingOutputWindow* log)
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

int runAnalyticCommand(const Arguments& args, CollectingOutputWindow* log)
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
  metric->SetH0(args.number("--h0", 0.001));
  metric->SetH(args.number("--h", 0.1));
  metric->SetInputData(grid);
  checkUpdate(metric, log, "analytic metric");
  writeGrid(vtkUnstructuredGrid::SafeDownCast(metric->GetOutputDataObject(0)), args.get("-o"));
  return 0;
}

/// The UGAWG start mesh: the unit box as N^3 hexahedra, each split into 6 tetrahedra that
/// share the main diagonal (conforming across hexahedra since every hex is split alike).
int runBoxCommand(const Arguments& args, CollectingOutputWindow*)
{
  if (args.positional.size() != 1 || !args.has("-o"))
  {
    throw std::runtime_error("box needs N and -o OUT");
  }
  const int n = static_cast<int>(std::strtol(args.positional[0].c_str(), nullptr, 10));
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

} // namespace cli
} // namespace metricalign
