<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricTransferFields" class="vtkMetricTransferFields"
      label="Metric Transfer Fields">
      <Documentation
        short_help="Carries every point and cell array of a source grid over to a target grid."
        long_help="Interpolates every point array of the Source linearly at the Input's points and takes every cell array from the Source cell containing each Input cell's centroid.">
        Carries every point and cell array of the Source grid over to the Input grid: point arrays
        are interpolated linearly (barycentric) in the source cell containing each target point
        (the nearest source boundary point when the target point is outside; integer arrays take
        the nearest source vertex's value), cell arrays take the value of the source cell
        containing the target cell's vertex centroid. Names, types, component names and active
        attributes are kept; source arrays replace target arrays of the same name. Exact for
        linear fields. Field data "TransferOutsidePoints" counts target points outside the source.
        The same transfer runs inside the Metric Aligned Mesher. Under MPI every rank receives
        the whole Source (its pieces gathered, ghost cells dropped), so each target piece
        interpolates from all of it. A multiblock Input keeps its structure: each unstructured
        block gets the arrays.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <Documentation>The target grid (e.g. the adapted mesh), or a multiblock of them: receives the arrays.</Documentation>
      </InputProperty>
      <InputProperty name="Source" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <Documentation>
          The source grid (linear 3D cells) whose point and cell arrays are transferred. A
          multiblock source is one field: its blocks with 3D cells, appended.
        </Documentation>
      </InputProperty>
    </SourceProxy>
  </ProxyGroup>
  <ParaViewFilters>
    <Category name="Mesh Adaptation" menu_label="Mesh Adaptation">
      <Proxy group="filters" name="MetricTransferFields"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
