#include "MeshPieces.h"

#include "Common/Geometry.h"
#include "Parallel/RankMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <vector>

namespace arm_vtk
{
namespace
{
/// Every rank's `local` on rank 0, as copies (the caller's data is left
/// alone): in rank order, the pieces with points (with cells, if
/// `needCells`); none on the other ranks. A rank without data sends an
/// instance of `empty`'s type. False if communication failed.
bool gatherOnRankZero(const RankGroup& ranks, vtkDataSet* local,
  vtkDataSet* empty, bool needCells, std::vector<vtkSmartPointer<vtkDataSet>>& pieces)
{
  vtkSmartPointer<vtkDataSet> mine;
  mine.TakeReference((local ? local : empty)->NewInstance());
  if (local)
  {
    mine->ShallowCopy(local);
  }
  std::vector<vtkSmartPointer<vtkDataObject>> gathered;
  if (!ranks.Gather(mine, gathered, 0))
  {
    return false;
  }
  for (const auto& g : gathered)
  {
    auto* ds = vtkDataSet::SafeDownCast(g);
    if (ds && ds->GetNumberOfPoints() > 0 && (!needCells || ds->GetNumberOfCells() > 0))
    {
      pieces.emplace_back(ds);
    }
  }
  return true;
}

/// Every rank's `local` gathered on rank 0 (gatherOnRankZero), made one
/// there by `merge(pieces, merged)`, and broadcast into `whole` on every
/// rank. False if communication failed.
template <class Data, class Merge>
bool mergeOnAll(const RankGroup& ranks, vtkDataSet* local, bool needCells,
  const Merge& merge, vtkDataSet* whole)
{
  vtkNew<Data> empty;
  std::vector<vtkSmartPointer<vtkDataSet>> pieces;
  if (!gatherOnRankZero(ranks, local, empty, needCells, pieces))
  {
    return false;
  }
  vtkNew<Data> merged;
  if (ranks.Rank() == 0)
  {
    merge(pieces, merged.GetPointer());
  }
  if (!ranks.Broadcast(merged, 0))
  {
    return false;
  }
  whole->ShallowCopy(merged);
  return true;
}
} // namespace

bool gatherOnAll(const RankGroup& ranks, vtkPolyData* local, vtkPolyData* whole)
{
  return mergeOnAll<vtkPolyData>(ranks, local, false,
    [](const std::vector<vtkSmartPointer<vtkDataSet>>& pieces, vtkPolyData* merged) {
      std::vector<vtkPolyData*> full;
      for (const auto& p : pieces)
      {
        if (auto* pd = vtkPolyData::SafeDownCast(p))
        {
          full.push_back(pd);
        }
      }
      if (full.size() == 1)
      {
        merged->ShallowCopy(full[0]);
      }
      else if (full.size() > 1)
      {
        // Points by their coordinates, cells renumbered, the point arrays of
        // the first piece that every piece has.
        vtkNew<vtkPoints> points;
        points->SetDataTypeToDouble();
        vtkPointData* out = merged->GetPointData();
        vtkPointData* first = full[0]->GetPointData();
        for (int a = 0; a < first->GetNumberOfArrays(); ++a)
        {
          const char* name = first->GetArrayName(a);
          bool everywhere = name != nullptr;
          for (vtkPolyData* pd : full)
          {
            everywhere = everywhere && pd->GetPointData()->GetArray(name);
          }
          if (everywhere)
          {
            vtkDataArray* like = first->GetArray(a);
            vtkSmartPointer<vtkDataArray> copy;
            copy.TakeReference(like->NewInstance());
            copy->SetName(name);
            copy->SetNumberOfComponents(like->GetNumberOfComponents());
            out->AddArray(copy);
          }
        }
        std::map<std::array<double, 3>, vtkIdType> where;
        vtkNew<vtkCellArray> lines, polys;
        std::set<std::vector<vtkIdType>> seenLines, seenPolys;
        for (vtkPolyData* pd : full)
        {
          std::vector<vtkIdType> id(pd->GetNumberOfPoints());
          for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
          {
            double x[3];
            pd->GetPoint(i, x);
            const auto found = where.find({ x[0], x[1], x[2] });
            if (found != where.end())
            {
              id[i] = found->second;
              continue;
            }
            id[i] = points->InsertNextPoint(x);
            where.emplace(std::array<double, 3>{ x[0], x[1], x[2] }, id[i]);
            for (int a = 0; a < out->GetNumberOfArrays(); ++a)
            {
              vtkDataArray* to = out->GetArray(a);
              to->InsertNextTuple(pd->GetPointData()->GetArray(to->GetName())->GetTuple(i));
            }
          }
          // A cell that another piece holds too (a source that gives all of
          // itself to every rank) is taken once.
          auto copyCells = [&id](vtkCellArray* from, vtkCellArray* to,
                             std::set<std::vector<vtkIdType>>& seen) {
            if (!from)
            {
              return;
            }
            vtkNew<vtkIdList> ids;
            for (from->InitTraversal(); from->GetNextCell(ids);)
            {
              std::vector<vtkIdType> cell(static_cast<std::size_t>(ids->GetNumberOfIds()));
              for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
              {
                cell[k] = id[ids->GetId(k)];
              }
              if (seen.insert(cell).second)
              {
                to->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
              }
            }
          };
          copyCells(pd->GetLines(), lines, seenLines);
          copyCells(pd->GetPolys(), polys, seenPolys);
        }
        merged->SetPoints(points);
        merged->SetLines(lines);
        merged->SetPolys(polys);
      }
    },
    whole);
}

bool gatherCellsOnAll(const RankGroup& ranks, vtkDataSet* local, vtkUnstructuredGrid* whole)
{
  return mergeOnAll<vtkUnstructuredGrid>(ranks, local, true,
    [](const std::vector<vtkSmartPointer<vtkDataSet>>& pieces, vtkUnstructuredGrid* merged) {
      for (vtkDataSet* ds : pieces)
      {
        for (vtkDataSetAttributes* a : { static_cast<vtkDataSetAttributes*>(ds->GetPointData()),
               static_cast<vtkDataSetAttributes*>(ds->GetCellData()) })
        {
          a->SetGlobalIds(nullptr);
          a->RemoveArray("GlobalIds");
        }
        ds->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
      }
      const int n = static_cast<int>(pieces.size());
      vtkDataSetAttributes::FieldList pointFields(n), cellFields(n);
      for (vtkDataSet* ds : pieces)
      {
        pointFields.IntersectFieldList(ds->GetPointData());
        cellFields.IntersectFieldList(ds->GetCellData());
      }
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      merged->SetPoints(points);
      merged->GetPointData()->CopyAllocate(pointFields);
      merged->GetCellData()->CopyAllocate(cellFields);
      merged->Allocate();
      std::map<std::array<double, 3>, vtkIdType> where;
      std::set<std::vector<vtkIdType>> seen;
      vtkNew<vtkIdList> ids;
      for (int k = 0; k < n; ++k)
      {
        vtkDataSet* ds = pieces[k];
        vtkDataArray* ghosts = ds->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
        std::vector<vtkIdType> id(ds->GetNumberOfPoints(), -1);
        for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
        {
          if (ghosts && (static_cast<int>(ghosts->GetComponent(c, 0)) & vtkDataSetAttributes::DUPLICATECELL))
          {
            continue;
          }
          ds->GetCellPoints(c, ids);
          for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
          {
            const vtkIdType i = ids->GetId(j);
            if (id[i] < 0)
            {
              double x[3];
              ds->GetPoint(i, x);
              const auto found =
                where.emplace(std::array<double, 3>{ x[0], x[1], x[2] }, points->GetNumberOfPoints());
              if (found.second)
              {
                points->InsertNextPoint(x);
                merged->GetPointData()->CopyData(pointFields, ds->GetPointData(), k, i, found.first->second);
              }
              id[i] = found.first->second;
            }
            ids->SetId(j, id[i]);
          }
          std::vector<vtkIdType> key(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
          std::sort(key.begin(), key.end());
          if (!seen.insert(key).second)
          {
            continue; // held by another piece too
          }
          const vtkIdType to = merged->InsertNextCell(ds->GetCellType(c), ids);
          merged->GetCellData()->CopyData(cellFields, ds->GetCellData(), k, c, to);
        }
      }
      merged->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
    },
    whole);
}

PieceRequest pieceRequest(vtkInformation* outInfo)
{
  PieceRequest r;
  using SDDP = vtkStreamingDemandDrivenPipeline;
  r.Pieces = outInfo->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) : 1;
  r.Piece = outInfo->Has(SDDP::UPDATE_PIECE_NUMBER()) ? outInfo->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  r.GhostLevels = outInfo->Has(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    ? outInfo->Get(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS())
    : 0;
  return r;
}

int fromRankZero(const RankGroup& ranks, int value)
{
  ranks.Broadcast(&value, 1, 0);
  return value;
}

void keepPiece(vtkUnstructuredGrid* whole, int piece, int pieces, int ghostLevels,
  vtkUnstructuredGrid* output)
{
  const vtkIdType nTri = whole->GetNumberOfCells();
  const vtkIdType nPts = whole->GetNumberOfPoints();
  std::vector<arm::Vec2> points(nPts);
  for (vtkIdType i = 0; i < nPts; ++i)
  {
    double x[3];
    whole->GetPoint(i, x);
    points[i] = { x[0], x[1] };
  }
  std::vector<std::array<std::int32_t, 3>> triangles(nTri);
  vtkNew<vtkIdList> ids;
  for (vtkIdType t = 0; t < nTri; ++t)
  {
    whole->GetCellPoints(t, ids);
    for (int k = 0; k < 3; ++k)
    {
      triangles[t][k] = static_cast<std::int32_t>(ids->GetId(k));
    }
  }
  const std::vector<int> owner = arm::trianglePieces(points, triangles, pieces);
  // Level of each triangle in this output: 0 its own, k a ghost ring
  // (arm::triangleRings around its own triangles' points), -1 out.
  std::vector<int> level(nTri, -1);
  std::vector<char> ownPoint(nPts, 0);
  for (vtkIdType t = 0; t < nTri; ++t)
  {
    if (owner[t] == piece)
    {
      level[t] = 0;
      for (std::int32_t v : triangles[t])
      {
        ownPoint[v] = 1;
      }
    }
  }
  const std::vector<int> ring = arm::triangleRings(nPts, triangles, ownPoint, std::max(0, ghostLevels));
  for (vtkIdType t = 0; t < nTri; ++t)
  {
    if (level[t] < 0 && ring[t] > 0)
    {
      level[t] = ring[t];
    }
  }
  // The points used, in the whole mesh's order; a point's owner is the lowest
  // piece among its triangles.
  std::vector<int> pointOwner(nPts, pieces);
  std::vector<vtkIdType> local(nPts, -1);
  for (vtkIdType t = 0; t < nTri; ++t)
  {
    for (std::int32_t v : triangles[t])
    {
      pointOwner[v] = std::min(pointOwner[v], owner[t]);
      if (level[t] >= 0)
      {
        local[v] = 0;
      }
    }
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToDouble();
  vtkPointData* inPD = whole->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD);
  vtkNew<vtkIdTypeArray> pointIds;
  pointIds->SetName("GlobalIds");
  vtkNew<vtkUnsignedCharArray> pointGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (vtkIdType v = 0; v < nPts; ++v)
  {
    if (local[v] < 0)
    {
      continue;
    }
    double x[3];
    whole->GetPoint(v, x);
    local[v] = outPoints->InsertNextPoint(x);
    outPD->CopyData(inPD, v, local[v]);
    pointIds->InsertNextValue(v);
    pointGhosts->InsertNextValue(pointOwner[v] == piece ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  output->SetPoints(outPoints);
  vtkCellData* inCD = whole->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD);
  output->Allocate();
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalIds");
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (vtkIdType t = 0; t < nTri; ++t)
  {
    if (level[t] < 0)
    {
      continue;
    }
    const auto& tri = triangles[t];
    const vtkIdType cell[3] = { local[tri[0]], local[tri[1]], local[tri[2]] };
    const vtkIdType to = output->InsertNextCell(VTK_TRIANGLE, 3, cell);
    outCD->CopyData(inCD, t, to);
    cellIds->InsertNextValue(t);
    cellGhosts->InsertNextValue(level[t] == 0 ? 0 : vtkDataSetAttributes::DUPLICATECELL);
  }
  outPD->SetGlobalIds(pointIds);
  outCD->SetGlobalIds(cellIds);
  if (ghostLevels > 0)
  {
    outPD->AddArray(pointGhosts);
    outCD->AddArray(cellGhosts);
  }
}

} // namespace arm_vtk
