// Medit's mesh and solution files (.mesh and .sol, the Gamma Mesh Format of
// libMeshb, as FreeFEM's savemesh/readmesh/savesol and MMG use them) on plain
// arrays: parsing and writing without VTK, so they can be tested and fuzzed
// alone. ASCII and binary (.meshb/.solb, libMeshb's versions 1-4, either byte
// order on read).
//
// A parser never trusts a count: a section that declares more entries than
// the bytes left could hold is refused before anything is allocated, so a
// truncated or hostile file costs at most its own size in memory.
#pragma once

#include "Common/Result.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace arm
{
namespace medit
{

/// The parts of a .mesh file this module keeps. Vertex ids are 0-based here
/// (1-based in the file).
struct Mesh
{
  /// 2, or 3 for a file with z coordinates (which must be planar on read).
  int Dimension = 2;
  /// x, y, z of each vertex (z = 0 for Dimension 2).
  std::vector<double> Points;
  std::vector<std::int32_t> PointRefs;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<std::int32_t> TriangleRefs;
  std::vector<std::array<std::int32_t, 2>> Edges;
  std::vector<std::int32_t> EdgeRefs;
  /// Vertex ids in file order; the flags say whether the section was there
  /// at all (an empty section survives a round trip).
  std::vector<std::int32_t> Corners;
  std::vector<std::int32_t> RequiredVertices;
  bool HasCorners = false;
  bool HasRequiredVertices = false;

  std::size_t numberOfPoints() const { return this->Points.size() / 3; }
};

/// A solution's kind (the type codes of a .sol file).
enum class FieldType
{
  Scalar = 1,
  Vector = 2,
  /// xx, xy, yy in 2D; xx, xy, yy, xz, yz, zz in 3D (MMG's metric order).
  SymmetricTensor = 3,
  /// Row by row.
  Tensor = 4,
};

/// The values per entity of a type at a dimension: 1, d, d(d+1)/2, d*d.
int componentsOf(FieldType type, int dimension);
/// The type whose component count at the dimension is `components`, if any.
bool fieldTypeOf(int components, int dimension, FieldType& type);

/// One solution field: Components values per entity.
struct Field
{
  /// From the writer's name comment ("# field SolAtVertices 1: Metric"), or
  /// empty when the file names none.
  std::string Name;
  FieldType Type = FieldType::Scalar;
  int Components = 1;
  std::vector<double> Values;
};

/// The fields of a .sol file, by where they live.
struct Solution
{
  int Dimension = 2;
  std::vector<Field> AtVertices;
  std::vector<Field> AtEdges;
  std::vector<Field> AtTriangles;
  /// Entities per location (every field of a location has this many).
  std::size_t NumberOfVertices = 0;
  std::size_t NumberOfEdges = 0;
  std::size_t NumberOfTriangles = 0;
};

/// How reading went: Ok, or BadInput with a message that names the line (or
/// byte offset) and what was expected; warnings for content that is valid
/// but not kept (quadrilaterals, ridges, normals...).
struct ReadStatus
{
  Outcome Code = Outcome::Ok;
  std::string Message;
  WarningList Warnings;
  bool ok() const { return this->Code == Outcome::Ok; }
};

/// Parses a whole .mesh or .meshb file (binary when isBinary). On error
/// `mesh` is left empty; a binary file's messages name the byte offset.
ReadStatus readMesh(std::string_view bytes, Mesh& mesh);
/// Parses a whole .sol or .solb file. On error `solution` is left empty. A
/// binary file names no fields (their kinds' names apply).
ReadStatus readSolution(std::string_view bytes, Solution& solution);
/// The binary parsers readMesh and readSolution hand a binary file to.
ReadStatus readBinaryMesh(std::string_view bytes, Mesh& mesh);
ReadStatus readBinarySolution(std::string_view bytes, Solution& solution);
/// Whether the bytes start like a Medit file (ASCII keywords or the binary
/// magic number), for readers' CanReadFile.
bool looksLikeMedit(std::string_view head);
/// Whether the bytes start with the binary (.meshb/.solb) magic number.
bool isBinary(std::string_view bytes);

/// Gives each unnamed field its kind's name ("Solution", "Vector", "Metric",
/// "Tensor") and a repeated name a count after it ("Solution2").
void nameFields(std::vector<Field>& fields);

/// The solution file beside a mesh file: x.mesh -> x.sol, x.meshb -> x.solb,
/// any other name with ".sol" after it.
std::string solutionPathBeside(const std::string& meshPath);

/// The whole file in `bytes`; false with a message when it cannot be read.
bool readFile(const std::string& path, std::string& bytes, std::string& error);
/// Writes `bytes` to the file; false with a message when it fails.
bool writeFile(const std::string& path, std::string_view bytes, std::string& error);

/// The mesh as an ASCII .mesh file (MeshVersionFormatted 2). Reals are written
/// in the shortest form that reads back to the same double, so a write and a
/// read give every coordinate and value back bit for bit. An error (empty
/// text, message set) when an index is out of range or a value not finite.
std::string writeMesh(const Mesh& mesh, std::string& error);
/// The mesh as a binary .meshb (version 2: doubles, 32-bit integers and
/// positions; version 3, 64-bit positions, past 2 GB). Same checks.
std::string writeBinaryMesh(const Mesh& mesh, std::string& error);
/// The solution as a binary .solb (no field names: the format has no place
/// that every reader skips).
std::string writeBinarySolution(const Solution& solution, std::string& error);
/// The solution as an ASCII .sol file, each field's name in a comment line
/// that Medit readers skip. The same guarantees as writeMesh.
std::string writeSolution(const Solution& solution, std::string& error);

/// What is wrong with the mesh's indices (every one below the vertex count),
/// or empty.
std::string indexProblem(const Mesh& mesh);
/// Why a Dimension 3 mesh is not planar (z constant to 1e-9 of its extent),
/// or empty.
std::string planarProblem(const Mesh& mesh);

/// The point marker this module uses (BoundaryMarker, -1 where none): each
/// edge's reference goes to the vertex the edge starts from when it is
/// followed in the vertex order of the one triangle it bounds (counter-
/// clockwise for this module's and FreeFEM's meshes). Every boundary vertex
/// starts exactly one boundary edge, so the markers give the boundary edges
/// back (boundaryEdges). `unkept` counts the edges they cannot give back:
/// edges inside the domain or outside every triangle, a second edge at a
/// vertex where the boundary meets itself, repeated edges.
std::vector<std::int32_t> boundaryMarkers(const Mesh& mesh, std::size_t& unkept);

/// The boundary edges of the triangles (edges of exactly one triangle), each
/// in its triangle's vertex order, with the marker of the vertex it starts
/// from as its reference; an edge whose start has a negative marker is left
/// out. Without markers (empty), every boundary edge with reference 0.
void boundaryEdges(const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::int32_t>& markers, std::vector<std::array<std::int32_t, 2>>& edges,
  std::vector<std::int32_t>& refs);

} // namespace medit
} // namespace arm
