<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="AdvancingFrontMesher" class="vtkAdvancingFrontMesher"
                 label="Advancing Front Mesher">
      <Documentation
        short_help="Graded triangle mesh of a planar domain bounded by closed polylines."
        long_help="Meshes the domain bounded by closed polylines with the advancing-front method.">
        Meshes the region bounded by the closed polylines (or polygons) of the
        input, which must lie in a plane of constant z, with counter-clockwise
        triangles. Holes are found from nesting: a loop inside one other loop is a
        hole, a loop inside a hole an island. Open polylines inside the domain are
        internal constraints the mesh conforms to. The target edge length at the
        boundary vertices comes from the Size Array (by default the input's
        MeshSize point array when it has one), or Target Size where there is
        none. Optional size control points on the second input, Source, refine
        the interior: in the GUI, connect them after creating the filter with
        Edit, Change Input (or right-click the filter in the Pipeline Browser);
        in Python, pass Source=... . The output carries the point arrays
        MeshSize and BoundaryMarker and the cell arrays Quality (2r/R, 1 for
        equilateral) and MinAngle (degrees).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          Boundary polylines: closed loops bound the domain; open polylines inside
          it are constraints.
        </Documentation>
      </InputProperty>
      <InputProperty name="Source" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <!-- Optional keeps the filter one click away: without it the GUI asks
             for both inputs in a dialog every time the filter is created. -->
        <Documentation>
          Optional size control points: a point set whose point array named by
          Control Size Array (default MeshSize) gives the target size at each
          point, refining the interior. In the GUI it is set with Change Input
          (Edit menu, or right-click on the filter in the Pipeline Browser),
          since an optional input has no place in the creation dialog.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="ControlSizeArrayName" label="Control Size Array"
                            command="SetControlSizeArrayName"
                            number_of_elements="1" default_values="MeshSize"
                            panel_visibility="advanced">
        <Documentation>
          Name of the point array of the Source (size control points) that gives
          the target size at each control point.
        </Documentation>
      </StringVectorProperty>
      <!-- The default is five space-separated fields: array index, port and
           connection left empty (read as 0), association 0 (points), the name;
           help pages then show "0 MeshSize", not the whole vector. NoDefault
           keeps it even when the input's arrays are not known yet (a pvpython
           reader not updated): the domain would otherwise pick None there. -->
      <StringVectorProperty name="SizeArray" label="Size Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="   0 MeshSize" default_values_delimiter=" "
                            animateable="0">
        <ArrayListDomain name="array_list"
                         data_type="VTK_FLOAT VTK_DOUBLE" none_string="None (use Target Size)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <NoDefault/>
        </Hints>
        <Documentation>
          Point array (one component) of the boundary that gives the target edge
          length at each boundary vertex. The default, MeshSize, applies when the
          input has such an array and Target Size otherwise (the list then shows
          it as "MeshSize (?)"). With None, Target Size applies everywhere. A
          cell array, or a name the input does not have, is an error.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TargetSize" label="Target Size" command="SetTargetSize"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Target edge length where no size array gives one; 0 (default): a
          twentieth of the larger side of the boundary's bounding box. It must
          not exceed the domain's extent.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gradation" command="SetGradation"
                            number_of_elements="1" default_values="1.25">
        <DoubleRangeDomain name="range" min="1.001" max="10"/>
        <Documentation>
          Largest ratio between the sizes of neighbouring elements: sizes grow
          away from small boundary sizes and control points by at most this
          factor per element.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepBoundaryVertices" label="Keep Boundary Vertices"
                         command="SetKeepBoundaryVertices"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          When on, the input boundary vertices are the only boundary nodes;
          when off, boundary edges are split to follow the size field. A kept
          edge much longer than the sizes at its ends sets the size next to
          it: the mesh there is as coarse as the edge and grades down to the
          sizes asked away from it (with a warning).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SineTolerance" label="Sine Tolerance"
                            command="SetSineTolerance" panel_visibility="advanced"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>
          The paper's inclusion tolerance: a front point whose sine against every
          edge of a candidate triangle exceeds minus this value rejects the
          triangle, which avoids very acute neighbours.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OptimizationPasses" label="Optimization Passes"
                         command="SetOptimizationPasses"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Rounds of local optimisation after the front closes (first, a
          right-angled corner filled with one triangle gets two): collapses of
          interior edges far below their target size, edge flips that raise the
          smallest angle, node moves kept only when they raise it, and a search
          that moves the nodes of the worst triangles; after them, flips that
          even out node valences and moves that raise the mean quality. Input
          vertices and boundary edges never change. 0 keeps the advancing
          front's mesh as it is; the front then keeps its new points a little
          farther from a closing front and may move a crowding point of its own
          to where a new one would go, which brings its own smallest angles to
          30 degrees on the test shapes (sharp wedges and constraint corners
          still need the passes).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads to mesh with; 0 (the default) uses all cores. With more than
          one thread the domain is cut by straight lines into one part per
          thread, the parts are meshed at the same time and joined at shared
          nodes, and the optimizer reworks a band of triangles along the seams.
          The mesh then depends on the thread count (the same count gives the
          same mesh). With 0, only meshes predicted above 20,000 triangles are
          cut, so small meshes are those of one thread; 1 always meshes on one
          thread. Where no cut meets the boundary well, or with Keep Boundary
          Vertices, one thread meshes the whole domain. The threads are the
          plugin's own (ParaView's SMP backend is Sequential on Debian unless
          VTK_SMP_BACKEND_IN_USE is set).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Adaptive Remeshing"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="PatchRemesher" class="vtkPatchRemesher" label="Patch Remesher">
      <Documentation short_help="Remeshes the flagged cells of a triangle mesh."
                     long_help="Replaces the flagged cells of a planar triangle mesh by an advancing-front mesh graded by new sizes.">
        The adaptive step for part of a domain: the cells whose Patch Array is
        non-zero (or every cell, with Remesh All) are replaced by a new mesh
        of the region they cover, graded by the new target edge lengths in the
        Size Array at the mesh's points. Every other cell and every point on
        the patch's boundary stays as it was. Carry the solution over with
        Segment Tree Probe (Input: this output, Source: the old mesh).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="cell_arrays" attribute_type="cell" optional="1"/>
        <InputArrayDomain name="point_arrays" attribute_type="point"/>
        <Documentation>A planar mesh of triangles (the old mesh).</Documentation>
      </InputProperty>
      <StringVectorProperty name="PatchArrayName" label="Patch Array"
                            command="SetPatchArrayName"
                            number_of_elements="1" default_values="RemeshPatch">
        <ArrayListDomain name="array_list" input_domain_name="cell_arrays">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <!-- Keeps the name even when the input has other cell arrays but not
             this one: the domain would pick one of them (Quality, say) and
             remesh every cell where it is non-zero. -->
        <Hints>
          <NoDefault/>
        </Hints>
        <Documentation>
          Cell array whose non-zero cells form the patch to remesh (default
          RemeshPatch). Without such an array the filter reports an error
          unless Remesh All is on.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RemeshAll" label="Remesh All" command="SetRemeshAll"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Remesh every cell (the whole domain, its boundary points kept),
          ignoring Patch Array.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SizeArrayName" label="Size Array"
                            command="SetSizeArrayName"
                            number_of_elements="1" default_values="MeshSize">
        <ArrayListDomain name="array_list" input_domain_name="point_arrays"
                         data_type="VTK_FLOAT VTK_DOUBLE">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <!-- As Patch Array: a solution array is never taken for sizes unasked. -->
        <Hints>
          <NoDefault/>
        </Hints>
        <Documentation>
          Point array of the new target edge lengths at the mesh's points
          (default MeshSize).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Gradation" command="SetGradation"
                            number_of_elements="1" default_values="1.25">
        <DoubleRangeDomain name="range" min="1.001" max="10"/>
        <Documentation>Largest ratio between neighbouring element sizes.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OptimizationPasses" label="Optimization Passes"
                         command="SetOptimizationPasses"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Rounds of local optimisation of the new patch, as in Advancing Front
          Mesher. 0 keeps the advancing front's mesh as it is.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" label="Number Of Threads"
                         command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads for a selection of several separate patches (0, the
          default: all cores): each patch is meshed on its own, at the same
          time; 1 meshes them together on one thread. One patch is meshed on
          one thread: its boundary is the kept cells' edges, which no cut may
          split.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Adaptive Remeshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SegmentTreeProbe" class="vtkSegmentTreeProbeFilter"
                 label="Segment Tree Probe">
      <Documentation
        short_help="Interpolates the point data of a source mesh onto the points of the input."
        long_help="Samples a source mesh at the input's points, locating them with a segment tree.">
        Locates every point of the Input in the cells of the Source with a
        static segment tree of segment trees over the cells' bounding boxes, and
        interpolates every point array of the Source with the containing cell's
        weights. The containing cell's cell data is sampled too. A mask array
        marks the points that were found; elsewhere floating-point arrays get the
        Null Value (NaN by default) and integer arrays 0. Runs in parallel.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The geometry to sample at, typically the new mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Source" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation>The mesh that carries the data, typically the old mesh.</Documentation>
      </InputProperty>
      <IntVectorProperty name="PassPointArrays" command="SetPassPointArrays"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the Input's own point arrays (a sampled array of the same name wins).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PassCellArrays" command="SetPassCellArrays"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the Input's own cell arrays.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PassFieldArrays" command="SetPassFieldArrays"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the Input's field arrays.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleSourceCellData" label="Sample Source Cell Data"
                         command="SetSampleSourceCellData"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also give each point the cell data of the Source cell that holds it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeTolerance" command="SetComputeTolerance"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Use a tolerance of 1e-9 of the Source's diagonal, enough for points on
          the Source's boundary; when off, Tolerance applies.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance"
                            number_of_elements="1" default_values="1e-6">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="ComputeTolerance" value="0"/>
        </Hints>
        <Documentation>How far outside a cell (absolute distance) a point may lie and still take its values.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NullValueIsNaN" label="NaN Where Not Found"
                         command="SetNullValueIsNaN" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Floating-point arrays get NaN at points in no cell of the Source; turn
          off to use Null Value instead. Integer arrays get 0.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NullValue" label="Null Value" command="SetNullValue"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="NullValueIsNaN" value="0"/>
        </Hints>
        <Documentation>Value of floating-point arrays at points in no cell, when NaN is off.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ValidPointMaskArrayName" label="Valid Point Mask Array Name"
                            command="SetValidPointMaskArrayName"
                            number_of_elements="1" default_values="vtkValidPointMask"
                            panel_visibility="advanced">
        <Documentation>Name of the array that is 1 where a cell holds the point, 0 elsewhere.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Adaptive Remeshing"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="cell_locators">
    <!-- Offered wherever ParaView lets users pick a cell locator, such as
         Resample With Dataset's Cell Locator. -->
    <Proxy class="vtkSegmentTreeCellLocator" name="SegmentTreeCellLocator" label="Segment Tree">
      <Documentation>
        The paper's static segment tree of segment trees over the cells'
        bounding boxes: its depth follows the number of cells, not their sizes,
        so strongly graded meshes cost no more than uniform ones.
      </Documentation>
      <IntVectorProperty name="UseLastCellHint" command="SetUseLastCellHint"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          For planar triangles, walk from the cell the previous query on the
          same thread found before asking the tree (probes ask in their own
          point order, so the next cell is usually close). The walk accepts only
          a triangle holding the point strictly inside, so answers do not change.
          Costs 12 bytes per cell.
        </Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="TrianglePolyReader" class="vtkTrianglePolyReader"
                 label="Triangle Poly Reader">
      <Documentation short_help="Reads Triangle .poly files."
                     long_help="Reads a planar straight-line graph in Triangle's .poly format.">
        Reads vertices, segments, boundary markers and holes of a Triangle .poly
        file into a vtkPolyData of line segments. The first vertex attribute
        becomes the MeshSize point array.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .poly file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="poly" file_description="Triangle Poly Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
