/**
 * @class   vtkMetricAlignedMesher
 * @brief   Generates an anisotropic tetrahedral mesh adapted to, and aligned with, a metric field.
 *
 * Input: a vtkUnstructuredGrid of linear 3D cells (tet, hex, voxel, wedge, pyramid) with a
 * metric point tensor array (6 components XX,YY,ZZ,XY,YZ,XZ, or 9): the background mesh, from
 * which the metric is interpolated (log-Euclidean) at every new point.
 *
 * Output port 0: a valid, conforming tetrahedral grid filling the input domain, with edges of
 * unit length in the metric, the interpolated metric as the point array "Metric", a "RegionId"
 * cell array when the input has one, and the run summary in field data.
 * Output port 1: the output's boundary surface (triangles) with its "BoundaryRegion" ids.
 *
 * Point placement (Marcum & Alauzet): STANDARD puts a front face's new point along its metric
 * normal, ALIGNED along the metric principal direction nearest that normal, ORTHOGONAL builds
 * right-angle (quasi-structured) elements along the principal directions.
 */
#ifndef vtkMetricAlignedMesher_h
#define vtkMetricAlignedMesher_h

#include "MetricAlignFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICALIGNFILTERS_EXPORT vtkMetricAlignedMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMetricAlignedMesher* New();
  vtkTypeMacro(vtkMetricAlignedMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum PlacementStrategies
  {
    STANDARD = 0,
    ALIGNED = 1,
    ORTHOGONAL = 2
  };

  ///@{
  /// Point placement strategy (STANDARD, ALIGNED, ORTHOGONAL). Default ORTHOGONAL.
  vtkSetClampMacro(Placement, int, STANDARD, ORTHOGONAL);
  vtkGetMacro(Placement, int);
  ///@}

  enum InputPointsModes
  {
    INPUT_POINTS_AUTO = 0,
    INPUT_POINTS_REPLACE = 1,
    INPUT_POINTS_KEEP = 2
  };

  ///@{
  /// What happens to the input's interior points. AUTO (default) keeps them and adapts the
  /// mesh in place when the input already conforms to the metric (>= 90% of its edges in
  /// [1/sqrt2, sqrt2] and worst quality >= 0.05; for ORTHOGONAL placement >= 85% in band and
  /// >= 40% of its edges aligned), as the previous pass of an adaptation loop does; otherwise the
  /// volume is re-placed. REPLACE always re-places; KEEP always adapts in place.
  vtkSetClampMacro(InputPoints, int, INPUT_POINTS_AUTO, INPUT_POINTS_KEEP);
  vtkGetMacro(InputPoints, int);
  ///@}

  ///@{
  /// Boundary edges whose faces meet at more than this angle (degrees) are ridges, kept
  /// exactly. Range [0, 180]; default 30.
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Freeze the input boundary surface (no surface adaptation). Default off.
  vtkSetMacro(KeepInputBoundary, bool);
  vtkGetMacro(KeepInputBoundary, bool);
  vtkBooleanMacro(KeepInputBoundary, bool);
  ///@}

  ///@{
  /// A straight orthogonal lattice moves the surface points of walls its rows meet at a right
  /// angle onto the rows' traces: right-corner tets against those walls, for 1-2% of the
  /// edges in band. Default on.
  vtkSetMacro(WallTraces, bool);
  vtkGetMacro(WallTraces, bool);
  vtkBooleanMacro(WallTraces, bool);
  ///@}

  ///@{
  /// Orthogonal placement from an input far from the metric (< 85% of its edges in band; 75%
  /// for the point-local flood)
  /// grows its lattice a second time, into the optimised first result emptied of its interior
  /// points (more right-corner tets, up to twice the time). Default on.
  vtkSetMacro(RefillLattice, bool);
  vtkGetMacro(RefillLattice, bool);
  vtkBooleanMacro(RefillLattice, bool);
  ///@}

  ///@{
  /// Size gradation beta applied to the input metric before meshing (sizes grow at most by a
  /// factor beta per unit metric length along the input's edges, MetricGradation.h); the
  /// output's "Metric" is then the graded one. Must be above 1; 0 (the default) meshes the
  /// metric as given. Range [0, 1000].
  vtkSetClampMacro(Gradation, double, 0.0, 1000.0);
  vtkGetMacro(Gradation, double);
  ///@}

  ///@{
  /// Cap on optimisation cycles. Range [1, 100]; default 30.
  vtkSetClampMacro(MaximumIterations, int, 1, 100);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Allow outputs predicted above 1e8 tetrahedra (otherwise refused). Default off.
  vtkSetMacro(AllowLargeOutput, bool);
  vtkGetMacro(AllowLargeOutput, bool);
  vtkBooleanMacro(AllowLargeOutput, bool);
  ///@}

  ///@{
  /// Repair metric tensors that are not positive definite (clamp eigenvalues). Default off.
  vtkSetMacro(RepairMetric, bool);
  vtkGetMacro(RepairMetric, bool);
  vtkBooleanMacro(RepairMetric, bool);
  ///@}

  ///@{
  /// Add the Metric Mesh Quality cell arrays to the output. Default off.
  vtkSetMacro(ComputeQuality, bool);
  vtkGetMacro(ComputeQuality, bool);
  vtkBooleanMacro(ComputeQuality, bool);
  ///@}

  ///@{
  /// Carry every input point array (linear interpolation in the containing input cell) and
  /// cell array (value of the input cell containing the output cell's centroid) to the output,
  /// names and types kept. Default on.
  vtkSetMacro(TransferFields, bool);
  vtkGetMacro(TransferFields, bool);
  vtkBooleanMacro(TransferFields, bool);
  ///@}

  ///@{
  /// Name of an optional integer cell array of region ids whose interfaces are kept.
  /// Default "RegionId" (ignored when absent).
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  ///@}

  ///@{
  /// Name of an optional integer cell array on the input's triangles/quads giving boundary-region
  /// ids; they are carried to the output boundary ("BoundaryRegion" on output port 1). Without
  /// it, regions are the ridge-bounded patches. Default "BoundaryRegion".
  vtkSetStringMacro(BoundaryRegionArrayName);
  vtkGetStringMacro(BoundaryRegionArrayName);
  ///@}

protected:
  vtkMetricAlignedMesher();
  ~vtkMetricAlignedMesher() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Placement = ORTHOGONAL;
  int InputPoints = INPUT_POINTS_AUTO;
  double FeatureAngle = 30.0;
  bool KeepInputBoundary = false;
  bool RefillLattice = true;
  bool WallTraces = true;
  double Gradation = 0.0;
  int MaximumIterations = 30;
  bool AllowLargeOutput = false;
  bool RepairMetric = false;
  bool ComputeQuality = false;
  bool TransferFields = true;
  char* RegionArrayName = nullptr;
  char* BoundaryRegionArrayName = nullptr;

private:
  vtkMetricAlignedMesher(const vtkMetricAlignedMesher&) = delete;
  void operator=(const vtkMetricAlignedMesher&) = delete;
};

#endif
