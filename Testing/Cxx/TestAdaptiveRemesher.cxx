// The Adaptive Remesh filter (vtkAdaptiveRemesher).
#include "ErrorCatcher.h"
#include "FilterMeshes.h"
#include "MeshChecker.h"
#include "vtkAdaptiveRemesher.h"
#include "vtkAdvancingFrontMesher.h"
#include "vtkMeshSizeFromSolution.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

using armtest::meshWith;
using armtest::polygon;
using armtest::Square;

namespace
{
const std::vector<std::array<double, 2>> LShape = { { -1, -1 }, { 0, -1 }, { 0, 0 }, { 1, 0 },
  { 1, 1 }, { -1, 1 } };

double singular(double x, double y)
{
  double theta = std::atan2(y, x);
  if (theta < 0.0)
  {
    theta += 2.0 * M_PI;
  }
  return std::pow(std::hypot(x, y), 2.0 / 3.0) * std::sin(2.0 * theta / 3.0);
}

double areaOf(vtkUnstructuredGrid* mesh)
{
  double a = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCells()->GetCellAtId(c, n, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
    }
    a += 0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
  }
  return a;
}
} // namespace

// A point count beyond one step's Maximum Refinement gives the closest mesh
// and a warning with the Maximum Refinement that reaches the count, which
// then does.
TEST(AdaptiveRemesher, UnreachableTargetGivesTheClosestMeshAndTheLimitToChange)
{
  auto mesh = meshWith(Square, 0.1, [](double x, double y) { return std::tanh(10.0 * (x + y - 1.0)); });
  auto remeshTo = [&](double refinement, std::string& warnings) {
    vtkNew<vtkAdaptiveRemesher> remesh;
    vtkNew<ErrorCatcher> messages;
    messages->watch(remesh);
    messages->watchWarnings(remesh);
    remesh->SetInputData(mesh);
    remesh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
    remesh->SetTargetNumberOfPoints(20000);
    remesh->SetMaximumRefinement(refinement);
    remesh->Update();
    warnings = messages->Messages;
    return remesh->GetOutput()->GetNumberOfPoints();
  };
  std::string warnings;
  const vtkIdType closest = remeshTo(4.0, warnings);
  EXPECT_GT(closest, 4 * mesh->GetNumberOfPoints()) << warnings;
  EXPECT_LT(closest, 15000) << warnings;
  const std::string words = "Maximum Refinement (now 4) of ";
  const std::size_t at = warnings.find(words);
  ASSERT_NE(at, std::string::npos) << warnings;
  const double advised = std::atof(warnings.c_str() + at + words.size());
  ASSERT_GT(advised, 4.0) << warnings;
  const vtkIdType reached = remeshTo(advised, warnings);
  EXPECT_NEAR(reached, 20000, 1000) << warnings;
  EXPECT_EQ(warnings.find("Maximum Refinement"), std::string::npos) << warnings;
}

// Without a solution array named, the filters take the first point array
// that is not one of the module's own (here u, after MeshSize and
// BoundaryMarker), as ParaView's Contour takes the first array.
TEST(AdaptiveRemesher, WithoutASolutionArrayTheFirstOtherPointArrayIsTaken)
{
  auto mesh = meshWith(Square, 0.1, [](double x, double y) { return std::tanh(10.0 * (x - y)); });
  ASSERT_EQ(std::string(mesh->GetPointData()->GetArrayName(0)), "MeshSize");
  auto sizes = [&](const char* name) {
    vtkNew<vtkMeshSizeFromSolution> f;
    vtkNew<ErrorCatcher> errors;
    errors->watch(f);
    f->SetInputData(mesh);
    if (name)
    {
      f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
    }
    f->Update();
    EXPECT_TRUE(errors->Messages.empty()) << errors->Messages;
    std::vector<double> h;
    if (vtkDataArray* a = vtkPointSet::SafeDownCast(f->GetOutput())->GetPointData()->GetArray("MeshSize"))
    {
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
      {
        h.push_back(a->GetTuple1(i));
      }
    }
    return h;
  };
  const std::vector<double> byName = sizes("u");
  ASSERT_EQ(byName.size(), static_cast<std::size_t>(mesh->GetNumberOfPoints()));
  EXPECT_EQ(sizes(nullptr), byName);
  EXPECT_EQ(sizes(""), byName);     // pvpython's empty choice
  EXPECT_EQ(sizes("None"), byName); // the panel's none_string
}

// One Apply: a linear solution is carried exactly, the count is met, cell
// data and markers follow, and the result is a valid mesh of the same domain.
TEST(AdaptiveRemesher, WholeDomainCarriesTheSolution)
{
  auto mesh = meshWith(LShape, 0.1, singular);
  vtkNew<vtkDoubleArray> linear;
  linear->SetName("linear");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    linear->InsertNextValue(2.0 * p[0] - 3.0 * p[1] + 1.0);
  }
  mesh->GetPointData()->AddArray(linear);
  vtkNew<vtkAdaptiveRemesher> remesh;
  vtkNew<ErrorCatcher> errors;
  errors->watch(remesh);
  remesh->SetInputData(mesh);
  remesh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  remesh->SetTargetNumberOfPoints(1600);
  remesh->SetMaximumRefinement(100.0);
  remesh->Update();
  ASSERT_EQ(errors->Messages, "");
  vtkUnstructuredGrid* out = remesh->GetOutput();
  EXPECT_NEAR(double(out->GetNumberOfPoints()), 1600.0, 160.0);
  EXPECT_NEAR(areaOf(out), 3.0, 1e-12);
  vtkDataArray* carried = out->GetPointData()->GetArray("linear");
  vtkDataArray* u = out->GetPointData()->GetArray("u");
  ASSERT_NE(carried, nullptr);
  ASSERT_NE(u, nullptr);
  double worstU = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    ASSERT_NEAR(carried->GetTuple1(i), 2.0 * p[0] - 3.0 * p[1] + 1.0, 1e-12) << "point " << i;
    worstU = std::max(worstU, std::fabs(u->GetTuple1(i) - singular(p[0], p[1])));
  }
  EXPECT_LT(worstU, 0.05); // the old mesh's interpolation error of u
  ASSERT_NE(out->GetPointData()->GetArray("MeshSize"), nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("BoundaryMarker"), nullptr);
  vtkDataArray* material = out->GetCellData()->GetArray("Material");
  ASSERT_NE(material, nullptr);
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    double b[6];
    out->GetCellBounds(c, b);
    const double cx = 0.5 * (b[0] + b[1]);
    if (std::fabs(cx - 0.5) > 0.15)
    {
      ASSERT_EQ(material->GetTuple1(c), cx < 0.5 ? 1.0 : 2.0) << "cell " << c;
    }
  }
  // The checker: valid, conforming to the L-shape's boundary.
  armtest::CheckInput check;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    check.Points.push_back({ p[0], p[1] });
  }
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCells()->GetCellAtId(c, n, ids);
    check.Triangles.push_back({ ids[0], ids[1], ids[2] });
  }
  for (std::size_t k = 0; k < LShape.size(); ++k)
  {
    const auto a = LShape[k], b = LShape[(k + 1) % LShape.size()];
    check.BoundaryEdges.push_back({ arm::Vec2{ a[0], a[1] }, arm::Vec2{ b[0], b[1] } });
    check.InputVertices.push_back({ a[0], a[1] });
  }
  check.DomainArea = 3.0;
  EXPECT_EQ(armtest::checkMesh(check), "");
}

TEST(AdaptiveRemesher, PatchesKeepUnchangedCells)
{
  auto mesh = meshWith(Square, 0.05, [](double x, double) { return std::tanh((x - 0.5) / 0.05); });
  vtkNew<vtkAdaptiveRemesher> remesh;
  remesh->SetInputData(mesh);
  remesh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  remesh->SetMode(vtkAdaptiveRemesher::PATCHES);
  remesh->SetTargetError(1e-3);
  remesh->SetRelativeError(false);
  remesh->SetMaximumSize(0.05);
  remesh->Update();
  vtkUnstructuredGrid* out = remesh->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 0);
  EXPECT_NEAR(areaOf(out), 1.0, 1e-12);
  vtkDataArray* remeshed = out->GetCellData()->GetArray("Remeshed");
  ASSERT_NE(remeshed, nullptr);
  // Every old cell away from the front is in the output, the same corners.
  std::map<std::array<double, 6>, int> outCells;
  vtkIdType kept = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCells()->GetCellAtId(c, n, ids);
    std::array<double, 6> key{};
    for (int k = 0; k < 3; ++k)
    {
      double p[3];
      out->GetPoint(ids[k], p);
      key[2 * k] = p[0];
      key[2 * k + 1] = p[1];
    }
    outCells[key] = 1;
    kept += remeshed->GetTuple1(c) == 0.0;
  }
  EXPECT_GT(kept, 0);
  vtkIdType far = 0, found = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCells()->GetCellAtId(c, n, ids);
    std::array<double, 6> key{};
    double cx = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      key[2 * k] = p[0];
      key[2 * k + 1] = p[1];
      cx += p[0] / 3.0;
    }
    if (std::fabs(cx - 0.5) > 0.35)
    {
      ++far;
      found += outCells.count(key);
    }
  }
  EXPECT_GT(far, 100);
  EXPECT_EQ(found, far);
}

// The Curves input: a disc meshed from a 16-gon and refined, its new boundary
// on the circle given as a 1,000-gon (area within the 1,000-gon's 2e-5 of pi)
// instead of on the 16-gon's chords (area 3.06).
TEST(AdaptiveRemesher, CurvesKeepTheBoundaryOnTheCircle)
{
  auto circle = [](int n) {
    std::vector<std::array<double, 2>> c;
    for (int i = 0; i < n; ++i)
    {
      c.push_back({ std::cos(2.0 * M_PI * i / n), std::sin(2.0 * M_PI * i / n) });
    }
    return c;
  };
  vtkSmartPointer<vtkUnstructuredGrid> mesh =
    meshWith(circle(16), 0.3, [](double x, double y) { return x * x + y * y; });
  vtkNew<vtkAdaptiveRemesher> remesh;
  vtkNew<ErrorCatcher> errors;
  errors->watch(remesh);
  remesh->SetInputData(mesh);
  remesh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  remesh->SetTargetNumberOfPoints(2000);
  remesh->SetMaximumRefinement(10.0);
  remesh->Update();
  ASSERT_EQ(errors->Messages, "");
  EXPECT_LT(areaOf(remesh->GetOutput()), 3.07);
  remesh->SetCurvesData(polygon(circle(1000)));
  remesh->Update();
  ASSERT_EQ(errors->Messages, "");
  EXPECT_NEAR(areaOf(remesh->GetOutput()), M_PI, 2e-3);
  // Curves without lines: an error and an empty output.
  vtkNew<vtkPolyData> empty;
  remesh->SetCurvesData(empty);
  remesh->Update();
  EXPECT_NE(errors->Messages.find("no lines"), std::string::npos) << errors->Messages;
  EXPECT_EQ(remesh->GetOutput()->GetNumberOfCells(), 0);
}

TEST(AdaptiveRemesher, BadInputGivesAnErrorAndAnEmptyOutput)
{
  auto mesh = meshWith(Square, 0.2, [](double x, double y) { return x * y; });
  vtkNew<vtkAdaptiveRemesher> remesh;
  vtkNew<ErrorCatcher> errors;
  errors->watch(remesh);
  remesh->SetInputData(mesh);
  remesh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "missing");
  remesh->Update();
  EXPECT_TRUE(errors->saw("no point array named \"missing\"")) << errors->Messages;
  EXPECT_EQ(remesh->GetOutput()->GetNumberOfPoints(), 0);
  errors->clear();
  remesh->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  remesh->SetMinimumSize(0.5);
  remesh->SetMaximumSize(0.1);
  remesh->Update();
  EXPECT_TRUE(errors->saw("minimum size")) << errors->Messages;
  EXPECT_EQ(remesh->GetOutput()->GetNumberOfCells(), 0);
}
