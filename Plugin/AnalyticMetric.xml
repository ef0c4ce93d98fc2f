<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AnalyticMetric" class="vtkAnalyticMetric" label="Analytic Metric">
      <Documentation
        short_help="Adds an analytic metric tensor point array (UGAWG benchmark metrics)."
        long_help="Adds the point array 'Metric' (6 components XX,YY,ZZ,XY,YZ,XZ, the active point tensors) holding one of the UGAWG benchmark metrics evaluated at every point.">
        Adds the point array "Metric" (6 components in VTK order XX, YY, ZZ, XY, YZ, XZ; set as
        the active point tensors) holding an analytic metric evaluated at every point of any
        dataset. Sizes h map to eigenvalues 1/h^2. Uniform: M = H^-2 I. Cube Linear: hx = hy = H,
        hz = H0 + 2 (H - H0) |z - 0.5| (a layer at z = 0.5). Polar 1: with r = sqrt(x^2 + y^2) and
        t = atan2(y, x), sizes hr = H0 + 2 (H - H0) |r - 0.5| along the radial direction and H
        tangentially and along z (a curved layer on the cylinder r = 0.5). The UGAWG benchmarks
        use H = 0.1 on the unit box. The input is not modified.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>Any dataset; the metric is evaluated at its points.</Documentation>
      </InputProperty>
      <IntVectorProperty name="MetricKind" label="Metric Kind" command="SetMetricKind"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Cube Linear"/>
          <Entry value="2" text="Polar 1"/>
        </EnumerationDomain>
        <Documentation>
          Which analytic metric: Uniform (size H everywhere), Cube Linear (UGAWG: a planar
          H0-thick layer at z = 0.5), Polar 1 (UGAWG: a curved layer at r = 0.5). Default Cube Linear.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="H0" label="H0" command="SetH0" number_of_elements="1"
        default_values="0.001">
        <DoubleRangeDomain name="range" min="1e-9" max="1e9"/>
        <Documentation>
          Smallest size, across the layer (Cube Linear and Polar 1), in length units.
          Range [1e-9, 1e9]; default 0.001 (the UGAWG standard case).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="H" label="H" command="SetH" number_of_elements="1"
        default_values="0.1">
        <DoubleRangeDomain name="range" min="1e-9" max="1e9"/>
        <Documentation>
          Far-field size (and the uniform size), in length units. Range [1e-9, 1e9]; default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ArrayName" label="Array Name" command="SetArrayName"
        number_of_elements="1" default_values="Metric">
        <Documentation>Name of the output point array. Default "Metric".</Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>
  <ParaViewFilters>
    <Category name="Mesh Adaptation" menu_label="Mesh Adaptation">
      <Proxy group="filters" name="AnalyticMetric"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
