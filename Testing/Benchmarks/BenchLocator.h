// The pieces of BenchLocator shared by its files: the meshes and query
// points the locators are timed on (BenchLocatorInputs.cxx), and the peers
// the segment tree is timed against: VTK's locators and the query rates
// (BenchLocatorPeers.cxx), and the straightforward search, whose class is
// here since the benchmarks build it. The benchmarks and the summary are in
// BenchLocator.cxx.
#pragma once

#include "Common/Geometry.h"

#include "vtkAbstractCellLocator.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace armbench
{
using Clock = std::chrono::steady_clock;
inline double seconds(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// --- Meshes ---------------------------------------------------------------

// An n x n grid of squares, each split in two triangles, mapped by `map`.
vtkSmartPointer<vtkUnstructuredGrid> gridTriangles(int n, const std::function<void(double&, double&)>& map);

// The project's mesher on the unit square: size h, refined toward (cx, cy)
// down to h / ratio when ratio > 1, sizes growing by `gradation`.
vtkSmartPointer<vtkUnstructuredGrid> frontMesh(
  double h, double ratio, double gradation = 1.25, double cx = 0.3, double cy = 0.3);

// n^3 cubes, each split into 6 tetrahedra.
vtkSmartPointer<vtkUnstructuredGrid> cubeTets(int n);

// --- Query points -----------------------------------------------------------

using Points = std::vector<std::array<double, 3>>;

Points uniformInBox(vtkDataSet* ds, int count, unsigned seed);
// A random point of a random cell: points distributed like the mesh.
Points likeTheMesh(vtkDataSet* ds, int count, unsigned seed);
Points pointsOf(vtkDataSet* ds, int count);

// --- Locators ----------------------------------------------------------------

vtkSmartPointer<vtkAbstractCellLocator> makeLocator(const std::string& name);
double queryRate(vtkAbstractCellLocator* locator, const Points& p, int threads, vtkIdType* found);

// The straightforward search, as a peer in every row: each cell in turn
// until one holds the point, with the tightest test there is for linear
// simplices (the exact orientation test for triangles, barycentric
// coordinates for tetrahedra, as the segment tree's own final test) on
// corners copied into one array, its "build". It answers an O(N) query, so
// it is timed on queryCount() points of each set, spread evenly over the set
// (the first ones of a probe set would all lie in the first cells it scans).
class BruteForceSearch
{
public:
  void build(vtkDataSet* ds)
  {
    this->Cells = ds->GetNumberOfCells();
    this->Tets = this->Cells > 0 && ds->GetCellType(0) == VTK_TETRA;
    const int n = this->Tets ? 4 : 3;
    const int dim = this->Tets ? 3 : 2;
    this->Corners.resize(static_cast<std::size_t>(this->Cells) * n * dim);
    this->Sign.resize(this->Cells);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < this->Cells; ++c)
    {
      ds->GetCellPoints(c, ids);
      for (int k = 0; k < n; ++k)
      {
        double x[3];
        ds->GetPoint(ids->GetId(k), x);
        for (int a = 0; a < dim; ++a)
        {
          this->Corners[(static_cast<std::size_t>(c) * n + k) * dim + a] = x[a];
        }
      }
      if (!this->Tets)
      {
        const double* t = &this->Corners[6 * static_cast<std::size_t>(c)];
        this->Sign[c] = static_cast<signed char>(
          arm::orient({ t[0], t[1] }, { t[2], t[3] }, { t[4], t[5] }));
      }
    }
  }

  std::size_t bytes() const { return this->Corners.size() * sizeof(double) + this->Sign.size(); }

  // A query costs N cell tests, so the rate is measured on at most about 2e8
  // cell tests' worth of points (200 at 1e6 cells).
  std::size_t queryCount(std::size_t available) const
  {
    const auto budget = static_cast<std::size_t>(2e8 / std::max<vtkIdType>(this->Cells, 1));
    return std::min(available, std::max<std::size_t>(budget, 100));
  }

  vtkIdType find(const double x[3]) const
  {
    return this->Tets ? this->findTet(x) : this->findTriangle(x);
  }

private:
  vtkIdType findTriangle(const double x[3]) const
  {
    const arm::Vec2 p{ x[0], x[1] };
    for (vtkIdType c = 0; c < this->Cells; ++c)
    {
      const double* t = &this->Corners[6 * static_cast<std::size_t>(c)];
      const int s = this->Sign[c];
      const arm::Vec2 a{ t[0], t[1] }, b{ t[2], t[3] }, d{ t[4], t[5] };
      if (s != 0 && arm::orient(a, b, p) * s >= 0 && arm::orient(b, d, p) * s >= 0 &&
        arm::orient(d, a, p) * s >= 0)
      {
        return c;
      }
    }
    return -1;
  }

  vtkIdType findTet(const double x[3]) const
  {
    auto det3 = [](const double* u, const double* v, const double* w) {
      return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
    };
    for (vtkIdType c = 0; c < this->Cells; ++c)
    {
      const double* t = &this->Corners[12 * static_cast<std::size_t>(c)];
      double e[3][3], q[3];
      for (int k = 0; k < 3; ++k)
      {
        for (int i = 0; i < 3; ++i)
        {
          e[k][i] = t[3 * (k + 1) + i] - t[i];
        }
        q[k] = x[k] - t[k];
      }
      const double volume = det3(e[0], e[1], e[2]);
      if (volume == 0.0)
      {
        continue;
      }
      const double l1 = det3(q, e[1], e[2]) / volume;
      const double l2 = det3(e[0], q, e[2]) / volume;
      const double l3 = det3(e[0], e[1], q) / volume;
      constexpr double slack = -1e-12;
      if (l1 >= slack && l2 >= slack && l3 >= slack && 1.0 - l1 - l2 - l3 >= slack)
      {
        return c;
      }
    }
    return -1;
  }

  vtkIdType Cells = 0;
  bool Tets = false;
  std::vector<double> Corners;
  std::vector<signed char> Sign;
};

double bruteForceRate(const BruteForceSearch& search, const Points& p, int threads, vtkIdType* found);
} // namespace armbench
