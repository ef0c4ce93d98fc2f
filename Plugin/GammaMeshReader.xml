<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="GammaMeshReader" class="vtkGammaMeshReader" label="Gamma Mesh Reader">
      <Documentation
        short_help="Reads Gamma mesh files (.mesh, .meshb) of Mmg, refine, libMeshb and the UGAWG benchmarks."
        long_help="Reads a .mesh (ASCII) or .meshb (binary) Gamma mesh file, versions 1 to 4, and the solution (.solb or .sol) beside it.">
        Reads a Gamma mesh file, ASCII (.mesh) or binary (.meshb), versions 1 to 4 in either byte
        order: the format of libMeshb, Mmg, refine and the UGAWG benchmarks. The output grid holds
        the tetrahedra, then the boundary triangles and the edges (optional), with the integer
        reference of each cell in the cell array "Ref" and of each vertex in the point array
        "Ref"; "Corner" (point data) and "Ridge" (cell data, on edges) flag the Corners and
        Ridges of the file. A solution at vertices (SolAtVertices) in the Solution File Name, or
        by default in the file of the same stem with extension .solb or .sol beside the mesh,
        becomes point data: a symmetric tensor, when it is the only tensor, is the array
        "Metric" (6 components XX, YY, ZZ, XY, YZ, XZ, converted from the file's m11, m12, m22,
        m13, m23, m33; the active point tensors); other fields are "Sol1", "Sol2", ... by position.
        Hexahedra, prisms and other keywords are skipped (with a warning for volume cells).
        A malformed or truncated file is an error that names the keyword and the place.
      </Documentation>
      <StringVectorProperty name="FileName" label="File Name" command="SetFileName"
        number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .mesh or .meshb file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SolutionFileName" label="Solution File Name"
        command="SetSolutionFileName" number_of_elements="1" default_values="" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>
          The .sol or .solb solution file. Empty (default): the file with the mesh's stem and
          extension .solb, else .sol, beside the mesh, when it exists. Its vertex count must be
          the mesh's.
        </Documentation>
        <Hints>
          <FileChooser extensions="sol solb" file_description="Gamma solution files"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="ReadSolution" label="Read Solution" command="SetReadSolution"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Read the solution file as point data. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ReadSurfaceCells" label="Read Surface Cells"
        command="SetReadSurfaceCells" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Output the file's triangles and edges as cells besides the tetrahedra (off: tetrahedra
          only, e.g. as input of the Metric Aligned Mesher). Default on.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="mesh meshb"
          file_description="Gamma Mesh Files (Mmg, refine, libMeshb)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
