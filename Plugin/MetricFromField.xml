<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricFromField" class="vtkMetricFromField" label="Metric From Field">
      <Documentation
        short_help="Builds the multiscale Lp metric of a solution field (recovered Hessian, target complexity)."
        long_help="Recovers the Hessian of a point field by a least-squares cubic fit and builds the multiscale Lp metric M = D det(|H|)^(-1/(2p+3)) |H| (Loseille and Alauzet), scaled so that its complexity meets a target.">
        Recovers the Hessian H of a point field at every point (weighted least-squares cubic fit
        over each point's neighbourhood, grown where the neighbourhood is small: exact on
        quadratic fields, second order on smooth ones) and builds the multiscale Lp metric of the
        continuous-mesh framework (Loseille and Alauzet), M = D det(|H|)^(-1/(2p+3)) |H|, with
        |H| the absolute-eigenvalue Hessian. D is iterated until the complexity
        C = integral of sqrt(det M) meets the target within 2% with the bounds, the intersection
        with additional fields and the gradation applied. Directions where the Hessian is zero
        get the size H Max (a constant or linear field gives a uniform metric, with a warning).
        Coincident points (cells carrying their own copies of shared points) are read as one,
        so each copy gets the Hessian of the cells around all of them; ghost cells (another
        piece's, vtkGhostType) are left out of the fits.
        Output: the input plus the point arrays "Metric" (6 components XX, YY, ZZ, XY, YZ, XZ,
        the active tensors) and "Hessian" (of the first field); field data "MetricComplexity"
        (achieved), "MetricTargetComplexity", "MetricPredictedVertices" (about sqrt(2) C) and
        "MetricFromFieldMessage". Any linear 3D cells are accepted. A cell-data field is
        averaged to the points first (as Cell Data to Point Data does), with a warning; near the
        boundary that averaging is one-sided and biases the Hessian. 2D grids are refused.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any"/>
        <Documentation>A 3D unstructured grid (linear cells) carrying the solution as point or cell data.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Field" label="Field" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The field whose Hessian drives the metric (point data, or cell data averaged to the
          points): a scalar, or a vector (its magnitude or one component, see Component).
          Default: the first point array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Component" label="Component" command="SetComponent"
        number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="8"/>
        <Documentation>
          For a multi-component field: -1 uses the magnitude, k uses component k. Ignored for
          scalars. Range [-1, 8]; default -1.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="AdditionalFields" label="Additional Fields"
        command="SetAdditionalFields" number_of_elements="1" default_values="">
        <Documentation>
          More fields (point, or cell data averaged to the points) whose metrics are intersected
          with the first field's: names separated by commas or spaces, each optionally "name:k"
          for component k (the magnitude otherwise).
          Each field is scaled alone to the target, then the intersection is rescaled to it.
          Default empty.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TargetMode" label="Target Mode" command="SetTargetMode"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Complexity"/>
          <Entry value="1" text="Vertices"/>
        </EnumerationDomain>
        <Documentation>
          What the target is: the complexity C directly, or a vertex count N (C = N / sqrt(2):
          regular unit tets give 8.49 tets per unit of complexity and about 6 tets per vertex).
          Default Vertices.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetComplexity" label="Target Complexity"
        command="SetTargetComplexity" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0" max="1e15"/>
        <Documentation>
          Target complexity C = integral of sqrt(det M) (Target Mode Complexity). Must be positive;
          targets predicting more than 1e8 tetrahedra are refused unless Allow Large Output is on.
          Range [0, 1e15]; default 1000.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetVertices" label="Target Vertices"
        command="SetTargetVertices" number_of_elements="1" default_values="10000">
        <DoubleRangeDomain name="range" min="0" max="1e15"/>
        <Documentation>
          Target vertex count (Target Mode Vertices). Range [0, 1e15]; default 10000.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="P" label="P" command="SetP" number_of_elements="1"
        default_values="2">
        <DoubleRangeDomain name="range" min="1" max="1000"/>
        <Documentation>
          The Lp norm of the interpolation error the metric minimises: small p refines the strong
          features less and spreads points more; large p (towards L-infinity) concentrates them on
          the strongest features. Range [1, 1000]; default 2.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HMin" label="H Min" command="SetHMin" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e30"/>
        <Documentation>Smallest size, in length units (0: none). Range [0, 1e30]; default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HMax" label="H Max" command="SetHMax" number_of_elements="1"
        default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e30"/>
        <Documentation>
          Largest size, in length units; also the size along directions where the Hessian is zero
          (0: the input's bounding-box diagonal). Range [0, 1e30]; default 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxAnisotropy" label="Max Anisotropy"
        command="SetMaxAnisotropy" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e12"/>
        <Documentation>
          Largest ratio of the largest to the smallest size at a point (the small size is kept;
          0: none, else at least 1). Range [0, 1e12]; default 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gradation" label="Gradation" command="SetGradation"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Size gradation beta: sizes grow at most by a factor beta per unit metric length
          (e.g. 1.5; must be above 1). 0 turns gradation off. Range [0, 1000]; default 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FitDegree" label="Fit Degree" command="SetFitDegree"
        number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Quadratic"/>
          <Entry value="3" text="Cubic"/>
        </EnumerationDomain>
        <Documentation>
          Polynomial of the Hessian fit. Cubic (default): second-order Hessian on any mesh.
          Quadratic: smaller neighbourhoods, first order on irregular meshes. Both are exact on
          quadratic fields.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AllowLargeOutput" label="Allow Large Output"
        command="SetAllowLargeOutput" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Accept targets predicting more than 1e8 tetrahedra. Default off.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ArrayName" label="Array Name" command="SetArrayName"
        number_of_elements="1" default_values="Metric">
        <Documentation>Name of the output metric point array. Default "Metric".</Documentation>
      </StringVectorProperty>
    </SourceProxy>
  </ProxyGroup>
  <ParaViewFilters>
    <Category name="Mesh Adaptation" menu_label="Mesh Adaptation">
      <Proxy group="filters" name="MetricFromField"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
