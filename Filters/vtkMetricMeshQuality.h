/**
 * @class   vtkMetricMeshQuality
 * @brief   Per-cell quality, size and alignment of a tetrahedral mesh measured in its metric.
 *
 * Input: a vtkUnstructuredGrid with a metric point tensor array (6 components
 * XX,YY,ZZ,XY,YZ,XZ, or 9), by default the active point tensors.
 *
 * Output port 0: the input grid plus
 * - cell data: MetricQuality (UGAWG mean ratio, 1 for a regular unit tet in the metric),
 *   MetricEdgeLengthMin/Max, MetricVolume, AlignmentAngleMean/Max (degrees, angle of each edge
 *   to the nearest principal axis or eigenspace of its edge metric), OrthogonalityDeviation
 *   (degrees), AlignedEdgeCount (edges below AlignedAngle);
 * - point data: SizeTensor = M^(-1/2) (9 components), for ParaView's Tensor Glyph;
 * - field data: statistics of each measure (min, mean, max, percentiles, count), the fraction of
 *   edges with metric length in [1/sqrt 2, sqrt 2], the aligned-edge fraction, the complexity,
 *   and the whole summary as JSON.
 * Output port 1: a vtkTable of histograms (metric edge length, quality, alignment angle).
 *
 * Non-tetrahedral 3D cells are skipped with a warning (their measures are NaN); a grid without
 * tetrahedra is an error. The input is never modified.
 */
#ifndef vtkMetricMeshQuality_h
#define vtkMetricMeshQuality_h

#include "MetricAlignFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICALIGNFILTERS_EXPORT vtkMetricMeshQuality : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMetricMeshQuality* New();
  vtkTypeMacro(vtkMetricMeshQuality, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// An edge is aligned when its alignment angle is below this (degrees). Range [0, 55]; default 10.
  vtkSetClampMacro(AlignedAngle, double, 0.0, 55.0);
  vtkGetMacro(AlignedAngle, double);
  ///@}

  ///@{
  /// Number of bins of each histogram. Range [2, 1000]; default 40.
  vtkSetClampMacro(HistogramBins, int, 2, 1000);
  vtkGetMacro(HistogramBins, int);
  ///@}

  ///@{
  /// Repair tensors that are not positive definite by clamping their eigenvalues instead of
  /// failing. Default off.
  vtkSetMacro(RepairMetric, bool);
  vtkGetMacro(RepairMetric, bool);
  vtkBooleanMacro(RepairMetric, bool);
  ///@}

  ///@{
  /// Worker threads (0 = all cores). Results are identical for any count. Range [0, 256].
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkMetricMeshQuality();
  ~vtkMetricMeshQuality() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double AlignedAngle = 10.0;
  int HistogramBins = 40;
  bool RepairMetric = false;
  int NumberOfThreads = 0;

private:
  vtkMetricMeshQuality(const vtkMetricMeshQuality&) = delete;
  void operator=(const vtkMetricMeshQuality&) = delete;
};

#endif
