/**
 * @class   vtkMetricFromField
 * @brief   Multiscale Lp metric ("Metric") from the recovered Hessian of one or more point fields.
 *
 * The Hessian of the selected point scalar (or a vector's magnitude, or one component) is
 * recovered at every point by a weighted least-squares cubic fit over the point's neighbourhood
 * (exact on quadratics, second order on smooth fields: Core/metric/HessianRecovery.h). The
 * metric is the multiscale Lp metric of the continuous-mesh framework (Loseille & Alauzet),
 *   M = D det(|H|)^(-1/(2p+3)) |H|,
 * with D chosen so that the complexity C = integral of sqrt(det M) meets the target (within 2%;
 * a target vertex count N gives C = N / sqrt(2)), after the size bounds, the maximum anisotropy,
 * the intersection with the metrics of the additional fields and the gradation
 * (Core/metric/MultiscaleMetric.h). Output: the input plus the point arrays "Metric"
 * (6 components XX,YY,ZZ,XY,YZ,XZ, the active tensors) and "Hessian" (of the first field), and in
 * field data "MetricComplexity" (achieved), "MetricTargetComplexity", "MetricPredictedVertices"
 * and "MetricFromFieldMessage" (notes such as a zero Hessian). Any linear 3D cells are accepted
 * (split into tetrahedra for the recovery). Cell-data fields are refused: apply Cell Data to
 * Point Data first. 2D grids are refused.
 */
#ifndef vtkMetricFromField_h
#define vtkMetricFromField_h

#include "MetricAlignFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICALIGNFILTERS_EXPORT vtkMetricFromField : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMetricFromField* New();
  vtkTypeMacro(vtkMetricFromField, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TargetModes
  {
    TARGET_COMPLEXITY = 0,
    TARGET_VERTICES = 1
  };

  ///@{
  /// Component of the field (input array 0) to use: -1 = magnitude (for vectors), else the
  /// component index. Scalars ignore it. Range [-1, 8]; default -1.
  vtkSetClampMacro(Component, int, -1, 8);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /// More point fields whose metrics are intersected with the first one's: array names
  /// separated by commas or spaces, each optionally "name:k" for component k (magnitude
  /// otherwise). Default empty.
  vtkSetStringMacro(AdditionalFields);
  vtkGetStringMacro(AdditionalFields);
  ///@}

  ///@{
  /// TARGET_COMPLEXITY or TARGET_VERTICES. Default TARGET_VERTICES.
  vtkSetClampMacro(TargetMode, int, TARGET_COMPLEXITY, TARGET_VERTICES);
  vtkGetMacro(TargetMode, int);
  ///@}

  ///@{
  /// Target complexity C = integral of sqrt(det M). Range [0, 1e15] (0 is refused with a
  /// message); default 1000.
  vtkSetClampMacro(TargetComplexity, double, 0.0, 1e15);
  vtkGetMacro(TargetComplexity, double);
  ///@}

  ///@{
  /// Target vertex count N (C = N / sqrt 2). Range [0, 1e15]; default 10000.
  vtkSetClampMacro(TargetVertices, double, 0.0, 1e15);
  vtkGetMacro(TargetVertices, double);
  ///@}

  ///@{
  /// Lp norm of the interpolation error to minimise. Range [1, 1000]; default 2.
  vtkSetClampMacro(P, double, 1.0, 1000.0);
  vtkGetMacro(P, double);
  ///@}

  ///@{
  /// Smallest size (0: none). Range [0, 1e30]; default 0.
  vtkSetClampMacro(HMin, double, 0.0, 1e30);
  vtkGetMacro(HMin, double);
  ///@}

  ///@{
  /// Largest size; also the size where the Hessian is zero (0: the input's bounding-box
  /// diagonal). Range [0, 1e30]; default 0.
  vtkSetClampMacro(HMax, double, 0.0, 1e30);
  vtkGetMacro(HMax, double);
  ///@}

  ///@{
  /// Largest size ratio per point (0: none). Range [0, 1e12]; default 0.
  vtkSetClampMacro(MaxAnisotropy, double, 0.0, 1e12);
  vtkGetMacro(MaxAnisotropy, double);
  ///@}

  ///@{
  /// Gradation beta (> 1: allowed size growth per unit metric length; 0: off).
  /// Range [0, 1e3]; default 0.
  vtkSetClampMacro(Gradation, double, 0.0, 1e3);
  vtkGetMacro(Gradation, double);
  ///@}

  ///@{
  /// Polynomial degree of the Hessian fit: 3 (cubic, default) or 2 (quadratic).
  vtkSetClampMacro(FitDegree, int, 2, 3);
  vtkGetMacro(FitDegree, int);
  ///@}

  ///@{
  /// Accept targets predicting more than 1e8 tetrahedra. Default off.
  vtkSetMacro(AllowLargeOutput, bool);
  vtkGetMacro(AllowLargeOutput, bool);
  vtkBooleanMacro(AllowLargeOutput, bool);
  ///@}

  ///@{
  /// Name of the output metric array. Default "Metric".
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

protected:
  vtkMetricFromField();
  ~vtkMetricFromField() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Component = -1;
  char* AdditionalFields = nullptr;
  int TargetMode = TARGET_VERTICES;
  double TargetComplexity = 1000.0;
  double TargetVertices = 10000.0;
  double P = 2.0;
  double HMin = 0.0;
  double HMax = 0.0;
  double MaxAnisotropy = 0.0;
  double Gradation = 0.0;
  int FitDegree = 3;
  bool AllowLargeOutput = false;
  char* ArrayName = nullptr;

private:
  vtkMetricFromField(const vtkMetricFromField&) = delete;
  void operator=(const vtkMetricFromField&) = delete;
};

#endif
