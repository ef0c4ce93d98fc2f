<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricMeshQuality" class="vtkMetricMeshQuality" label="Metric Mesh Quality">
      <Documentation
        short_help="Quality, size and alignment of a tetrahedral mesh measured in its metric."
        long_help="Adds per-cell metric mean-ratio quality, metric edge lengths, metric volume, alignment with the metric's principal directions and orthogonality; per-point size tensors for Tensor Glyph; summary statistics in field data; and a histogram table on the second output.">
        Measures, cell by cell, how well a tetrahedral mesh conforms to and aligns with its metric.
        Cell arrays: MetricQuality (UGAWG mean ratio (V_M/V_eq)^(2/3) / mean(e^T M e), 1 for a
        regular unit tetrahedron in the metric; the vertex metric of largest determinant is
        used), MetricEdgeLengthMin and MetricEdgeLengthMax (UGAWG edge length; the target is 1,
        the band [1/sqrt 2, sqrt 2]), MetricVolume, AlignmentAngleMean and AlignmentAngleMax
        (degrees: the angle, in metric space, between each edge and the nearest principal axis
        or eigenspace of the log-Euclidean mean of its end metrics; 0 along a principal
        direction, at most 54.7), OrthogonalityDeviation (degrees: 0 for a right-corner
        tetrahedron, 30 for a regular one) and AlignedEdgeCount (edges below Aligned Angle).
        Point array SizeTensor = M^(-1/2) (9 components): apply Tensor Glyph with it (sphere
        glyph, no extra scaling) to draw each point's metric unit ball. Field data: statistics
        (min, mean, max, 5/25/50/75/95 percentiles, count) of each measure, EdgesInBandFraction,
        AlignedEdgeFraction, MetricComplexity and the whole summary as JSON. The second output
        is a table of histograms (metric edge length, quality, alignment angle) for the Bar
        Chart view. Non-tetrahedral cells are skipped with a warning (their measures are NaN).
        The input is not modified.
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
        <Documentation>A tetrahedral unstructured grid with a metric point tensor array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Metric" label="Metric" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The metric point array: 6 components (XX, YY, ZZ, XY, YZ, XZ) or 9 (a symmetric 3x3
          matrix, row major). A cell array is taken to the points first, each point getting the
          log-Euclidean mean of its cells' metrics (with a warning). Default: the active point
          tensors.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="AlignedAngle" label="Aligned Angle" command="SetAlignedAngle"
        number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" max="55"/>
        <Documentation>
          An edge counts as aligned when its alignment angle is below this, in degrees.
          Range [0, 55]; default 10.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HistogramBins" label="Histogram Bins" command="SetHistogramBins"
        number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="2" max="1000"/>
        <Documentation>Number of bins of each histogram. Range [2, 1000]; default 40.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairMetric" label="Repair Metric" command="SetRepairMetric"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair tensors that are not positive definite by clamping their eigenvalues, instead
          of stopping with an error naming the first bad point. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
        command="SetNumberOfThreads" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>
          Worker threads; 0 uses every core. The results do not depend on it. Range [0, 256];
          default 0.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Histograms" index="1"/>
    </SourceProxy>
  </ProxyGroup>
  <ParaViewFilters>
    <Category name="Mesh Adaptation" menu_label="Mesh Adaptation">
      <Proxy group="filters" name="MetricMeshQuality"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
