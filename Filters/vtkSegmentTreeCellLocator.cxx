#include "vtkSegmentTreeCellLocator.h"

#include "Common/Geometry.h"
#include "Location/SegmentTree.h"
#include "Location/SimplexLocator.h"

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

namespace
{
// The cell the last FindCell on this thread found, and in which structure: a
// probe asks in the order of its own points, and the next answer is then
// usually a few cells away. Keyed by locator and build time so that a stale or
// foreign entry is never used.
struct LastCell
{
  const void* Owner = nullptr;
  vtkMTimeType Built = 0;
  vtkIdType Cell = -1;
};
thread_local LastCell t_lastCell;
}

struct vtkSegmentTreeCellLocator::Internals
{
  int Dim = 0; // 0: nothing built; 2: planar; 3: volumetric
  // Planar triangles and tetrahedra go to the Core's simplex locators, which
  // test on cached coordinates; other cells to a plain tree and vtkCell.
  enum class Kind
  {
    None,
    Triangles,
    Tetrahedra,
    General
  } Mode = Kind::None;
  arm::TriangleLocator Triangles;
  arm::TetrahedronLocator Tetrahedra;
  arm::SegmentTree<2> Tree2;
  arm::SegmentTree<3> Tree3;
  double PlaneZ = 0.0;

  void clear()
  {
    this->Dim = 0;
    this->Mode = Kind::None;
    this->Triangles.clear();
    this->Tetrahedra.clear();
    this->Tree2.clear();
    this->Tree3.clear();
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
  return this->Impl->Triangles.memoryBytes() + this->Impl->Tetrahedra.memoryBytes() +
    this->Impl->Tree2.memoryBytes() + this->Impl->Tree3.memoryBytes();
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

  // Planar triangles or tetrahedra only: corner ids and coordinates to Core.
  bool triangles = planar;
  bool tetrahedra = !planar;
  for (vtkIdType c = 0; c < nCells && (triangles || tetrahedra); ++c)
  {
    const int type = ds->GetCellType(c);
    triangles = triangles && type == VTK_TRIANGLE;
    tetrahedra = tetrahedra && type == VTK_TETRA;
  }
  const vtkIdType nPoints = ds->GetNumberOfPoints();
  if (triangles || tetrahedra)
  {
    const int per = triangles ? 3 : 4;
    const int coords = triangles ? 2 : 3;
    std::vector<double> xyz(static_cast<size_t>(coords) * nPoints);
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      double p[3];
      ds->GetPoint(i, p);
      for (int a = 0; a < coords; ++a)
      {
        xyz[coords * i + a] = p[a];
      }
    }
    std::vector<std::int32_t> corners(static_cast<size_t>(per) * nCells);
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      ds->GetCellPoints(c, ids);
      for (int k = 0; k < per; ++k)
      {
        corners[per * c + k] = static_cast<std::int32_t>(ids->GetId(k));
      }
    }
    if (triangles)
    {
      in.Mode = Internals::Kind::Triangles;
      in.Triangles.build(std::move(xyz), std::move(corners), pad);
      if (this->UseLastCellHint)
      {
        in.Triangles.buildNeighbors();
      }
    }
    else
    {
      in.Mode = Internals::Kind::Tetrahedra;
      in.Tetrahedra.build(std::move(xyz), std::move(corners), pad);
    }
    this->StructureTime.Modified();
    return;
  }
  in.Mode = Internals::Kind::General;
  const int dim = in.Dim;
  std::vector<double> boxes(2 * static_cast<size_t>(dim) * nCells);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    double b[6];
    ds->GetCellBounds(c, b);
    for (int k = 0; k < 2 * dim; ++k)
    {
      boxes[2 * dim * c + k] = b[k];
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
  if (!this->UseLastCellHint)
  {
    return this->Locate(x, tol2, cell, subId, pcoords, weights, true, -1);
  }
  LastCell& last = t_lastCell;
  const vtkMTimeType built = this->StructureTime.GetMTime();
  const vtkIdType hint = (last.Owner == this && last.Built == built) ? last.Cell : -1;
  const vtkIdType c = this->Locate(x, tol2, cell, subId, pcoords, weights, true, hint);
  if (c >= 0)
  {
    last = { this, built, c };
  }
  return c;
}

void vtkSegmentTreeCellLocator::BuildWalkingHints()
{
  if (this->Impl->Mode == Internals::Kind::Triangles)
  {
    this->Impl->Triangles.buildNeighbors();
  }
}

vtkIdType vtkSegmentTreeCellLocator::FindCellPoints(const double x[3], double tol2,
  vtkGenericCell* cell, double* weights, vtkIdList* pointIds, vtkIdType hint)
{
  int subId = 0;
  double pcoords[3];
  const vtkIdType c = this->Locate(x, tol2, cell, subId, pcoords, weights, false, hint);
  const Internals& in = *this->Impl;
  if (c < 0)
  {
    pointIds->Reset();
  }
  else if (in.Mode == Internals::Kind::Triangles || in.Mode == Internals::Kind::Tetrahedra)
  {
    const bool tri = in.Mode == Internals::Kind::Triangles;
    const std::int32_t* ids = tri ? in.Triangles.corners(static_cast<std::int32_t>(c))
                                  : in.Tetrahedra.corners(static_cast<std::int32_t>(c));
    const int n = tri ? 3 : 4;
    pointIds->SetNumberOfIds(n);
    for (int k = 0; k < n; ++k)
    {
      pointIds->SetId(k, ids[k]);
    }
  }
  else
  {
    pointIds->DeepCopy(cell->PointIds);
  }
  return c;
}

// The corners straight in, without the data set's generic (array-dispatched)
// copy: half the cost of a query on small meshes.
void vtkSegmentTreeCellLocator::FillSimplex(
  vtkGenericCell* cell, int type, const std::int32_t* ids, int count)
{
  cell->SetCellType(type);
  cell->PointIds->SetNumberOfIds(count);
  cell->Points->SetNumberOfPoints(count);
  for (int k = 0; k < count; ++k)
  {
    double p[3];
    this->DataSet->GetPoint(ids[k], p);
    cell->PointIds->SetId(k, ids[k]);
    cell->Points->SetPoint(k, p);
  }
}

vtkIdType vtkSegmentTreeCellLocator::Locate(const double x[3], double tol2, vtkGenericCell* cell,
  int& subId, double pcoords[3], double* weights, bool fillCell, vtkIdType hint)
{
  Internals& in = *this->Impl;
  if (in.Mode == Internals::Kind::None)
  {
    return -1;
  }
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
  {
    return -1;
  }
  tol2 = std::max(tol2, 0.0);
  subId = 0;
  if (in.Mode == Internals::Kind::Triangles)
  {
    const double dz = x[2] - in.PlaneZ;
    if (dz * dz > tol2)
    {
      return -1;
    }
    const std::int32_t c = in.Triangles.locate(x, std::sqrt(tol2 - dz * dz),
      hint >= 0 && hint < std::numeric_limits<std::int32_t>::max() ? static_cast<std::int32_t>(hint) : -1,
      weights);
    if (c >= 0)
    {
      pcoords[0] = weights[1];
      pcoords[1] = weights[2];
      pcoords[2] = 0.0;
      if (cell && fillCell)
      {
        this->FillSimplex(cell, VTK_TRIANGLE, in.Triangles.corners(c), 3);
      }
    }
    return c;
  }
  if (in.Mode == Internals::Kind::Tetrahedra)
  {
    const std::int32_t c = in.Tetrahedra.locate(x, weights);
    if (c >= 0)
    {
      pcoords[0] = weights[1];
      pcoords[1] = weights[2];
      pcoords[2] = weights[3];
      if (cell && fillCell)
      {
        this->FillSimplex(cell, VTK_TETRA, in.Tetrahedra.corners(c), 4);
      }
      return c;
    }
    if (tol2 <= 0.0)
    {
      return -1;
    }
    // Within the tolerance but in no cell: the general search finds the nearest.
  }

  // General cells: the cell's own test, on candidates from the tree.
  const double tol = std::sqrt(tol2);
  const double lo[3] = { x[0] - tol, x[1] - tol, x[2] - tol };
  const double hi[3] = { x[0] + tol, x[1] + tol, x[2] + tol };
  vtkIdType found = -1;
  vtkIdType nearest = -1;
  double nearestDist2 = std::numeric_limits<double>::infinity();
  double closest[3];
  double dist2 = 0.0;
  auto test = [&](std::int32_t c) {
    this->DataSet->GetCell(c, cell);
    double xx[3] = { x[0], x[1], x[2] };
    const int status = cell->EvaluatePosition(xx, closest, subId, pcoords, dist2, weights);
    if (status == 1 && dist2 <= tol2)
    {
      found = c;
      return true; // the first holder in the tree's order: stop
    }
    if (status == 0 && dist2 <= tol2 && dist2 < nearestDist2)
    {
      nearestDist2 = dist2;
      nearest = c;
    }
    return false;
  };
  if (in.Mode == Internals::Kind::Tetrahedra)
  {
    in.Tetrahedra.tree().queryBox(lo, hi, test);
  }
  else if (in.Dim == 2)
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
  switch (in.Mode)
  {
    case Internals::Kind::Triangles:
      in.Triangles.tree().queryBox(lo, hi, collect);
      break;
    case Internals::Kind::Tetrahedra:
      in.Tetrahedra.tree().queryBox(lo, hi, collect);
      break;
    default:
      if (in.Dim == 2)
      {
        in.Tree2.queryBox(lo, hi, collect);
      }
      else
      {
        in.Tree3.queryBox(lo, hi, collect);
      }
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
  os << indent << "UseLastCellHint: " << this->UseLastCellHint << "\n";
  os << indent << "MemoryBytes: " << this->GetMemoryBytes() << "\n";
}
