// Metric From Field on finite-element output: the mid-edge nodes of quadratic tetrahedra are
// no vertex of the tets the Hessian is recovered on.
#include "vtkMetricFromField.h"

#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>

namespace
{

/// Collects warning texts.
class WarningLog : public vtkCommand
{
public:
  static WarningLog* New() { return new WarningLog; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += static_cast<const char*>(data);
  }
  std::string Text;
};

/// The unit cube as n^3 Kuhn-split cubes of quadratic tetrahedra (a node on every edge),
/// with u = x^2 + 2 y^2 (a constant Hessian) on every node; `corners` receives the ids of the
/// tets' corner points.
vtkSmartPointer<vtkUnstructuredGrid> quadraticTetGrid(int n, std::vector<char>& isCorner)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  grid->SetPoints(points);
  std::map<std::array<int, 3>, vtkIdType> idOf; // in units of 1 / (2n)
  auto id = [&](int i, int j, int k)
  {
    const auto [at, added] = idOf.try_emplace({ i, j, k }, points->GetNumberOfPoints());
    if (added)
    {
      points->InsertNextPoint(i / (2.0 * n), j / (2.0 * n), k / (2.0 * n));
    }
    return at->second;
  };
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  std::vector<vtkIdType> cornerIds;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto& p : paths)
        {
          std::array<std::array<int, 3>, 4> c;
          const int bits[4] = { 0, p[0], p[1], 7 };
          for (int v = 0; v < 4; ++v)
          {
            c[v] = { 2 * (i + (bits[v] & 1)), 2 * (j + ((bits[v] >> 1) & 1)),
              2 * (k + ((bits[v] >> 2) & 1)) };
          }
          // Positive orientation: the Kuhn paths through 3 and 6 are mirrored.
          if (p[1] == 3 || p[1] == 6)
          {
            std::swap(c[1], c[2]);
          }
          auto mid = [&](int a, int b)
          {
            return id((c[a][0] + c[b][0]) / 2, (c[a][1] + c[b][1]) / 2, (c[a][2] + c[b][2]) / 2);
          };
          vtkIdType ids[10];
          for (int v = 0; v < 4; ++v)
          {
            ids[v] = id(c[v][0], c[v][1], c[v][2]);
            cornerIds.push_back(ids[v]);
          }
          ids[4] = mid(0, 1);
          ids[5] = mid(1, 2);
          ids[6] = mid(0, 2);
          ids[7] = mid(0, 3);
          ids[8] = mid(1, 3);
          ids[9] = mid(2, 3);
          grid->InsertNextCell(VTK_QUADRATIC_TETRA, 10, ids);
        }
  isCorner.assign(static_cast<std::size_t>(points->GetNumberOfPoints()), 0);
  for (vtkIdType v : cornerIds)
  {
    isCorner[static_cast<std::size_t>(v)] = 1;
  }
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  for (vtkIdType v = 0; v < points->GetNumberOfPoints(); ++v)
  {
    double x[3];
    points->GetPoint(v, x);
    u->InsertNextValue(x[0] * x[0] + 2.0 * x[1] * x[1]);
  }
  grid->GetPointData()->AddArray(u);
  return grid;
}

} // namespace

TEST(MetricFromFieldNodes, MidEdgeNodesTakeTheirCellsMetricNotTheMaximumSize)
{
  std::vector<char> isCorner;
  auto grid = quadraticTetGrid(3, isCorner);
  vtkNew<vtkMetricFromField> filter;
  vtkNew<WarningLog> warnings;
  filter->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  filter->SetTargetComplexity(500);
  ASSERT_EQ(filter->GetExecutive()->Update(), 1);
  vtkDataArray* metric =
    vtkUnstructuredGrid::SafeDownCast(filter->GetOutput())->GetPointData()->GetArray("Metric");
  ASSERT_NE(metric, nullptr);
  // The Hessian is constant: every node, corner or not, has the same metric.
  double reference[6];
  vtkIdType firstCorner = 0;
  while (!isCorner[static_cast<std::size_t>(firstCorner)])
  {
    ++firstCorner;
  }
  metric->GetTuple(firstCorner, reference);
  double worst = 0.0;
  for (vtkIdType v = 0; v < metric->GetNumberOfTuples(); ++v)
  {
    double t[6];
    metric->GetTuple(v, t);
    for (int k = 0; k < 6; ++k)
    {
      worst = std::max(worst, std::abs(t[k] - reference[k]) / std::abs(reference[0]));
    }
  }
  EXPECT_LT(worst, 1e-6) << "a mid-edge node's metric is not its cell's";
  EXPECT_EQ(warnings->Text.find("zero Hessian"), std::string::npos) << warnings->Text;
}
