// The valid fuzz domains: the families (stars, grid walks, channels, spikes,
// holes and islands, constraints, multi-scale sizes), their scales and places,
// and checkShape, the exact test that randomValidCase draws again until the
// domain passes.
#include "FuzzCases.h"
#include "FuzzDraw.h"
#include "MesherCases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace armfuzz
{
namespace
{
using arm::Vec2;
using Loop = std::vector<Vec2>;

double signedArea(const Loop& loop)
{
  double s = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    s += arm::cross(loop[i] - loop[0], loop[(i + 1) % loop.size()] - loop[0]);
  }
  return 0.5 * s;
}

Loop oriented(Loop loop, bool counterClockwise)
{
  if ((signedArea(loop) > 0.0) != counterClockwise)
  {
    std::reverse(loop.begin(), loop.end());
  }
  return loop;
}

// Exact: whether p lies inside the loop (p on no edge of it).
bool inside(const Loop& loop, Vec2 p)
{
  bool in = false;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 a = loop[i];
    const Vec2 b = loop[(i + 1) % loop.size()];
    if ((a.y > p.y) != (b.y > p.y))
    {
      const int o = arm::orient(a, b, p);
      if (b.y > a.y ? o > 0 : o < 0)
      {
        in = !in;
      }
    }
  }
  return in;
}

// A star-shaped loop about c: n vertices at radii in [rMin, 1] of r, at the
// angles of armtest::starAngles.
Loop starLoop(Draw& d, Vec2 c, double r, int n, bool spiky, double rMin)
{
  const std::vector<double> angles = armtest::starAngles(n, spiky, [&d] { return d.u(); });
  Loop loop;
  for (double a : angles)
  {
    const double rr = r * d.range(rMin, 1.0);
    loop.push_back({ c.x + rr * std::cos(a), c.y + rr * std::sin(a) });
  }
  return loop;
}

// The outline of a self-avoiding walk of grid cells (cell side 1, a cell
// touching none of the earlier ones but its predecessor), counter-clockwise.
Loop walkLoop(Draw& d, int steps)
{
  std::vector<std::pair<int, int>> cells{ { 0, 0 } };
  std::set<std::pair<int, int>> taken{ { 0, 0 } };
  const int dx[4] = { 1, 0, -1, 0 };
  const int dy[4] = { 0, 1, 0, -1 };
  for (int s = 0; s < steps; ++s)
  {
    const auto [x, y] = cells.back();
    bool moved = false;
    const int first = d.pick(4);
    for (int k = 0; k < 4 && !moved; ++k)
    {
      const int nx = x + dx[(first + k) % 4];
      const int ny = y + dy[(first + k) % 4];
      bool free = true;
      for (int ax = -1; ax <= 1 && free; ++ax)
      {
        for (int ay = -1; ay <= 1 && free; ++ay)
        {
          const std::pair<int, int> near{ nx + ax, ny + ay };
          if (!taken.count(near))
          {
            continue;
          }
          // Only the last two cells may touch the new one.
          const std::size_t n = cells.size();
          free = near == cells[n - 1] || (n >= 2 && near == cells[n - 2]);
        }
      }
      if (free)
      {
        cells.push_back({ nx, ny });
        taken.insert({ nx, ny });
        moved = true;
      }
    }
    if (!moved)
    {
      break;
    }
  }
  // Boundary edges: each cell's counter-clockwise edges whose reverse is not there.
  std::map<std::pair<int, int>, std::pair<int, int>> next;
  std::set<std::array<int, 4>> edges;
  for (const auto& [x, y] : cells)
  {
    const int c[4][2] = { { x, y }, { x + 1, y }, { x + 1, y + 1 }, { x, y + 1 } };
    for (int k = 0; k < 4; ++k)
    {
      edges.insert({ c[k][0], c[k][1], c[(k + 1) % 4][0], c[(k + 1) % 4][1] });
    }
  }
  for (const auto& e : edges)
  {
    if (!edges.count({ e[2], e[3], e[0], e[1] }))
    {
      next[{ e[0], e[1] }] = { e[2], e[3] };
    }
  }
  Loop loop;
  const auto start = next.begin()->first;
  auto at = start;
  do
  {
    loop.push_back({ static_cast<double>(at.first), static_cast<double>(at.second) });
    at = next[at];
  } while (at != start && loop.size() <= next.size());
  // Straight runs: keep their middle vertices only sometimes.
  Loop kept;
  const bool keepCollinear = d.chance(0.3);
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 a = loop[(i + loop.size() - 1) % loop.size()];
    const Vec2 b = loop[(i + 1) % loop.size()];
    if (keepCollinear || arm::orient(a, loop[i], b) != 0)
    {
      kept.push_back(loop[i]);
    }
  }
  return kept;
}

// Two unit squares joined by a channel (width w, length len, walls tapering
// by `taper` of w), optionally with a thin spike of `spikeDeg` degrees rising
// next to the channel's mouth; rotated by `turn`.
Loop channelLoop(double w, double len, double cy, double taper, double spikeDeg, double turn)
{
  const double y0 = cy - w / 2;
  const double y1 = cy + w / 2;
  const double t = taper * w / 2;
  Loop loop{ { 0, 0 } };
  if (spikeDeg > 0.0)
  {
    const double height = 0.8 * cy;
    const double half = height * std::tan(0.5 * spikeDeg * M_PI / 180.0);
    const double x = 0.85; // the base stays within the left square below 20 degrees
    loop.insert(loop.end(), { { x - half, 0 }, { x, height }, { x + half, 0 } });
  }
  loop.insert(loop.end(), { { 1, 0 }, { 1, y0 }, { 1 + len, y0 + t }, { 1 + len, 0 },
    { 2 + len, 0 }, { 2 + len, 1 }, { 1 + len, 1 }, { 1 + len, y1 - t }, { 1, y1 }, { 1, 1 },
    { 0, 1 } });
  const double c = std::cos(turn);
  const double s = std::sin(turn);
  for (Vec2& p : loop)
  {
    p = { c * p.x - s * p.y, s * p.x + c * p.y };
  }
  return loop;
}

// A bump of height `depth` (negative: a notch) on the edge a-b of the loop
// after vertex i: multi-scale detail on one wall.
void addBump(Loop& loop, std::size_t i, double width, double depth)
{
  const Vec2 a = loop[i];
  const Vec2 b = loop[(i + 1) % loop.size()];
  const double len = arm::dist(a, b);
  if (!(width < 0.5 * len))
  {
    return;
  }
  const Vec2 t = (1.0 / len) * (b - a);
  const Vec2 n{ -t.y, t.x }; // left of a->b: into the domain of a counter-clockwise loop
  const Vec2 m = 0.5 * (a + b);
  const Loop bump{ m - (0.5 * width) * t, m - (0.5 * width) * t + depth * n,
    m + (0.5 * width) * t + depth * n, m + (0.5 * width) * t };
  loop.insert(loop.begin() + static_cast<std::ptrdiff_t>(i) + 1, bump.begin(), bump.end());
}

// A random polyline inside the disc of radius r about c.
std::vector<Vec2> constraintLine(Draw& d, Vec2 c, double r)
{
  std::vector<Vec2> line;
  const double a0 = 2.0 * M_PI * d.u();
  const double rho = r * std::sqrt(d.u());
  line.push_back({ c.x + rho * std::cos(a0), c.y + rho * std::sin(a0) });
  const int n = 1 + d.pick(6);
  double heading = 2.0 * M_PI * d.u();
  for (int i = 0; i < n; ++i)
  {
    heading += d.chance(0.3) ? d.range(-2.9, 2.9) : d.range(-0.6, 0.6);
    const double step = r * d.range(0.1, 0.5);
    const Vec2 p{ line.back().x + step * std::cos(heading), line.back().y + step * std::sin(heading) };
    if (arm::dist(p, c) > r)
    {
      break;
    }
    line.push_back(p);
  }
  if (line.size() < 2)
  {
    line.push_back({ line[0].x + 0.3 * r, line[0].y });
  }
  return line;
}

void transform(armtest::Shape& s, arm::MesherOptions& o, double scale, Vec2 offset)
{
  auto move = [&](Vec2& p) { p = { offset.x + scale * p.x, offset.y + scale * p.y }; };
  for (auto& loop : s.Loops)
  {
    std::for_each(loop.begin(), loop.end(), move);
  }
  for (auto& line : s.Constraints)
  {
    std::for_each(line.begin(), line.end(), move);
  }
  std::for_each(s.ControlPoints.begin(), s.ControlPoints.end(), move);
  for (auto* sizes : { &s.Sizes, &s.ConstraintSizes })
  {
    for (auto& v : *sizes)
    {
      for (double& h : v)
      {
        h *= scale;
      }
    }
  }
  for (double& h : s.ControlSizes)
  {
    h *= scale;
  }
  o.TargetSize *= scale;
}

// Per-vertex sizes: uniform at h, or spread over a factor `spread` below h.
void drawSizes(Draw& d, armtest::Shape& s, double h, double spread)
{
  s.Sizes.clear();
  s.ConstraintSizes.clear();
  for (const auto& loop : s.Loops)
  {
    std::vector<double> v;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      v.push_back(h / d.logRange(1.0, spread));
    }
    s.Sizes.push_back(v);
  }
  for (const auto& line : s.Constraints)
  {
    std::vector<double> v;
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      v.push_back(h / d.logRange(1.0, spread));
    }
    s.ConstraintSizes.push_back(v);
  }
}

// The domain before scaling: kind, shape and a target size.
ValidCase drawDomain(Draw& d)
{
  ValidCase c;
  armtest::Shape& s = c.Shape;
  double h = 0.1;
  double coreRadius = 0.0; // a disc about the origin inside the domain, for holes and constraints
  switch (d.pick(4))
  {
    case 0:
    {
      const bool spiky = d.chance(0.4);
      c.Kind = spiky ? "spiky-star" : "star";
      s.Loops.push_back(starLoop(d, { 0, 0 }, 1.0, 5 + d.pick(40), spiky, 0.6));
      h = d.logRange(0.03, 0.2);
      // The disc of radius 0.5 is inside when no angular gap exceeds 2 acos(0.5 / 0.6).
      bool convexEnough = true;
      const Loop& outer = s.Loops[0];
      for (std::size_t i = 0; i < outer.size(); ++i)
      {
        const Vec2 a = outer[i];
        const Vec2 b = outer[(i + 1) % outer.size()];
        double gap = std::atan2(arm::cross(a, b), arm::dot(a, b));
        convexEnough = convexEnough && gap > 0.0 && gap < 2.0 * std::acos(0.5 / 0.6);
      }
      coreRadius = convexEnough ? 0.45 : 0.0;
      break;
    }
    case 1:
    {
      c.Kind = "walk";
      s.Loops.push_back(walkLoop(d, 4 + d.pick(30)));
      h = d.logRange(0.15, 1.2);
      break;
    }
    case 2:
    {
      h = d.logRange(0.02, 0.1);
      const double frac = d.logRange(1e-4, 3.0);
      const double spike = d.chance(0.4) ? d.logRange(0.5, 20.0) : 0.0;
      c.Kind = spike > 0.0 ? "channel-spike" : "channel";
      s.Loops.push_back(channelLoop(frac * h, d.logRange(0.01, 1.0), d.range(0.2, 0.8),
        d.chance(0.3) ? d.range(-0.9, 0.9) : 0.0, spike, d.chance(0.5) ? 2.0 * M_PI * d.u() : 0.0));
      break;
    }
    default:
    {
      c.Kind = "multiscale-star";
      Loop outer = starLoop(d, { 0, 0 }, 1.0, 5 + d.pick(12), false, 0.8);
      outer = oriented(outer, true);
      const int bumps = 1 + d.pick(3);
      for (int b = 0; b < bumps; ++b)
      {
        const std::size_t i = static_cast<std::size_t>(d.pick(static_cast<int>(outer.size())));
        const double width = d.logRange(1e-3, 0.2);
        addBump(outer, i, width, (d.chance(0.5) ? 1.0 : -1.0) * width * d.logRange(0.2, 5.0));
      }
      s.Loops.push_back(outer);
      h = d.logRange(0.03, 0.2);
      coreRadius = 0.35;
    }
  }
  s.Loops[0] = oriented(s.Loops[0], true);
  // Holes (with islands) and constraints inside the core disc.
  if (coreRadius > 0.0)
  {
    const int holes = d.pick(4);
    std::vector<std::pair<Vec2, double>> placed;
    for (int k = 0; k < holes; ++k)
    {
      const double r = d.range(0.04, 0.12);
      const double rho = (coreRadius - r) * d.u();
      const double phi = 2.0 * M_PI * d.u();
      const Vec2 at{ rho * std::cos(phi), rho * std::sin(phi) };
      bool apart = true;
      for (const auto& p : placed)
      {
        apart = apart && arm::dist(p.first, at) > p.second + r + d.logRange(1e-4, 0.05);
      }
      if (!apart)
      {
        continue;
      }
      placed.emplace_back(at, r);
      s.Loops.push_back(oriented(d.chance(0.5) ? armtest::circleLoop(at.x, at.y, r, 6 + d.pick(20), true)
                                               : starLoop(d, at, r, 5 + d.pick(12), false, 0.6),
        false));
      if (r > 0.07 && d.chance(0.4))
      {
        c.Kind += "+island";
        s.Loops.push_back(oriented(armtest::circleLoop(at.x, at.y, 0.4 * r, 5 + d.pick(10), false), true));
      }
    }
    if (!placed.empty())
    {
      c.Kind += "+holes";
    }
    if (d.chance(0.35))
    {
      const int lines = 1 + d.pick(2);
      for (int k = 0; k < lines; ++k)
      {
        armtest::Shape trial = s;
        trial.Constraints.push_back(constraintLine(d, { 0, 0 }, coreRadius));
        if (checkShape(trial).empty())
        {
          s = trial;
        }
      }
      if (!s.Constraints.empty())
      {
        c.Kind += "+constraints";
      }
    }
  }
  if (d.chance(0.3))
  {
    drawSizes(d, s, h, d.logRange(1.5, 30.0));
    c.Kind += "+sizes";
  }
  if (d.chance(0.15) && coreRadius > 0.0)
  {
    s.ControlPoints.push_back({ 0.3 * coreRadius, -0.2 * coreRadius });
    s.ControlSizes.push_back(h / d.logRange(2.0, 10.0));
    c.Kind += "+control";
  }
  c.Options.TargetSize = h;
  if (d.chance(0.25))
  {
    c.Options.Gradation = d.range(1.1, 2.0);
  }
  if (d.chance(0.2))
  {
    c.Options.OptimizePasses = 0;
    c.Kind += "+front-alone";
  }
  c.Options.Front.MaxTriangles = 400000;
  return c;
}

// Near-degenerate scales and places.
void drawPlace(Draw& d, ValidCase& c)
{
  double scale = 1.0;
  Vec2 offset{ 0.0, 0.0 };
  switch (d.pick(6))
  {
    case 0:
      scale = 1e-6;
      c.Kind += "@1e-6";
      break;
    case 1:
      scale = 1e6;
      c.Kind += "@1e6";
      break;
    case 2:
      // Up to 1e4 extents away (a 100 m domain in UTM coordinates): at 1e7
      // the split nodes' rounding to the user's coordinates alone moves the
      // area by 1e-10 of it, beyond the checker's 1e-12.
      scale = d.logRange(1e-3, 1e3);
      offset = { d.range(-1e4, 1e4), d.range(-1e4, 1e4) };
      offset = { offset.x * scale, offset.y * scale };
      c.Kind += "@far";
      break;
    default:
      break;
  }
  if (scale != 1.0 || offset.x != 0.0)
  {
    transform(c.Shape, c.Options, scale, offset);
  }
}

std::vector<std::array<Vec2, 2>> segmentsOf(const armtest::Shape& s, std::vector<std::array<int, 3>>& who)
{
  std::vector<std::array<Vec2, 2>> segs;
  for (std::size_t l = 0; l < s.Loops.size(); ++l)
  {
    const auto& loop = s.Loops[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      segs.push_back({ loop[i], loop[(i + 1) % loop.size()] });
      who.push_back({ static_cast<int>(l), static_cast<int>(i), static_cast<int>(loop.size()) });
    }
  }
  for (std::size_t c = 0; c < s.Constraints.size(); ++c)
  {
    const auto& line = s.Constraints[c];
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      segs.push_back({ line[i], line[i + 1] });
      who.push_back({ static_cast<int>(s.Loops.size() + c), static_cast<int>(i), -1 });
    }
  }
  return segs;
}
} // namespace

std::string checkShape(const armtest::Shape& s)
{
  std::ostringstream err;
  std::set<std::pair<double, double>> seen;
  auto point = [&](Vec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
    {
      return false;
    }
    return seen.insert({ p.x, p.y }).second;
  };
  for (const auto& loop : s.Loops)
  {
    if (loop.size() < 3)
    {
      return "a loop has fewer than 3 vertices";
    }
    for (Vec2 p : loop)
    {
      if (!point(p))
      {
        return "a loop vertex is repeated or not finite";
      }
    }
  }
  for (const auto& line : s.Constraints)
  {
    for (Vec2 p : line)
    {
      if (!point(p))
      {
        return "a constraint vertex is repeated or not finite";
      }
    }
  }
  std::vector<std::array<int, 3>> who;
  const auto segs = segmentsOf(s, who);
  for (std::size_t i = 0; i < segs.size(); ++i)
  {
    for (std::size_t j = i + 1; j < segs.size(); ++j)
    {
      const auto& a = segs[i];
      const auto& b = segs[j];
      if (std::max(a[0].x, a[1].x) < std::min(b[0].x, b[1].x) ||
        std::max(b[0].x, b[1].x) < std::min(a[0].x, a[1].x) ||
        std::max(a[0].y, a[1].y) < std::min(b[0].y, b[1].y) ||
        std::max(b[0].y, b[1].y) < std::min(a[0].y, a[1].y))
      {
        continue;
      }
      // Neighbours along one loop or line share one vertex and must not fold back.
      const bool sameOwner = who[i][0] == who[j][0];
      const int di = who[j][1] - who[i][1];
      const bool closing = who[i][2] > 0 && di == who[i][2] - 1;
      if (sameOwner && (di == 1 || closing))
      {
        const Vec2 p = closing ? a[1] : a[0];
        const Vec2 v = closing ? a[0] : a[1]; // shared
        const Vec2 q = closing ? b[0] : b[1];
        if (arm::orient(p, v, q) == 0 && arm::dot(p - v, q - v) > 0.0)
        {
          err << "two neighbouring edges fold back at (" << v.x << ", " << v.y << ")";
          return err.str();
        }
        continue;
      }
      if (arm::segmentsIntersect(a[0], a[1], b[0], b[1]))
      {
        err << "edges from (" << a[0].x << ", " << a[0].y << ") and (" << b[0].x << ", " << b[0].y
            << ") meet";
        return err.str();
      }
    }
  }
  // Orientation from nesting, and constraints inside the domain.
  for (std::size_t l = 0; l < s.Loops.size(); ++l)
  {
    int depth = 0;
    for (std::size_t m = 0; m < s.Loops.size(); ++m)
    {
      depth += m != l && inside(s.Loops[m], s.Loops[l][0]) ? 1 : 0;
    }
    if ((signedArea(s.Loops[l]) > 0.0) != (depth % 2 == 0))
    {
      return "a loop does not have the domain on its left";
    }
  }
  for (const auto& line : s.Constraints)
  {
    int count = 0;
    for (const auto& loop : s.Loops)
    {
      count += inside(loop, line[0]) ? 1 : 0;
    }
    if (count % 2 == 0)
    {
      return "a constraint lies outside the domain";
    }
  }
  return {};
}

ValidCase randomValidCase(std::uint64_t seed)
{
  for (std::uint64_t attempt = 0;; ++attempt)
  {
    Draw d(seed * 1000 + attempt);
    ValidCase c = drawDomain(d);
    drawPlace(d, c);
    if (checkShape(c.Shape).empty())
    {
      return c;
    }
  }
}

} // namespace armfuzz
