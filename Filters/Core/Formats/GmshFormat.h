// Gmsh .msh files written without the Gmsh SDK: ASCII versions 2.2 and 4.1
// with triangles, lines, physical tags and $NodeData/$ElementData. The SDK
// writes reals with 16 significant digits, which loses the last bit of about
// half the doubles; this writer puts each real in its shortest exact form, so
// a file written and read gives the same doubles back.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{
namespace msh
{

/// A field of $NodeData (one tuple per point) or $ElementData (one tuple per
/// triangle; the lines get none).
struct Field
{
  std::string Name;
  int Components = 1;
  std::vector<double> Values;
};

/// The mesh as written: points (x, y, z), triangles and lines as point
/// indices from 0, each with its physical tag (0 for none).
struct Mesh
{
  std::vector<double> Points;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<std::int32_t> TriangleTags;
  std::vector<std::array<std::int32_t, 2>> Lines;
  std::vector<std::int32_t> LineTags;
  std::vector<Field> NodeData;
  std::vector<Field> ElementData;
};

/// The file's text in version 2.2 (version 22) or 4.1 (41); empty with
/// `error` set when the mesh cannot be written (a negative physical tag, a
/// point index out of range, a field of the wrong size or with a quote in its
/// name). Node tags are the point indices plus 1; element tags number the
/// triangles from 1 and the lines after them, so a reader that sorts by tag
/// gets the order back. Each physical tag gets an entity of its own.
std::string writeMsh(const Mesh& mesh, int version, std::string& error);

} // namespace msh
} // namespace arm
