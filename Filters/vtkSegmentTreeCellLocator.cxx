#include "vtkSegmentTreeCellLocator.h"

#include "Core/Geometry.h"
#include "Core/SegmentTree.h"

#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkSegmentTreeCellLocator);

struct vtkSegmentTreeCellLocator::Internals
{
  int Dim = 0; // 0: nothing built; 2: planar; 3: volumetric
  arm::SegmentTree<2> Tree2;
  arm::SegmentTree<3> Tree3;
  // Planar data made only of triangles is tested without vtkCell: the corner
  // ids and the points' x, y are cached.
  bool Triangles = false;
  std::vector<signed char> Orientation; // of each triangle: +1, -1, 0 (degenerate)
  // Triangle across each edge k (corner k to k + 1), -1 on the boundary; built
  // on request for walks from a hint.
  std::vector<std::int32_t> Neighbors;
  // Likewise for data made only of tetrahedra: corners and x, y, z.
  bool Tetrahedra = false;
  std::vector<std::int32_t> Corners;
  std::vector<double> XY; // 2 (triangles) or 3 (tetrahedra) coordinates per point
  double PlaneZ = 0.0;

  void clear()
  {
    this->Dim = 0;
    this->Tree2.clear();
    this->Tree3.clear();
    this->Triangles = false;
    this->Tetrahedra = false;
    this->Orientation = {};
    this->Neighbors = {};
    this->Corners = {};
    this->XY = {};
  }
};

vtkSegmentTreeCellLocator::vtkSegmentTreeCellLocator()
  : Impl(new Internals)
{
}

vtkSegmentTreeCellLocator::~vtkSegmentTreeCellLocator() = default;

void vtkSegmentTreeCellLocator::FreeSearchStructure()
{
  this->Impl->clear();
}

int vtkSegmentTreeCellLocator::GetDimension() const
{
  return this->Impl->Dim;
}

size_t vtkSegmentTreeCellLocator::GetMemoryBytes() const
{
  return this->Impl->Tree2.memoryBytes() + this->Impl->Tree3.memoryBytes() +
    this->Impl->Orientation.capacity() + this->Impl->Neighbors.capacity() * sizeof(std::int32_t) +
    this->Impl->Corners.capacity() * sizeof(std::int32_t) +
    this->Impl->XY.capacity() * sizeof(double);
}

void vtkSegmentTreeCellLocator::BuildLocator()
{
  if (this->Impl->Dim != 0 && this->DataSet && this->StructureTime > this->GetMTime() &&
    this->StructureTime > this->DataSet->GetMTime())
  {
    return;
  }
  this->BuildLocatorInternal();
}

void vtkSegmentTreeCellLocator::ForceBuildLocator()
{
  this->BuildLocatorInternal();
}

void vtkSegmentTreeCellLocator::BuildLocatorInternal()
{
  Internals& in = *this->Impl;
  in.clear();
  vtkDataSet* ds = this->DataSet;
  if (!ds)
  {
    vtkErrorMacro("No data set to build the locator on: call SetDataSet first.");
    return;
  }
  const vtkIdType nCells = ds->GetNumberOfCells();
  if (nCells == 0)
  {
    this->StructureTime.Modified();
    return;
  }
  if (nCells >= std::numeric_limits<std::int32_t>::max())
  {
    vtkErrorMacro("The data set has " << nCells << " cells; this locator indexes fewer than 2^31.");
    return;
  }
  double bounds[6];
  ds->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const bool planar = bounds[5] - bounds[4] <= 1e-12 * diagonal;
  in.Dim = planar ? 2 : 3;
  in.PlaneZ = 0.5 * (bounds[4] + bounds[5]);
  // Boxes grow by a hair so that points on a cell's boundary are strictly
  // inside its box whatever the rounding of the box to floats.
  const double pad = 1e-12 * diagonal;

  // The triangle fast path: every cell a VTK_TRIANGLE of planar data.
  bool triangles = planar;
  for (vtkIdType c = 0; c < nCells && triangles; ++c)
  {
    triangles = ds->GetCellType(c) == VTK_TRIANGLE;
  }
  const int dim = in.Dim;
  std::vector<double> boxes(2 * static_cast<size_t>(dim) * nCells);
  if (triangles)
  {
    in.Triangles = true;
    const vtkIdType nPoints = ds->GetNumberOfPoints();
    in.XY.resize(2 * static_cast<size_t>(nPoints));
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      double p[3];
      ds->GetPoint(i, p);
      in.XY[2 * i] = p[0];
      in.XY[2 * i + 1] = p[1];
    }
    in.Corners.resize(3 * static_cast<size_t>(nCells));
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      ds->GetCellPoints(c, ids);
      double* b = &boxes[4 * c];
      b[0] = b[2] = std::numeric_limits<double>::infinity();
      b[1] = b[3] = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k)
      {
        const auto id = static_cast<std::int32_t>(ids->GetId(k));
        in.Corners[3 * c + k] = id;
        b[0] = std::min(b[0], in.XY[2 * id]);
        b[1] = std::max(b[1], in.XY[2 * id]);
        b[2] = std::min(b[2], in.XY[2 * id + 1]);
        b[3] = std::max(b[3], in.XY[2 * id + 1]);
      }
    }
    in.Orientation.resize(static_cast<size_t>(nCells));
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      auto at = [&](int k) {
        const std::int32_t id = in.Corners[3 * c + k];
        return arm::Vec2{ in.XY[2 * id], in.XY[2 * id + 1] };
      };
      in.Orientation[c] = static_cast<signed char>(arm::orient(at(0), at(1), at(2)));
    }
  }
  bool tetrahedra = !planar;
  for (vtkIdType c = 0; c < nCells && tetrahedra; ++c)
  {
    tetrahedra = ds->GetCellType(c) == VTK_TETRA;
  }
  if (tetrahedra)
  {
    in.Tetrahedra = true;
    const vtkIdType nPoints = ds->GetNumberOfPoints();
    in.XY.resize(3 * static_cast<size_t>(nPoints));
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      ds->GetPoint(i, &in.XY[3 * i]);
    }
    in.Corners.resize(4 * static_cast<size_t>(nCells));
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      ds->GetCellPoints(c, ids);
      double* b = &boxes[6 * c];
      for (int a = 0; a < 3; ++a)
      {
        b[2 * a] = std::numeric_limits<double>::infinity();
        b[2 * a + 1] = -std::numeric_limits<double>::infinity();
      }
      for (int k = 0; k < 4; ++k)
      {
        const auto id = static_cast<std::int32_t>(ids->GetId(k));
        in.Corners[4 * c + k] = id;
        for (int a = 0; a < 3; ++a)
        {
          b[2 * a] = std::min(b[2 * a], in.XY[3 * id + a]);
          b[2 * a + 1] = std::max(b[2 * a + 1], in.XY[3 * id + a]);
        }
      }
    }
  }
  else if (!triangles)
  {
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      double b[6];
      ds->GetCellBounds(c, b);
      for (int k = 0; k < 2 * dim; ++k)
      {
        boxes[2 * dim * c + k] = b[k];
      }
    }
  }
  if (dim == 2)
  {
    in.Tree2.build(boxes.data(), static_cast<std::int32_t>(nCells), pad);
  }
  else
  {
    in.Tree3.build(boxes.data(), static_cast<std::int32_t>(nCells), pad);
  }
  this->StructureTime.Modified();
}

vtkIdType vtkSegmentTreeCellLocator::FindCell(
  double x[3], double tol2, vtkGenericCell* cell, double pcoords[3], double* weights)
{
  int subId = 0;
  return this->FindCell(x, tol2, cell, subId, pcoords, weights);
}

vtkIdType vtkSegmentTreeCellLocator::FindCell(double x[3], double tol2, vtkGenericCell* cell,
  int& subId, double pcoords[3], double* weights)
{
  return this->Locate(x, tol2, cell, subId, pcoords, weights, true, -1);
}

void vtkSegmentTreeCellLocator::BuildWalkingHints()
{
  Internals& in = *this->Impl;
  if (!in.Triangles || !in.Neighbors.empty())
  {
    return;
  }
  const auto nCells = static_cast<std::int32_t>(in.Corners.size() / 3);
  const auto nPoints = static_cast<std::int32_t>(in.XY.size() / 2);
  // Node -> incident triangles, then for each edge the other triangle on it.
  std::vector<std::int32_t> start(static_cast<size_t>(nPoints) + 1, 0);
  for (std::int32_t id : in.Corners)
  {
    ++start[id + 1];
  }
  for (std::int32_t v = 0; v < nPoints; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::int32_t> incident(in.Corners.size());
  for (std::int32_t c = 0; c < nCells; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      incident[fill[in.Corners[3 * c + k]]++] = c;
    }
  }
  in.Neighbors.assign(in.Corners.size(), -1);
  for (std::int32_t c = 0; c < nCells; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = in.Corners[3 * c + k];
      const std::int32_t b = in.Corners[3 * c + (k + 1) % 3];
      for (std::int32_t j = start[a]; j < start[a + 1]; ++j)
      {
        const std::int32_t u = incident[j];
        if (u != c &&
          (in.Corners[3 * u] == b || in.Corners[3 * u + 1] == b || in.Corners[3 * u + 2] == b))
        {
          in.Neighbors[3 * c + k] = u;
          break;
        }
      }
    }
  }
}

vtkIdType vtkSegmentTreeCellLocator::FindCellPoints(const double x[3], double tol2,
  vtkGenericCell* cell, double* weights, vtkIdList* pointIds, vtkIdType hint)
{
  int subId = 0;
  double pcoords[3];
  const vtkIdType c = this->Locate(x, tol2, cell, subId, pcoords, weights, false, hint);
  if (c < 0)
  {
    pointIds->Reset();
  }
  else if (this->Impl->Triangles || this->Impl->Tetrahedra)
  {
    const int n = this->Impl->Triangles ? 3 : 4;
    pointIds->SetNumberOfIds(n);
    for (int k = 0; k < n; ++k)
    {
      pointIds->SetId(k, this->Impl->Corners[static_cast<size_t>(n) * c + k]);
    }
  }
  else
  {
    pointIds->DeepCopy(cell->PointIds);
  }
  return c;
}

vtkIdType vtkSegmentTreeCellLocator::Locate(const double x[3], double tol2, vtkGenericCell* cell,
  int& subId, double pcoords[3], double* weights, bool fillCell, vtkIdType hint)
{
  Internals& in = *this->Impl;
  if (in.Dim == 0)
  {
    return -1;
  }
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
  {
    return -1;
  }
  const double tol = tol2 > 0.0 ? std::sqrt(tol2) : 0.0;
  const double lo[3] = { x[0] - tol, x[1] - tol, x[2] - tol };
  const double hi[3] = { x[0] + tol, x[1] + tol, x[2] + tol };
  vtkIdType found = -1;
  vtkIdType nearest = -1;
  double nearestDist2 = std::numeric_limits<double>::infinity();

  if (in.Triangles)
  {
    const double dz = x[2] - in.PlaneZ;
    if (dz * dz > tol2)
    {
      return -1;
    }
    const arm::Vec2 p{ x[0], x[1] };
    auto corner = [&in](std::int32_t c, int k) {
      const std::int32_t id = in.Corners[3 * c + k];
      return arm::Vec2{ in.XY[2 * id], in.XY[2 * id + 1] };
    };
    // strict: only a point strictly inside counts (for the hint, so that a
    // point on a shared edge gets the tree's answer, whatever came before).
    bool strict = false;
    auto test = [&](std::int32_t c) {
      if (found >= 0)
      {
        return;
      }
      const int s = in.Orientation[c];
      if (s == 0)
      {
        return; // a degenerate triangle holds no area; its neighbours do
      }
      const arm::Vec2 a = corner(c, 0);
      const arm::Vec2 b = corner(c, 1);
      const arm::Vec2 d = corner(c, 2);
      const int least = strict ? 1 : 0;
      if (arm::orient(a, b, p) * s >= least && arm::orient(b, d, p) * s >= least &&
        arm::orient(d, a, p) * s >= least)
      {
        found = c;
        return;
      }
      if (tol2 > 0.0 && !strict)
      {
        const double e = std::min({ arm::distToSegment(p, a, b), arm::distToSegment(p, b, d),
          arm::distToSegment(p, d, a) });
        if (e * e + dz * dz <= tol2 && e * e < nearestDist2)
        {
          nearestDist2 = e * e;
          nearest = c;
        }
      }
    };
    if (hint >= 0 && hint < static_cast<vtkIdType>(in.Corners.size() / 3))
    {
      // Walk from the hint toward p, across the edge that p lies beyond, for a
      // few steps; a triangle that holds p strictly inside is the only one that
      // holds it, so the answer is the tree's whatever the path.
      std::int32_t c = static_cast<std::int32_t>(hint);
      strict = true;
      const int steps = in.Neighbors.empty() ? 1 : 12;
      for (int step = 0; step < steps && c >= 0 && found < 0; ++step)
      {
        test(c);
        if (found >= 0 || in.Neighbors.empty() || in.Orientation[c] == 0)
        {
          break;
        }
        int beyond = -1;
        for (int k = 0; k < 3 && beyond < 0; ++k)
        {
          if (arm::orient(corner(c, k), corner(c, (k + 1) % 3), p) * in.Orientation[c] < 0)
          {
            beyond = k;
          }
        }
        c = beyond < 0 ? -1 : in.Neighbors[3 * static_cast<size_t>(c) + beyond];
      }
      strict = false;
    }
    if (found < 0)
    {
      in.Tree2.queryBox(lo, hi, test);
    }
    const vtkIdType c = found >= 0 ? found : nearest;
    if (c >= 0)
    {
      // Barycentric weights (extrapolated for a point just outside, as VTK does).
      const arm::Vec2 a = corner(static_cast<std::int32_t>(c), 0);
      const arm::Vec2 b = corner(static_cast<std::int32_t>(c), 1);
      const arm::Vec2 d = corner(static_cast<std::int32_t>(c), 2);
      const double area = arm::cross(b - a, d - a);
      const double r = arm::cross(p - a, d - a) / area;
      const double t = arm::cross(b - a, p - a) / area;
      pcoords[0] = r;
      pcoords[1] = t;
      pcoords[2] = 0.0;
      weights[0] = 1.0 - r - t;
      weights[1] = r;
      weights[2] = t;
      subId = 0;
      if (cell && fillCell)
      {
        this->DataSet->GetCell(c, cell);
      }
    }
    return c;
  }

  if (in.Tetrahedra)
  {
    // Barycentric coordinates from cached corners; a point on a face or edge
    // (within rounding) is inside. Cells are tried in the tree's order, so the
    // answer is deterministic.
    auto corner = [&in](std::int32_t c, int k) { return &in.XY[3 * static_cast<size_t>(in.Corners[4 * c + k])]; };
    auto det3 = [](const double* u, const double* v, const double* w) {
      return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
        u[2] * (v[0] * w[1] - v[1] * w[0]);
    };
    double lambda[4] = { 0, 0, 0, 0 };
    in.Tree3.queryBox(lo, hi, [&](std::int32_t c) {
      if (found >= 0)
      {
        return;
      }
      const double* a = corner(c, 0);
      double e[3][3];
      double q[3];
      for (int k = 0; k < 3; ++k)
      {
        const double* v = corner(c, k + 1);
        for (int i = 0; i < 3; ++i)
        {
          e[k][i] = v[i] - a[i];
        }
        q[k] = x[k] - a[k];
      }
      const double volume = det3(e[0], e[1], e[2]);
      if (volume == 0.0)
      {
        return; // a flat tetrahedron holds no volume; its neighbours do
      }
      const double l1 = det3(q, e[1], e[2]) / volume;
      const double l2 = det3(e[0], q, e[2]) / volume;
      const double l3 = det3(e[0], e[1], q) / volume;
      const double l0 = 1.0 - l1 - l2 - l3;
      constexpr double slack = -1e-12;
      if (l0 >= slack && l1 >= slack && l2 >= slack && l3 >= slack)
      {
        found = c;
        lambda[0] = l0;
        lambda[1] = l1;
        lambda[2] = l2;
        lambda[3] = l3;
      }
    });
    if (found >= 0)
    {
      for (int k = 0; k < 4; ++k)
      {
        weights[k] = lambda[k];
      }
      pcoords[0] = lambda[1];
      pcoords[1] = lambda[2];
      pcoords[2] = lambda[3];
      subId = 0;
      if (cell && fillCell)
      {
        this->DataSet->GetCell(found, cell);
      }
      return found;
    }
    if (tol2 <= 0.0)
    {
      return -1;
    }
    // Within the tolerance but in no cell: the general search finds the nearest.
  }

  // General cells: the cell's own test.
  double closest[3];
  double dist2 = 0.0;
  auto test = [&](std::int32_t c) {
    if (found >= 0)
    {
      return;
    }
    this->DataSet->GetCell(c, cell);
    double xx[3] = { x[0], x[1], x[2] };
    const int status = cell->EvaluatePosition(xx, closest, subId, pcoords, dist2, weights);
    if (status == 1 && dist2 <= tol2)
    {
      found = c;
    }
    else if (status == 0 && dist2 <= tol2 && dist2 < nearestDist2)
    {
      nearestDist2 = dist2;
      nearest = c;
    }
  };
  if (in.Dim == 2)
  {
    in.Tree2.queryBox(lo, hi, test);
  }
  else
  {
    in.Tree3.queryBox(lo, hi, test);
  }
  const vtkIdType c = found >= 0 ? found : nearest;
  if (c >= 0)
  {
    double xx[3] = { x[0], x[1], x[2] };
    this->DataSet->GetCell(c, cell);
    cell->EvaluatePosition(xx, closest, subId, pcoords, dist2, weights);
  }
  return c;
}

void vtkSegmentTreeCellLocator::FindCellsWithinBounds(double* bbox, vtkIdList* cells)
{
  cells->Reset();
  Internals& in = *this->Impl;
  if (in.Dim == 0)
  {
    return;
  }
  const double lo[3] = { bbox[0], bbox[2], bbox[4] };
  const double hi[3] = { bbox[1], bbox[3], bbox[5] };
  std::vector<std::int32_t> hits;
  auto collect = [&hits](std::int32_t c) { hits.push_back(c); };
  if (in.Dim == 2)
  {
    in.Tree2.queryBox(lo, hi, collect);
  }
  else
  {
    in.Tree3.queryBox(lo, hi, collect);
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  for (std::int32_t c : hits)
  {
    double b[6];
    this->DataSet->GetCellBounds(c, b);
    if (b[0] <= bbox[1] && b[1] >= bbox[0] && b[2] <= bbox[3] && b[3] >= bbox[2] &&
      (in.Dim == 2 || (b[4] <= bbox[5] && b[5] >= bbox[4])))
    {
      cells->InsertNextId(c);
    }
  }
}

void vtkSegmentTreeCellLocator::GenerateRepresentation(int, vtkPolyData* pd)
{
  // The structure is a tree of trees over ranks; as a picture, the outline of
  // the data's bounds is given.
  pd->Initialize();
  if (!this->DataSet)
  {
    return;
  }
  double b[6];
  this->DataSet->GetBounds(b);
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(b[0], b[2], b[4]);
  pts->InsertNextPoint(b[1], b[2], b[4]);
  pts->InsertNextPoint(b[1], b[3], b[4]);
  pts->InsertNextPoint(b[0], b[3], b[4]);
  vtkNew<vtkCellArray> lines;
  const vtkIdType loop[5] = { 0, 1, 2, 3, 0 };
  lines->InsertNextCell(5, loop);
  pd->SetPoints(pts);
  pd->SetLines(lines);
}

void vtkSegmentTreeCellLocator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimension: " << this->Impl->Dim << "\n";
  os << indent << "MemoryBytes: " << this->GetMemoryBytes() << "\n";
}
