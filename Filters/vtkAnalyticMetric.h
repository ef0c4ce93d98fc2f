/**
 * @class   vtkAnalyticMetric
 * @brief   Adds an analytic metric tensor point array ("Metric") to any dataset.
 *
 * The UGAWG benchmark metrics (sizes h, eigenvalues h^-2):
 * - Uniform:     M = H^-2 I.
 * - CubeLinear:  M = diag(H^-2, H^-2, hz^-2), hz = H0 + 2 (H - H0) |z - 0.5|.
 * - Polar1:      M = R diag(hr^-2, H^-2, H^-2) R^T, R the rotation about z by atan2(y, x),
 *                hr = H0 + 2 (H - H0) |r - 0.5|, r = sqrt(x^2 + y^2).
 * The output array has 6 components in VTK order (XX, YY, ZZ, XY, YZ, XZ) and is set as the
 * active point tensors. The input is not modified.
 */
#ifndef vtkAnalyticMetric_h
#define vtkAnalyticMetric_h

#include "MetricAlignFiltersModule.h"
#include "vtkDataSetAlgorithm.h"

class METRICALIGNFILTERS_EXPORT vtkAnalyticMetric : public vtkDataSetAlgorithm
{
public:
  static vtkAnalyticMetric* New();
  vtkTypeMacro(vtkAnalyticMetric, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MetricKinds
  {
    UNIFORM = 0,
    CUBE_LINEAR = 1,
    POLAR_1 = 2
  };

  ///@{
  /// Which analytic metric (UNIFORM, CUBE_LINEAR, POLAR_1). Default CUBE_LINEAR.
  vtkSetClampMacro(MetricKind, int, UNIFORM, POLAR_1);
  vtkGetMacro(MetricKind, int);
  ///@}

  ///@{
  /// Smallest size, in the layer (CubeLinear, Polar1). Range [1e-9, 1e9]; default 0.001.
  vtkSetClampMacro(H0, double, 1e-9, 1e9);
  vtkGetMacro(H0, double);
  ///@}

  ///@{
  /// Far-field size (all metrics; the uniform size). Range [1e-9, 1e9]; default 0.1.
  vtkSetClampMacro(H, double, 1e-9, 1e9);
  vtkGetMacro(H, double);
  ///@}

  ///@{
  /// Name of the output point array. Default "Metric".
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

protected:
  vtkAnalyticMetric();
  ~vtkAnalyticMetric() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int MetricKind = CUBE_LINEAR;
  double H0 = 0.001;
  double H = 0.1;
  char* ArrayName = nullptr;

private:
  vtkAnalyticMetric(const vtkAnalyticMetric&) = delete;
  void operator=(const vtkAnalyticMetric&) = delete;
};

#endif
