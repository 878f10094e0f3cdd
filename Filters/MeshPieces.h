// The mesher under MPI (pvbatch --symmetric, pvserver): the boundary, small,
// is gathered on rank 0 from whatever ranks hold it and broadcast to all.
// Where the ranks cannot divide the domain (RankPieces.h), every rank meshes
// the whole domain (the same input and thread count give the same mesh on
// every rank) and keeps one piece of it, so the pieces conform exactly and a
// point has the same global id on every rank.
// Private to the module's sources (not installed).
#pragma once

#include "Meshing/Geometry.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#if defined(VTK_MODULE_ENABLE_VTK_ParallelCore) && VTK_MODULE_ENABLE_VTK_ParallelCore
#define ARM_MESHER_PARALLEL 1
#include "vtkMultiProcessController.h"
#else
#define ARM_MESHER_PARALLEL 0
#endif

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <vector>

namespace arm_vtk
{

/// The ranks of a distributed run: null unless the global controller has
/// several processes and the pipeline asks for one piece per process.
inline void* distributedController(int pieces)
{
#if ARM_MESHER_PARALLEL
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  if (c && c->GetNumberOfProcesses() > 1 && pieces == c->GetNumberOfProcesses())
  {
    return c;
  }
#else
  (void)pieces;
#endif
  return nullptr;
}

/// The union of every rank's `local` polydata (points, lines, polygons and
/// the point arrays all non-empty pieces have), on every rank. Points at the
/// same place in different pieces become one. False if communication failed.
inline bool gatherOnAll(void* controllerHandle, vtkPolyData* local, vtkPolyData* whole)
{
#if ARM_MESHER_PARALLEL
  auto* controller = static_cast<vtkMultiProcessController*>(controllerHandle);
  vtkNew<vtkPolyData> mine;
  if (local)
  {
    mine->ShallowCopy(local);
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  if (!controller->Gather(mine, pieces, 0))
  {
    return false;
  }
  vtkNew<vtkPolyData> merged;
  if (controller->GetLocalProcessId() == 0)
  {
    std::vector<vtkPolyData*> full;
    for (const auto& p : pieces)
    {
      auto* pd = vtkPolyData::SafeDownCast(p);
      if (pd && pd->GetNumberOfPoints() > 0)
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
        auto copyCells = [&id](vtkCellArray* from, vtkCellArray* to) {
          if (!from)
          {
            return;
          }
          vtkNew<vtkIdList> ids;
          for (from->InitTraversal(); from->GetNextCell(ids);)
          {
            to->InsertNextCell(static_cast<int>(ids->GetNumberOfIds()));
            for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
            {
              to->InsertCellPoint(id[ids->GetId(k)]);
            }
          }
        };
        copyCells(pd->GetLines(), lines);
        copyCells(pd->GetPolys(), polys);
      }
      merged->SetPoints(points);
      merged->SetLines(lines);
      merged->SetPolys(polys);
    }
  }
  if (!controller->Broadcast(merged, 0))
  {
    return false;
  }
  whole->ShallowCopy(merged);
  return true;
#else
  (void)controllerHandle;
  whole->ShallowCopy(local);
  return true;
#endif
}

/// The same int on every rank: rank 0's.
inline int fromRankZero(void* controllerHandle, int value)
{
#if ARM_MESHER_PARALLEL
  static_cast<vtkMultiProcessController*>(controllerHandle)->Broadcast(&value, 1, 0);
#else
  (void)controllerHandle;
#endif
  return value;
}

/// Splits the triangles into `pieces` groups of nearly equal size, each a
/// compact region: recursive bisection of the centroids at the median of the
/// longer side (ties by index, so every rank gets the same split).
inline std::vector<int> trianglePieces(
  const std::vector<arm::Vec2>& points, const std::vector<std::array<std::int32_t, 3>>& triangles, int pieces)
{
  std::vector<int> piece(triangles.size(), 0);
  std::vector<arm::Vec2> centre(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    centre[t] = { (points[tri[0]].x + points[tri[1]].x + points[tri[2]].x) / 3.0,
      (points[tri[0]].y + points[tri[1]].y + points[tri[2]].y) / 3.0 };
  }
  std::vector<std::int32_t> order(triangles.size());
  std::iota(order.begin(), order.end(), 0);
  // (begin, end, first piece, piece count) ranges still to split; the depth
  // is at most log2(pieces) + 1, so the stack stays small.
  struct Range
  {
    std::size_t Begin, End;
    int First, Count;
  };
  std::vector<Range> todo{ { 0, order.size(), 0, pieces } };
  while (!todo.empty())
  {
    const Range r = todo.back();
    todo.pop_back();
    if (r.Count <= 1 || r.End - r.Begin < 2)
    {
      for (std::size_t i = r.Begin; i < r.End; ++i)
      {
        piece[order[i]] = r.First;
      }
      continue;
    }
    double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
    for (std::size_t i = r.Begin; i < r.End; ++i)
    {
      const arm::Vec2 c = centre[order[i]];
      lo[0] = std::min(lo[0], c.x);
      hi[0] = std::max(hi[0], c.x);
      lo[1] = std::min(lo[1], c.y);
      hi[1] = std::max(hi[1], c.y);
    }
    const bool alongX = hi[0] - lo[0] >= hi[1] - lo[1];
    const int left = r.Count / 2;
    const std::size_t mid = r.Begin + (r.End - r.Begin) * left / r.Count;
    std::nth_element(order.begin() + r.Begin, order.begin() + mid, order.begin() + r.End,
      [&](std::int32_t a, std::int32_t b) {
        const double ka = alongX ? centre[a].x : centre[a].y;
        const double kb = alongX ? centre[b].x : centre[b].y;
        return ka < kb || (ka == kb && a < b);
      });
    todo.push_back({ r.Begin, mid, r.First, left });
    todo.push_back({ mid, r.End, r.First + left, r.Count - left });
  }
  return piece;
}

} // namespace arm_vtk
