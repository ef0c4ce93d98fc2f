/// \file MetricAlignVTKConversion.h
/// \brief Conversions between VTK data and Core's plain arrays (the only VTK <-> Core bridge).
#pragma once

#include "common/Progress.h"
#include "mesh/CellTetrahedralizer.h"
#include "mesh/CoincidentPoints.h"
#include "metric/Metric.h"
#include "metric/MetricValidation.h"

#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataSet;
class vtkDoubleArray;
class vtkInformation;
class vtkPoints;
class vtkUnstructuredGrid;

namespace metricalign
{

/// The metric array: the selected one (`selected`, found with `association`), or, when no
/// name was selected, the active point tensors and then a point array named "Metric" (ParaView
/// proxies can hold an empty selection made before their input had data). A selected cell
/// array is accepted too (cellData set). Returns nullptr with a user-facing message when there
/// is none or it is neither point nor cell data.
vtkDataArray* resolveMetricArray(vtkDataSet* input, vtkDataArray* selected, int association,
  const char* selectedName, std::string& message, bool& cellData);

/// Everything a filter does to obtain its point metrics: resolve the array (resolveMetricArray,
/// the name taken from `selection`, the algorithm's input-array information), then validate
/// and convert it (repair = clamp eigenvalues); a cell-data metric (a solver's per-cell
/// metric) is carried to the points by cellMetricsAtPoints. Returns false with the user-facing
/// error; `warning` gets notes such as repaired tensors or the cell-to-point averaging.
bool readInputMetrics(vtkDataSet* input, vtkDataArray* selected, int association,
  vtkInformation* selection, bool repair, std::vector<Metric>& metrics, std::string& error,
  std::string& warning);

/// The log-Euclidean mean at each point of the metrics of the cells around it (one metric per
/// cell); a point of no cell gets the mean over all cells.
std::vector<Metric> cellMetricsAtPoints(vtkDataSet* input, const std::vector<Metric>& cellMetrics);

/// Reads a 6- or 9-component point tensor array (float or double) into validated metrics.
/// Returns false with a message naming the first offending point on bad input.
bool toCoreMetrics(vtkDataArray* array, const MetricValidationOptions& options,
  std::vector<Metric>& metrics, std::string& message);

/// 6-component double array (XX,YY,ZZ,XY,YZ,XZ) with named components.
vtkSmartPointer<vtkDoubleArray> toVTKMetrics(const std::vector<Metric>& metrics, const char* name);

/// 9-component array of M^(-1/2) (Tensor Glyph draws the unit ball of M with it).
vtkSmartPointer<vtkDoubleArray> toVTKSizeTensors(
  const std::vector<Metric>& metrics, const char* name);

std::vector<Vec3> toCorePoints(vtkPoints* points);

/// The input's coincident points (within 1e-10 of its bounding-box diagonal: exact and
/// round-off copies of shared points, as blocks appended without merging carry), which every
/// filter reads as one point.
WeldResult findInputCopies(const std::vector<Vec3>& points);

/// values[i] = values[canonical[i]] for every point of `canonical`: each copy takes what its
/// canonical point was given.
template <class T>
void copyToCopies(const std::vector<int>& canonical, std::vector<T>& values)
{
  for (std::size_t i = 0; i < canonical.size(); ++i)
  {
    values[i] = values[static_cast<std::size_t>(canonical[i])];
  }
}

/// Every cell of the grid, tetrahedralised conformingly (see CellTetrahedralizer). With
/// `canonical` (one id per point, e.g. WeldResult::canonical), cells are read through it, so
/// cells carrying their own copies of shared points become one conforming mesh.
TetrahedralizeResult toCoreTetrahedra(
  vtkUnstructuredGrid* grid, const std::vector<int>* canonical = nullptr);

/// A tetrahedral grid from Core points and tets.
vtkSmartPointer<vtkUnstructuredGrid> toVTKTetGrid(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets);

/// Bridges Core progress and abort to a VTK algorithm (UpdateProgress / CheckAbort).
class AlgorithmProgress final : public ProgressObserver
{
public:
  AlgorithmProgress(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);
  void progress(double fraction, const char* stage) override;
  bool shouldAbort() override;

private:
  vtkAlgorithm* Algorithm;
  double Begin;
  double End;
};

} // namespace metricalign
