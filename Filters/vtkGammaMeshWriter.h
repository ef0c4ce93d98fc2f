/**
 * @class   vtkGammaMeshWriter
 * @brief   Writes an unstructured grid as a Gamma mesh file (.mesh ASCII or .meshb binary, by
 *          extension) and its point fields as a solution beside it (.sol / .solb, same stem).
 *
 * Cells: VTK_TETRA -> Tetrahedra, VTK_TRIANGLE -> Triangles, VTK_LINE -> Edges, each with the
 * integer cell array "Ref" when present (else 0); vertices carry the point array "Ref". Point
 * array "Corner" (non-zero) -> Corners, cell array "Ridge" (non-zero on lines) -> Ridges. Vertex
 * cells are ignored; any other cell type is an error (apply Tetrahedralize first).
 * Solution: the metric array (MetricArrayName, default "Metric"; 6 components XX,YY,ZZ,XY,YZ,XZ
 * or 9) is written as a symmetric tensor in the file's order m11,m12,m22,m13,m23,m33. With
 * WritePointArrays, the other numeric point arrays of 1, 3, 6 or 9 components follow as scalar,
 * vector, symmetric tensor or matrix fields (names are not stored by the format).
 */
#ifndef vtkGammaMeshWriter_h
#define vtkGammaMeshWriter_h

#include "MetricAlignFiltersModule.h"
#include "vtkWriter.h"

class vtkUnstructuredGrid;

class METRICALIGNFILTERS_EXPORT vtkGammaMeshWriter : public vtkWriter
{
public:
  static vtkGammaMeshWriter* New();
  vtkTypeMacro(vtkGammaMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .mesh (ASCII) or .meshb (binary) file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// File version: 0 = automatic (2, or 3 above 2 GiB), 1 = single precision reals, 2 = double,
  /// 3 = double with 64-bit positions, 4 = 64-bit integers too. Range [0, 4]; default 0.
  vtkSetClampMacro(Version, int, 0, 4);
  vtkGetMacro(Version, int);
  ///@}

  ///@{
  /// Write the solution file (.sol beside .mesh, .solb beside .meshb). Default on; nothing is
  /// written when there is no field to write.
  vtkSetMacro(WriteSolution, bool);
  vtkGetMacro(WriteSolution, bool);
  vtkBooleanMacro(WriteSolution, bool);
  ///@}

  ///@{
  /// Name of the metric point array written as the symmetric tensor field. Default "Metric".
  vtkSetStringMacro(MetricArrayName);
  vtkGetStringMacro(MetricArrayName);
  ///@}

  ///@{
  /// Also write the other point arrays (1, 3, 6 or 9 components) to the solution. Default off.
  vtkSetMacro(WritePointArrays, bool);
  vtkGetMacro(WritePointArrays, bool);
  vtkBooleanMacro(WritePointArrays, bool);
  ///@}

  vtkUnstructuredGrid* GetInput();

protected:
  vtkGammaMeshWriter();
  ~vtkGammaMeshWriter() override;
  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;
  int Version = 0;
  bool WriteSolution = true;
  char* MetricArrayName = nullptr;
  bool WritePointArrays = false;

private:
  vtkGammaMeshWriter(const vtkGammaMeshWriter&) = delete;
  void operator=(const vtkGammaMeshWriter&) = delete;
};

#endif
