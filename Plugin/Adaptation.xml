<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshSizeFromSolution" class="vtkMeshSizeFromSolution"
                 label="Mesh Size From Solution">
      <Documentation
        short_help="The mesh size that reaches a chosen error, from a solution."
        long_help="Sizes from the interpolation error of linear elements, estimated from the solution's recovered Hessian.">
        Estimates the interpolation error of linear elements from the
        solution's Hessian, recovered at each point by a least-squares
        quadratic fit over the point's patch (two rings on the boundary), and
        gives each point the edge length that brings the error to the level
        asked: h = sqrt(eps / (2/9 |lambda|max)). The level is Target Error
        (relative to the solution's range when Relative Error is on), or the
        one whose mesh has about Target Number Of Points points (or Target
        Number Of Cells cells). Output: the input with point arrays MeshSize
        and Metric (the tensor (2/9)|H|/eps as xx, xy, yy), MetricEllipse (the
        lengths the metric asks, as a 9-component tensor that Tensor Glyph
        draws as ellipses) and Anisotropy (the ratio of those lengths), the
        cell array
        ErrorEstimate, and field data ErrorLevel, PredictedNumberOfPoints and
        PredictedNumberOfCells (the Information panel shows what a mesh of
        these sizes will have); feed it to Advancing Front Mesher (as size
        control points) or Patch Remesher, or use Adaptive Remesh for the
        whole step. A target count the limits cannot reach gets the closest
        sizes and a warning naming the limit to change.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>
          A planar triangle mesh (vtkUnstructuredGrid or vtkPolyData) with the
          solution as a point array.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SolutionArray" label="Solution Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array" none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The solution: a point array. Every component of a vector array
          counts; the size is the smallest over them. None (or no choice):
          the active scalars, else the first point array other than this
          module's own (MeshSize, Metric, BoundaryMarker, InputPointId).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TargetError" label="Target Error" command="SetTargetError"
                            number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          The interpolation error asked, relative to the solution's range when
          Relative Error is on. Unused when a target number is set.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RelativeError" label="Relative Error" command="SetRelativeError"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Target Error is a fraction of the solution's range (max - min); off:
          an absolute error in the solution's units.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TargetNumberOfPoints" label="Target Number Of Points"
                         command="SetTargetNumberOfPoints"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          When above 0, the error level is the one whose mesh has about this
          many points (Target Error is then unused).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TargetNumberOfCells" label="Target Number Of Cells"
                         command="SetTargetNumberOfCells"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          When above 0 (and no point count is set), the error level is the one
          whose mesh has about this many cells.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumSize" label="Minimum Size" command="SetMinimumSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The smallest size (0: no bound).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSize" label="Maximum Size" command="SetMaximumSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The largest size (0: the mesh's extent).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumRefinement" label="Maximum Refinement"
                            command="SetMaximumRefinement"
                            number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>
          The new size is at least the current edge length divided by this.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumCoarsening" label="Maximum Coarsening"
                            command="SetMaximumCoarsening"
                            number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>
          The new size is at most the current edge length times this.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gradation" label="Gradation" command="SetGradation"
                            number_of_elements="1" default_values="1.25">
        <DoubleRangeDomain name="range" min="1.001" max="10"/>
        <Documentation>
          Largest ratio between neighbouring sizes, as the mesher's: the sizes
          are limited by it before points are counted.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Adaptive Remeshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="AdaptiveRemesh" class="vtkAdaptiveRemesher" label="Adaptive Remesh"
                 base_proxygroup="filters" base_proxyname="MeshSizeFromSolution">
      <Documentation
        short_help="One adaptive step: a new mesh for a solution's error, the solution carried over."
        long_help="Sizes from the solution's error, a new mesh of the whole domain or of patches, and the solution interpolated onto it.">
        One adaptive step in one filter: the sizes that reach the error asked
        (the properties of Mesh Size From Solution), a new mesh, and every point
        array of the input interpolated onto it. Whole Domain meshes the domain
        anew: its boundary is the old mesh's, with the vertices where it turns
        by more than Feature Angle or where BoundaryMarker changes kept and the
        stretches between them split again by the new sizes (on the Curves
        input's lines where it is given). Patches remeshes only the cells whose
        new size differs from their edge lengths by more than Patch Factor,
        grown until the gradation can reach the sizes asked from the kept
        cells; every other cell stays as it is. The output has the new MeshSize and BoundaryMarker point arrays,
        the input's cell data (a new cell takes the old cell's under its
        centroid), and cell arrays Remeshed, Quality and MinAngle. A point or
        cell target is met within 5% on the mesh made where four meshes suffice.
      </Documentation>
      <InputProperty name="Curves" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          Optional: the domain's original boundary curves as lines, finer than
          the mesh's boundary edges. The new boundary nodes are put on them, so
          a curved boundary stays on its curve rather than on the old chords
          (Whole Domain mode).
        </Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <IntVectorProperty name="Mode" label="Mode" command="SetMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Whole Domain"/>
          <Entry value="1" text="Patches"/>
        </EnumerationDomain>
        <Documentation>
          Whole Domain: mesh the domain anew (steady problems). Patches: remesh
          only where the size changes (time-dependent and moving fronts).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PatchFactor" label="Patch Factor" command="SetPatchFactor"
                            number_of_elements="1" default_values="1.5">
        <DoubleRangeDomain name="range" min="1.01"/>
        <Documentation>
          Patches mode: a cell is remeshed when its new size and its edge
          lengths differ by more than this factor.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" label="Feature Angle" command="SetFeatureAngle"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>
          Boundary vertices turning by more than this many degrees stay.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OptimizationPasses" label="Optimization Passes"
                         command="SetOptimizationPasses"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          As the mesher's: rounds of collapses, flips and smoothing after the
          front closes (0: the raw front).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads for the Whole Domain mesh (default 1); 0 uses all cores for
          meshes predicted above 20,000 triangles. With more than one, the
          domain is cut into parts as in Advancing Front Mesher, and each cut
          adds a boundary node where it crosses the boundary (between the new
          boundary's nodes, with the marker of the edge it splits); the sizes
          next to such a node may then be floored by the edges beside it, with
          a warning. In Patches mode, separate patches are meshed at the same
          time; one patch is meshed on one thread.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Adaptive Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
