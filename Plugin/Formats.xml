<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MeditReader" class="vtkMeditReader" label="Medit Mesh Reader">
      <Documentation short_help="Reads Medit .mesh files (FreeFEM, MMG) and their .sol solutions."
                     long_help="Reads a Medit .mesh file's triangles, references, edges, corners and required vertices, and the fields of its .sol.">
        Reads the triangles of a Medit .mesh file (FreeFEM's savemesh, MMG's
        input and output) into an unstructured grid. The point array Reference
        holds the vertices' references and the cell array Reference the
        triangles'. The edges' references go to the point array BoundaryMarker
        (each edge's on the vertex it starts from, going round its triangle;
        -1 elsewhere), which this module's adaptive filters keep on the
        boundary; Edges As Lines adds the edges themselves as line cells.
        Corners and RequiredVertices become the point arrays Corner and
        Required. The .sol beside the file (same name), or Solution File Name,
        gives the point arrays of SolAtVertices (Solution for a scalar,
        Vector, Metric for a symmetric tensor in MMG's order xx, xy, yy) and
        the cell arrays of SolAtTriangles; names written by the Medit writer
        are kept. 2D files, and 3D ones whose z is constant; ASCII .mesh and
        binary .meshb. A malformed file gives an error naming the line (the
        byte offset in a binary file).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .mesh or .meshb file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SolutionFileName" label="Solution File Name"
                            command="SetSolutionFileName" number_of_elements="1"
                            default_values="" animateable="0" panel_visibility="advanced">
        <FileListDomain name="files"/>
        <Documentation>
          The .sol file of the mesh's fields. Empty (the default) reads the .sol
          beside the .mesh when there is one (x.mesh, x.sol; x.meshb, x.solb);
          a bad one found there gives a warning and the mesh alone, a bad one
          named here an error.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="EdgesAsLines" label="Edges As Lines"
                         command="SetEdgesAsLines" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Adds the file's edges after the triangles as line cells with their
          Reference, so that every edge and its tag shows, interior ones too.
          Off by default: this module's filters take triangles only, and the
          boundary edges' tags are in BoundaryMarker either way.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="mesh meshb" file_description="Medit Mesh Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="MeditWriter" class="vtkMeditWriter" label="Medit Mesh Writer">
      <Documentation short_help="Writes triangles as a Medit .mesh file and the arrays as its .sol."
                     long_help="Writes a triangle mesh as a Medit .mesh file (for FreeFEM's readmesh and MMG) and its point and cell arrays as a .sol.">
        Writes the triangles (and line cells, as edges) with the Reference
        arrays as the references; without line cells, the boundary edges go
        out with the BoundaryMarker of the vertex each starts from, as the
        Medit reader reads them. Corner and Required point arrays become
        Corners and RequiredVertices. The other point arrays go to the .sol
        beside the file (SolAtVertices: 1 component a scalar, 2 a vector, 3 a
        symmetric tensor xx, xy, yy with Metric first for MMG, 4 a tensor),
        the cell arrays to SolAtTriangles, each with its name. Reals are
        written exactly. A .meshb name writes binary .meshb and .solb (the
        .solb without field names).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .mesh (or binary .meshb) file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="WriteSolution" label="Write Solution"
                         command="SetWriteSolution" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Writes the point and cell arrays to the .sol beside the .mesh (same
          name, extension .sol).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="mesh meshb" file_description="Medit Mesh Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
