#include "Parallel/RankMesher.h"

#include "Parallel/Decomposition.h"
#include "Parallel/MeshingInParts.h"
#include "Parallel/ThreadPool.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace arm
{

RankMesh meshRankParts(const BoundaryInput& in, const MesherOptions& options, const RankOptions& ro)
{
  RankMesh out;
  const int ranks = std::max(1, ro.Ranks);
  const int threads = std::max(1, ro.Threads);
  auto whole = [&out](const std::string& why) {
    out.Divided = false;
    out.Reason = why;
    out.Mesh = MeshResult();
    return std::move(out);
  };
  if (ranks < 2)
  {
    return whole("one rank");
  }
  parallel::PreparedParts prepared =
    parallel::prepareParts(in, options, ranks * threads, ro.MinTriangles);
  if (prepared.Kind == parallel::PreparedParts::BadInput)
  {
    out.Mesh = std::move(prepared.Checked);
    return out;
  }
  if (prepared.Kind == parallel::PreparedParts::Serial)
  {
    return whole(prepared.Reason);
  }
  const Decomposition& dec = prepared.Dec;
  const std::size_t nParts = dec.Parts.size();
  if (nParts < static_cast<std::size_t>(ranks))
  {
    std::ostringstream why;
    why << "the domain was cut into " << nParts << " parts for " << ranks << " ranks ("
        << dec.Shortfall << ")";
    return whole(why.str());
  }

  // A run of consecutive parts per rank: the parts whose middle of work
  // falls in the rank's share of it, and at least one each.
  double total = 0.0;
  for (const Subdomain& p : dec.Parts)
  {
    total += p.Work;
  }
  out.PartRank.assign(nParts, 0);
  double before = 0.0;
  for (std::size_t k = 0; k < nParts; ++k)
  {
    const double middle = total > 0.0 ? (before + 0.5 * dec.Parts[k].Work) / total
                                      : (static_cast<double>(k) + 0.5) / nParts;
    before += dec.Parts[k].Work;
    int r = std::clamp(static_cast<int>(middle * ranks), 0, ranks - 1);
    // Parts left must cover the ranks left; a rank never gets none.
    const int previous = k > 0 ? out.PartRank[k - 1] : -1;
    r = std::max(r, static_cast<int>(ranks - (nParts - k)));
    r = std::min(r, previous + 1);
    r = std::max(r, previous);
    out.PartRank[k] = r;
  }
  std::vector<std::size_t> mine;
  for (std::size_t k = 0; k < nParts; ++k)
  {
    if (out.PartRank[k] == ro.Rank)
    {
      mine.push_back(k);
    }
  }
  if (mine.empty())
  {
    return whole("no part for this rank");
  }

  // Who uses each shared point: its index among the used ones, the lowest
  // rank, and whether two ranks do (pinned: it must not move).
  const std::size_t nShared = dec.Points.size();
  std::vector<int> lowest(nShared, ranks);
  std::vector<int> highest(nShared, -1);
  for (std::size_t k = 0; k < nParts; ++k)
  {
    for (std::int32_t g : dec.Parts[k].GlobalPoint)
    {
      lowest[g] = std::min(lowest[g], out.PartRank[k]);
      highest[g] = std::max(highest[g], out.PartRank[k]);
    }
  }
  std::vector<std::int64_t> sharedIndex(nShared, -1);
  std::vector<char> pinned(nShared, 0);
  for (std::size_t g = 0; g < nShared; ++g)
  {
    if (highest[g] >= 0)
    {
      sharedIndex[g] = out.SharedPoints++;
      pinned[g] = lowest[g] != highest[g] ? 1 : 0;
    }
  }

  parallel::ProgressRelay relay;
  relay.Progress = options.Front.Progress;
  constexpr double MeshShare = 0.95;
  ThreadPool pool(static_cast<int>(std::min<std::size_t>(mine.size(), threads)));
  std::vector<MeshResult> results;
  if (!parallel::meshParts(dec, mine, options, MeshShare, pool, relay, results))
  {
    markAborted(out.Mesh);
    return out;
  }
  parallel::JoinedParts join =
    parallel::joinParts(in, options, dec, mine, results, pinned, ro.SeamRings, pool, relay, MeshShare);
  if (!join.Fallback.empty())
  {
    return whole(join.Fallback);
  }
  if (!join.Mesh.Ok)
  {
    out.Mesh = std::move(join.Mesh);
    return out;
  }
  out.Mesh = std::move(join.Mesh);
  const std::size_t nNodes = out.Mesh.Points.size();
  out.NodePart.assign(nNodes, -1);
  out.NodeIndex.assign(nNodes, -1);
  out.NodeOwner.assign(nNodes, ro.Rank);
  out.Border.assign(nNodes, 0);
  for (std::size_t g = 0; g < nShared; ++g)
  {
    const std::int32_t v = join.SharedNode[g];
    if (v >= 0)
    {
      out.NodeIndex[v] = sharedIndex[g];
      out.NodeOwner[v] = lowest[g];
      out.Border[v] = pinned[g];
    }
  }
  out.PartNodes.assign(nParts, 0);
  out.PartTriangles.assign(nParts, 0);
  out.TrianglePart.assign(out.Mesh.Triangles.size(), -1);
  out.TriangleIndex.assign(out.Mesh.Triangles.size(), -1);
  for (std::size_t i = 0; i < mine.size(); ++i)
  {
    const auto k = static_cast<std::int32_t>(mine[i]);
    out.PartNodes[k] = static_cast<std::int64_t>(join.NodeStart[i + 1] - join.NodeStart[i]);
    out.PartTriangles[k] = static_cast<std::int64_t>(join.TriangleStart[i + 1] - join.TriangleStart[i]);
    for (std::size_t v = join.NodeStart[i]; v < join.NodeStart[i + 1]; ++v)
    {
      out.NodePart[v] = k;
      out.NodeIndex[v] = static_cast<std::int64_t>(v - join.NodeStart[i]);
    }
    for (std::size_t t = join.TriangleStart[i]; t < join.TriangleStart[i + 1]; ++t)
    {
      out.TrianglePart[t] = k;
      out.TriangleIndex[t] = static_cast<std::int64_t>(t - join.TriangleStart[i]);
    }
  }
  relay.report(1.0);
  out.Divided = true;
  return out;
}

void rankGlobalIds(const RankMesh& mesh, const std::vector<std::int64_t>& partNodes,
  const std::vector<std::int64_t>& partTriangles, std::vector<std::int64_t>& pointIds,
  std::vector<std::int64_t>& cellIds)
{
  std::vector<std::int64_t> nodeOffset(partNodes.size() + 1, mesh.SharedPoints);
  std::vector<std::int64_t> triangleOffset(partTriangles.size() + 1, 0);
  for (std::size_t k = 0; k < partNodes.size(); ++k)
  {
    nodeOffset[k + 1] = nodeOffset[k] + partNodes[k];
    triangleOffset[k + 1] = triangleOffset[k] + partTriangles[k];
  }
  pointIds.resize(mesh.NodePart.size());
  for (std::size_t v = 0; v < mesh.NodePart.size(); ++v)
  {
    const std::int32_t k = mesh.NodePart[v];
    pointIds[v] = (k < 0 ? 0 : nodeOffset[k]) + mesh.NodeIndex[v];
  }
  cellIds.resize(mesh.TrianglePart.size());
  for (std::size_t t = 0; t < mesh.TrianglePart.size(); ++t)
  {
    cellIds[t] = triangleOffset[mesh.TrianglePart[t]] + mesh.TriangleIndex[t];
  }
}

std::vector<int> trianglePieces(
  const std::vector<Vec2>& points, const std::vector<std::array<std::int32_t, 3>>& triangles, int pieces)
{
  std::vector<int> piece(triangles.size(), 0);
  std::vector<Vec2> centre(triangles.size());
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
      const Vec2 c = centre[order[i]];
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

std::vector<int> triangleRings(std::size_t nodes,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<char>& seed,
  int rings)
{
  // reached[v]: the ring that first touched node v (0 for seeds).
  std::vector<int> reached(nodes, -1);
  for (std::size_t v = 0; v < nodes && v < seed.size(); ++v)
  {
    reached[v] = seed[v] ? 0 : -1;
  }
  std::vector<int> taken(triangles.size(), 0);
  for (int ring = 1; ring <= rings; ++ring)
  {
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      if (taken[t])
      {
        continue;
      }
      const auto& tri = triangles[t];
      bool touches = false;
      for (std::int32_t v : tri)
      {
        touches = touches || (reached[v] >= 0 && reached[v] < ring);
      }
      if (touches)
      {
        taken[t] = ring;
        for (std::int32_t v : tri)
        {
          if (reached[v] < 0)
          {
            reached[v] = ring;
          }
        }
      }
    }
  }
  return taken;
}

} // namespace arm
