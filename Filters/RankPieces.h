// The mesher's output under MPI when the ranks divide the domain
// (arm::meshRankParts): each rank holds the triangles of its own parts. The
// ranks agree, through the controller, on the global ids (from every part's
// node and triangle counts) and on the size at each shared point (the
// smallest any rank's parts give it); with ghost levels asked, each rank
// sends the triangles within that many rings of its border with the others,
// and keeps those of the others' within that many rings of its own cells,
// marked in vtkGhostType. Private to the module's sources (not installed).
#pragma once

#include "MeshPieces.h"
#include "Parallel/RankMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#if ARM_MESHER_PARALLEL
#include "vtkCommunicator.h"
#endif

#include <cmath>
#include <unordered_map>
#include <vector>

namespace arm_vtk
{

/// The smallest of every rank's `value`.
inline int minOverRanks(void* controllerHandle, int value)
{
#if ARM_MESHER_PARALLEL
  int least = value;
  static_cast<vtkMultiProcessController*>(controllerHandle)
    ->AllReduce(&value, &least, 1, vtkCommunicator::MIN_OP);
  return least;
#else
  (void)controllerHandle;
  return value;
#endif
}

/// This rank's piece of a divided mesh as `output` (see above). False if
/// communication failed.
inline bool outputRankPiece(void* controllerHandle, const arm::RankMesh& rm, double z0, int piece,
  int ghostLevels, vtkUnstructuredGrid* output)
{
#if ARM_MESHER_PARALLEL
  auto* controller = static_cast<vtkMultiProcessController*>(controllerHandle);
  const arm::MeshResult& mesh = rm.Mesh;
  const std::size_t nParts = rm.PartNodes.size();
  std::vector<long long> mine(2 * nParts), all(2 * nParts);
  for (std::size_t k = 0; k < nParts; ++k)
  {
    mine[k] = rm.PartNodes[k];
    mine[nParts + k] = rm.PartTriangles[k];
  }
  if (!controller->AllReduce(mine.data(), all.data(), static_cast<vtkIdType>(all.size()),
        vtkCommunicator::SUM_OP))
  {
    return false;
  }
  const std::vector<std::int64_t> partNodes(all.begin(), all.begin() + nParts);
  const std::vector<std::int64_t> partTriangles(all.begin() + nParts, all.end());
  std::vector<std::int64_t> pointIds, cellIds;
  arm::rankGlobalIds(rm, partNodes, partTriangles, pointIds, cellIds);

  // The size at a shared point: the smallest over the ranks.
  const std::size_t nNodes = mesh.Points.size();
  std::vector<double> sizes = mesh.Sizes;
  {
    std::vector<double> local(static_cast<std::size_t>(rm.SharedPoints), HUGE_VAL);
    std::vector<double> least(local.size(), HUGE_VAL);
    for (std::size_t v = 0; v < nNodes; ++v)
    {
      if (rm.NodePart[v] < 0)
      {
        local[rm.NodeIndex[v]] = sizes[v];
      }
    }
    if (!local.empty() &&
      !controller->AllReduce(local.data(), least.data(), static_cast<vtkIdType>(local.size()),
        vtkCommunicator::MIN_OP))
    {
      return false;
    }
    for (std::size_t v = 0; v < nNodes; ++v)
    {
      if (rm.NodePart[v] < 0)
      {
        sizes[v] = least[rm.NodeIndex[v]];
      }
    }
  }

  // Ghosts: every rank's triangles near its border, to all; of the others',
  // those within ghostLevels rings of this rank's own cells are kept.
  struct Ghost
  {
    long long Cell;
    long long Point[3];
    int Level;
  };
  std::vector<Ghost> ghosts;
  struct ForeignPoint
  {
    double X, Y, Size;
    int Marker;
  };
  std::unordered_map<long long, ForeignPoint> foreign;
  if (ghostLevels > 0)
  {
    const std::vector<int> band = arm::triangleRings(nNodes, mesh.Triangles, rm.Border, ghostLevels);
    // Per triangle sent: cell id and three point ids (ids); per point of
    // theirs: x, y, size, marker (doubles), in the order of the ids.
    std::vector<long long> ids;
    std::vector<double> values;
    for (std::size_t t = 0; t < band.size(); ++t)
    {
      if (band[t] == 0)
      {
        continue;
      }
      ids.push_back(cellIds[t]);
      for (std::int32_t v : mesh.Triangles[t])
      {
        ids.push_back(pointIds[v]);
        values.insert(values.end(), { mesh.Points[v].x, mesh.Points[v].y, sizes[v],
                                      static_cast<double>(mesh.Markers[v]) });
      }
    }
    const int ranks = controller->GetNumberOfProcesses();
    const int me = controller->GetLocalProcessId();
    std::vector<vtkIdType> counts(ranks), offsets(ranks);
    const vtkIdType sent = static_cast<vtkIdType>(ids.size());
    if (!controller->AllGather(&sent, counts.data(), 1))
    {
      return false;
    }
    vtkIdType total = 0;
    for (int r = 0; r < ranks; ++r)
    {
      offsets[r] = total;
      total += counts[r];
    }
    std::vector<long long> allIds(static_cast<std::size_t>(total));
    std::vector<vtkIdType> valueCounts(ranks), valueOffsets(ranks);
    for (int r = 0; r < ranks; ++r)
    {
      valueCounts[r] = counts[r] / 4 * 12;
      valueOffsets[r] = offsets[r] / 4 * 12;
    }
    std::vector<double> allValues(static_cast<std::size_t>(total / 4 * 12));
    if (!controller->AllGatherV(ids.data(), allIds.data(), sent, counts.data(), offsets.data()) ||
      !controller->AllGatherV(values.data(), allValues.data(), static_cast<vtkIdType>(values.size()),
        valueCounts.data(), valueOffsets.data()))
    {
      return false;
    }
    // Local numbering: this rank's nodes, then the others' points.
    std::unordered_map<long long, std::int32_t> local;
    for (std::size_t v = 0; v < nNodes; ++v)
    {
      local.emplace(pointIds[v], static_cast<std::int32_t>(v));
    }
    std::vector<std::array<std::int32_t, 3>> tris = mesh.Triangles;
    std::vector<Ghost> candidates;
    for (int r = 0; r < ranks; ++r)
    {
      if (r == me)
      {
        continue;
      }
      for (vtkIdType at = offsets[r]; at < offsets[r] + counts[r]; at += 4)
      {
        Ghost g{ allIds[at], { allIds[at + 1], allIds[at + 2], allIds[at + 3] }, 0 };
        std::array<std::int32_t, 3> tri{};
        for (int k = 0; k < 3; ++k)
        {
          const double* x = &allValues[static_cast<std::size_t>(at / 4 * 12 + 4 * k)];
          const auto it = local.emplace(g.Point[k], static_cast<std::int32_t>(nNodes + foreign.size()));
          if (it.second)
          {
            foreign.emplace(g.Point[k], ForeignPoint{ x[0], x[1], x[2], static_cast<int>(x[3]) });
          }
          tri[k] = it.first->second;
        }
        tris.push_back(tri);
        candidates.push_back(g);
      }
    }
    std::vector<char> seed(nNodes + foreign.size(), 0);
    std::fill(seed.begin(), seed.begin() + static_cast<std::ptrdiff_t>(nNodes), 1);
    const std::vector<int> ring = arm::triangleRings(seed.size(), tris, seed, ghostLevels);
    for (std::size_t i = 0; i < candidates.size(); ++i)
    {
      const int level = ring[mesh.Triangles.size() + i];
      if (level > 0)
      {
        candidates[i].Level = level;
        ghosts.push_back(candidates[i]);
      }
    }
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> gids;
  gids->SetName("GlobalIds");
  vtkNew<vtkDoubleArray> meshSize;
  meshSize->SetName("MeshSize");
  vtkNew<vtkIntArray> marker;
  marker->SetName("BoundaryMarker");
  vtkNew<vtkUnsignedCharArray> pointGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  std::unordered_map<long long, vtkIdType> outId;
  for (std::size_t v = 0; v < nNodes; ++v)
  {
    outId[pointIds[v]] = points->InsertNextPoint(mesh.Points[v].x, mesh.Points[v].y, z0);
    gids->InsertNextValue(pointIds[v]);
    meshSize->InsertNextValue(sizes[v]);
    marker->InsertNextValue(mesh.Markers[v]);
    pointGhosts->InsertNextValue(rm.NodeOwner[v] == piece ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  auto pointOf = [&](long long g) {
    const auto it = outId.find(g);
    if (it != outId.end())
    {
      return it->second;
    }
    const ForeignPoint& p = foreign.at(g);
    const vtkIdType id = points->InsertNextPoint(p.X, p.Y, z0);
    outId.emplace(g, id);
    gids->InsertNextValue(g);
    meshSize->InsertNextValue(p.Size);
    marker->InsertNextValue(p.Marker);
    pointGhosts->InsertNextValue(vtkDataSetAttributes::DUPLICATEPOINT);
    return id;
  };
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdTypeArray> cellGids;
  cellGids->SetName("GlobalIds");
  vtkNew<vtkDoubleArray> quality;
  quality->SetName("Quality");
  vtkNew<vtkDoubleArray> minAngle;
  minAngle->SetName("MinAngle");
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  auto addCell = [&](const vtkIdType ids[3], long long cellId, bool ghost) {
    cells->InsertNextCell(3, ids);
    cellGids->InsertNextValue(cellId);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      points->GetPoint(ids[k], p[k]);
    }
    const arm::Vec2 a{ p[0][0], p[0][1] }, b{ p[1][0], p[1][1] }, c{ p[2][0], p[2][1] };
    quality->InsertNextValue(arm::radiusRatio(a, b, c));
    minAngle->InsertNextValue(arm::minAngleDeg(a, b, c));
    cellGhosts->InsertNextValue(ghost ? vtkDataSetAttributes::DUPLICATECELL : 0);
  };
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto& tri = mesh.Triangles[t];
    const vtkIdType ids[3] = { static_cast<vtkIdType>(tri[0]), static_cast<vtkIdType>(tri[1]),
      static_cast<vtkIdType>(tri[2]) };
    addCell(ids, cellIds[t], false);
  }
  for (const Ghost& g : ghosts)
  {
    const vtkIdType ids[3] = { pointOf(g.Point[0]), pointOf(g.Point[1]), pointOf(g.Point[2]) };
    addCell(ids, g.Cell, true);
  }
  output->SetPoints(points);
  output->SetCells(VTK_TRIANGLE, cells);
  output->GetPointData()->AddArray(meshSize);
  output->GetPointData()->AddArray(marker);
  output->GetPointData()->SetGlobalIds(gids);
  output->GetCellData()->AddArray(quality);
  output->GetCellData()->AddArray(minAngle);
  output->GetCellData()->SetGlobalIds(cellGids);
  if (ghostLevels > 0)
  {
    output->GetPointData()->AddArray(pointGhosts);
    output->GetCellData()->AddArray(cellGhosts);
  }
  return true;
#else
  (void)controllerHandle;
  (void)rm;
  (void)z0;
  (void)piece;
  (void)ghostLevels;
  (void)output;
  return false;
#endif
}

} // namespace arm_vtk
