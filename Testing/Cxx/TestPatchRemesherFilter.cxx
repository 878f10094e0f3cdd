// The Patch Remesher filter (vtkPatchRemesher).
#include "ErrorCatcher.h"
#include "FilterMeshes.h"
#include "vtkAdvancingFrontMesher.h"
#include "vtkPatchRemesher.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using armtest::checkOutput;
using armtest::readData;

TEST(PatchRemesherFilter, RefinesTheFlaggedCellsOnly)
{
  auto boundary = readData("square.vtp");
  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputData(boundary);
  mesher->SetTargetSize(0.1);
  mesher->Update();
  vtkNew<vtkUnstructuredGrid> old;
  old->DeepCopy(mesher->GetOutput());
  // New sizes: 0.02 at the centre, 0.1 from radius 0.2; the patch: cells
  // whose centroid is within 0.42 of the centre (room for the gradation to
  // get from the interface's 0.1 down to 0.02).
  vtkNew<vtkDoubleArray> h;
  h->SetName("MeshSize");
  for (vtkIdType i = 0; i < old->GetNumberOfPoints(); ++i)
  {
    double p[3];
    old->GetPoint(i, p);
    h->InsertNextValue(std::min(0.1, 0.02 + 0.4 * std::hypot(p[0] - 0.5, p[1] - 0.5)));
  }
  old->GetPointData()->AddArray(h); // replaces the mesher's MeshSize
  vtkNew<vtkIntArray> flag;
  flag->SetName("RemeshPatch");
  vtkIdType flagged = 0;
  for (vtkIdType c = 0; c < old->GetNumberOfCells(); ++c)
  {
    double b[6];
    old->GetCellBounds(c, b);
    const bool in = std::hypot(0.5 * (b[0] + b[1]) - 0.5, 0.5 * (b[2] + b[3]) - 0.5) < 0.42;
    flag->InsertNextValue(in ? 1 : 0);
    flagged += in;
  }
  old->GetCellData()->AddArray(flag);
  // A material id by side: cells must keep theirs, new cells take their place's.
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  for (vtkIdType c = 0; c < old->GetNumberOfCells(); ++c)
  {
    double b[6];
    old->GetCellBounds(c, b);
    material->InsertNextValue(0.5 * (b[0] + b[1]) < 0.5 ? 1 : 2);
  }
  old->GetCellData()->AddArray(material);

  vtkNew<vtkPatchRemesher> remesher;
  remesher->SetInputData(old);
  remesher->Update();
  vtkUnstructuredGrid* mesh = remesher->GetOutput();
  EXPECT_EQ(checkOutput(boundary, mesh, 1.0), "");
  vtkDataArray* remeshed = mesh->GetCellData()->GetArray("Remeshed");
  ASSERT_NE(remeshed, nullptr);
  ASSERT_NE(mesh->GetPointData()->GetArray("InputPointId"), nullptr);
  vtkIdType added = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    added += remeshed->GetComponent(c, 0) != 0.0;
  }
  EXPECT_EQ(mesh->GetNumberOfCells() - added, old->GetNumberOfCells() - flagged);
  EXPECT_GT(added, flagged);
  vtkDataArray* outMaterial = mesh->GetCellData()->GetArray("Material");
  ASSERT_NE(outMaterial, nullptr);
  vtkIdType kept = 0;
  for (vtkIdType c = 0; c < old->GetNumberOfCells(); ++c)
  {
    if (flag->GetValue(c) == 0)
    {
      EXPECT_EQ(outMaterial->GetComponent(kept++, 0), material->GetValue(c));
    }
  }
  int wrongSide = 0;
  for (vtkIdType c = kept; c < mesh->GetNumberOfCells(); ++c)
  {
    double b[6];
    mesh->GetCellBounds(c, b);
    const double x = 0.5 * (b[0] + b[1]);
    // Old cells straddle x = 0.5 by up to an edge length; away from it the
    // material must match the side.
    if (std::fabs(x - 0.5) > 0.1)
    {
      wrongSide += outMaterial->GetComponent(c, 0) != (x < 0.5 ? 1 : 2);
    }
  }
  EXPECT_EQ(wrongSide, 0);
  // Quality and MinAngle are each output cell's own (2r/R = 16 A^2 / (P a b c),
  // P the perimeter), not the old cells' passed on with the cell data.
  vtkDataArray* quality = mesh->GetCellData()->GetArray("Quality");
  vtkDataArray* minAngle = mesh->GetCellData()->GetArray("MinAngle");
  ASSERT_NE(quality, nullptr);
  ASSERT_NE(minAngle, nullptr);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(mesh->GetCell(c)->GetPointId(k), p[k]);
    }
    const double a = std::hypot(p[1][0] - p[2][0], p[1][1] - p[2][1]);
    const double b = std::hypot(p[2][0] - p[0][0], p[2][1] - p[0][1]);
    const double d = std::hypot(p[0][0] - p[1][0], p[0][1] - p[1][1]);
    const double area = 0.5 *
      std::fabs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]));
    EXPECT_NEAR(quality->GetComponent(c, 0), 16.0 * area * area / ((a + b + d) * a * b * d), 1e-9)
      << "cell " << c;
    const double shortest = std::min({ a, b, d });
    const double opposite = std::asin(std::min(1.0, 2.0 * area / (std::max({ a, b, d }) *
      (a + b + d - shortest - std::max({ a, b, d }))))) * 180.0 / M_PI;
    EXPECT_NEAR(minAngle->GetComponent(c, 0), opposite, 1e-6) << "cell " << c;
  }

  // Without the flags: a clear error and an empty output.
  old->GetCellData()->RemoveArray("RemeshPatch");
  vtkNew<ErrorCatcher> errors;
  errors->watch(remesher);
  remesher->Modified();
  remesher->Update();
  EXPECT_TRUE(errors->saw("no cell array named \"RemeshPatch\"")) << errors->Messages;
  EXPECT_EQ(remesher->GetOutput()->GetNumberOfCells(), 0);
  // RemeshAll needs none: the whole square at the new sizes, boundary kept.
  remesher->RemeshAllOn();
  remesher->Update();
  EXPECT_EQ(checkOutput(boundary, remesher->GetOutput(), 1.0), "");
  EXPECT_GT(remesher->GetOutput()->GetNumberOfCells(), old->GetNumberOfCells());
}
