#include "SquareMeshes.h"
#include "vtkSegmentTreeCellLocator.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDelaunay3D.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> meshSquare(double size, bool withHole, bool graded)
{
  return armtest::meshUnitSquare(size, withHole, graded ? size / 100.0 : 0.0, 0.1, 0.1);
}

// The reference: every cell asked with VTK's own EvaluatePosition.
std::vector<vtkIdType> bruteForce(vtkDataSet* ds, const double x[3])
{
  std::vector<vtkIdType> hits;
  vtkNew<vtkGenericCell> cell;
  double closest[3], pcoords[3], dist2, weights[8];
  int subId;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    ds->GetCell(c, cell);
    double xx[3] = { x[0], x[1], x[2] };
    if (cell->EvaluatePosition(xx, closest, subId, pcoords, dist2, weights) == 1 && dist2 < 1e-20)
    {
      hits.push_back(c);
    }
  }
  return hits;
}

// Random points, every vertex, edge mid-points; checks the locator against
// brute force: a found cell must contain the point, and -1 only where no cell does.
void compareWithBruteForce(vtkDataSet* ds, int randomPoints, unsigned seed)
{
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(ds);
  locator->BuildLocator();
  double b[6];
  ds->GetBounds(b);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::vector<std::array<double, 3>> queries;
  for (int i = 0; i < randomPoints; ++i)
  {
    queries.push_back({ b[0] + u(rng) * (b[1] - b[0]), b[2] + u(rng) * (b[3] - b[2]),
      b[4] + (b[5] > b[4] ? u(rng) * (b[5] - b[4]) : 0.0) });
  }
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); i += 7)
  {
    double p[3];
    ds->GetPoint(i, p);
    queries.push_back({ p[0], p[1], p[2] });
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); c += 5)
  {
    ds->GetCellPoints(c, ids);
    double p[3], q[3];
    ds->GetPoint(ids->GetId(0), p);
    ds->GetPoint(ids->GetId(1), q);
    queries.push_back({ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) });
  }
  vtkNew<vtkGenericCell> cell;
  int subId;
  double pcoords[3], weights[8];
  int inside = 0;
  for (auto& q : queries)
  {
    const std::vector<vtkIdType> expected = bruteForce(ds, q.data());
    const vtkIdType got = locator->FindCell(q.data(), 0.0, cell, subId, pcoords, weights);
    // VTK's test may put a point exactly on a cell's edge or vertex just
    // outside it by rounding: a cell within 1e-10 of the point also holds it.
    auto onCell = [&](vtkIdType c) {
      vtkNew<vtkGenericCell> check;
      ds->GetCell(c, check);
      double closest[3], pc[3], dist2, w[8];
      int sub;
      check->EvaluatePosition(q.data(), closest, sub, pc, dist2, w);
      return dist2 < 1e-20;
    };
    if (expected.empty())
    {
      EXPECT_TRUE(got == -1 || onCell(got)) << "found " << got << " at " << q[0] << " " << q[1] << " " << q[2];
    }
    else
    {
      ++inside;
      const bool contains = std::find(expected.begin(), expected.end(), got) != expected.end() ||
        (got >= 0 && onCell(got));
      EXPECT_TRUE(contains) << "found " << got << " at " << q[0] << " " << q[1] << " " << q[2];
      double sum = 0.0;
      for (vtkIdType k = 0; k < ds->GetCell(got >= 0 ? got : 0)->GetNumberOfPoints(); ++k)
      {
        sum += weights[k];
      }
      EXPECT_NEAR(sum, 1.0, 1e-9);
      // The generic cell holds the cell found: its type and its points.
      if (got >= 0)
      {
        EXPECT_EQ(cell->GetCellType(), ds->GetCellType(got));
        vtkNew<vtkIdList> cellIds;
        ds->GetCellPoints(got, cellIds);
        ASSERT_EQ(cell->GetNumberOfPoints(), cellIds->GetNumberOfIds());
        for (vtkIdType k = 0; k < cellIds->GetNumberOfIds(); ++k)
        {
          EXPECT_EQ(cell->GetPointId(k), cellIds->GetId(k));
          double p[3];
          ds->GetPoint(cellIds->GetId(k), p);
          EXPECT_EQ(cell->GetPoints()->GetPoint(k)[2], p[2]);
        }
      }
    }
    // Deterministic: the same query gives the same cell.
    EXPECT_EQ(locator->FindCell(q.data(), 0.0, cell, subId, pcoords, weights), got);
  }
  EXPECT_GT(inside, 0);
}
} // namespace

TEST(SegmentTreeCellLocator, UniformTrianglesMatchBruteForce)
{
  auto mesh = meshSquare(0.05, false, false);
  compareWithBruteForce(mesh, 2000, 1);
}

TEST(SegmentTreeCellLocator, GradedTrianglesWithHoleMatchBruteForce)
{
  auto mesh = meshSquare(0.05, true, true);
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  EXPECT_EQ(locator->GetDimension(), 2);
  compareWithBruteForce(mesh, 2000, 2);
  // A point in the hole and one outside are in no cell.
  double hole[3] = { 0.5, 0.5, 0.0 };
  double outside[3] = { 1.5, 0.5, 0.0 };
  EXPECT_EQ(locator->FindCell(hole), -1);
  EXPECT_EQ(locator->FindCell(outside), -1);
  // Off the plane: not found without tolerance.
  double above[3] = { 0.2, 0.2, 0.1 };
  EXPECT_EQ(locator->FindCell(above), -1);
}

TEST(SegmentTreeCellLocator, ToleranceFindsPointsJustOutside)
{
  auto mesh = meshSquare(0.1, false, false);
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  int subId;
  double pcoords[3], weights[3];
  double near[3] = { 1.0 + 1e-4, 0.5, 0.0 };
  EXPECT_EQ(locator->FindCell(near, 0.0, cell, subId, pcoords, weights), -1);
  const vtkIdType c = locator->FindCell(near, 1e-6, cell, subId, pcoords, weights);
  ASSERT_GE(c, 0);
  double b[6];
  mesh->GetCellBounds(c, b);
  EXPECT_DOUBLE_EQ(b[1], 1.0); // the cell at the right edge
  double far[3] = { 1.01, 0.5, 0.0 };
  EXPECT_EQ(locator->FindCell(far, 1e-6, cell, subId, pcoords, weights), -1);
}

TEST(SegmentTreeCellLocator, TetrahedraMatchBruteForce)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 300; ++i)
  {
    const double r = u(rng);
    pts->InsertNextPoint(r * r * r, u(rng), u(rng)); // graded toward x = 0
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pts);
  vtkNew<vtkDelaunay3D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  vtkUnstructuredGrid* tets = delaunay->GetOutput();
  ASSERT_GT(tets->GetNumberOfCells(), 500);
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(tets);
  locator->BuildLocator();
  EXPECT_EQ(locator->GetDimension(), 3);
  compareWithBruteForce(tets, 500, 3);
}

namespace
{
// A structured block of n^dim quads (dim 2) or hexahedra (dim 3) as an
// unstructured grid, with coordinates mapped by x -> x^2 for grading.
vtkSmartPointer<vtkUnstructuredGrid> block(int n, int dim)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  const int nz = dim == 3 ? n + 1 : 1;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double x = static_cast<double>(i) / n;
        pts->InsertNextPoint(x * x, static_cast<double>(j) / n, dim == 3 ? static_cast<double>(k) / n : 0.0);
      }
    }
  }
  grid->SetPoints(pts);
  auto id = [n](int i, int j, int k) { return static_cast<vtkIdType>((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k < (dim == 3 ? n : 1); ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        if (dim == 2)
        {
          const vtkIdType q[4] = { id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0) };
          grid->InsertNextCell(VTK_QUAD, 4, q);
        }
        else
        {
          const vtkIdType h[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) };
          grid->InsertNextCell(VTK_HEXAHEDRON, 8, h);
        }
      }
    }
  }
  return grid;
}
} // namespace

TEST(SegmentTreeCellLocator, QuadsMatchBruteForce)
{
  compareWithBruteForce(block(30, 2), 1500, 4);
}

TEST(SegmentTreeCellLocator, HexahedraMatchBruteForce)
{
  compareWithBruteForce(block(10, 3), 800, 5);
}

TEST(SegmentTreeCellLocator, DegenerateCellsDoNotBreakIt)
{
  auto mesh = meshSquare(0.1, false, false);
  // Add zero-area triangles: three collinear points, and three equal ones.
  const vtkIdType a = mesh->GetPoints()->InsertNextPoint(0.2, 0.2, 0.0);
  const vtkIdType b = mesh->GetPoints()->InsertNextPoint(0.3, 0.3, 0.0);
  const vtkIdType c = mesh->GetPoints()->InsertNextPoint(0.4, 0.4, 0.0);
  const vtkIdType line[3] = { a, b, c };
  mesh->InsertNextCell(VTK_TRIANGLE, 3, line);
  const vtkIdType point[3] = { a, a, a };
  mesh->InsertNextCell(VTK_TRIANGLE, 3, point);
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  double x[3] = { 0.3, 0.3, 0.0 };
  const vtkIdType found = locator->FindCell(x);
  EXPECT_GE(found, 0);
  EXPECT_LT(found, mesh->GetNumberOfCells() - 2);
}

TEST(SegmentTreeCellLocator, ThreadsGiveTheSameAnswers)
{
  auto mesh = meshSquare(0.02, true, true);
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  const int n = 20000;
  std::vector<vtkIdType> serial(n), parallel(n);
  auto query = [&](int i, vtkGenericCell* cell) {
    double x[3] = { std::fmod(i * 0.61803398875, 1.0), std::fmod(i * 0.41421356237, 1.0), 0.0 };
    int subId;
    double pcoords[3], weights[3];
    return locator->FindCell(x, 0.0, cell, subId, pcoords, weights);
  };
  vtkNew<vtkGenericCell> cell;
  for (int i = 0; i < n; ++i)
  {
    serial[i] = query(i, cell);
  }
  // STDThread: Debian's VTK defaults to the Sequential backend.
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, "STDThread", false }, [&]() {
    vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      vtkNew<vtkGenericCell> local;
      for (vtkIdType i = begin; i < end; ++i)
      {
        parallel[i] = query(static_cast<int>(i), local);
      }
    });
  });
  EXPECT_EQ(serial, parallel);
}

TEST(SegmentTreeCellLocator, FindCellsWithinBounds)
{
  auto mesh = meshSquare(0.1, false, false);
  vtkNew<vtkSegmentTreeCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  double box[6] = { 0.3, 0.5, 0.3, 0.5, -1, 1 };
  vtkNew<vtkIdList> cells;
  locator->FindCellsWithinBounds(box, cells);
  int expected = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double b[6];
    mesh->GetCellBounds(c, b);
    expected += (b[0] <= 0.5 && b[1] >= 0.3 && b[2] <= 0.5 && b[3] >= 0.3) ? 1 : 0;
  }
  EXPECT_EQ(cells->GetNumberOfIds(), expected);
  EXPECT_GT(expected, 0);
  EXPECT_GT(locator->GetMemoryBytes(), 0u);
  locator->FreeSearchStructure();
  EXPECT_EQ(locator->GetDimension(), 0);
  EXPECT_EQ(locator->GetMemoryBytes(), 0u); // released, not just cleared
}

TEST(SegmentTreeCellLocator, LastCellHintDoesNotChangeAnswers)
{
  // Coherent queries (the vertices and edge mid-points of the mesh, in its own
  // order, each followed by a point near it) with the hint and without: the
  // same cells, also for points on edges and vertices where several cells
  // touch, and a generic cell that holds that cell's corners.
  auto ds = meshSquare(0.02, true, true);
  vtkNew<vtkSegmentTreeCellLocator> hinted;
  hinted->SetDataSet(ds);
  hinted->BuildLocator();
  ASSERT_TRUE(hinted->GetUseLastCellHint());
  vtkNew<vtkSegmentTreeCellLocator> plain;
  plain->UseLastCellHintOff();
  plain->SetDataSet(ds);
  plain->BuildLocator();
  EXPECT_GT(hinted->GetMemoryBytes(), plain->GetMemoryBytes()); // the neighbours
  std::vector<std::array<double, 3>> queries;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    ds->GetCellPoints(c, ids);
    double p[3], q[3];
    ds->GetPoint(ids->GetId(0), p);
    ds->GetPoint(ids->GetId(1), q);
    queries.push_back({ p[0], p[1], 0.0 });
    queries.push_back({ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.0 });
    queries.push_back({ 0.6 * p[0] + 0.3 * q[0] + 0.1 * 0.5, 0.6 * p[1] + 0.3 * q[1] + 0.1 * 0.5, 0.0 });
  }
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkGenericCell> reference;
  int subId;
  double pcoords[3], weights[8], pw[8];
  int found = 0;
  for (auto& q : queries)
  {
    const vtkIdType got = hinted->FindCell(q.data(), 0.0, cell, subId, pcoords, weights);
    const vtkIdType expected = plain->FindCell(q.data(), 0.0, reference, subId, pcoords, pw);
    ASSERT_EQ(got, expected) << "at " << q[0] << " " << q[1];
    if (got < 0)
    {
      continue;
    }
    ++found;
    ASSERT_EQ(cell->GetCellType(), VTK_TRIANGLE);
    ds->GetCellPoints(got, ids);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(cell->GetPointId(k), ids->GetId(k));
      double p[3];
      ds->GetPoint(ids->GetId(k), p);
      EXPECT_EQ(cell->GetPoints()->GetPoint(k)[0], p[0]);
      EXPECT_EQ(cell->GetPoints()->GetPoint(k)[1], p[1]);
      EXPECT_NEAR(weights[k], pw[k], 1e-15);
    }
  }
  EXPECT_GT(found, static_cast<int>(queries.size()) / 2);
}
