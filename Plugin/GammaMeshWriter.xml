<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="GammaMeshWriter" class="vtkGammaMeshWriter" label="Gamma Mesh Writer">
      <Documentation
        short_help="Writes a tetrahedral grid as a Gamma mesh file (.mesh, .meshb) with its metric as .sol/.solb."
        long_help="Writes tetrahedra, triangles and lines with their 'Ref' arrays to .mesh (ASCII) or .meshb (binary), and the metric (and optionally other point arrays) to the .sol/.solb file beside it.">
        Writes an unstructured grid as a Gamma mesh file: .mesh is ASCII, .meshb binary.
        Tetrahedra, triangles and lines are written as Tetrahedra, Triangles and Edges with the
        integer cell array "Ref" (0 when absent), the vertices with the point array "Ref";
        point array "Corner" and cell array "Ridge" (non-zero entries) become Corners and Ridges.
        Other cell types are refused (apply Tetrahedralize first); vertex cells are ignored.
        The metric point array (6 components XX, YY, ZZ, XY, YZ, XZ, or 9) is written beside the
        mesh as a symmetric tensor solution (.sol beside .mesh, .solb beside .meshb) in the
        format's order m11, m12, m22, m13, m23, m33, the file Mmg and refine read as a metric.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <Documentation>The grid to write.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        panel_visibility="never">
        <Documentation>The .mesh or .meshb file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Version" label="Version" command="SetVersion"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="1 (single precision)"/>
          <Entry value="2" text="2 (double precision)"/>
          <Entry value="3" text="3 (double, files over 2 GiB)"/>
          <Entry value="4" text="4 (64-bit integers)"/>
        </EnumerationDomain>
        <Documentation>
          File version. Automatic (default): 2 (32-bit integers, 64-bit reals; read by every
          tool), or 3 when the file exceeds 2 GiB. 1 stores reals in single precision, 4 stores
          64-bit integers. Range [0, 4].
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WriteSolution" label="Write Solution" command="SetWriteSolution"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Write the solution file beside the mesh (when there is a field to write). Default on.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="MetricArrayName" label="Metric Array Name"
        command="SetMetricArrayName" number_of_elements="1" default_values="Metric">
        <Documentation>
          The point array written as the symmetric tensor field (6 or 9 components; a 9-component
          tensor is symmetrised). Default "Metric"; nothing is written when it is absent.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="WritePointArrays" label="Write Point Arrays"
        command="SetWritePointArrays" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also write the other point arrays with 1, 3, 6 or 9 components (scalar, vector,
          symmetric tensor, matrix fields, after the metric). The format stores no names: they
          read back as Sol1, Sol2, ... Default off.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="mesh meshb" file_description="Gamma Mesh Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
