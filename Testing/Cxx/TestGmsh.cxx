// vtkGmshReader and vtkGmshWriter: exact round trips of points, triangles,
// tags, markers and arrays in versions 2.2 and 4.1; the files the Gmsh SDK
// itself writes of a square with physical groups; errors with empty outputs
// (and nothing printed by the SDK) for bad files.
#include "vtkGmshReader.h"
#include "vtkGmshWriter.h"

#include "ErrorCatcher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace
{
std::string slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// An n x n grid of the unit square cut into counter-clockwise triangles,
// the points jittered by random doubles (every bit matters in the round
// trip), cells tagged 1 (left half) and 2, sides marked 1-4 as Gmsh's square,
// a scalar, a 3-component metric and a cell array.
vtkNew<vtkUnstructuredGrid> jitteredSquare(int n)
{
  std::mt19937 random(29);
  std::uniform_real_distribution<double> jitter(-0.2 / n, 0.2 / n), any(-1, 1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIntArray> marker;
  marker->SetName("BoundaryMarker");
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const bool inside = i > 0 && i < n && j > 0 && j < n;
      const double x = double(i) / n + (inside ? jitter(random) : 0.0);
      const double y = double(j) / n + (inside ? jitter(random) : 0.0);
      points->InsertNextPoint(x, y, 0.0);
      marker->InsertNextValue(inside ? -1 : j == 0 && i < n ? 1 : i == n && j < n ? 2 : j == n ? 3 : 4);
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  vtkNew<vtkIntArray> reference;
  reference->SetName("Reference");
  vtkNew<vtkDoubleArray> area;
  area->SetName("Weight");
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, d };
      grid->InsertNextCell(VTK_TRIANGLE, 3, t1);
      grid->InsertNextCell(VTK_TRIANGLE, 3, t2);
      for (int k = 0; k < 2; ++k)
      {
        reference->InsertNextValue(2 * i < n ? 1 : 2);
        area->InsertNextValue(any(random));
      }
    }
  }
  vtkNew<vtkDoubleArray> u, metric;
  u->SetName("u");
  metric->SetName("Metric");
  metric->SetNumberOfComponents(3);
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    u->InsertNextValue(any(random));
    metric->InsertNextTuple3(1 + any(random), any(random) / 3, 1 + any(random));
  }
  grid->GetPointData()->AddArray(marker);
  grid->GetPointData()->AddArray(u);
  grid->GetPointData()->AddArray(metric);
  grid->GetCellData()->AddArray(reference);
  grid->GetCellData()->AddArray(area);
  return grid;
}

void expectSameArray(vtkDataArray* a, vtkDataArray* b, const std::string& name)
{
  ASSERT_NE(a, nullptr) << name;
  ASSERT_NE(b, nullptr) << name;
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples()) << name;
  ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents()) << name;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      ASSERT_EQ(a->GetComponent(i, c), b->GetComponent(i, c)) << name << " at " << i;
    }
  }
}

void write(vtkDataSet* grid, const std::string& path, int version)
{
  vtkNew<vtkGmshWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(path.c_str());
  writer->SetFileVersion(version);
  ASSERT_EQ(writer->Write(), 1);
}
} // namespace

TEST(GmshFormat, WriteAndReadIsExactInBothVersions)
{
  vtkNew<vtkUnstructuredGrid> grid = jitteredSquare(12);
  for (const int version : { 22, 41 })
  {
    const std::string path = ::testing::TempDir() + "roundtrip" + std::to_string(version) + ".msh";
    write(grid, path, version);
    vtkNew<vtkGmshReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkUnstructuredGrid* out = reader->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), grid->GetNumberOfPoints());
    ASSERT_EQ(out->GetNumberOfCells(), grid->GetNumberOfCells());
    expectSameArray(out->GetPoints()->GetData(), grid->GetPoints()->GetData(), "points");
    vtkNew<vtkIdList> a, b;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      ASSERT_EQ(out->GetCellType(c), VTK_TRIANGLE);
      out->GetCellPoints(c, a);
      grid->GetCellPoints(c, b);
      for (int k = 0; k < 3; ++k)
      {
        ASSERT_EQ(a->GetId(k), b->GetId(k)) << "cell " << c;
      }
    }
    for (const char* name : { "BoundaryMarker", "u", "Metric" })
    {
      expectSameArray(out->GetPointData()->GetArray(name), grid->GetPointData()->GetArray(name), name);
    }
    for (const char* name : { "Reference", "Weight" })
    {
      expectSameArray(out->GetCellData()->GetArray(name), grid->GetCellData()->GetArray(name), name);
    }
    // Read and written again, the file is the same bytes.
    const std::string again = path + ".again.msh";
    write(out, again, version);
    EXPECT_EQ(slurp(again), slurp(path));
  }
}

TEST(GmshFormat, ReadsTheFilesOfTheGmshSdk)
{
  const std::string dir = ::testing::TempDir() + "gmsh-sdk";
  ASSERT_EQ(std::system(("mkdir -p '" + dir + "' && '" ARM_MAKE_GMSH_SQUARE "' '" + dir + "'").c_str()), 0);
  for (const char* name : { "sdk22.msh", "sdk41.msh", "sdk41b.msh" })
  {
    SCOPED_TRACE(name);
    vtkNew<vtkGmshReader> reader;
    vtkNew<ErrorCatcher> errors;
    errors->watch(reader);
    errors->watchWarnings(reader);
    reader->SetFileName((dir + "/" + name).c_str());
    reader->Update();
    EXPECT_EQ(errors->Messages, "");
    vtkUnstructuredGrid* out = reader->GetOutput();
    ASSERT_GT(out->GetNumberOfCells(), 20);
    vtkDataArray* reference = out->GetCellData()->GetArray("Reference");
    ASSERT_NE(reference, nullptr);
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      ASSERT_EQ(reference->GetComponent(c, 0), 7.0);
    }
    // Each side's physical group on the vertices its edges start from,
    // counter-clockwise; -1 inside.
    vtkDataArray* marker = out->GetPointData()->GetArray("BoundaryMarker");
    ASSERT_NE(marker, nullptr);
    int boundary = 0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      double x[3];
      out->GetPoint(p, x);
      const int expected = x[1] == 0 && x[0] < 1 ? 1
        : x[0] == 1 && x[1] < 1                  ? 2
        : x[1] == 1 && x[0] > 0                  ? 3
        : x[0] == 0 && x[1] > 0                  ? 4
                                                 : -1;
      boundary += expected > 0;
      ASSERT_EQ(marker->GetComponent(p, 0), expected) << "at " << x[0] << " " << x[1];
    }
    EXPECT_GE(boundary, 20);
    if (std::string(name) == "sdk41.msh")
    {
      vtkDataArray* u = out->GetPointData()->GetArray("u");
      ASSERT_NE(u, nullptr);
      EXPECT_EQ(out->GetPointData()->GetScalars(), u);
      for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
      {
        double x[3];
        out->GetPoint(p, x);
        ASSERT_NEAR(u->GetComponent(p, 0), x[0] + 2 * x[1], 1e-14);
      }
    }
  }
}

TEST(GmshFormat, BadFilesGiveAnErrorAndAnEmptyOutput)
{
  vtkNew<vtkUnstructuredGrid> grid = jitteredSquare(3);
  const std::string good = ::testing::TempDir() + "good41.msh";
  write(grid, good, 41);
  const std::string text = slurp(good);
  const std::string good22 = ::testing::TempDir() + "good22.msh";
  write(grid, good22, 22);
  const std::string text22 = slurp(good22);
  struct Bad
  {
    std::string Name, Text, Words;
  };
  std::vector<Bad> bad = {
    { "empty.msh", "", "not $MeshFormat" },
    { "notmsh.msh", "MeshVersionFormatted 2\n", "not $MeshFormat" },
    { "version.msh", "$MeshFormat\n9.9 0 8\n$EndMeshFormat\n", "" },
    { "nodeindex.msh",
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
      "$Elements\n1\n1 2 2 0 1 1 2 9\n$EndElements\n",
      "" },
    { "garbage.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\nx y z\n", "" },
  };
  // Every tenth cut of both versions: an error or (when the cut leaves whole
  // sections) a smaller mesh, never a crash.
  for (std::size_t cut = 40; cut < text.size(); cut += text.size() / 10)
  {
    bad.push_back({ "cut41_" + std::to_string(cut) + ".msh", text.substr(0, cut), "" });
  }
  for (std::size_t cut = 40; cut < text22.size(); cut += text22.size() / 10)
  {
    bad.push_back({ "cut22_" + std::to_string(cut) + ".msh", text22.substr(0, cut), "" });
  }
  int errorsSeen = 0;
  for (const Bad& b : bad)
  {
    SCOPED_TRACE(b.Name);
    const std::string path = writeTemp(b.Name, b.Text);
    vtkNew<vtkGmshReader> reader;
    vtkNew<ErrorCatcher> errors;
    errors->watch(reader);
    reader->SetFileName(path.c_str());
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    reader->Update();
    const std::string printed =
      ::testing::internal::GetCapturedStdout() + ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed, "") << "the SDK printed";
    if (!errors->Messages.empty())
    {
      ++errorsSeen;
      EXPECT_NE(errors->Messages.find(path), std::string::npos) << errors->Messages;
      EXPECT_TRUE(errors->saw(b.Words)) << errors->Messages;
      EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
      EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
    }
    else
    {
      EXPECT_TRUE(b.Name.rfind("cut", 0) == 0) << "no error for " << b.Name;
      EXPECT_LE(reader->GetOutput()->GetNumberOfCells(), grid->GetNumberOfCells());
    }
  }
  EXPECT_GE(errorsSeen, 10);

  vtkNew<vtkGmshReader> missing;
  vtkNew<ErrorCatcher> errors;
  errors->watch(missing);
  missing->SetFileName((::testing::TempDir() + "no-such-file.msh").c_str());
  missing->Update();
  EXPECT_TRUE(errors->saw("cannot be opened")) << errors->Messages;
  EXPECT_EQ(missing->GetOutput()->GetNumberOfPoints(), 0);

  // The good file still reads after all that: the SDK's state was cleared.
  vtkNew<vtkGmshReader> reader;
  reader->SetFileName(good.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), grid->GetNumberOfCells());
}

TEST(GmshFormat, WriterRefusesWhatGmshCannotHold)
{
  vtkNew<vtkUnstructuredGrid> grid = jitteredSquare(2);
  const std::string path = ::testing::TempDir() + "refused.msh";
  std::remove(path.c_str());
  vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("Reference"))->SetValue(3, -2);
  vtkNew<vtkGmshWriter> writer;
  vtkNew<ErrorCatcher> errors;
  errors->watch(writer);
  writer->SetInputData(grid);
  writer->SetFileName(path.c_str());
  writer->Write();
  EXPECT_TRUE(errors->saw("physical tags are whole numbers from 0")) << errors->Messages;
  EXPECT_FALSE(std::ifstream(path).good());

  vtkNew<vtkUnstructuredGrid> quads;
  quads->SetPoints(grid->GetPoints());
  const vtkIdType quad[4] = { 0, 1, 4, 3 };
  quads->InsertNextCell(VTK_QUAD, 4, quad);
  errors->clear();
  writer->SetInputData(quads);
  writer->Write();
  EXPECT_TRUE(errors->saw("triangles and lines only")) << errors->Messages;
  EXPECT_FALSE(std::ifstream(path).good());
}
