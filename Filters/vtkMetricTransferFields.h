/**
 * @class   vtkMetricTransferFields
 * @brief   Carries every point and cell array of a source grid (port 1) over to a target grid
 *          (port 0).
 *
 * Point arrays are interpolated linearly (barycentric) in the source cell containing each
 * target point (the nearest source boundary point outside the source); integer arrays take
 * the value of the nearest source vertex of that cell. Cell arrays take the value of the
 * source cell containing the target cell's vertex centroid. Names, types, component names
 * and active attributes are kept; source arrays replace target arrays of the same name.
 * The source may have any linear 3D cells; the target any cells. Exact for linear fields.
 * Field data "TransferOutsidePoints": target points that were outside the source.
 * A multiblock target gets every unstructured block transferred (other blocks pass through),
 * in one execution: under MPI the source is gathered once for all blocks.
 */
#ifndef vtkMetricTransferFields_h
#define vtkMetricTransferFields_h

#include "MetricAlignFiltersModule.h"
#include "vtkPassInputTypeAlgorithm.h"

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkUnstructuredGrid;

class METRICALIGNFILTERS_EXPORT vtkMetricTransferFields : public vtkPassInputTypeAlgorithm
{
public:
  static vtkMetricTransferFields* New();
  vtkTypeMacro(vtkMetricTransferFields, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The source (background) grid whose arrays are transferred: input port 1.
  void SetSourceConnection(vtkAlgorithmOutput* source);
  void SetSourceData(vtkDataObject* source);

protected:
  vtkMetricTransferFields();
  ~vtkMetricTransferFields() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  /// Transfers onto one grid: output = target with the source's arrays. 0 on error, -1 when
  /// aborted (the output is then empty), 1 otherwise.
  int TransferOnto(vtkUnstructuredGrid* source, vtkUnstructuredGrid* target,
    vtkUnstructuredGrid* output, double progressFrom, double progressTo);
  vtkMetricTransferFields(const vtkMetricTransferFields&) = delete;
  void operator=(const vtkMetricTransferFields&) = delete;
};

#endif
