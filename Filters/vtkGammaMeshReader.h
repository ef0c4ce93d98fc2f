/**
 * @class   vtkGammaMeshReader
 * @brief   Reads Gamma mesh files (.mesh ASCII, .meshb binary; versions 1 to 4) written by
 *          libMeshb, Mmg, refine and the UGAWG benchmarks, with the solution beside them.
 *
 * Output: a vtkUnstructuredGrid with, in this order, the tetrahedra (VTK_TETRA), the triangles
 * (VTK_TRIANGLE) and the edges (VTK_LINE) of the file, and
 * - cell data "Ref": the integer reference of each cell;
 * - cell data "Ridge": 1 on the edges listed under Ridges, else 0 (only when there are edges);
 * - point data "Ref": the vertex references, and "Corner": 1 at the Corners vertices, else 0;
 * - point data from the solution (SolAtVertices) when one is found: SolutionFileName when set,
 *   else <stem>.solb then <stem>.sol beside the mesh. Each field becomes one array: scalars 1,
 *   vectors 3, symmetric tensors 6 components (XX, YY, ZZ, XY, YZ, XZ; converted from the
 *   file's m11, m12, m22, m13, m23, m33), matrices 9. A symmetric tensor that is the only
 *   tensor of the file is named "Metric" and set as the active point tensors; every other field
 *   is named "Sol<i>" (i = 1-based field index).
 * A malformed file is an error naming the keyword and the place; nothing is output then.
 */
#ifndef vtkGammaMeshReader_h
#define vtkGammaMeshReader_h

#include "MetricAlignFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICALIGNFILTERS_EXPORT vtkGammaMeshReader : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkGammaMeshReader* New();
  vtkTypeMacro(vtkGammaMeshReader, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .mesh or .meshb file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /// The .sol or .solb file; empty (default) looks for <stem>.solb, then <stem>.sol.
  vtkSetStringMacro(SolutionFileName);
  vtkGetStringMacro(SolutionFileName);
  ///@}

  ///@{
  /// Read the solution as point data. Default on.
  vtkSetMacro(ReadSolution, bool);
  vtkGetMacro(ReadSolution, bool);
  vtkBooleanMacro(ReadSolution, bool);
  ///@}

  ///@{
  /// Output the boundary triangles and the edges as cells besides the tetrahedra. Default on.
  vtkSetMacro(ReadSurfaceCells, bool);
  vtkGetMacro(ReadSurfaceCells, bool);
  vtkBooleanMacro(ReadSurfaceCells, bool);
  ///@}

  /// 1 when the file starts like a Gamma mesh (binary code word or MeshVersionFormatted).
  static int CanReadFile(const char* fileName);

protected:
  vtkGammaMeshReader();
  ~vtkGammaMeshReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  char* SolutionFileName = nullptr;
  bool ReadSolution = true;
  bool ReadSurfaceCells = true;

private:
  vtkGammaMeshReader(const vtkGammaMeshReader&) = delete;
  void operator=(const vtkGammaMeshReader&) = delete;
};

#endif
