// The meshes and query points of BenchLocator: triangle grids, graded meshes
// from the project's mesher, tetrahedral cubes, and query points uniform in
// the bounding box, distributed like the mesh, or a mesh's own points.
#include "BenchLocator.h"
#include "SquareMeshes.h"

#include "vtkPoints.h"

#include <cmath>
#include <random>

namespace armbench
{
vtkSmartPointer<vtkUnstructuredGrid> gridTriangles(int n, const std::function<void(double&, double&)>& map)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      double x = static_cast<double>(i) / n;
      double y = static_cast<double>(j) / n;
      map(x, y);
      pts->SetPoint(static_cast<vtkIdType>(j) * (n + 1) + i, x, y, 0.0);
    }
  }
  grid->SetPoints(pts);
  grid->AllocateExact(2 * static_cast<vtkIdType>(n) * n, 6 * static_cast<vtkIdType>(n) * n);
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = static_cast<vtkIdType>(j) * (n + 1) + i;
      const vtkIdType t1[3] = { a, a + 1, a + n + 2 };
      const vtkIdType t2[3] = { a, a + n + 2, a + n + 1 };
      grid->InsertNextCell(VTK_TRIANGLE, 3, t1);
      grid->InsertNextCell(VTK_TRIANGLE, 3, t2);
    }
  }
  return grid;
}

vtkSmartPointer<vtkUnstructuredGrid> frontMesh(
  double h, double ratio, double gradation, double cx, double cy)
{
  // The raw front (no optimisation rounds), as the locator sees a mesher's output.
  return armtest::meshUnitSquare(h, false, ratio > 1.0 ? h / ratio : 0.0, cx, cy, gradation, 0);
}

vtkSmartPointer<vtkUnstructuredGrid> cubeTets(int n)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int k = 0; k <= n; ++k)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        pts->InsertNextPoint(static_cast<double>(i) / n, static_cast<double>(j) / n, static_cast<double>(k) / n);
      }
    }
  }
  grid->SetPoints(pts);
  auto id = [n](int i, int j, int k) { return static_cast<vtkIdType>((k * (n + 1) + j) * (n + 1) + i); };
  grid->AllocateExact(6 * static_cast<vtkIdType>(n) * n * n, 24 * static_cast<vtkIdType>(n) * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType v[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) };
        // Six tetrahedra around the diagonal v0 - v6.
        const int tets[6][4] = { { 0, 1, 2, 6 }, { 0, 2, 3, 6 }, { 0, 3, 7, 6 }, { 0, 7, 4, 6 },
          { 0, 4, 5, 6 }, { 0, 5, 1, 6 } };
        for (const auto& t : tets)
        {
          const vtkIdType ids[4] = { v[t[0]], v[t[1]], v[t[2]], v[t[3]] };
          grid->InsertNextCell(VTK_TETRA, 4, ids);
        }
      }
    }
  }
  return grid;
}

Points uniformInBox(vtkDataSet* ds, int count, unsigned seed)
{
  double b[6];
  ds->GetBounds(b);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p(count);
  for (auto& q : p)
  {
    q = { b[0] + u(rng) * (b[1] - b[0]), b[2] + u(rng) * (b[3] - b[2]), b[4] + u(rng) * (b[5] - b[4]) };
  }
  return p;
}

Points likeTheMesh(vtkDataSet* ds, int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p(count);
  vtkNew<vtkIdList> ids;
  for (auto& q : p)
  {
    const vtkIdType c = static_cast<vtkIdType>(rng() % ds->GetNumberOfCells());
    ds->GetCellPoints(c, ids);
    std::vector<double> w(ids->GetNumberOfIds());
    double sum = 0.0;
    for (auto& wi : w)
    {
      wi = -std::log(u(rng) + 1e-300);
      sum += wi;
    }
    q = { 0, 0, 0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3];
      ds->GetPoint(ids->GetId(k), x);
      for (int a = 0; a < 3; ++a)
      {
        q[a] += w[k] / sum * x[a];
      }
    }
  }
  return p;
}

Points pointsOf(vtkDataSet* ds, int count)
{
  Points p;
  const vtkIdType n = std::min<vtkIdType>(count, ds->GetNumberOfPoints());
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    ds->GetPoint(i, x);
    p.push_back({ x[0], x[1], x[2] });
  }
  return p;
}
} // namespace armbench
