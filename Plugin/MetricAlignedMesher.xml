<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricAlignedMesher" class="vtkMetricAlignedMesher" label="Metric Aligned Mesher">
      <Documentation
        short_help="Generates an anisotropic tetrahedral mesh adapted to and aligned with a metric."
        long_help="Generates a valid, boundary-conforming tetrahedral mesh of the input's domain whose edges have unit length in the metric, with metric-aligned or metric-orthogonal point placement and local reconnection.">
        Generates a valid, boundary-conforming tetrahedral mesh of the input's domain whose edges
        have unit length in the metric. The input is the background mesh: any linear 3D cells
        (tetrahedra, hexahedra, voxels, wedges, pyramids, prisms, polyhedra; higher-order
        cells through their corner points, with a warning) with a metric point tensor array; the
        metric is interpolated (log-Euclidean) from it at every new point. Coincident input
        points (cells carrying their own copies of shared points) are merged first, with a
        warning, so the domain is meshed as one piece; ghost cells (vtkGhostType
        DUPLICATECELL or HIDDENCELL: another piece's cells) are skipped. The boundary is
        adapted too (its points stay on the input surface; ridges and corners are kept exactly);
        regions given by an integer cell array keep their interfaces. Output 0: the tetrahedral
        grid with the interpolated "Metric" point array, "RegionId" cell data when the input has
        regions, and the run summary (time per stage, counts, edges in band, quality,
        alignment) in field data as JSON. Output 1: the boundary surface with "BoundaryRegion"
        cell data. Progress is reported by stage and Abort is honoured. Under MPI (pvbatch,
        pvserver) the pieces of a distributed input (without their ghost cells) are gathered on
        rank 0, which meshes the whole domain; the other ranks' outputs are empty.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any"/>
        <Documentation>
          The background mesh: linear 3D cells with a metric point tensor array. A multiblock
          input (multi-zone solver output) is meshed as one domain: its blocks with 3D cells are
          appended with their shared points merged, each block becoming a region whose
          interfaces are kept (unless every block carries the Region Array); blocks of
          triangles and quads (boundary patches) become boundary regions of output 1 (their own
          Boundary Region Array values when every patch has them, else the patch's ordinal);
          blocks of lines or points are left out with a warning.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="Metric" label="Metric" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The metric point array: 6 components (XX, YY, ZZ, XY, YZ, XZ) or 9. A cell array (a
          solver's per-cell metric) is taken to the points first, each point getting the
          log-Euclidean mean of its cells' metrics (with a warning). Default: the active point
          tensors.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Placement" label="Placement" command="SetPlacement"
        number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Standard"/>
          <Entry value="1" text="Aligned"/>
          <Entry value="2" text="Orthogonal"/>
        </EnumerationDomain>
        <Documentation>
          Point placement. Standard: the ideal point of a front face along its metric normal.
          Aligned: along the metric principal direction nearest that normal. Orthogonal:
          right-angle placement along the principal directions, giving quasi-structured,
          metric-aligned elements; where the lattice cannot grow (a mesh whose points are all
          on its surface, as Delaunay 3D makes), the standard front completes the fill and the
          summary's "placement_used" says so. Where a straight lattice's rows meet a wall at
          a right angle, the wall's surface points move onto the rows' traces (summary
          "wall_traces"), so that the tets against the wall get right corners too. When the
          input is far from the metric (under 85% of its edges in band for a straight
          lattice, 75% where the principal frame turns), the lattice is grown twice: the second time into the
          optimised first result emptied of its interior points, against its optimised
          surface (summary "lattice_refilled"; the second fill is more regular, for up to
          twice the time). Orthogonal trades edges in band for orientation: where the
          principal frame is straight it gives about 60% aligned edges at 94-97% in band; where
          the frame turns (curved layers, Hessian metrics) 86-90% in band and 12-30% aligned,
          against 93-97% and 5-15% with Standard. Choose Standard when edge lengths matter more
          than orientation. Orthogonal falls back to the standard front (and says so in the
          summary's targets not met) where its lattice cannot grow (a domain thinner than about
          two steps) or cannot connect (over 5% of its edges longer than 10, as across a metric
          that jumps 40:1 between two lattice steps). Default Orthogonal.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InputPoints" label="Input Points" command="SetInputPoints"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Replace"/>
          <Entry value="2" text="Keep"/>
        </EnumerationDomain>
        <Documentation>
          What happens to the input's interior points. Auto: kept, and the mesh adapted in
          place by split, collapse, swap and smoothing, when the input already conforms to the
          metric (at least 90% of its edges in [1/sqrt2, sqrt2] and worst quality at least 0.05;
          for Orthogonal placement at least 85% in band and 40% of its edges aligned), as the previous
          pass of an adaptation loop does; otherwise removed and the volume re-placed by the
          Placement strategy. Replace: always re-placed. Keep: always adapted in place (an
          input that does not conform is then repaired as a re-placed mesh is). The
          summary says which happened ("input_points_kept") and the input's measured
          conformity ("input_edges_in_band", "input_quality_min", "input_aligned").
          Default Auto.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle" command="SetFeatureAngle"
        number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Boundary edges whose faces meet at more than this angle (degrees) are ridges and are
          kept exactly. Range [0, 180]; default 30.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepInputBoundary" label="Keep Input Boundary"
        command="SetKeepInputBoundary" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Freeze the input boundary surface (only the volume is adapted). The tets
          against it can conform to the metric only as far as it does: when targets are not met
          and over 10% of its edges are outside [1/sqrt2, sqrt2] in the metric, a warning says
          so. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WallTraces" label="Wall Traces"
        command="SetWallTraces" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Orthogonal placement only. Where a straight lattice's rows meet a wall at a right
          angle, the wall's surface points move onto the rows' traces (summary "wall_traces"),
          so that the tets against those walls get right corners too. Costs 1-2% of the edges
          in band and, on large meshes, up to 30% more time. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefillLattice" label="Refill Lattice"
        command="SetRefillLattice" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Orthogonal placement only. When the input is far from the metric (under 85% of its
          edges in band for a straight lattice, 75% where the principal frame turns and the
          point-local flood grows), grow the lattice a second time, into the optimised first result
          emptied of its interior points: more right-corner tets, for up to twice the time.
          Summary key "lattice_refilled". Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Gradation" label="Gradation" command="SetGradation"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Size gradation beta applied to the input metric before meshing: sizes grow at most by
          a factor beta per unit metric length along the input's edges (e.g. 1.5; must be above
          1). A metric computed from a solution with shocks or jumps (a raw Hessian metric) asks
          for size changes no mesh can follow; graded, its edges can all be near unit length.
          The output's Metric array is then the graded metric, which the mesh conforms to.
          0 meshes the metric as given. Range [0, 1000]; default 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" label="Maximum Iterations"
        command="SetMaximumIterations" number_of_elements="1" default_values="30">
        <IntRangeDomain name="range" min="1" max="100"/>
        <Documentation>
          Cap on optimisation cycles; the run stops earlier once a cycle changes fewer than
          0.2% of the tets (after the third cycle, or the first when the input points are kept),
          or, from the tenth cycle on, once the changes fell by less than 15% over two cycles
          (they churn in place; an orthogonal lattice always stops at ten).
          The cap applies to each optimisation stage (the orthogonal lattice's second fill has
          its own). On an orthogonal lattice, a short edge at the boundary that no collapse can
          remove is lengthened by moving its end along its patch or ridge, and after the last
          cycle the edges still outside [0.41, 2.45] (the [0.4, 2.5] target with a 2% margin for
          the metric an adaptation loop re-evaluates at the new points) are split, swapped away,
          lengthened or collapsed (new tets kept above quality 0.1). After the last stage,
          each tet below quality 0.3, worst first, is mended by the first of its edge and face
          swaps that raises the worst tet it replaces, or of its edge collapses whose new tets
          all beat it, then by a pattern search, in
          rounds (any edge length for Standard and Aligned, trading the band for the worst tets;
          [0.41, 2.45] on a lattice); then the vertices of tets below quality 0.4 move where the
          worst tet of their ball is better (a pattern search; edges stay within the
          placement's length target). Throughout, a tet
          is scored by its worst mean ratio in the metrics of those of its vertices whose
          sqrt(det) is at least 0.7 of the largest (the UGAWG value, which the summary reports,
          takes the largest alone and jumps where two vertices nearly tie). When a target is not
          met within it, a warning names the target and where. Range [1, 100]; default 30.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AllowLargeOutput" label="Allow Large Output"
        command="SetAllowLargeOutput" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Allow metrics that ask for more than 1e8 tetrahedra (otherwise refused with the
          predicted count). Default off. A metric whose mesh cannot fit in this machine's
          memory (about 320 bytes per tetrahedron) is refused even so, and the live-vertex cap
          never exceeds what the memory holds.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RepairMetric" label="Repair Metric" command="SetRepairMetric"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair tensors that are not positive definite by clamping their eigenvalues, instead
          of stopping with an error naming the first bad point. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeQuality" label="Compute Quality" command="SetComputeQuality"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Add the Metric Mesh Quality cell arrays to the output. Default off.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TransferFields" label="Transfer Fields" command="SetTransferFields"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Carry every input point array to the output points (linear interpolation in the
          containing input cell; integer arrays take the nearest vertex's value) and every cell
          array to the output cells (value of the input cell containing the cell centroid),
          names and types kept. Default on.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RegionArrayName" label="Region Array Name"
        command="SetRegionArrayName" number_of_elements="1" default_values="RegionId"
        panel_visibility="advanced">
        <Documentation>
          Integer cell array of region ids whose interfaces are kept; ignored when the input has
          no such array. Default "RegionId".
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="BoundaryRegionArrayName" label="Boundary Region Array Name"
        command="SetBoundaryRegionArrayName" number_of_elements="1"
        default_values="BoundaryRegion" panel_visibility="advanced">
        <Documentation>
          Integer cell array on the input's triangles or quads holding boundary-region ids; they
          are carried to the output boundary (output 1, "BoundaryRegion"). Without it, the
          regions are the ridge-bounded surface patches. Default "BoundaryRegion".
        </Documentation>
      </StringVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Boundary" index="1"/>
    </SourceProxy>
  </ProxyGroup>
  <ParaViewFilters>
    <Category name="Mesh Adaptation" menu_label="Mesh Adaptation">
      <Proxy group="filters" name="MetricAlignedMesher"/>
    </Category>
  </ParaViewFilters>
</ServerManagerConfiguration>
