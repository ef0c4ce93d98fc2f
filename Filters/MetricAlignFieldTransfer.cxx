#include "MetricAlignFieldTransfer.h"

#include "MetricAlignVTKConversion.h"
#include "transfer/FieldTransfer.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>

namespace metricalign
{

namespace
{

bool isIntegral(vtkDataArray* a)
{
  const int t = a->GetDataType();
  return t != VTK_FLOAT && t != VTK_DOUBLE;
}

bool skipped(const char* name, const FieldTransferOptions& options)
{
  return !name || std::find(options.skip.begin(), options.skip.end(), name) != options.skip.end();
}

/// Source point values as doubles, extended to the Steiner points of the tetrahedralisation
/// (each the mean of its cell's vertices, like the point the tetrahedraliser added).
std::vector<double> sourcePointValues(
  vtkUnstructuredGrid* source, const TetrahedralizeResult& cells, vtkDataArray* a)
{
  const int nc = a->GetNumberOfComponents();
  const std::size_t n = cells.mesh.points.size();
  std::vector<double> v(n * static_cast<std::size_t>(nc), 0.0);
  const vtkIdType np =
    std::min<vtkIdType>(a->GetNumberOfTuples(), static_cast<vtkIdType>(cells.numInputPoints));
  for (vtkIdType i = 0; i < np; ++i)
  {
    a->GetTuple(i, v.data() + static_cast<std::size_t>(i) * nc);
  }
  for (std::size_t k = 0; k < cells.steinerPointCells.size(); ++k)
  {
    const vtkIdType* ids = nullptr;
    vtkIdType count = 0;
    source->GetCellPoints(cells.steinerPointCells[k], count, ids);
    double* out = v.data() + (cells.numInputPoints + k) * nc;
    for (vtkIdType j = 0; j < count; ++j)
    {
      for (int c = 0; c < nc; ++c)
      {
        out[c] += v[static_cast<std::size_t>(ids[j]) * nc + c] / static_cast<double>(count);
      }
    }
  }
  return v;
}

std::vector<Vec3> cellCentroids(vtkUnstructuredGrid* grid)
{
  std::vector<Vec3> centroids;
  vtkCellArray* cells = grid->GetCells();
  if (!cells)
  {
    return centroids;
  }
  centroids.reserve(static_cast<std::size_t>(grid->GetNumberOfCells()));
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(count, ids);
    Vec3 c = Vec3::Zero();
    for (vtkIdType j = 0; j < count; ++j)
    {
      double p[3];
      grid->GetPoints()->GetPoint(ids[j], p);
      c += Vec3(p[0], p[1], p[2]);
    }
    centroids.push_back(count > 0 ? Vec3(c / static_cast<double>(count)) : c);
  }
  return centroids;
}

vtkSmartPointer<vtkDataArray> emptyLike(vtkDataArray* a, vtkIdType tuples)
{
  vtkSmartPointer<vtkDataArray> out = vtkSmartPointer<vtkDataArray>::Take(a->NewInstance());
  out->SetName(a->GetName());
  out->SetNumberOfComponents(a->GetNumberOfComponents());
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    if (a->GetComponentName(c))
    {
      out->SetComponentName(c, a->GetComponentName(c));
    }
  }
  out->SetNumberOfTuples(tuples);
  return out;
}

void fillFromDoubles(vtkDataArray* out, const std::vector<double>& values)
{
  const int nc = out->GetNumberOfComponents();
  for (vtkIdType i = 0; i < out->GetNumberOfTuples(); ++i)
  {
    out->SetTuple(i, values.data() + static_cast<std::size_t>(i) * nc);
  }
}

/// Adds `array` to `target`, keeping the attribute role it had in `from`.
void addArray(vtkDataSetAttributes* from, vtkDataSetAttributes* target, vtkDataArray* source,
  vtkDataArray* array, const FieldTransferOptions& options)
{
  const char* name = array->GetName();
  if (target->GetArray(name))
  {
    if (!options.overwrite)
    {
      return;
    }
    target->RemoveArray(name);
  }
  target->AddArray(array);
  for (int attr = 0; attr < vtkDataSetAttributes::NUM_ATTRIBUTES; ++attr)
  {
    if (from->GetAttribute(attr) == source && (!target->GetAttribute(attr) || options.overwrite))
    {
      target->SetActiveAttribute(name, attr);
    }
  }
}

/// The target keeps its own array of that name (no overwrite): computing it would be wasted.
bool shadowed(vtkDataArray* a, vtkDataSetAttributes* target, const FieldTransferOptions& options)
{
  return !options.overwrite && a->GetName() && target->GetArray(a->GetName());
}

/// Whether `from` has arrays the target may receive. With overwrite that is any array (so the
/// report always counts outside points); otherwise arrays the target already has do not count.
bool hasCandidates(vtkDataSetAttributes* from, vtkDataSetAttributes* target,
  const FieldTransferOptions& options)
{
  for (int k = 0; k < from->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* a = from->GetArray(k);
    if (!a || !shadowed(a, target, options))
    {
      return true;
    }
  }
  return false;
}

} // namespace

FieldTransferReport transferFields(vtkUnstructuredGrid* source, const TetrahedralizeResult& cells,
  const BackgroundMesh& sourceMesh, vtkUnstructuredGrid* target,
  const FieldTransferOptions& options, ProgressObserver* progress)
{
  FieldTransferReport report;
  const std::vector<Vec3> points =
    target->GetPoints() ? toCorePoints(target->GetPoints()) : std::vector<Vec3>{};
  const std::vector<Vec3> centroids =
    hasCandidates(source->GetCellData(), target->GetCellData(), options) ? cellCentroids(target)
                                                                          : std::vector<Vec3>{};
  const TransferMap map = buildTransferMap(sourceMesh,
    hasCandidates(source->GetPointData(), target->GetPointData(), options) ? points
                                                                            : std::vector<Vec3>{},
    centroids, progress);
  report.outsidePoints = map.outsidePoints;
  report.maxDistance = map.maxDistance;

  vtkPointData* spd = source->GetPointData();
  for (int k = 0; k < spd->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* a = spd->GetArray(k);
    if (!a || skipped(a->GetName(), options) || shadowed(a, target->GetPointData(), options) ||
      a->GetNumberOfTuples() < source->GetNumberOfPoints())
    {
      continue;
    }
    const int nc = a->GetNumberOfComponents();
    const std::vector<double> in = sourcePointValues(source, cells, a);
    std::vector<double> out(points.size() * static_cast<std::size_t>(nc));
    if (isIntegral(a))
    {
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        const auto& w = map.pointWeights[i];
        const auto best =
          static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin());
        const auto v = static_cast<std::size_t>(map.pointVertices[i][best]);
        std::copy(in.begin() + v * nc, in.begin() + (v + 1) * nc, out.begin() + i * nc);
      }
    }
    else
    {
      transferPointArray(map, in.data(), nc, out.data());
    }
    vtkSmartPointer<vtkDataArray> result = emptyLike(a, static_cast<vtkIdType>(points.size()));
    fillFromDoubles(result, out);
    addArray(spd, target->GetPointData(), a, result, options);
    ++report.pointArrays;
  }

  vtkCellData* scd = source->GetCellData();
  for (int k = 0; k < scd->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* a = scd->GetArray(k);
    if (!a || skipped(a->GetName(), options) || shadowed(a, target->GetCellData(), options) ||
      a->GetNumberOfTuples() < source->GetNumberOfCells())
    {
      continue;
    }
    const int nc = a->GetNumberOfComponents();
    std::vector<double> in(static_cast<std::size_t>(a->GetNumberOfTuples()) * nc);
    for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    {
      a->GetTuple(i, in.data() + static_cast<std::size_t>(i) * nc);
    }
    std::vector<double> out(centroids.size() * static_cast<std::size_t>(nc));
    transferCellArray(map, cells.parentCell.data(), in.data(), nc, out.data());
    vtkSmartPointer<vtkDataArray> result = emptyLike(a, static_cast<vtkIdType>(centroids.size()));
    fillFromDoubles(result, out);
    addArray(scd, target->GetCellData(), a, result, options);
    ++report.cellArrays;
  }
  return report;
}

bool transferFields(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target,
  const FieldTransferOptions& options, FieldTransferReport& report, std::string& message,
  ProgressObserver* progress)
{
  const TetrahedralizeResult cells = toCoreTetrahedra(source);
  if (!cells.ok || cells.mesh.tets.empty())
  {
    message = cells.ok ? "the source grid has no 3D cells (fields are transferred from tetrahedra, "
                         "hexahedra, wedges, pyramids or voxels)"
                       : "cannot use the source cells: " + cells.message;
    return false;
  }
  const BackgroundMesh mesh(cells.mesh, std::vector<Metric>(cells.mesh.points.size(), Metric()));
  report = transferFields(source, cells, mesh, target, options, progress);
  return true;
}

} // namespace metricalign
