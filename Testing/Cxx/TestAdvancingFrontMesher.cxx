#include "AddressSpaceCap.h"
#include "ErrorCatcher.h"
#include "FilterMeshes.h"
#include "MeshChecker.h"
#include "vtkAdvancingFrontMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

using armtest::checkOutput;
using armtest::MeshArrays;
using armtest::meshArrays;
using armtest::readData;

namespace
{
struct DataCase
{
  const char* File;
  double TargetSize;
  double Area; // < 0: the largest loop's area minus the others' (holes in one outer loop)
};

// Shoelace areas of the polyline cells: the largest minus the rest.
double holesInOuterArea(vtkPolyData* boundary)
{
  std::vector<double> areas;
  vtkCellArray* lines = boundary->GetLines();
  vtkIdType npts;
  const vtkIdType* ids;
  for (lines->InitTraversal(); lines->GetNextCell(npts, ids);)
  {
    double sum = 0.0;
    for (vtkIdType i = 0; i + 1 < npts; ++i)
    {
      double a[3], b[3];
      boundary->GetPoint(ids[i], a);
      boundary->GetPoint(ids[i + 1], b);
      sum += a[0] * b[1] - a[1] * b[0];
    }
    areas.push_back(std::fabs(0.5 * sum));
  }
  std::sort(areas.begin(), areas.end());
  double area = areas.back();
  for (std::size_t i = 0; i + 1 < areas.size(); ++i)
  {
    area -= areas[i];
  }
  return area;
}

void PrintTo(const DataCase& c, std::ostream* os)
{
  *os << c.File;
}

class DataFiles : public ::testing::TestWithParam<DataCase>
{
};
} // namespace

// The three quality bars on every Data shape, with the default post-pass and
// with the front alone (OptimizationPasses 0).
TEST_P(DataFiles, MeshesValidlyWithGoodQuality)
{
  const DataCase c = GetParam();
  auto boundary = readData(c.File);
  ASSERT_GT(boundary->GetNumberOfPoints(), 0) << c.File;
  for (const int passes : { -1, 0 })
  {
    const std::string what = std::string(c.File) + (passes == 0 ? ", front alone" : "");
    vtkNew<vtkAdvancingFrontMesher> mesher;
    mesher->SetInputData(boundary);
    mesher->SetTargetSize(c.TargetSize);
    if (passes >= 0)
    {
      mesher->SetOptimizationPasses(passes);
    }
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    ASSERT_GT(mesh->GetNumberOfCells(), 0) << what;
    EXPECT_EQ(checkOutput(boundary, mesh, c.Area >= 0.0 ? c.Area : holesInOuterArea(boundary)), "")
      << what;
    vtkDataArray* quality = mesh->GetCellData()->GetArray("Quality");
    ASSERT_NE(quality, nullptr);
    ASSERT_NE(mesh->GetCellData()->GetArray("MinAngle"), nullptr);
    vtkDataArray* sizes = mesh->GetPointData()->GetArray("MeshSize");
    ASSERT_NE(sizes, nullptr);
    ASSERT_NE(mesh->GetPointData()->GetArray("BoundaryMarker"), nullptr);
    double mean = 0.0;
    for (vtkIdType i = 0; i < quality->GetNumberOfTuples(); ++i)
    {
      mean += quality->GetTuple1(i);
    }
    mean /= quality->GetNumberOfTuples();
    std::vector<double> pointSizes;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      pointSizes.push_back(sizes->GetTuple1(i));
    }
    const MeshArrays arrays = meshArrays(mesh);
    const double inBand =
      armtest::edgeSizeStats(arrays.Points, pointSizes, arrays.Triangles).FractionInBand;
    const double minAngle = mesh->GetCellData()->GetArray("MinAngle")->GetRange()[0];
    std::printf("  %s: %lld triangles, min angle %.2f, mean quality %.4f, edges in band %.4f\n",
      what.c_str(), static_cast<long long>(mesh->GetNumberOfCells()), minAngle, mean, inBand);
    EXPECT_GE(mean, 0.9) << what;
    // Every corner of the Data shapes is 60 degrees or wider: the bar is 30 everywhere.
    EXPECT_GE(minAngle, 30.0) << what;
    EXPECT_GE(inBand, 0.95) << what;
  }
}

// Areas from the geometry written by Data/make_data.py.
INSTANTIATE_TEST_SUITE_P(AdvancingFrontMesher, DataFiles,
  ::testing::Values(DataCase{ "square.vtp", 0.05, 1.0 },
    DataCase{ "lshape.vtp", 0.04, 1.0 - 0.36 },
    DataCase{ "contraction.vtp", 0.5, 20.0 * 1.0 + 10.0 * 3.0 },
    DataCase{ "letter.vtp", 0.03, 0.5359 - 0.0934 }, DataCase{ "comb.vtp", 0.05, 0.5 - 4 * 0.04 * 0.4 },
    DataCase{ "circle.vtp", 0.05, -1.0 }, DataCase{ "square_holes.vtp", 0.03, -1.0 },
    DataCase{ "naca0012.vtp", 0.4, -1.0 }),
  [](const ::testing::TestParamInfo<DataCase>& info) {
    std::string name = info.param.File;
    return name.substr(0, name.find('.'));
  });

TEST(AdvancingFrontMesher, EmptyInputGivesErrorAndEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkAdvancingFrontMesher> mesher;
  vtkNew<ErrorCatcher> errors;
  errors->watch(mesher);
  mesher->SetInputData(empty);
  mesher->Update();
  EXPECT_TRUE(errors->saw("no points")) << errors->Messages;
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfPoints(), 0);
}

namespace
{
// A boundary of polyline cells over the given points, with a "MeshSize" point
// array when `sizes` is not empty.
vtkSmartPointer<vtkPolyData> polylines(const std::vector<std::array<double, 3>>& coordinates,
  const std::vector<std::vector<vtkIdType>>& cells, const std::vector<double>& sizes = {})
{
  vtkNew<vtkPoints> points;
  for (const auto& p : coordinates)
  {
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> lines;
  for (const auto& line : cells)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(line.size()), line.data());
  }
  auto boundary = vtkSmartPointer<vtkPolyData>::New();
  boundary->SetPoints(points);
  boundary->SetLines(lines);
  if (!sizes.empty())
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName("MeshSize");
    for (const double h : sizes)
    {
      array->InsertNextValue(h);
    }
    boundary->GetPointData()->AddArray(array);
  }
  return boundary;
}

// Each kind of bad input, through the filter: a vtkErrorMacro that says
// what is wrong, and an empty output.
struct BadBoundary
{
  const char* Name;
  std::vector<std::array<double, 3>> Points;
  std::vector<std::vector<vtkIdType>> Lines;
  std::vector<double> Sizes; // a "MeshSize" point array when not empty
  double TargetSize;
  const char* Words; // in the error
};

void PrintTo(const BadBoundary& c, std::ostream* os)
{
  *os << c.Name;
}

class BadBoundaries : public ::testing::TestWithParam<BadBoundary>
{
};

const double NaN = std::numeric_limits<double>::quiet_NaN();
const std::vector<std::array<double, 3>> SquarePoints{ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 },
  { 0, 1, 0 } };
} // namespace

TEST_P(BadBoundaries, GiveAnErrorAndAnEmptyOutput)
{
  const BadBoundary& c = GetParam();
  vtkNew<vtkAdvancingFrontMesher> mesher;
  vtkNew<ErrorCatcher> errors;
  errors->watch(mesher);
  mesher->SetInputData(polylines(c.Points, c.Lines, c.Sizes));
  mesher->SetTargetSize(c.TargetSize);
  mesher->Update();
  EXPECT_TRUE(errors->saw(c.Words)) << errors->Messages;
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfPoints(), 0);
}

INSTANTIATE_TEST_SUITE_P(AdvancingFrontMesher, BadBoundaries,
  ::testing::Values(
    BadBoundary{ "OpenOuterLoop", SquarePoints, { { 0, 1, 2, 3 } }, {}, 0.1, "no closed loop" },
    BadBoundary{ "SelfIntersectingLoop", { { 0, 0, 0 }, { 1, 1, 0 }, { 1, 0, 0 }, { 0, 1, 0 } },
      { { 0, 1, 2, 3, 0 } }, {}, 0.1, "cross or overlap" },
    BadBoundary{ "CrossingLoops",
      { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0.5, 0.5, 0 }, { 1.5, 0.5, 0 },
        { 1.5, 1.5, 0 }, { 0.5, 1.5, 0 } },
      { { 0, 1, 2, 3, 0 }, { 4, 5, 6, 7, 4 } }, {}, 0.1, "cross or overlap" },
    BadBoundary{ "CoincidentVertices",
      { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, 0, 0 } }, { { 0, 4, 1, 2, 3, 0 } },
      {}, 0.1, "coincide" },
    BadBoundary{ "NaNCoordinate", { { 0, 0, 0 }, { 1, 0, 0 }, { 1, NaN, 0 }, { 0, 1, 0 } },
      { { 0, 1, 2, 3, 0 } }, {}, 0.1, "non-finite" },
    BadBoundary{ "InfiniteCoordinate",
      { { 0, 0, 0 }, { 1, 0, 0 }, { std::numeric_limits<double>::infinity(), 1, 0 }, { 0, 1, 0 } },
      { { 0, 1, 2, 3, 0 } }, {}, 0.1, "non-finite" },
    BadBoundary{ "PointOffThePlane", { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.5 }, { 0, 1, 0 } },
      { { 0, 1, 2, 3, 0 } }, {}, 0.1, "off the plane" },
    BadBoundary{ "ZeroSize", SquarePoints, { { 0, 1, 2, 3, 0 } }, { 0.1, 0.0, 0.1, 0.1 }, 0.1,
      "sizes must be positive" },
    BadBoundary{ "NegativeSize", SquarePoints, { { 0, 1, 2, 3, 0 } }, { 0.1, 0.1, -0.1, 0.1 }, 0.1,
      "sizes must be positive" },
    BadBoundary{ "NaNSize", SquarePoints, { { 0, 1, 2, 3, 0 } }, { 0.1, 0.1, 0.1, NaN }, 0.1,
      "sizes must be positive" },
    BadBoundary{ "TargetSizeLargerThanTheDomain", SquarePoints, { { 0, 1, 2, 3, 0 } }, {}, 5.0,
      "larger than the domain" }),
  [](const ::testing::TestParamInfo<BadBoundary>& info) { return std::string(info.param.Name); });

// A polyline that names one point twice in a row has a zero-length edge of a
// single point: it is left out with a warning, and the mesh is the square's.
// (Two distinct points at one place are an error: see CoincidentVertices.)
TEST(AdvancingFrontMesher, PointRepeatedInARowIsLeftOutWithAWarning)
{
  auto mesh = [](vtkPolyData* boundary, ErrorCatcher* messages) {
    vtkNew<vtkAdvancingFrontMesher> mesher;
    messages->watchWarnings(mesher);
    messages->watch(mesher);
    mesher->SetInputData(boundary);
    mesher->SetTargetSize(0.1);
    mesher->Update();
    return vtkSmartPointer<vtkUnstructuredGrid>(mesher->GetOutput());
  };
  const auto plainBoundary = polylines(SquarePoints, { { 0, 1, 2, 3, 0 } });
  vtkNew<ErrorCatcher> plain;
  vtkNew<ErrorCatcher> repeated;
  const auto reference = mesh(plainBoundary, plain);
  const auto result = mesh(polylines(SquarePoints, { { 0, 1, 1, 2, 3, 3, 0 } }), repeated);
  EXPECT_EQ(plain->Messages, "");
  EXPECT_TRUE(repeated->saw("Cell 0 repeats point 1 in a row (2 zero-length edges"))
    << repeated->Messages;
  ASSERT_GT(reference->GetNumberOfCells(), 0);
  EXPECT_EQ(result->GetNumberOfCells(), reference->GetNumberOfCells());
  EXPECT_EQ(result->GetNumberOfPoints(), reference->GetNumberOfPoints());
  EXPECT_EQ(checkOutput(plainBoundary, result, 1.0), "");
}

// A 12-gon of kept vertices (edges 0.52) meshed at 0.05: the mesh next to the
// edges is as coarse as they are, and the filter says so in a warning, with a
// mesh that keeps exactly the 12 vertices on the boundary.
TEST(AdvancingFrontMesher, KeptEdgesLongerThanTheSizeWarn)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ids;
  for (int i = 0; i < 12; ++i)
  {
    const double a = 2.0 * M_PI * i / 12;
    ids.push_back(pts->InsertNextPoint(std::cos(a), std::sin(a), 0.0));
  }
  ids.push_back(0);
  lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  vtkNew<vtkAdvancingFrontMesher> mesher;
  vtkNew<ErrorCatcher> messages;
  messages->watch(mesher);
  messages->watchWarnings(mesher);
  mesher->SetInputData(pd);
  mesher->SetTargetSize(0.05);
  mesher->KeepBoundaryVerticesOn();
  mesher->Update();
  EXPECT_TRUE(messages->saw("12 kept input edges are longer than")) << messages->Messages;
  vtkUnstructuredGrid* out = mesher->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 0);
  vtkDataArray* marker = out->GetPointData()->GetArray("BoundaryMarker");
  ASSERT_NE(marker, nullptr);
  int onBoundary = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    onBoundary += marker->GetTuple1(i) >= 0 ? 1 : 0;
  }
  EXPECT_EQ(onBoundary, 12);
}

TEST(AdvancingFrontMesher, SizeArrayAndControlPointsRefine)
{
  auto boundary = readData("square.vtp");
  vtkNew<vtkAdvancingFrontMesher> uniform;
  uniform->SetInputData(boundary);
  uniform->SetTargetSize(0.1);
  uniform->Update();

  vtkNew<vtkPoints> cp;
  cp->InsertNextPoint(0.5, 0.5, 0);
  vtkNew<vtkDoubleArray> cs;
  cs->SetName("MeshSize");
  cs->InsertNextValue(0.01);
  vtkNew<vtkPolyData> controls;
  controls->SetPoints(cp);
  controls->GetPointData()->AddArray(cs);
  vtkNew<vtkAdvancingFrontMesher> refined;
  refined->SetInputData(0, boundary);
  refined->SetInputData(1, controls);
  refined->SetTargetSize(0.1);
  refined->Update();
  vtkUnstructuredGrid* mesh = refined->GetOutput();
  EXPECT_EQ(checkOutput(boundary, mesh, 1.0), "");
  // A size of 0.01 at the centre growing by 0.25 per unit length fills a disc
  // of radius 0.36 with about 300 triangles more than the uniform 0.1 mesh.
  EXPECT_GT(mesh->GetNumberOfCells(), uniform->GetOutput()->GetNumberOfCells() + 100);
  // The smallest triangle sits at the control point.
  double best = 1e300;
  arm::Vec2 at{ 0, 0 };
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double bounds[6];
    mesh->GetCellBounds(c, bounds);
    const double diag = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
    if (diag < best)
    {
      best = diag;
      at = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]) };
    }
  }
  EXPECT_LT(arm::dist(at, { 0.5, 0.5 }), 0.05);

  // The control points' size array is found by its name; a wrong name is an
  // error that names it, with an empty output.
  const vtkIdType refinedCells = mesh->GetNumberOfCells();
  cs->SetName("h");
  vtkNew<ErrorCatcher> errors;
  errors->watch(refined);
  refined->Modified();
  refined->Update();
  EXPECT_TRUE(errors->saw("no point array named \"MeshSize\"")) << errors->Messages;
  EXPECT_EQ(refined->GetOutput()->GetNumberOfCells(), 0);
  refined->SetControlSizeArrayName("h");
  refined->Update();
  EXPECT_EQ(refined->GetOutput()->GetNumberOfCells(), refinedCells);
}

#ifdef __linux__
// Running out of memory in RequestData ends in an error and an empty output,
// not in an uncaught std::bad_alloc. The sizes fall to 1e-4 at one corner
// of a unit square, so the largest size (0.5) promises a small mesh while
// the graded one needs about 5e6 triangles; the address space is capped at
// 300 MB above what the process holds.
TEST(AdvancingFrontMesher, RunningOutOfMemoryGivesAnErrorAndAnEmptyOutput)
{
  vtkNew<vtkPolyData> square;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> loop;
  vtkNew<vtkDoubleArray> sizes;
  sizes->SetName("MeshSize");
  const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  loop->InsertNextCell(5);
  for (int i = 0; i < 4; ++i)
  {
    loop->InsertCellPoint(points->InsertNextPoint(corners[i][0], corners[i][1], 0.0));
    sizes->InsertNextValue(i == 0 ? 1e-4 : 0.5);
  }
  loop->InsertCellPoint(0);
  square->SetPoints(points);
  square->SetLines(loop);
  square->GetPointData()->AddArray(sizes);

  vtkNew<vtkAdvancingFrontMesher> mesher;
  vtkNew<ErrorCatcher> errors;
  errors->watch(mesher);
  mesher->SetInputData(square);
  mesher->SetGradation(1.001);
  mesher->SetNumberOfThreads(1);

  {
    const armtest::AddressSpaceCap cap(300u << 20);
    ASSERT_TRUE(cap.ok());
    mesher->Update();
  }

  EXPECT_TRUE(errors->saw("memory ran out")) << errors->Messages;
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfPoints(), 0);
}
#endif
