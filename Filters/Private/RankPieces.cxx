#include "RankPieces.h"

#include "TriangleOutput.h"

#include "Common/Geometry.h"
#include "Parallel/RankMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace arm_vtk
{
int minOverRanks(const RankGroup& ranks, int value)
{
  int least = value;
  ranks.AllReduce(&value, &least, 1, RankGroup::Reduction::Min);
  return least;
}

bool outputRankPiece(const RankGroup& ranks, const arm::RankMesh& rm, double z0, int piece,
  int ghostLevels, vtkUnstructuredGrid* output)
{
  const arm::MeshResult& mesh = rm.Mesh;
  const std::size_t nParts = rm.PartNodes.size();
  std::vector<long long> mine(2 * nParts), all(2 * nParts);
  for (std::size_t k = 0; k < nParts; ++k)
  {
    mine[k] = rm.PartNodes[k];
    mine[nParts + k] = rm.PartTriangles[k];
  }
  if (!ranks.AllReduce(mine.data(), all.data(), static_cast<vtkIdType>(all.size()),
        RankGroup::Reduction::Sum))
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
      !ranks.AllReduce(local.data(), least.data(), static_cast<vtkIdType>(local.size()),
        RankGroup::Reduction::Min))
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
  // those within ghostLevels rings of this rank's own cells are kept. Local
  // numbering: this rank's nodes, then the others' points received.
  struct ForeignPoint
  {
    long long Id;
    double X, Y, Size;
    int Marker;
  };
  std::vector<ForeignPoint> foreign;
  std::vector<std::array<std::int32_t, 3>> ghostTriangles;
  std::vector<long long> ghostIds;
  // The exchange is collective: it runs when any rank asks for ghosts, with
  // bands as wide as the widest asked.
  int widest = ghostLevels;
  if (!ranks.AllReduce(&ghostLevels, &widest, 1, RankGroup::Reduction::Max))
  {
    return false;
  }
  if (widest > 0)
  {
    const std::vector<int> band = arm::triangleRings(nNodes, mesh.Triangles, rm.Border, widest);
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
    const int size = ranks.Size();
    const int me = ranks.Rank();
    std::vector<vtkIdType> counts(size), offsets(size);
    const vtkIdType sent = static_cast<vtkIdType>(ids.size());
    if (!ranks.AllGather(&sent, counts.data(), 1))
    {
      return false;
    }
    vtkIdType total = 0;
    for (int r = 0; r < size; ++r)
    {
      offsets[r] = total;
      total += counts[r];
    }
    std::vector<long long> allIds(static_cast<std::size_t>(total));
    std::vector<vtkIdType> valueCounts(size), valueOffsets(size);
    for (int r = 0; r < size; ++r)
    {
      valueCounts[r] = counts[r] / 4 * 12;
      valueOffsets[r] = offsets[r] / 4 * 12;
    }
    std::vector<double> allValues(static_cast<std::size_t>(total / 4 * 12));
    if (!ranks.AllGatherV(ids.data(), allIds.data(), sent, counts.data(), offsets.data()) ||
      !ranks.AllGatherV(values.data(), allValues.data(), static_cast<vtkIdType>(values.size()),
        valueCounts.data(), valueOffsets.data()))
    {
      return false;
    }
    // Only this rank's border nodes can be met by the others' triangles.
    std::unordered_map<long long, std::int32_t> local;
    for (std::size_t v = 0; v < nNodes; ++v)
    {
      if (rm.Border[v])
      {
        local.emplace(pointIds[v], static_cast<std::int32_t>(v));
      }
    }
    std::vector<std::array<std::int32_t, 3>> tris = mesh.Triangles;
    std::vector<long long> received;
    for (int r = 0; r < size; ++r)
    {
      if (r == me)
      {
        continue;
      }
      for (vtkIdType at = offsets[r]; at < offsets[r] + counts[r]; at += 4)
      {
        std::array<std::int32_t, 3> tri{};
        for (int k = 0; k < 3; ++k)
        {
          const double* x = &allValues[static_cast<std::size_t>(at / 4 * 12 + 4 * k)];
          const auto it = local.emplace(allIds[at + 1 + k], static_cast<std::int32_t>(nNodes + foreign.size()));
          if (it.second)
          {
            foreign.push_back({ allIds[at + 1 + k], x[0], x[1], x[2], static_cast<int>(x[3]) });
          }
          tri[k] = it.first->second;
        }
        tris.push_back(tri);
        received.push_back(allIds[at]);
      }
    }
    std::vector<char> seed(nNodes + foreign.size(), 0);
    std::fill(seed.begin(), seed.begin() + static_cast<std::ptrdiff_t>(nNodes), 1);
    const std::vector<int> ring = arm::triangleRings(seed.size(), tris, seed, std::max(0, ghostLevels));
    for (std::size_t i = 0; i < received.size(); ++i)
    {
      if (ring[mesh.Triangles.size() + i] > 0)
      {
        ghostTriangles.push_back(tris[mesh.Triangles.size() + i]);
        ghostIds.push_back(received[i]);
      }
    }
  }

  // Points: this rank's nodes (output ids 0 .. n-1), then the others' points
  // that kept ghost triangles use.
  std::vector<vtkIdType> foreignOut(foreign.size(), -1);
  std::vector<std::size_t> foreignUsed;
  for (const auto& tri : ghostTriangles)
  {
    for (std::int32_t v : tri)
    {
      if (v >= static_cast<std::int32_t>(nNodes) && foreignOut[v - nNodes] < 0)
      {
        foreignOut[v - nNodes] = static_cast<vtkIdType>(nNodes + foreignUsed.size());
        foreignUsed.push_back(v - nNodes);
      }
    }
  }
  const std::size_t nOut = nNodes + foreignUsed.size();
  std::vector<arm::Vec2> xy = mesh.Points;
  std::vector<std::int32_t> markers = mesh.Markers;
  sizes.resize(nOut);
  xy.resize(nOut);
  markers.resize(nOut);
  vtkNew<vtkIdTypeArray> gids;
  gids->SetName("GlobalIds");
  gids->SetNumberOfValues(static_cast<vtkIdType>(nOut));
  vtkNew<vtkUnsignedCharArray> pointGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  pointGhosts->SetNumberOfValues(static_cast<vtkIdType>(nOut));
  for (std::size_t v = 0; v < nNodes; ++v)
  {
    const auto id = static_cast<vtkIdType>(v);
    gids->SetValue(id, pointIds[v]);
    pointGhosts->SetValue(id, rm.NodeOwner[v] == piece ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  for (std::size_t i = 0; i < foreignUsed.size(); ++i)
  {
    const ForeignPoint& p = foreign[foreignUsed[i]];
    const std::size_t v = nNodes + i;
    xy[v] = { p.X, p.Y };
    sizes[v] = p.Size;
    markers[v] = p.Marker;
    gids->SetValue(static_cast<vtkIdType>(v), p.Id);
    pointGhosts->SetValue(static_cast<vtkIdType>(v), vtkDataSetAttributes::DUPLICATEPOINT);
  }

  // Cells: this rank's triangles, then the ghosts.
  const std::size_t nOwn = mesh.Triangles.size();
  std::vector<std::array<std::int32_t, 3>> triangles = mesh.Triangles;
  for (const auto& tri : ghostTriangles)
  {
    std::array<std::int32_t, 3> local{};
    for (int k = 0; k < 3; ++k)
    {
      local[k] = tri[k] < static_cast<std::int32_t>(nNodes)
        ? tri[k]
        : static_cast<std::int32_t>(foreignOut[tri[k] - nNodes]);
    }
    triangles.push_back(local);
  }
  const auto nCells = static_cast<vtkIdType>(triangles.size());
  vtkNew<vtkIdTypeArray> cellGids;
  cellGids->SetName("GlobalIds");
  cellGids->SetNumberOfValues(nCells);
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  cellGhosts->SetNumberOfValues(nCells);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    const bool own = c < static_cast<vtkIdType>(nOwn);
    cellGids->SetValue(c, own ? cellIds[c] : ghostIds[c - nOwn]);
    cellGhosts->SetValue(c, own ? 0 : vtkDataSetAttributes::DUPLICATECELL);
  }
  writeTriangles({ xy, triangles, z0, &sizes, &markers }, 1, output);
  output->GetPointData()->SetGlobalIds(gids);
  output->GetCellData()->SetGlobalIds(cellGids);
  if (ghostLevels > 0)
  {
    output->GetPointData()->AddArray(pointGhosts);
    output->GetCellData()->AddArray(cellGhosts);
  }
  return true;
}

} // namespace arm_vtk
