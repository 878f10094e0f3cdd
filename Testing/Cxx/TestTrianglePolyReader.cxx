#include "vtkAdvancingFrontMesher.h"
#include "vtkTrianglePolyReader.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace
{
std::string writeTemp(const std::string& name, const std::string& text)
{
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
} // namespace

TEST(TrianglePolyReader, ReadsTheDataFile)
{
  vtkNew<vtkTrianglePolyReader> reader;
  const std::string file = std::string(ARM_DATA_DIR) + "/square_hole.poly";
  EXPECT_EQ(reader->CanReadFile(file.c_str()), 1);
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  ASSERT_EQ(pd->GetNumberOfPoints(), 8);
  EXPECT_EQ(pd->GetNumberOfLines(), 8);
  vtkDataArray* size = pd->GetPointData()->GetArray("MeshSize");
  ASSERT_NE(size, nullptr);
  EXPECT_DOUBLE_EQ(size->GetTuple1(0), 0.05);
  EXPECT_DOUBLE_EQ(size->GetTuple1(5), 0.02);
  EXPECT_EQ(pd->GetPointData()->GetArray("BoundaryMarker")->GetTuple1(6), 2);
  EXPECT_EQ(pd->GetCellData()->GetArray("BoundaryMarker")->GetTuple1(0), 1);
  ASSERT_NE(pd->GetFieldData()->GetArray("Holes"), nullptr);
  EXPECT_EQ(pd->GetFieldData()->GetArray("Holes")->GetNumberOfTuples(), 1);

  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->Update();
  double area = 0.0;
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  ASSERT_GT(mesh->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(mesh->GetCell(c)->GetPointId(k), p[k]);
    }
    area += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  }
  EXPECT_NEAR(area, 1.0 - 0.04, 1e-12);
}

TEST(TrianglePolyReader, MalformedFilesNameTheLine)
{
  struct Bad
  {
    const char* Text;
    int Line;
  };
  const Bad cases[] = {
    { "4 2 0 0\n1 0 0\n2 1 0\n3 1 x\n4 0 1\n", 4 },       // not a number
    { "4 3 0 0\n", 1 },                                    // not 2D
    { "4 2 0 0\n1 0 0\n2 1 0\n", 3 },                      // ends early
    { "3 2 0 0\n1 0 0\n2 1 0\n3 1 1\n3 0\n1 1 2\n2 2 9\n", 7 }, // missing vertex
    { "3 2 0 0\n0 0 0\n2 1 0\n", 3 },                      // numbering jumps
    // Numbers no int holds, where the file gives a count, a flag or a marker:
    // each is checked before it is converted (unchecked, the conversion is
    // undefined behaviour).
    { "3 2 1e30 0\n0 0 0\n1 1 0\n2 0 1\n", 1 },           // attribute count
    { "3 2 0 1e30\n0 0 0\n1 1 0\n2 0 1\n", 1 },           // marker flag
    { "3 2 0 0\n1e30 0 0\n1 1 0\n2 0 1\n", 2 },           // first vertex number
    { "3 2 0 1\n0 0 0 1e30\n1 1 0 0\n2 0 1 0\n", 2 },     // vertex marker
    { "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 1e30\n", 5 },     // segment marker flag
    { "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 1\n0 0 1 1e30\n", 6 }, // segment marker
  };
  int k = 0;
  for (const Bad& bad : cases)
  {
    const std::string path = writeTemp("bad" + std::to_string(k++) + ".poly", bad.Text);
    vtkNew<vtkTrianglePolyReader> reader;
    reader->SetFileName(path.c_str());
    std::string message;
    reader->GetExecutive();
    testing::internal::CaptureStderr();
    reader->Update();
    message = testing::internal::GetCapturedStderr();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << bad.Text;
    EXPECT_NE(message.find(path + ":" + std::to_string(bad.Line) + ":"), std::string::npos)
      << "expected line " << bad.Line << " in: " << message;
  }
}
