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
    <SourceProxy name="GmshReader" class="vtkGmshReader" label="Gmsh Mesh Reader">
      <Documentation short_help="Reads Gmsh .msh files (versions 2.2 and 4.1) with their physical groups and data."
                     long_help="Reads a Gmsh .msh file's triangles, physical groups, boundary lines and $NodeData/$ElementData through the Gmsh SDK.">
        Reads the 3-node triangles of a Gmsh .msh file (versions 2.2 and 4.1,
        ASCII or binary) into an unstructured grid. The cell array Reference
        holds each triangle's physical group (0 for none). The physical groups
        of the line elements go to the point array BoundaryMarker (each line's
        on the vertex it starts from, going round its triangle; -1
        elsewhere), which this module's adaptive filters keep on the boundary.
        Each $NodeData view becomes a point array and each $ElementData view a
        cell array, under the view's name (first time step). Other elements
        are skipped with a warning. A file Gmsh cannot read gives an error
        with Gmsh's message and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .msh file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="msh" file_description="Gmsh Mesh Files"/>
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
    <WriterProxy name="GmshWriter" class="vtkGmshWriter" label="Gmsh Mesh Writer">
      <Documentation short_help="Writes triangles as a Gmsh .msh file (2.2 or 4.1) with physical groups and data."
                     long_help="Writes a triangle mesh as an ASCII Gmsh .msh file with Reference as physical groups, boundary lines and the arrays as $NodeData/$ElementData.">
        Writes the triangles (and line cells) with the cell array Reference as
        their physical groups; without line cells, the boundary edges go out
        as lines with the BoundaryMarker of the vertex each starts from as
        their physical group, as the Gmsh reader reads them. The other point
        arrays become $NodeData and the other cell arrays $ElementData, each
        under its name. ASCII, version 4.1 or 2.2; reals are written exactly.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="0">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .msh file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileVersion" label="File Version"
                         command="SetFileVersion" number_of_elements="1" default_values="41">
        <EnumerationDomain name="enum">
          <Entry value="41" text="4.1"/>
          <Entry value="22" text="2.2"/>
        </EnumerationDomain>
        <Documentation>
          The .msh format version: 4.1 (Gmsh 4's default) or 2.2 (for older
          solvers and converters).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <Property name="Input" show="0"/>
        <Property name="FileName" show="0"/>
        <WriterFactory extensions="msh" file_description="Gmsh Mesh Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
