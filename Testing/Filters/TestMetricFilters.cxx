// VTK-level tests of the filters: tensor formats, errors that return 0, empty input.
#include "vtkAnalyticMetric.h"
#include "vtkMetricMeshQuality.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

/// Counts error events so that expected errors do not print and can be asserted.
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long event, void*) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
  }
  int Errors = 0;
  int Warnings = 0;
};

/// Unit cube split in 6 tets (Kuhn), with a constant metric diag(4, 9, 16).
vtkSmartPointer<vtkUnstructuredGrid> kuhnCube()
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (int b = 0; b < 8; ++b)
  {
    points->InsertNextPoint(b & 1, (b >> 1) & 1, (b >> 2) & 1);
  }
  grid->SetPoints(points);
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (const auto& p : paths)
  {
    vtkIdType ids[4] = { 0, p[0], p[1], 7 };
    double a[3], b[3], c[3], d[3];
    points->GetPoint(ids[0], a);
    points->GetPoint(ids[1], b);
    points->GetPoint(ids[2], c);
    points->GetPoint(ids[3], d);
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
    if (det < 0)
    {
      std::swap(ids[1], ids[2]);
    }
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  return grid;
}

template <typename ArrayT>
void addMetric(vtkUnstructuredGrid* grid, int components)
{
  vtkNew<ArrayT> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(components);
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    if (components == 6)
    {
      const double t[6] = { 4, 9, 16, 0, 0, 0 };
      metric->InsertNextTuple(t);
    }
    else
    {
      const double t[9] = { 4, 0, 0, 0, 9, 0, 0, 0, 16 };
      metric->InsertNextTuple(t);
    }
  }
  grid->GetPointData()->AddArray(metric);
  grid->GetPointData()->SetActiveTensors("Metric");
}

std::vector<double> qualityOf(vtkUnstructuredGrid* grid, int* status = nullptr, ErrorCounter* errors = nullptr)
{
  vtkNew<vtkMetricMeshQuality> filter;
  if (errors)
  {
    filter->AddObserver(vtkCommand::ErrorEvent, errors);
    filter->AddObserver(vtkCommand::WarningEvent, errors);
  }
  filter->SetInputData(grid);
  const int ok = filter->GetExecutive()->Update();
  if (status)
  {
    *status = ok;
  }
  std::vector<double> q;
  vtkDataArray* array = filter->GetOutput()->GetCellData()->GetArray("MetricQuality");
  for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
  {
    q.push_back(array->GetTuple1(i));
  }
  return q;
}

} // namespace

TEST(MetricMeshQualityFilter, SixAndNineComponentsFloatAndDoubleAgree)
{
  auto g6 = kuhnCube();
  addMetric<vtkDoubleArray>(g6, 6);
  auto g9 = kuhnCube();
  addMetric<vtkDoubleArray>(g9, 9);
  auto gf = kuhnCube();
  addMetric<vtkFloatArray>(gf, 6);
  const auto q6 = qualityOf(g6);
  const auto q9 = qualityOf(g9);
  const auto qf = qualityOf(gf);
  ASSERT_EQ(q6.size(), 6u);
  ASSERT_EQ(q9.size(), 6u);
  ASSERT_EQ(qf.size(), 6u);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(q6[i], q9[i], 1e-14);
    EXPECT_NEAR(q6[i], qf[i], 1e-6);
    EXPECT_GT(q6[i], 0.0);
    EXPECT_LE(q6[i], 1.0);
  }
}

TEST(MetricMeshQualityFilter, MissingArrayIsAnErrorAndReturnsZero)
{
  auto grid = kuhnCube();
  vtkNew<ErrorCounter> errors;
  int status = 1;
  const auto q = qualityOf(grid, &status, errors);
  EXPECT_EQ(status, 0);
  EXPECT_GE(errors->Errors, 1);
  EXPECT_TRUE(q.empty());
}

TEST(MetricMeshQualityFilter, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkUnstructuredGrid> empty;
  vtkNew<ErrorCounter> errors;
  int status = 0;
  const auto q = qualityOf(empty, &status, errors);
  EXPECT_EQ(status, 1);
  EXPECT_EQ(errors->Errors, 0);
  EXPECT_TRUE(q.empty());
}

TEST(MetricMeshQualityFilter, InputIsNotModified)
{
  auto grid = kuhnCube();
  addMetric<vtkDoubleArray>(grid, 6);
  const int pointArrays = grid->GetPointData()->GetNumberOfArrays();
  const int cellArrays = grid->GetCellData()->GetNumberOfArrays();
  qualityOf(grid);
  EXPECT_EQ(grid->GetPointData()->GetNumberOfArrays(), pointArrays);
  EXPECT_EQ(grid->GetCellData()->GetNumberOfArrays(), cellArrays);
}

TEST(AnalyticMetricFilter, CubeLinearValuesAtPoints)
{
  auto grid = kuhnCube();
  vtkNew<vtkAnalyticMetric> metric;
  metric->SetMetricKind(vtkAnalyticMetric::CUBE_LINEAR);
  metric->SetH0(0.001);
  metric->SetH(0.1);
  metric->SetInputData(grid);
  metric->Update();
  vtkDataArray* m = metric->GetOutput()->GetPointData()->GetTensors();
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->GetNumberOfComponents(), 6);
  // Point 0 is at z = 0: hz = h0 + 2 (h - h0) 0.5 = h.
  EXPECT_NEAR(m->GetComponent(0, 2), 1.0 / (0.1 * 0.1), 1e-9);
  EXPECT_NEAR(m->GetComponent(0, 0), 100.0, 1e-9);
  EXPECT_EQ(m->GetComponent(0, 3), 0.0);
}
