// Loop nesting for generateMesh: a loop inside an even number of other loops
// bounds the domain from outside, one inside an odd number is a hole, so the
// loops' orientation and order in the input do not matter.
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <array>
#include <sstream>

namespace arm
{
namespace mesher
{
namespace
{

double signedArea(const std::vector<Vec2>& pts, const std::vector<std::int32_t>& loop)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 a = pts[loop[i]];
    const Vec2 b = pts[loop[(i + 1) % loop.size()]];
    sum += cross(a, b);
  }
  return 0.5 * sum;
}

// Exact crossing-number test; p must not lie on the loop.
bool insideLoop(const std::vector<Vec2>& pts, const std::vector<std::int32_t>& loop, Vec2 p)
{
  bool inside = false;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 u = pts[loop[i]];
    const Vec2 v = pts[loop[(i + 1) % loop.size()]];
    if ((u.y > p.y) != (v.y > p.y))
    {
      const int o = orient(u, v, p);
      if ((v.y > u.y && o > 0) || (v.y < u.y && o < 0))
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

} // namespace

bool domainLeftOf(const std::vector<double>& area, const std::vector<int>& depth, std::int32_t l)
{
  return (area[l] > 0.0) == (depth[l] % 2 == 0);
}

std::vector<char> domainLeftOfLoops(const BoundaryInput& in)
{
  const std::vector<Vec2>& pts = in.Points;
  std::vector<std::array<double, 4>> box(in.Loops.size(), { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL });
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    for (std::int32_t id : in.Loops[l])
    {
      auto& b = box[l];
      b = { std::min(b[0], pts[id].x), std::max(b[1], pts[id].x), std::min(b[2], pts[id].y),
        std::max(b[3], pts[id].y) };
    }
  }
  std::vector<double> area(in.Loops.size());
  std::vector<int> depth(in.Loops.size(), 0);
  std::vector<char> left(in.Loops.size(), 1);
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const Vec2 probe = pts[in.Loops[l][0]];
    for (std::size_t m = 0; m < in.Loops.size(); ++m)
    {
      const auto& b = box[m];
      const bool inBox = probe.x >= b[0] && probe.x <= b[1] && probe.y >= b[2] && probe.y <= b[3];
      if (m != l && inBox && insideLoop(pts, in.Loops[m], probe))
      {
        ++depth[l];
      }
    }
    area[l] = signedArea(pts, in.Loops[l]);
    left[l] = domainLeftOf(area, depth, static_cast<std::int32_t>(l)) ? 1 : 0;
  }
  return left;
}

std::string nestLoops(const BoundaryInput& in, const CheckedBoundary& boundary, LoopNesting& nesting)
{
  const std::vector<Vec2>& pts = in.Points;
  const std::vector<std::int32_t>& loopOf = boundary.LoopOf;
  // A loop's bounding box rules most pairs out at once.
  std::vector<std::array<double, 4>> loopBox(in.Loops.size(), { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL });
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    for (std::int32_t id : in.Loops[l])
    {
      auto& b = loopBox[l];
      b = { std::min(b[0], pts[id].x), std::max(b[1], pts[id].x), std::min(b[2], pts[id].y),
        std::max(b[3], pts[id].y) };
    }
  }
  std::vector<int>& depth = nesting.Depth;
  depth.assign(in.Loops.size(), 0);
  std::vector<double>& area = nesting.Area;
  area.assign(in.Loops.size(), 0.0);
  double& domainArea = nesting.DomainArea;
  domainArea = 0.0;
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    area[l] = signedArea(pts, in.Loops[l]);
    const Vec2 probe = pts[in.Loops[l][0]];
    for (std::size_t m = 0; m < in.Loops.size(); ++m)
    {
      const auto& b = loopBox[m];
      const bool inBox = probe.x >= b[0] && probe.x <= b[1] && probe.y >= b[2] && probe.y <= b[3];
      if (m != l && inBox && insideLoop(pts, in.Loops[m], probe))
      {
        ++depth[l];
      }
    }
    domainArea += (depth[l] % 2 == 0 ? 1.0 : -1.0) * std::fabs(area[l]);
  }
  if (!(domainArea > 0.0))
  {
    return "the loops enclose no area";
  }
  auto insideDomain = [&](Vec2 p) {
    int count = 0;
    for (const auto& loop : in.Loops)
    {
      count += insideLoop(pts, loop, p) ? 1 : 0;
    }
    return count % 2 == 1;
  };
  for (std::size_t c = 0; c < in.Constraints.size(); ++c)
  {
    const auto& line = in.Constraints[c];
    Vec2 probe = 0.5 * (pts[line[0]] + pts[line[1]]);
    for (std::int32_t id : line)
    {
      if (loopOf[id] < 0)
      {
        probe = pts[id];
        break;
      }
    }
    if (!insideDomain(probe))
    {
      std::ostringstream msg;
      msg << "constraint polyline " << c << " lies outside the domain near " << where(probe);
      return msg.str();
    }
  }
  return {};
}

} // namespace mesher
} // namespace arm
