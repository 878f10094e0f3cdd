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
        boundary vertices comes from the chosen Size Array, or Target Size where
        there is none; optional size control points (Source) refine the interior.
        The output carries the point arrays MeshSize and BoundaryMarker and the
        cell arrays Quality (2r/R, 1 for equilateral) and MinAngle (degrees).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="1" optional="1"/>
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
        <Documentation>
          Optional size control points: a point set whose MeshSize point array
          gives the target size at each point, refining the interior.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SizeArray" label="Size Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0 0 0 0 MeshSize" animateable="0">
        <ArrayListDomain name="array_list" input_domain_name="input_array"
                         data_type="VTK_FLOAT VTK_DOUBLE" none_string="None (use Target Size)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array of the boundary that gives the target edge length at each
          boundary vertex. With None, Target Size applies everywhere.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TargetSize" label="Target Size" command="SetTargetSize"
                            number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Target edge length where no size array gives one. It must not exceed
          the domain's extent.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gradation" command="SetGradation"
                            number_of_elements="1" default_values="1.25">
        <DoubleRangeDomain name="range" min="1.01" max="10"/>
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
          when off, boundary edges are split to follow the size field.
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
          Rounds of local optimisation after the front closes: edge flips that
          raise the smallest angle, and node moves kept only when they raise it.
          Boundary nodes and edges never change. 0 keeps the advancing front's
          mesh as it is.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Adaptive Remeshing"/>
      </Hints>
    </SourceProxy>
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
