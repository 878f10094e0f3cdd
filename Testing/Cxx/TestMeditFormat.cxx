// The Medit parser and writer of the Core (Filters/Core/Formats), without VTK:
// exact round trips, the files FreeFEM and MMG write, the boundary-marker
// rule, and bad files, each refused with its line.
#include "Formats/MeditFormat.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace medit = arm::medit;

namespace
{
// A unit square of two triangles with its four boundary edges, awkward
// reals and references at the ends of their range.
medit::Mesh square()
{
  medit::Mesh m;
  m.Points = { 0.0, 0.0, 0.0, 0.1, -0.0, 0.0, 1.0 / 3.0, 1e300, 0.0, 5e-324, 2.0 / 3.0, 0.0 };
  m.PointRefs = { 1, std::numeric_limits<std::int32_t>::min(), -7,
    std::numeric_limits<std::int32_t>::max() };
  m.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  m.TriangleRefs = { 4, -5 };
  m.Edges = { { 0, 1 }, { 1, 2 }, { 2, 3 }, { 3, 0 } };
  m.EdgeRefs = { 10, 11, 12, 13 };
  m.HasCorners = true;
  m.Corners = { 3, 1 };
  m.HasRequiredVertices = true;
  return m;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

medit::Mesh reread(const medit::Mesh& m)
{
  std::string error;
  const std::string text = medit::writeMesh(m, error);
  EXPECT_EQ(error, "");
  medit::Mesh back;
  const medit::ReadStatus s = medit::readMesh(text, back);
  EXPECT_TRUE(s.ok()) << s.Message << "\n" << text;
  EXPECT_TRUE(s.Warnings.empty()) << s.Warnings.text();
  return back;
}

// The message a bad .mesh gets (empty when it reads).
std::string meshError(const std::string& text)
{
  medit::Mesh m;
  const medit::ReadStatus s = medit::readMesh(text, m);
  if (!s.ok())
  {
    EXPECT_EQ(m.numberOfPoints(), 0u) << "a refused file must leave the mesh empty";
    EXPECT_TRUE(m.Triangles.empty());
  }
  return s.Message;
}

std::string solError(const std::string& text)
{
  medit::Solution sol;
  const medit::ReadStatus s = medit::readSolution(text, sol);
  if (!s.ok())
  {
    EXPECT_TRUE(sol.AtVertices.empty());
  }
  return s.Message;
}

const std::string header = "MeshVersionFormatted 2\nDimension 2\n";
const std::string triangle = header +
  "Vertices\n3\n0 0 1\n1 0 2\n0 1 3\nTriangles\n1\n1 2 3 7\nEdges\n1\n1 2 5\nEnd\n";
} // namespace

TEST(MeditFormat, RoundTripIsExact)
{
  const medit::Mesh m = square();
  const medit::Mesh back = reread(m);
  EXPECT_EQ(back.Dimension, 2);
  EXPECT_TRUE(sameBits(back.Points, m.Points)) << "coordinates must come back bit for bit";
  EXPECT_TRUE(std::signbit(back.Points[4])) << "-0 keeps its sign";
  EXPECT_EQ(back.PointRefs, m.PointRefs);
  EXPECT_EQ(back.Triangles, m.Triangles);
  EXPECT_EQ(back.TriangleRefs, m.TriangleRefs);
  EXPECT_EQ(back.Edges, m.Edges);
  EXPECT_EQ(back.EdgeRefs, m.EdgeRefs);
  EXPECT_TRUE(back.HasCorners);
  EXPECT_EQ(back.Corners, m.Corners);
  EXPECT_TRUE(back.HasRequiredVertices) << "an empty section survives";
  EXPECT_TRUE(back.RequiredVertices.empty());
}

TEST(MeditFormat, PlanarDimensionThreeKeepsItsZ)
{
  medit::Mesh m = square();
  m.Dimension = 3;
  for (std::size_t i = 0; i < m.numberOfPoints(); ++i)
  {
    m.Points[3 * i + 2] = 0.25;
  }
  m.Points[1 * 3 + 1] = 0.5; // keep the extent finite for the planarity test
  m.Points[2 * 3 + 1] = 1.0;
  const medit::Mesh back = reread(m);
  EXPECT_EQ(back.Dimension, 3);
  EXPECT_TRUE(sameBits(back.Points, m.Points));

  const std::string bent = "MeshVersionFormatted 2\nDimension 3\nVertices\n3\n0 0 0 0\n1 0 0 0\n"
                           "0 1 0.5 0\nEnd\n";
  EXPECT_NE(meshError(bent).find("not planar: vertex 3 has z = 0.5"), std::string::npos)
    << meshError(bent);
}

TEST(MeditFormat, ReadsFreeFemSavemesh)
{
  // The sections FreeFEM 4's savemesh writes for a 2D mesh, its
  // "Dimension\n2" on two lines and quoted strings with spaces included.
  const std::string text = "MeshVersionFormatted 1\n\nDimension\n2\n\nIdentifier\n"
                           "\";2, Date: 26/12/24 05:00 40s\"\n\nGeometry\n\"sq.mesh.gmsh\"\n\n"
                           "Vertices\n4\n0 1 4\n0 0 4\n1 0 2\n1 1 3\n\nEdges\n4\n2 3 1\n3 4 2\n"
                           "4 1 3\n1 2 4\n\nTriangles\n2\n1 2 3 0\n1 3 4 0\n\n"
                           "SubDomainFromMesh\n1\n3 1 1 0\n\nSubDomainFromGeom\n1\n2 1 1 0\n\n"
                           "VertexOnGeometricVertex\n2\n 1 1\n 2 2\n\nVertexOnGeometricEdge\n"
                           "1\n3 1 0.5\n\nEdgeOnGeometricEdge\n1\n1 1\n\nEnd\n";
  medit::Mesh m;
  const medit::ReadStatus s = medit::readMesh(text, m);
  ASSERT_TRUE(s.ok()) << s.Message;
  EXPECT_TRUE(s.Warnings.empty()) << "FreeFEM's geometry links are dropped silently";
  EXPECT_EQ(m.numberOfPoints(), 4u);
  EXPECT_EQ(m.Triangles.size(), 2u);
  EXPECT_EQ(m.Edges.size(), 4u);
  EXPECT_EQ(m.PointRefs[3], 3);
  EXPECT_EQ(m.Edges[0], (std::array<std::int32_t, 2>{ 1, 2 }));
}

TEST(MeditFormat, SkipsWhatItDoesNotKeepWithAWarning)
{
  const std::string text = header +
    "# a comment\nVertices\n4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\nQuadrilaterals\n1\n1 2 3 4 9\n"
    "Ridges\n1\n1\nNormals\n1\n0 1\nNormalAtVertices\n1\n1 1\nEnd\n";
  medit::Mesh m;
  const medit::ReadStatus s = medit::readMesh(text, m);
  ASSERT_TRUE(s.ok()) << s.Message;
  EXPECT_EQ(m.numberOfPoints(), 4u);
  EXPECT_NE(s.Warnings.text().find("Quadrilaterals section is not kept (line 10)"),
    std::string::npos)
    << s.Warnings.text();
  EXPECT_NE(s.Warnings.text().find("Ridges"), std::string::npos);
  EXPECT_NE(s.Warnings.text().find("NormalAtVertices"), std::string::npos);
}

TEST(MeditFormat, KeywordsAnyCaseAndFortranReals)
{
  medit::Mesh m;
  const medit::ReadStatus s = medit::readMesh(
    "meshversionformatted 1 dimension 2 VERTICES 2 1.5D+00 +2 0 -1e-3 0.0d0 0 end", m);
  ASSERT_TRUE(s.ok()) << s.Message;
  EXPECT_EQ(m.Points, (std::vector<double>{ 1.5, 2, 0, -1e-3, 0, 0 }));
}

TEST(MeditFormat, SolutionRoundTripKeepsNamesAndValues)
{
  medit::Solution sol;
  sol.Dimension = 2;
  sol.NumberOfVertices = 2;
  sol.NumberOfTriangles = 1;
  sol.NumberOfEdges = 3;
  sol.AtVertices = { { "Metric", medit::FieldType::SymmetricTensor, 3, { 1, 0.1, 2, 3, -0.0, 4 } },
    { "u with spaces", medit::FieldType::Scalar, 1, { 1.0 / 3.0, 1e-310 } },
    { "", medit::FieldType::Vector, 2, { 1, 2, 3, 4 } },
    { "J", medit::FieldType::Tensor, 4, { 1, 2, 3, 4, 5, 6, 7, 8 } } };
  sol.AtTriangles = { { "Quality", medit::FieldType::Scalar, 1, { 0.75 } } };
  sol.AtEdges = { { "Flux", medit::FieldType::Scalar, 1, { 1, 2, 3 } } };
  std::string error;
  const std::string text = medit::writeSolution(sol, error);
  ASSERT_EQ(error, "");
  medit::Solution back;
  const medit::ReadStatus s = medit::readSolution(text, back);
  ASSERT_TRUE(s.ok()) << s.Message << "\n" << text;
  ASSERT_EQ(back.AtVertices.size(), 4u);
  for (std::size_t f = 0; f < 4; ++f)
  {
    EXPECT_EQ(back.AtVertices[f].Name, sol.AtVertices[f].Name);
    EXPECT_EQ(back.AtVertices[f].Type, sol.AtVertices[f].Type);
    EXPECT_TRUE(sameBits(back.AtVertices[f].Values, sol.AtVertices[f].Values)) << f;
  }
  ASSERT_EQ(back.AtTriangles.size(), 1u);
  EXPECT_EQ(back.AtTriangles[0].Name, "Quality");
  ASSERT_EQ(back.AtEdges.size(), 1u);
  EXPECT_EQ(back.AtEdges[0].Values, (std::vector<double>{ 1, 2, 3 }));
  medit::nameFields(back.AtVertices);
  EXPECT_EQ(back.AtVertices[2].Name, "Vector") << "an unnamed field gets its kind's name";
}

TEST(MeditFormat, ReadsFreeFemSavesol)
{
  // savesol("uv.sol", Th, u, [u, v], [m11, m12, m22]) with FreeFEM's blank lines.
  const std::string text = "MeshVersionFormatted 1\n\nDimension 2\n\nSolAtVertices\n2\n3 1 2 3 \n\n"
                           "2 2 0 1 0.5 2 \n1.33333 1.33333 0 4 0 4 \n\nEnd\n";
  medit::Solution sol;
  const medit::ReadStatus s = medit::readSolution(text, sol);
  ASSERT_TRUE(s.ok()) << s.Message;
  ASSERT_EQ(sol.AtVertices.size(), 3u);
  medit::nameFields(sol.AtVertices);
  EXPECT_EQ(sol.AtVertices[0].Name, "Solution");
  EXPECT_EQ(sol.AtVertices[1].Name, "Vector");
  EXPECT_EQ(sol.AtVertices[2].Name, "Metric");
  EXPECT_EQ(sol.AtVertices[2].Values, (std::vector<double>{ 1, 0.5, 2, 4, 0, 4 }));
  std::vector<medit::Field> twice = { { "", medit::FieldType::Scalar, 1, {} },
    { "", medit::FieldType::Scalar, 1, {} } };
  medit::nameFields(twice);
  EXPECT_EQ(twice[1].Name, "Solution2");
}

TEST(MeditFormat, BoundaryMarkersGiveTheBoundaryEdgesBack)
{
  const medit::Mesh m = square();
  std::size_t unkept = 0;
  const std::vector<std::int32_t> markers = medit::boundaryMarkers(m, unkept);
  EXPECT_EQ(unkept, 0u);
  // Each edge starts at its first vertex in the triangles' order.
  EXPECT_EQ(markers, (std::vector<std::int32_t>{ 10, 11, 12, 13 }));
  std::vector<std::array<std::int32_t, 2>> edges;
  std::vector<std::int32_t> refs;
  medit::boundaryEdges(m.Triangles, markers, edges, refs);
  EXPECT_EQ(edges, m.Edges) << "the same edges, each in its triangle's order";
  EXPECT_EQ(refs, m.EdgeRefs);

  // An edge written backwards still marks the vertex its triangle starts it
  // from; an interior edge and a repeated one cannot be carried.
  medit::Mesh other = m;
  other.Edges = { { 1, 0 }, { 0, 2 }, { 0, 1 } };
  other.EdgeRefs = { 20, 21, 22 };
  const std::vector<std::int32_t> marks = medit::boundaryMarkers(other, unkept);
  EXPECT_EQ(marks, (std::vector<std::int32_t>{ 20, -1, -1, -1 }));
  EXPECT_EQ(unkept, 2u);
  medit::boundaryEdges(other.Triangles, marks, edges, refs);
  EXPECT_EQ(edges, (std::vector<std::array<std::int32_t, 2>>{ { 0, 1 } }));

  medit::boundaryEdges(m.Triangles, {}, edges, refs);
  EXPECT_EQ(edges.size(), 4u) << "without markers every boundary edge, reference 0";
  EXPECT_EQ(refs, (std::vector<std::int32_t>{ 0, 0, 0, 0 }));
}

TEST(MeditFormat, BadFilesNameTheLineAndWhatWasExpected)
{
  const struct
  {
    std::string Text;
    const char* Expected;
  } cases[] = {
    { "", "line 1: the file is empty" },
    { "Vertices\n1\n0 0 0\n", "line 1: expected 'MeshVersionFormatted' or 'Dimension'" },
    { "MeshVersionFormatted 2\nDimension 4\n", "line 2: the dimension (2 or 3) 4 is outside [2, 3]" },
    { header + "Vertices\n3\n0 0 1\n1 0 2\n", "line 4: 3 vertices declared, but the 13 bytes left hold at most 2" },
    { header + "Vertices\n2\n0 0 1\n1 0\n", "line 6: the file ends where the reference of vertex 2" },
    { header + "Vertices\n1\n0 0 1\n1 0 2\nEnd\n", "line 6: expected a keyword, found '1'" },
    { header + "Vertices\n1\nnan 0 1\n", "line 5: x of vertex 1 is 'nan': values must be finite" },
    { header + "Vertices\n1\n0 -inf 1\n", "line 5: y of vertex 1 is '-inf'" },
    { header + "Vertices\n1\n0 1e999 1\n", "out of the range of a double" },
    { header + "Vertices\n1\n0 x 1\n", "line 5: expected y of vertex 1 (a number), found 'x'" },
    { header + "Vertices\n1\n0 0 1.5\n", "expected the reference of vertex 1 (a whole number)" },
    { header + "Vertices\n1\n0 0 2147483648\n", "2147483648 is outside" },
    { header + "Vertices\n-1\n", "the number of vertices -1 is outside" },
    { header + "Vertices\n99999999999999999999\n", "the number of vertices '99999999999999999999' is out of range" },
    { header + "Vertices\n2000000000\n0 0 1\n", "line 4: 2000000000 vertices declared, but the 7 bytes left hold at most 1" },
    { triangle.substr(0, triangle.find("Triangles")) + "Triangles\n1\n1 2 4 7\n",
      "line 10: triangle 1 refers to vertex 4, but the file has 3 vertices" },
    { triangle.substr(0, triangle.find("Triangles")) + "Triangles\n1\n0 2 3 7\n",
      "a vertex of triangle 1 0 is outside [1," },
    { header + "Edges\n1\n1 5 1\nVertices\n2\n0 0 0\n1 1 1\nEnd\n",
      "a Edges section refers to vertex 5, but the file has 2 vertices" },
    { header + "Corners\n1\n3\nVertices\n1\n0 0 0\nEnd\n", "refers to vertex 3" },
    { header + "Vertices\n1\n0 0 0\nVertices\n1\n0 0 0\n", "line 6: a second Vertices section" },
    { header + "Vertices\n1\n0 0 0\nTetrahedrons\n0\n", "line 6: unknown keyword 'Tetrahedrons'" },
    { header + "Identifier\n\"never closed\nEnd\n", "the string of Identifier" },
  };
  for (const auto& c : cases)
  {
    const std::string message = meshError(c.Text);
    EXPECT_NE(message.find(c.Expected), std::string::npos)
      << "file:\n" << c.Text << "\nmessage: " << message << "\nexpected: " << c.Expected;
  }
}

TEST(MeditFormat, BadSolutionsNameTheLine)
{
  const std::string sh = "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n";
  const struct
  {
    std::string Text;
    const char* Expected;
  } cases[] = {
    { sh + "2\n1 1\n0.5\n", "line 6: the file ends where value 1 of field 1 at entry 2" },
    { sh + "1\n1 5\n0.5\n", "line 5: the type of field 1 (1 scalar, 2 vector, 3 symmetric tensor, 4 tensor) 5 is outside" },
    { sh + "1\n0\n", "the number of fields 0 is outside [1, 1000]" },
    { sh + "1\n1 1\nnan\n", "line 6: value 1 of field 1 at entry 1 of SolAtVertices is 'nan'" },
    { sh + "2000000000\n2 3 3\n1 2 3\n", "line 4: 2000000000 solution entries declared" },
    { sh + "3\n2 3 3\n1 2 3 4 5 6\n", "line 5: 3 entries of 6 values declared in SolAtVertices, but the 13 bytes left hold at most 1" },
    { sh + "1\n1 1\n1\nSolAtVertices\n1\n1 1\n1\n", "line 7: a second SolAtVertices section" },
    { sh + "1\n1 1\n1\nVertices\n", "unknown keyword 'Vertices' (expected SolAtVertices" },
  };
  for (const auto& c : cases)
  {
    const std::string message = solError(c.Text);
    EXPECT_NE(message.find(c.Expected), std::string::npos)
      << "file:\n" << c.Text << "\nmessage: " << message << "\nexpected: " << c.Expected;
  }
}

TEST(MeditFormat, EveryTruncationReadsOrFailsCleanly)
{
  std::string error;
  const std::string text = medit::writeMesh(square(), error);
  std::size_t refused = 0;
  for (std::size_t n = 0; n < text.size(); ++n)
  {
    medit::Mesh m;
    const medit::ReadStatus s = medit::readMesh(std::string_view(text).substr(0, n), m);
    if (!s.ok())
    {
      ++refused;
      EXPECT_EQ(s.Message.compare(0, 5, "line "), 0) << s.Message;
    }
    else
    {
      // A cut at a section's end or inside a last number reads, and says
      // that End is missing.
      EXPECT_TRUE(text.substr(0, n).find("End") != std::string::npos ||
        s.Warnings.has(arm::Notice::Other))
        << n;
      EXPECT_LE(m.numberOfPoints(), 4u);
    }
  }
  EXPECT_GT(refused, text.size() * 3 / 4);
}

TEST(MeditFormat, WriterRefusesWhatItCannotWrite)
{
  medit::Mesh m = square();
  m.Points[0] = std::numeric_limits<double>::quiet_NaN();
  std::string error;
  EXPECT_EQ(medit::writeMesh(m, error), "");
  EXPECT_EQ(error, "point 0 has a coordinate that is not finite");
  m = square();
  m.Triangles[1][2] = 4;
  EXPECT_EQ(medit::writeMesh(m, error), "");
  EXPECT_EQ(error, "triangle 2 refers to point 4, but there are 4 points");
  medit::Solution sol;
  sol.NumberOfVertices = 2;
  sol.AtVertices = { { "u", medit::FieldType::Scalar, 1, { 1.0 } } };
  EXPECT_EQ(medit::writeSolution(sol, error), "");
  EXPECT_NE(error.find("has 1 values where 2 entries of 1 were expected"), std::string::npos);
  EXPECT_EQ(medit::solutionPathBeside("a/b.mesh"), "a/b.sol");
  EXPECT_EQ(medit::solutionPathBeside("b.MESHB"), "b.solb");
  EXPECT_EQ(medit::solutionPathBeside("b.txt"), "b.txt.sol");
}

TEST(MeditFormat, BinaryRoundTripIsExact)
{
  const medit::Mesh m = square();
  std::string error;
  const std::string bytes = medit::writeBinaryMesh(m, error);
  ASSERT_EQ(error, "");
  ASSERT_TRUE(medit::isBinary(bytes));
  medit::Mesh back;
  const medit::ReadStatus s = medit::readMesh(bytes, back);
  ASSERT_TRUE(s.ok()) << s.Message;
  EXPECT_TRUE(s.Warnings.empty()) << s.Warnings.text();
  EXPECT_TRUE(sameBits(back.Points, m.Points));
  EXPECT_EQ(back.PointRefs, m.PointRefs);
  EXPECT_EQ(back.Triangles, m.Triangles);
  EXPECT_EQ(back.TriangleRefs, m.TriangleRefs);
  EXPECT_EQ(back.Edges, m.Edges);
  EXPECT_EQ(back.EdgeRefs, m.EdgeRefs);
  EXPECT_EQ(back.Corners, m.Corners);
  EXPECT_TRUE(back.HasRequiredVertices);

  medit::Solution sol;
  sol.NumberOfVertices = 2;
  sol.AtVertices = { { "", medit::FieldType::SymmetricTensor, 3, { 1, 0.1, 2, 3, -0.0, 1e-310 } },
    { "", medit::FieldType::Scalar, 1, { 1.0 / 3.0, 7 } } };
  const std::string solBytes = medit::writeBinarySolution(sol, error);
  ASSERT_EQ(error, "");
  medit::Solution solBack;
  ASSERT_TRUE(medit::readSolution(solBytes, solBack).ok());
  ASSERT_EQ(solBack.AtVertices.size(), 2u);
  EXPECT_EQ(solBack.AtVertices[0].Type, medit::FieldType::SymmetricTensor);
  EXPECT_TRUE(sameBits(solBack.AtVertices[0].Values, sol.AtVertices[0].Values));
  EXPECT_TRUE(sameBits(solBack.AtVertices[1].Values, sol.AtVertices[1].Values));

  // Every cut of the binary file reads or fails with a byte offset.
  for (std::size_t n = 4; n < bytes.size(); ++n)
  {
    medit::Mesh cut;
    const medit::ReadStatus r = medit::readMesh(bytes.substr(0, n), cut);
    EXPECT_TRUE(r.ok() || r.Message.compare(0, 5, "byte ") == 0) << r.Message;
  }
}

namespace
{
// Big-endian words, for a file written on such a machine.
void be(std::string& out, const void* value, std::size_t size)
{
  const auto* b = static_cast<const char*>(value);
  for (std::size_t i = size; i-- > 0;)
  {
    out.push_back(b[i]);
  }
}
} // namespace

TEST(MeditFormat, BinaryBigEndianAndBadFiles)
{
  // Version 1 (floats), big-endian: Dimension 2, one vertex, End.
  std::string f;
  for (std::int32_t w : { 1, 1, 3, 0, 2, 4, 0, 1 })
  {
    be(f, &w, 4);
  }
  for (float x : { 0.5f, -2.0f })
  {
    be(f, &x, 4);
  }
  const std::int32_t tail[] = { 9, 54, 0 };
  for (std::int32_t w : tail)
  {
    be(f, &w, 4);
  }
  medit::Mesh m;
  medit::ReadStatus s = medit::readMesh(f, m);
  ASSERT_TRUE(s.ok()) << s.Message;
  EXPECT_EQ(m.Points, (std::vector<double>{ 0.5, -2.0, 0.0 }));
  EXPECT_EQ(m.PointRefs, (std::vector<std::int32_t>{ 9 }));

  std::string error;
  const std::string good = medit::writeBinaryMesh(square(), error);
  auto patched = [&](std::size_t at, std::int32_t v) {
    std::string b = good;
    std::memcpy(&b[at], &v, 4);
    return b;
  };
  // Layout: code, version, Dimension (kw, pos, 2), Vertices (kw at 20, pos, count at 28).
  const struct
  {
    std::string Bytes;
    const char* Expected;
  } cases[] = {
    { patched(4, 7), "byte 4: version 7 is not one of libMeshb's 1 to 4" },
    { patched(16, 5), "byte 16: the dimension 5 is not 2 or 3" },
    { patched(28, 2000000000), "byte 28: 2000000000 vertices declared, but the" },
    { patched(28, -3), "byte 28: the number of vertices -3 is outside" },
    { patched(20, 999), "byte 20: 999 is not a Medit keyword code" },
    { patched(20, 7), "a Triangles section refers to vertex 1, but the file has 0 vertices" },
  };
  for (const auto& c : cases)
  {
    s = medit::readMesh(c.Bytes, m);
    EXPECT_NE(s.Message.find(c.Expected), std::string::npos) << s.Message;
    EXPECT_EQ(m.numberOfPoints(), 0u);
  }
  // A section skipped by a next position that points back.
  std::string back = patched(20, 7);
  const std::int32_t behind = 8;
  std::memcpy(&back[24], &behind, 4);
  s = medit::readMesh(back, m);
  EXPECT_NE(s.Message.find("byte 24: the next position 8 of Quadrilaterals is outside the rest"),
    std::string::npos)
    << s.Message;
  // A NaN coordinate (the high word of vertex 1's y).
  std::string nan = good;
  const double q = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&nan[32 + 8], &q, 8);
  s = medit::readMesh(nan, m);
  EXPECT_NE(s.Message.find("byte 40: a coordinate of vertex 1 is not finite"), std::string::npos)
    << s.Message;
}
