// Inputs as parallel solvers and block exports write them: cells carrying their own copies of
// shared points, and a ghost layer (another piece's cells, flagged DUPLICATECELL).
#include "vtkMetricAlignedMesher.h"
#include "vtkMetricFromField.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

namespace
{

constexpr int kCells = 4; // hexahedra per unit along each axis

/// Appends the hexahedra of [x0, x0 + 1] x [0, 1]^2 with their own points; with `ghost`, each
/// cell is flagged as another piece's.
void appendBlock(vtkUnstructuredGrid* grid, double x0, bool ghost, vtkUnsignedCharArray* flags)
{
  vtkPoints* points = grid->GetPoints();
  const vtkIdType first = points->GetNumberOfPoints();
  const int n = kCells + 1;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        points->InsertNextPoint(x0 + static_cast<double>(i) / kCells,
          static_cast<double>(j) / kCells, static_cast<double>(k) / kCells);
      }
    }
  }
  auto id = [&](int i, int j, int k) { return first + (k * n + j) * n + i; };
  for (int k = 0; k < kCells; ++k)
  {
    for (int j = 0; j < kCells; ++j)
    {
      for (int i = 0; i < kCells; ++i)
      {
        const vtkIdType hex[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k),
          id(i, j + 1, k), id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) };
        grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
        flags->InsertNextValue(ghost ? vtkDataSetAttributes::DUPLICATECELL : 0);
      }
    }
  }
}

/// Blocks at the given offsets, none sharing points; `ghostBlocks` of them (the last ones)
/// flagged as ghost cells.
vtkSmartPointer<vtkUnstructuredGrid> blocks(const std::vector<double>& offsets, int ghostBlocks)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  grid->SetPoints(points);
  grid->AllocateEstimate(static_cast<vtkIdType>(offsets.size()) * kCells * kCells * kCells, 8);
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName(vtkDataSetAttributes::GhostArrayName());
  for (std::size_t b = 0; b < offsets.size(); ++b)
  {
    appendBlock(grid, offsets[b], static_cast<int>(b + ghostBlocks) >= static_cast<int>(offsets.size()), flags);
  }
  if (ghostBlocks > 0)
  {
    grid->GetCellData()->AddArray(flags);
  }
  return grid;
}

/// A field with a steep layer across the seam x = 1, and a uniform metric h = 0.3.
void addFieldAndMetric(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(6);
  const double m = 1.0 / (0.3 * 0.3);
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    double x[3];
    grid->GetPoint(p, x);
    u->InsertNextValue(std::tanh(8.0 * (x[0] - 1.0)) + 0.3 * x[1] * x[1]);
    const double t[6] = { m, m, m, 0, 0, 0 };
    metric->InsertNextTuple(t);
  }
  grid->GetPointData()->AddArray(u);
  grid->GetPointData()->AddArray(metric);
}

vtkSmartPointer<vtkUnstructuredGrid> metricFromField(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkMetricFromField> filter;
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  filter->SetTargetComplexity(2000);
  filter->GlobalWarningDisplayOff();
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> mesh(vtkUnstructuredGrid* grid)
{
  vtkNew<vtkMetricAlignedMesher> filter;
  filter->SetInputData(grid);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Metric");
  filter->SetPlacement(vtkMetricAlignedMesher::STANDARD);
  filter->GlobalWarningDisplayOff();
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

using Key = std::array<long long, 3>;
Key keyOf(const double x[3])
{
  return { std::llround(x[0] * 1e6), std::llround(x[1] * 1e6), std::llround(x[2] * 1e6) };
}

} // namespace

TEST(PiecesAndCopies, EachCopyOfASharedPointGetsTheMetricOfTheMergedPoint)
{
  // Two blocks meeting at x = 1, each with its own copy of the seam's points, against the
  // same two blocks with shared points (a 2 x 1 x 1 grid written as one block).
  auto copies = blocks({ 0.0, 1.0 }, 0);
  addFieldAndMetric(copies);
  auto merged = vtkSmartPointer<vtkUnstructuredGrid>::New();
  {
    vtkNew<vtkPoints> points;
    merged->SetPoints(points);
    std::map<Key, vtkIdType> idOf;
    for (vtkIdType p = 0; p < copies->GetNumberOfPoints(); ++p)
    {
      double x[3];
      copies->GetPoint(p, x);
      if (idOf.emplace(keyOf(x), points->GetNumberOfPoints()).second)
      {
        points->InsertNextPoint(x);
      }
    }
    for (vtkIdType c = 0; c < copies->GetNumberOfCells(); ++c)
    {
      vtkIdType ids[8];
      for (int k = 0; k < 8; ++k)
      {
        double x[3];
        copies->GetPoint(copies->GetCell(c)->GetPointId(k), x);
        ids[k] = idOf[keyOf(x)];
      }
      merged->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
    }
    addFieldAndMetric(merged);
  }
  ASSERT_LT(merged->GetNumberOfPoints(), copies->GetNumberOfPoints());
  const auto fromCopies = metricFromField(copies);
  const auto fromMerged = metricFromField(merged);
  std::map<Key, std::array<double, 6>> reference;
  vtkDataArray* m = fromMerged->GetPointData()->GetArray("Metric");
  ASSERT_NE(m, nullptr);
  for (vtkIdType p = 0; p < fromMerged->GetNumberOfPoints(); ++p)
  {
    double x[3];
    fromMerged->GetPoint(p, x);
    std::array<double, 6> t{};
    m->GetTuple(p, t.data());
    reference[keyOf(x)] = t;
  }
  vtkDataArray* c = fromCopies->GetPointData()->GetArray("Metric");
  ASSERT_NE(c, nullptr);
  double worst = 0.0;
  for (vtkIdType p = 0; p < fromCopies->GetNumberOfPoints(); ++p)
  {
    double x[3];
    fromCopies->GetPoint(p, x);
    std::array<double, 6> t{};
    c->GetTuple(p, t.data());
    const std::array<double, 6>& r = reference.at(keyOf(x));
    for (int k = 0; k < 6; ++k)
    {
      worst = std::max(worst, std::abs(t[k] - r[k]) / std::max(1.0, std::abs(r[0])));
    }
  }
  EXPECT_LT(worst, 1e-9) << "a seam copy's metric differs from the merged point's";
}

TEST(PiecesAndCopies, GhostCellsAreNotMeshed)
{
  // Piece 0's view of a two-piece domain: its own block, the neighbour's block, and a copy of
  // the neighbour's block flagged as ghost cells (as a .pvtu's pieces are appended). Meshed,
  // the copy overlapped its owner: "a face is shared by 3+ tets".
  auto owned = blocks({ 0.0, 1.0 }, 0);
  auto withGhosts = blocks({ 0.0, 1.0, 1.0 }, 1);
  addFieldAndMetric(owned);
  addFieldAndMetric(withGhosts);
  const auto a = mesh(owned);
  const auto b = mesh(withGhosts);
  ASSERT_GT(a->GetNumberOfCells(), 0);
  EXPECT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  EXPECT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
}
