// vtkMeditReader and vtkMeditWriter: what a FreeFEM-style file becomes in
// VTK, exact round trips of points, tags and arrays, and errors with empty
// outputs for bad files.
#include "vtkMeditReader.h"
#include "vtkMeditWriter.h"

#include "ErrorCatcher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

namespace
{
std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A square of two counter-clockwise triangles, its four sides tagged 1-4
// as FreeFEM tags a square's borders, and corner 1 listed.
const char* const squareMesh = "MeshVersionFormatted 1\nDimension 2\nVertices\n4\n"
                               "0 0 4\n1 0 1\n1 1 2\n0 1 3\n"
                               "Edges\n4\n1 2 1\n2 3 2\n3 4 3\n4 1 4\n"
                               "Triangles\n2\n1 2 3 7\n1 3 4 8\nCorners\n1\n1\nEnd\n";
// savesol's layout: a scalar and a symmetric tensor per vertex.
const char* const squareSol = "MeshVersionFormatted 1\nDimension 2\nSolAtVertices\n4\n2 1 3\n"
                              "0 1 0 1\n1 2 0.5 2\n3 3 0 3\n2 4 -0.5 4\nEnd\n";

vtkUnstructuredGrid* read(vtkMeditReader* reader, const std::string& path)
{
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

std::vector<double> values(vtkDataArray* a)
{
  std::vector<double> v;
  for (vtkIdType i = 0; a && i < a->GetNumberOfValues(); ++i)
  {
    v.push_back(a->GetComponent(i / a->GetNumberOfComponents(), i % a->GetNumberOfComponents()));
  }
  return v;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Every point, cell and array of `b` equals `a`'s, bit for bit.
void expectSameGrid(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    EXPECT_EQ(std::memcmp(p, q, sizeof(p)), 0) << "point " << i;
  }
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(a->GetCellType(c), b->GetCellType(c));
    vtkNew<vtkIdList> x, y;
    a->GetCellPoints(c, x);
    b->GetCellPoints(c, y);
    ASSERT_EQ(x->GetNumberOfIds(), y->GetNumberOfIds());
    for (vtkIdType k = 0; k < x->GetNumberOfIds(); ++k)
    {
      EXPECT_EQ(x->GetId(k), y->GetId(k)) << "cell " << c;
    }
  }
  using Pair = std::pair<vtkFieldData*, vtkFieldData*>;
  for (const Pair& data :
    { Pair(a->GetPointData(), b->GetPointData()), Pair(a->GetCellData(), b->GetCellData()) })
  {
    EXPECT_EQ(data.first->GetNumberOfArrays(), data.second->GetNumberOfArrays());
    for (int i = 0; i < data.first->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* x = data.first->GetArray(i);
      vtkDataArray* y = data.second->GetArray(x->GetName());
      ASSERT_NE(y, nullptr) << x->GetName() << " did not survive";
      EXPECT_EQ(x->GetNumberOfComponents(), y->GetNumberOfComponents()) << x->GetName();
      EXPECT_TRUE(sameBits(values(x), values(y))) << x->GetName();
    }
  }
}
} // namespace

TEST(MeditReader, ReadsTrianglesTagsMarkersAndTheSolutionBeside)
{
  const std::string path = writeTemp("medit_square.mesh", squareMesh);
  writeTemp("medit_square.sol", squareSol);
  vtkNew<vtkMeditReader> reader;
  EXPECT_EQ(reader->CanReadFile(path.c_str()), 1);
  vtkUnstructuredGrid* g = read(reader, path);
  ASSERT_EQ(g->GetNumberOfPoints(), 4);
  ASSERT_EQ(g->GetNumberOfCells(), 2) << "triangles only by default";
  EXPECT_EQ(g->GetCellType(1), VTK_TRIANGLE);
  vtkPointData* pd = g->GetPointData();
  EXPECT_EQ(values(pd->GetArray("Reference")), (std::vector<double>{ 4, 1, 2, 3 }));
  // Each side's tag on the vertex it starts from, counter-clockwise.
  EXPECT_EQ(values(pd->GetArray("BoundaryMarker")), (std::vector<double>{ 1, 2, 3, 4 }));
  EXPECT_EQ(values(pd->GetArray("Corner")), (std::vector<double>{ 1, 0, 0, 0 }));
  EXPECT_EQ(pd->GetArray("Required"), nullptr) << "no RequiredVertices section, no array";
  EXPECT_EQ(values(pd->GetArray("Solution")), (std::vector<double>{ 0, 1, 3, 2 }));
  ASSERT_NE(pd->GetArray("Metric"), nullptr);
  EXPECT_EQ(pd->GetArray("Metric")->GetNumberOfComponents(), 3);
  EXPECT_EQ(pd->GetArray("Metric")->GetComponent(1, 1), 0.5) << "xx, xy, yy";
  EXPECT_EQ(values(g->GetCellData()->GetArray("Reference")), (std::vector<double>{ 7, 8 }));
}

TEST(MeditReader, EdgesAsLinesKeepsEveryEdgeAndItsTag)
{
  // An interior edge (1-3) that BoundaryMarker cannot carry.
  std::string text = squareMesh;
  text.replace(text.find("Edges\n4\n"), 8, "Edges\n5\n1 3 9\n");
  const std::string path = writeTemp("medit_interior.mesh", text);
  vtkNew<vtkMeditReader> reader;
  vtkNew<ErrorCatcher> warnings;
  warnings->watchWarnings(reader);
  vtkUnstructuredGrid* g = read(reader, path);
  EXPECT_EQ(g->GetNumberOfCells(), 2);
  EXPECT_TRUE(warnings->saw("1 of the file's 5 edges are not on the boundary")) << warnings->Messages;

  reader->EdgesAsLinesOn();
  reader->Modified();
  g = read(reader, path);
  ASSERT_EQ(g->GetNumberOfCells(), 7);
  EXPECT_EQ(g->GetCellType(2), VTK_LINE);
  EXPECT_EQ(values(g->GetCellData()->GetArray("Reference")),
    (std::vector<double>{ 7, 8, 9, 1, 2, 3, 4 }));

  // Written and read again with lines: the same edges in the same order.
  const std::string out = ::testing::TempDir() + "medit_interior_out.mesh";
  vtkNew<vtkMeditWriter> writer;
  writer->SetInputData(g);
  writer->SetFileName(out.c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkMeditReader> again;
  again->EdgesAsLinesOn();
  expectSameGrid(g, read(again, out));
}

TEST(MeditReader, WriteAndReadIsExact)
{
  // A grid as the module's filters leave it: awkward coordinates, markers,
  // a Metric, a scalar, a 2D vector and cell arrays.
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const double xy[][2] = { { 0, 0 }, { 0.1, 1e-310 }, { 1.0 / 3.0, 0.7 }, { -0.0, 2.0 / 3.0 },
    { 1e300, 1e-300 } };
  for (const auto& p : xy)
  {
    pts->InsertNextPoint(p[0], p[1], 0.0);
  }
  g->SetPoints(pts);
  const vtkIdType tris[][3] = { { 0, 1, 2 }, { 0, 2, 3 }, { 1, 4, 2 } };
  for (const auto& t : tris)
  {
    g->InsertNextCell(VTK_TRIANGLE, 3, t);
  }
  auto pointArray = [&](const char* name, int nc, std::vector<double> v) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(nc);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()) / nc);
    std::copy(v.begin(), v.end(), a->GetPointer(0));
    return a;
  };
  vtkNew<vtkIntArray> marker;
  marker->SetName("BoundaryMarker");
  for (int m : { 1, 2, -1, 3, 5 })
  {
    marker->InsertNextValue(m);
  }
  g->GetPointData()->AddArray(marker);
  g->GetPointData()->AddArray(pointArray("u", 1, { 0.1, 0.2, 1.0 / 7.0, -1e-200, 4 }));
  g->GetPointData()->AddArray(pointArray("velocity", 2, { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10 }));
  g->GetPointData()->AddArray(
    pointArray("Metric", 3, { 1, 0, 1, 2, 0.5, 2, 3, -0.25, 3, 4, 0, 4, 5, 1e-9, 5 }));
  vtkNew<vtkDoubleArray> quality;
  quality->SetName("Quality");
  for (double q : { 0.9, 1.0 / 3.0, 0.25 })
  {
    quality->InsertNextValue(q);
  }
  g->GetCellData()->AddArray(quality);

  const std::string path = ::testing::TempDir() + "medit_exact.mesh";
  vtkNew<vtkMeditWriter> writer;
  writer->SetInputData(g);
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  const std::string sol = slurp(::testing::TempDir() + "medit_exact.sol");
  EXPECT_LT(sol.find("# field SolAtVertices 1: Metric"), sol.find("SolAtVertices\n"))
    << "the Metric goes first, where MMG looks for it:\n" << sol;

  vtkNew<vtkMeditReader> reader;
  vtkUnstructuredGrid* back = read(reader, path);
  // The reader adds Reference arrays (from the markers, the cells' 0).
  ASSERT_NE(back->GetPointData()->GetArray("Reference"), nullptr);
  EXPECT_EQ(values(back->GetPointData()->GetArray("Reference")),
    (std::vector<double>{ 1, 2, 0, 3, 5 }));
  back->GetPointData()->RemoveArray("Reference");
  back->GetCellData()->RemoveArray("Reference");
  expectSameGrid(g, back);

  // Binary: the same, but a .solb names no fields, so they come back by kind.
  const std::string binary = ::testing::TempDir() + "medit_exact.meshb";
  writer->SetFileName(binary.c_str());
  ASSERT_EQ(writer->Write(), 1);
  vtkNew<vtkMeditReader> binaryReader;
  vtkUnstructuredGrid* b = read(binaryReader, binary);
  b->GetPointData()->RemoveArray("Reference");
  b->GetCellData()->RemoveArray("Reference");
  for (auto rename : { std::make_pair("Solution", "u"), std::make_pair("Vector", "velocity") })
  {
    ASSERT_NE(b->GetPointData()->GetArray(rename.first), nullptr) << rename.first;
    b->GetPointData()->GetArray(rename.first)->SetName(rename.second);
  }
  ASSERT_NE(b->GetCellData()->GetArray("Solution"), nullptr);
  b->GetCellData()->GetArray("Solution")->SetName("Quality");
  expectSameGrid(g, b);
}

TEST(MeditReader, ReadAndWriteGivesTheFileBack)
{
  const std::string path = writeTemp("medit_square2.mesh", squareMesh);
  writeTemp("medit_square2.sol", squareSol);
  vtkNew<vtkMeditReader> reader;
  vtkUnstructuredGrid* g = read(reader, path);
  const std::string out = ::testing::TempDir() + "medit_square2_out.mesh";
  vtkNew<vtkMeditWriter> writer;
  writer->SetInputData(g);
  writer->SetFileName(out.c_str());
  ASSERT_EQ(writer->Write(), 1);
  const std::string text = slurp(out);
  for (const char* part : { "Edges\n4\n1 2 1\n2 3 2\n3 4 3\n4 1 4\n", "Corners\n1\n1\n",
         "Triangles\n2\n1 2 3 7\n1 3 4 8\n", "0 0 4\n1 0 1\n1 1 2\n0 1 3\n" })
  {
    EXPECT_NE(text.find(part), std::string::npos) << part << " missing from\n" << text;
  }
  vtkNew<vtkMeditReader> again;
  expectSameGrid(g, read(again, out));
}

TEST(MeditReader, BadFilesGiveAnErrorWithTheLineAndAnEmptyOutput)
{
  std::string text = squareMesh;
  text.replace(text.find("1 3 4 8"), 7, "1 3 5 8");
  const std::string path = writeTemp("medit_bad.mesh", text);
  vtkNew<vtkMeditReader> reader;
  vtkNew<ErrorCatcher> errors;
  errors->watch(reader);
  vtkUnstructuredGrid* g = read(reader, path);
  EXPECT_EQ(g->GetNumberOfPoints(), 0);
  EXPECT_EQ(g->GetNumberOfCells(), 0);
  EXPECT_TRUE(errors->saw("medit_bad.mesh: line 18: triangle 2 refers to vertex 5, but the "
                          "file has 4 vertices"))
    << errors->Messages;

  errors->clear();
  reader->SetFileName((::testing::TempDir() + "no_such.mesh").c_str());
  reader->Update();
  EXPECT_TRUE(errors->saw("cannot open")) << errors->Messages;
}

TEST(MeditReader, ABadSolutionAskedForIsAnErrorOneBesideAWarning)
{
  const std::string path = writeTemp("medit_solcount.mesh", squareMesh);
  // Three vertices' values for a mesh of four.
  const std::string badSol =
    writeTemp("medit_solcount.sol", "MeshVersionFormatted 1\nDimension 2\nSolAtVertices\n3\n1 1\n"
                                    "1\n2\n3\nEnd\n");
  vtkNew<vtkMeditReader> reader;
  vtkNew<ErrorCatcher> messages;
  messages->watch(reader);
  messages->watchWarnings(reader);
  vtkUnstructuredGrid* g = read(reader, path);
  EXPECT_EQ(g->GetNumberOfCells(), 2) << "the mesh is read without the .sol found beside it";
  EXPECT_EQ(g->GetPointData()->GetArray("Solution"), nullptr);
  EXPECT_TRUE(messages->saw("(found beside the mesh) is not read: its counts (3 vertices"))
    << messages->Messages;

  messages->clear();
  reader->SetSolutionFileName(badSol.c_str());
  g = read(reader, path);
  EXPECT_EQ(g->GetNumberOfCells(), 0) << "a .sol asked for must be right";
  EXPECT_TRUE(messages->saw("do not match the mesh's (4, 2, 4)")) << messages->Messages;
}

TEST(MeditReader, WriterRefusesOtherCellsAndEmptiesAStaleSolution)
{
  const std::string path = writeTemp("medit_stale.mesh", squareMesh);
  const std::string solPath = writeTemp("medit_stale.sol", squareSol);
  vtkNew<vtkUnstructuredGrid> g;
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 4; ++i)
  {
    pts->InsertNextPoint(i % 2, i / 2, 0);
  }
  g->SetPoints(pts);
  const vtkIdType quad[] = { 0, 1, 3, 2 };
  g->InsertNextCell(VTK_QUAD, 4, quad);
  vtkNew<vtkMeditWriter> writer;
  vtkNew<ErrorCatcher> errors;
  errors->watch(writer);
  writer->SetInputData(g);
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(errors->saw("Cell 0 is of VTK type 9: the Medit writer writes triangles and lines"))
    << errors->Messages;
  EXPECT_EQ(slurp(path), squareMesh) << "nothing is written on an error";

  vtkNew<vtkUnstructuredGrid> plain;
  plain->SetPoints(pts);
  const vtkIdType tri[] = { 0, 1, 3 };
  plain->InsertNextCell(VTK_TRIANGLE, 3, tri);
  writer->SetInputData(plain);
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(slurp(solPath).find("SolAtVertices"), std::string::npos)
    << "the old .sol beside is emptied";
  EXPECT_NE(slurp(path).find("Edges\n3\n1 2 0\n2 4 0\n4 1 0\n"), std::string::npos)
    << "without markers, every boundary edge with reference 0:\n" << slurp(path);
}
