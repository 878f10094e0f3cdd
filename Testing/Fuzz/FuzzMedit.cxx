// libFuzzer target: the Core's Medit parser on any bytes, as a .mesh and as a
// .sol. A file that parses must write and parse again to the same content
// (the round trip the VTK classes rely on), and the boundary-marker rule and
// its inverse must run on it; a file that does not parse must say why, at a
// line or byte. Binary files go through the same round trip in binary.
// Nothing may crash, hang, trip a sanitizer or allocate beyond the
// input's size (libFuzzer's -rss_limit_mb and -malloc_limit_mb catch that).
#include "Formats/MeditFormat.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace
{
namespace medit = arm::medit;

// A refusal names where: a line of an ASCII file, a byte of a binary one.
bool saysWhere(const std::string& message)
{
  return message.compare(0, 5, "line ") == 0 || message.compare(0, 5, "byte ") == 0;
}

void require(bool condition)
{
  if (!condition)
  {
    std::abort();
  }
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * 8) == 0);
}

void meshRoundTrip(std::string_view bytes)
{
  medit::Mesh m;
  const medit::ReadStatus s = medit::readMesh(bytes, m);
  if (!s.ok())
  {
    require(saysWhere(s.Message) && m.numberOfPoints() == 0);
    return;
  }
  std::size_t unkept = 0;
  const std::vector<std::int32_t> markers = medit::boundaryMarkers(m, unkept);
  require(unkept <= m.Edges.size() && markers.size() == m.numberOfPoints());
  std::vector<std::array<std::int32_t, 2>> edges;
  std::vector<std::int32_t> refs;
  medit::boundaryEdges(m.Triangles, markers, edges, refs);
  require(edges.size() == refs.size() && edges.size() <= 3 * m.Triangles.size());
  std::string error;
  const std::string text =
    medit::isBinary(bytes) ? medit::writeBinaryMesh(m, error) : medit::writeMesh(m, error);
  require(error.empty());
  medit::Mesh back;
  require(medit::readMesh(text, back).ok());
  require(sameBits(back.Points, m.Points) && back.PointRefs == m.PointRefs &&
    back.Triangles == m.Triangles && back.TriangleRefs == m.TriangleRefs &&
    back.Edges == m.Edges && back.EdgeRefs == m.EdgeRefs && back.Corners == m.Corners &&
    back.RequiredVertices == m.RequiredVertices && back.HasCorners == m.HasCorners &&
    back.HasRequiredVertices == m.HasRequiredVertices && back.Dimension == m.Dimension);
}

void solutionRoundTrip(std::string_view bytes)
{
  medit::Solution sol;
  const medit::ReadStatus s = medit::readSolution(bytes, sol);
  if (!s.ok())
  {
    require(saysWhere(s.Message) && sol.AtVertices.empty());
    return;
  }
  for (auto* fields : { &sol.AtVertices, &sol.AtEdges, &sol.AtTriangles })
  {
    medit::nameFields(*fields);
  }
  std::string error;
  const std::string text = medit::isBinary(bytes) ? medit::writeBinarySolution(sol, error)
                                                  : medit::writeSolution(sol, error);
  if (!error.empty())
  {
    // A name read from a comment ends at its line, so none holds a line break.
    std::abort();
  }
  medit::Solution back;
  require(medit::readSolution(text, back).ok());
  // A binary file names no fields: both sides get their kinds' names.
  for (auto* fields : { &back.AtVertices, &back.AtEdges, &back.AtTriangles })
  {
    medit::nameFields(*fields);
  }
  require(back.AtVertices.size() == sol.AtVertices.size() &&
    back.AtEdges.size() == sol.AtEdges.size() && back.AtTriangles.size() == sol.AtTriangles.size());
  for (std::size_t f = 0; f < sol.AtVertices.size(); ++f)
  {
    require(back.AtVertices[f].Name == sol.AtVertices[f].Name &&
      sameBits(back.AtVertices[f].Values, sol.AtVertices[f].Values));
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  meshRoundTrip(bytes);
  solutionRoundTrip(bytes);
  return 0;
}
