// The first stage of generateMesh: the options, loops, constraints and
// points are checked, and a bad input gets an error that names what is wrong
// and where (the loop or point index, the coordinates in the user's frame).
#include "Common/Frame.h"
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <sstream>

namespace arm
{
namespace mesher
{
namespace
{

// Checks every pair of segments that share a bucket of a uniform grid.
std::string findCrossing(const std::vector<Vec2>& pts, const std::vector<Segment>& segs)
{
  if (segs.empty())
  {
    return {};
  }
  Vec2 lo = pts[segs[0].U];
  Vec2 hi = lo;
  double totalLength = 0.0;
  for (const Segment& s : segs)
  {
    for (Vec2 p : { pts[s.U], pts[s.V] })
    {
      lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
      hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
    }
    totalLength += dist(pts[s.U], pts[s.V]);
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double cell = std::max(totalLength / segs.size(), extent / 1024.0);
  const int nx = std::max(1, static_cast<int>((hi.x - lo.x) / cell) + 1);
  const int ny = std::max(1, static_cast<int>((hi.y - lo.y) / cell) + 1);
  std::vector<std::pair<std::int64_t, std::int32_t>> entries;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Vec2 a = pts[segs[k].U];
    const Vec2 b = pts[segs[k].V];
    const int x0 = std::min(nx - 1, static_cast<int>((std::min(a.x, b.x) - lo.x) / cell));
    const int x1 = std::min(nx - 1, static_cast<int>((std::max(a.x, b.x) - lo.x) / cell));
    const int y0 = std::min(ny - 1, static_cast<int>((std::min(a.y, b.y) - lo.y) / cell));
    const int y1 = std::min(ny - 1, static_cast<int>((std::max(a.y, b.y) - lo.y) / cell));
    for (int iy = y0; iy <= y1; ++iy)
    {
      for (int ix = x0; ix <= x1; ++ix)
      {
        entries.emplace_back(static_cast<std::int64_t>(iy) * nx + ix, static_cast<std::int32_t>(k));
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  for (std::size_t i = 0; i < entries.size();)
  {
    std::size_t j = i;
    while (j < entries.size() && entries[j].first == entries[i].first)
    {
      ++j;
    }
    for (std::size_t m = i; m < j; ++m)
    {
      for (std::size_t n = m + 1; n < j; ++n)
      {
        const Segment& s = segs[entries[m].second];
        const Segment& t = segs[entries[n].second];
        const int shared = (s.U == t.U || s.U == t.V) + (s.V == t.U || s.V == t.V);
        const Vec2 p = pts[s.U];
        const Vec2 q = pts[s.V];
        const Vec2 u = pts[t.U];
        const Vec2 v = pts[t.V];
        bool bad = false;
        if (shared == 2)
        {
          bad = true;
        }
        else if (shared == 1)
        {
          const std::int32_t common = (s.U == t.U || s.U == t.V) ? s.U : s.V;
          const Vec2 c = pts[common];
          const Vec2 sOther = common == s.U ? q : p;
          const Vec2 tOther = common == t.U ? v : u;
          bad = onSegment(c, sOther, tOther) || onSegment(c, tOther, sOther);
        }
        else
        {
          bad = segmentsIntersect(p, q, u, v);
        }
        if (bad)
        {
          std::ostringstream msg;
          msg << "boundary edges cross or overlap: " << where(p) << " - " << where(q) << " and "
              << where(u) << " - " << where(v);
          return msg.str();
        }
      }
    }
    i = j;
  }
  return {};
}

} // namespace

MeshResult fail(const std::string& message, Outcome code)
{
  MeshResult r;
  r.Code = code;
  r.Error = message;
  return r;
}

std::string where(Vec2 p)
{
  return describePoint(p);
}

std::string checkInput(const BoundaryInput& in, const MesherOptions& options, CheckedBoundary& boundary)
{
  const std::vector<Vec2>& pts = in.Points;
  const bool hasSizes = !in.Sizes.empty();
  if (!(options.TargetSize > 0.0) || !std::isfinite(options.TargetSize))
  {
    return "the target size must be a positive finite number";
  }
  if (!(options.Gradation > 1.0) || !std::isfinite(options.Gradation))
  {
    return "the gradation must be a finite number larger than 1";
  }
  if (hasSizes && in.Sizes.size() != pts.size())
  {
    return "the size array must have one value per point";
  }
  if (in.Loops.empty())
  {
    return "the input has no closed boundary loop";
  }
  if (in.ControlSizes.size() != in.ControlPoints.size())
  {
    return "each control point needs one size";
  }

  // Which points are used, by which loop, and the segments.
  std::vector<std::int32_t>& loopOf = boundary.LoopOf;
  loopOf.assign(pts.size(), -1);
  std::vector<char> used(pts.size(), 0);
  std::vector<Segment>& segs = boundary.Segments;
  segs.clear();
  const auto nLoops = static_cast<std::int32_t>(in.Loops.size());
  boundary.LoopCount = nLoops;
  auto checkIndex = [&](std::int32_t id, const char* what, std::size_t which) -> std::string {
    if (id < 0 || static_cast<std::size_t>(id) >= pts.size())
    {
      std::ostringstream msg;
      msg << what << " " << which << " refers to point " << id << ", which does not exist";
      return msg.str();
    }
    return {};
  };
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    if (loop.size() < 3)
    {
      std::ostringstream msg;
      msg << "loop " << l << " has " << loop.size() << " vertices; a closed loop needs at least 3";
      return msg.str();
    }
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const std::string bad = checkIndex(loop[i], "loop", l);
      if (!bad.empty())
      {
        return bad;
      }
      if (loopOf[loop[i]] >= 0)
      {
        std::ostringstream msg;
        msg << "the point " << where(pts[loop[i]]) << " is used twice by loops " << loopOf[loop[i]]
            << " and " << l << "; loops must be simple and must not touch";
        return msg.str();
      }
      loopOf[loop[i]] = static_cast<std::int32_t>(l);
      used[loop[i]] = 1;
    }
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const bool keep = l < in.KeptLoopEdges.size() && i < in.KeptLoopEdges[l].size() &&
        in.KeptLoopEdges[l][i] != 0;
      segs.push_back({ loop[i], loop[(i + 1) % loop.size()], static_cast<std::int32_t>(l), keep });
    }
  }
  for (std::size_t c = 0; c < in.Constraints.size(); ++c)
  {
    const auto& line = in.Constraints[c];
    if (line.size() < 2)
    {
      std::ostringstream msg;
      msg << "constraint polyline " << c << " has fewer than 2 vertices";
      return msg.str();
    }
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const std::string bad = checkIndex(line[i], "constraint", c);
      if (!bad.empty())
      {
        return bad;
      }
      used[line[i]] = 1;
      if (i + 1 < line.size())
      {
        if (line[i] == line[i + 1])
        {
          std::ostringstream msg;
          msg << "constraint " << c << " has a zero-length edge at " << where(pts[line[i]]);
          return msg.str();
        }
        segs.push_back({ line[i], line[i + 1], nLoops + static_cast<std::int32_t>(c) });
      }
    }
  }

  // Coordinates and sizes of every used point.
  std::vector<std::int32_t>& usedIds = boundary.UsedIds;
  usedIds.clear();
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    if (!used[i])
    {
      continue;
    }
    usedIds.push_back(static_cast<std::int32_t>(i));
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y))
    {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate " << where(pts[i]);
      return msg.str();
    }
    if (hasSizes && (!(in.Sizes[i] > 0.0) || !std::isfinite(in.Sizes[i])))
    {
      std::ostringstream msg;
      msg << "the size at point " << i << " " << where(pts[i]) << " is " << in.Sizes[i]
          << "; sizes must be positive and finite";
      return msg.str();
    }
  }
  for (std::size_t i = 0; i < in.ControlPoints.size(); ++i)
  {
    const Vec2 p = in.ControlPoints[i];
    const double h = in.ControlSizes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !(h > 0.0) || !std::isfinite(h))
    {
      std::ostringstream msg;
      msg << "control point " << i << " " << where(p) << " with size " << h
          << " needs finite coordinates and a positive finite size";
      return msg.str();
    }
  }
  {
    std::vector<std::int32_t> order = usedIds;
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
      return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
    });
    for (std::size_t k = 1; k < order.size(); ++k)
    {
      const Vec2 a = pts[order[k - 1]];
      const Vec2 b = pts[order[k]];
      if (a.x == b.x && a.y == b.y)
      {
        std::ostringstream msg;
        msg << "points " << order[k - 1] << " and " << order[k] << " coincide at " << where(a);
        return msg.str();
      }
    }
  }
  return findCrossing(pts, segs);
}

// What is wrong with the background mesh (empty when fine).
std::string checkBackground(const BoundaryInput& in)
{
  const std::size_t n = in.BackgroundPoints.size();
  if (in.BackgroundPointSizes.size() != n)
  {
    return "the background mesh needs one size per point";
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const double h = in.BackgroundPointSizes[i];
    if (!(h > 0.0) || !std::isfinite(h) || !std::isfinite(in.BackgroundPoints[i].x) ||
      !std::isfinite(in.BackgroundPoints[i].y))
    {
      std::ostringstream msg;
      msg << "background point " << i << " " << where(in.BackgroundPoints[i]) << " has size " << userLength(h)
          << "; it needs finite coordinates and a positive finite size";
      return msg.str();
    }
  }
  for (const auto& t : in.BackgroundTriangles)
  {
    for (std::int32_t v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        return "a background triangle refers to a point that does not exist";
      }
    }
  }
  return {};
}

} // namespace mesher
} // namespace arm
