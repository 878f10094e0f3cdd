#include "FuzzCases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace armfuzz
{
namespace
{
using arm::Vec2;
using Loop = std::vector<Vec2>;

class Draw
{
public:
  explicit Draw(std::uint64_t seed)
    : Rng(seed * 0x9E3779B97F4A7C15ull + 12345)
  {
  }
  double u() { return std::uniform_real_distribution<double>(0.0, 1.0)(this->Rng); }
  double range(double lo, double hi) { return lo + (hi - lo) * this->u(); }
  double logRange(double lo, double hi) { return lo * std::pow(hi / lo, this->u()); }
  int pick(int n) { return static_cast<int>(this->Rng() % static_cast<std::uint64_t>(n)); }
  bool chance(double p) { return this->u() < p; }

private:
  std::mt19937_64 Rng;
};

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

// A star-shaped loop about c: n vertices at radii in [rMin, rMax] of r, with
// jittered or fully random angles (spikes); gaps wider than 0.9 pi get a vertex.
Loop starLoop(Draw& d, Vec2 c, double r, int n, bool spiky, double rMin)
{
  std::vector<double> angles;
  for (int i = 0; i < n; ++i)
  {
    angles.push_back(spiky ? 2.0 * M_PI * d.u() : 2.0 * M_PI * (i + 0.8 * d.u()) / n);
  }
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
  for (std::size_t i = 0; i < angles.size(); ++i)
  {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2.0 * M_PI;
    if (next - angles[i] > 0.9 * M_PI)
    {
      angles.insert(angles.begin() + static_cast<std::ptrdiff_t>(i) + 1, 0.5 * (angles[i] + next));
    }
  }
  std::sort(angles.begin(), angles.end());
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

std::string hex(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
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

BadCase randomBadCase(std::uint64_t seed)
{
  Draw d(seed ^ 0xBADC0FFEEull);
  const ValidCase base = randomValidCase(seed + 7777777);
  BadCase b;
  b.Input = armtest::toInput(base.Shape);
  b.Options = base.Options;
  arm::BoundaryInput& in = b.Input;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto outer = in.Loops[0];
  Vec2 lo = in.Points[outer[0]];
  Vec2 hi = lo;
  for (auto id : outer)
  {
    lo = { std::min(lo.x, in.Points[id].x), std::min(lo.y, in.Points[id].y) };
    hi = { std::max(hi.x, in.Points[id].x), std::max(hi.y, in.Points[id].y) };
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  auto addPoint = [&](Vec2 p, double h) {
    in.Points.push_back(p);
    if (!in.Sizes.empty())
    {
      in.Sizes.push_back(h);
    }
    return static_cast<std::int32_t>(in.Points.size() - 1);
  };
  auto anyId = [&]() { return outer[static_cast<std::size_t>(d.pick(static_cast<int>(outer.size())))]; };
  auto ensureSizes = [&]() {
    if (in.Sizes.empty())
    {
      in.Sizes.assign(in.Points.size(), b.Options.TargetSize);
    }
  };
  switch (d.pick(22))
  {
    case 0:
      b.Kind = "open-loop";
      in.Loops[0].resize(2);
      break;
    case 1:
      b.Kind = "loops-as-polylines";
      for (auto loop : in.Loops)
      {
        in.Constraints.push_back(loop);
      }
      in.Loops.clear();
      break;
    case 2:
    {
      b.Kind = "self-intersection";
      // A loop in one edge a-b: a, (0.75, e), (0.5, -e), (0.25, e), b along
      // and across it, whose first and third new edges cross.
      const std::size_t i = static_cast<std::size_t>(d.pick(static_cast<int>(outer.size())));
      const Vec2 a = in.Points[outer[i]];
      const Vec2 t = in.Points[outer[(i + 1) % outer.size()]] - a;
      const Vec2 n = 0.01 * Vec2{ -t.y, t.x };
      auto& loop = in.Loops[0];
      loop.insert(loop.begin() + static_cast<std::ptrdiff_t>(i) + 1,
        { addPoint(a + 0.75 * t + n, b.Options.TargetSize), addPoint(a + 0.5 * t - n, b.Options.TargetSize),
          addPoint(a + 0.25 * t + n, b.Options.TargetSize) });
      break;
    }
    case 3:
    {
      b.Kind = "crossing-loops";
      std::vector<std::int32_t> copy;
      // A copy moved by less than the domain's width: the two boundaries
      // cross, since neither can hold the other (equal areas).
      const Vec2 shift{ 0.0137 * extent, 0.0071 * extent };
      for (auto id : outer)
      {
        copy.push_back(addPoint(in.Points[id] + shift, b.Options.TargetSize));
      }
      in.Loops.push_back(copy);
      break;
    }
    case 4:
    {
      b.Kind = "coincident-points";
      const Vec2 p = in.Points[anyId()];
      const double r = 0.05 * extent;
      std::vector<std::int32_t> hole{ addPoint(p, b.Options.TargetSize),
        addPoint({ p.x + r, p.y + 2 * r }, b.Options.TargetSize),
        addPoint({ p.x - r, p.y + 2 * r }, b.Options.TargetSize) };
      in.Loops.push_back(hole);
      break;
    }
    case 5:
    {
      b.Kind = "shared-vertex";
      const std::int32_t v = anyId();
      const Vec2 p = in.Points[v];
      const Vec2 m = 0.5 * (lo + hi);
      in.Loops.push_back({ v, addPoint(0.5 * (p + m), b.Options.TargetSize),
        addPoint(0.5 * (p + m) + Vec2{ 0.01 * extent, 0.0 }, b.Options.TargetSize) });
      break;
    }
    case 6:
      b.Kind = "nan-coordinate";
      in.Points[anyId()].x = nan;
      break;
    case 7:
      b.Kind = "inf-coordinate";
      in.Points[anyId()].y = d.chance(0.5) ? inf : -inf;
      break;
    case 8:
    {
      const double bad[4] = { 0.0, -b.Options.TargetSize, nan, inf };
      const int k = d.pick(4);
      b.Kind = std::string("vertex-size-") + (k == 0 ? "zero" : k == 1 ? "negative" : k == 2 ? "nan" : "inf");
      ensureSizes();
      in.Sizes[anyId()] = bad[k];
      break;
    }
    case 9:
    {
      const double bad[4] = { 0.0, -1.0, nan, inf };
      const int k = d.pick(4);
      b.Kind = std::string("target-size-") + (k == 0 ? "zero" : k == 1 ? "negative" : k == 2 ? "nan" : "inf");
      in.Sizes.clear();
      b.Options.TargetSize = bad[k] * (k == 1 ? b.Options.TargetSize : 1.0);
      break;
    }
    case 10:
      b.Kind = "target-size-above-domain";
      in.Sizes.clear();
      b.Options.TargetSize = extent * d.range(1.01, 100.0);
      break;
    case 11:
    {
      const double bad[3] = { 1.0, 0.5, nan };
      b.Kind = "bad-gradation";
      b.Options.Gradation = bad[d.pick(3)];
      break;
    }
    case 12:
      b.Kind = "index-out-of-range";
      in.Loops[0][static_cast<std::size_t>(d.pick(static_cast<int>(outer.size())))] =
        d.chance(0.5) ? -1 : static_cast<std::int32_t>(in.Points.size() + d.pick(5));
      break;
    case 13:
    {
      b.Kind = "constraint-outside";
      const Vec2 far{ hi.x + extent, hi.y + extent };
      in.Constraints.push_back({ addPoint(far, b.Options.TargetSize),
        addPoint(far + Vec2{ 0.1 * extent, 0.0 }, b.Options.TargetSize) });
      break;
    }
    case 14:
    {
      b.Kind = "constraint-crossing-boundary";
      const Vec2 m = 0.5 * (lo + hi);
      in.Constraints.push_back({ addPoint(m + Vec2{ 0.013 * extent, 0.007 * extent }, b.Options.TargetSize),
        addPoint({ hi.x + extent, m.y }, b.Options.TargetSize) });
      break;
    }
    case 15:
      b.Kind = "size-count";
      ensureSizes();
      in.Sizes.resize(in.Sizes.size() + (d.chance(0.5) ? 1 : 0) - (d.chance(0.5) ? 2 : 0));
      if (in.Sizes.size() == in.Points.size())
      {
        in.Sizes.pop_back();
      }
      break;
    case 16:
    {
      const int k = d.pick(3);
      b.Kind = k == 0 ? "control-size-count" : k == 1 ? "control-size-nan" : "control-point-inf";
      const Vec2 m = 0.5 * (lo + hi);
      in.ControlPoints.push_back(k == 2 ? Vec2{ inf, m.y } : m);
      if (k != 0)
      {
        in.ControlSizes.push_back(k == 1 ? nan : b.Options.TargetSize);
      }
      else
      {
        in.ControlSizes.clear();
      }
      break;
    }
    case 17:
      b.Kind = "short-constraint";
      in.Constraints.push_back({ anyId() });
      break;
    case 18:
    {
      b.Kind = "zero-length-constraint-edge";
      const Vec2 m = 0.5 * (lo + hi);
      const std::int32_t v = addPoint(m + Vec2{ 0.011 * extent, 0.003 * extent }, b.Options.TargetSize);
      in.Constraints.push_back({ v, v });
      break;
    }
    case 19:
    {
      b.Kind = "collinear-loop";
      const Vec2 p = in.Points[outer[0]];
      const Vec2 q = in.Points[outer[1]];
      in.Loops = { { outer[0], outer[1], addPoint(q + (q - p), b.Options.TargetSize) } };
      in.Constraints.clear();
      break;
    }
    case 20:
      b.Kind = "size-below-1e-9-of-extent";
      ensureSizes();
      in.Sizes[anyId()] = 1e-13 * extent;
      break;
    default:
    {
      b.Kind = "duplicate-loop";
      std::vector<std::int32_t> copy;
      for (auto id : outer)
      {
        copy.push_back(addPoint(in.Points[id], b.Options.TargetSize));
      }
      in.Loops.push_back(copy);
      break;
    }
  }
  b.Kind += "(" + base.Kind + ")";
  return b;
}

ValidOutcome runValidCase(const ValidCase& c)
{
  ValidOutcome out;
  arm::MeshResult mesh;
  const armtest::Report report = armtest::meshAndCheck(c.Shape, c.Options, &mesh);
  if (!report.Validity.empty())
  {
    out.Failure = report.Validity;
    return out;
  }
  out.Triangles = mesh.Triangles.size();
  out.Warned = !mesh.Warning.empty();
  out.Shortfall = report.AngleShortfall;
  out.MissedBar = report.AngleShortfall > 0.0;
  // Where the worst triangle is, and how far from a sharp loop corner.
  std::vector<Vec2> sharp;
  for (const auto& loop : c.Shape.Loops)
  {
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 u = loop[(i + loop.size() - 1) % loop.size()];
      const Vec2 v = loop[i];
      const Vec2 w = loop[(i + 1) % loop.size()];
      double angle = std::atan2(arm::cross(w - v, u - v), arm::dot(w - v, u - v));
      angle = angle < 0.0 ? angle + 2.0 * M_PI : angle;
      if (angle < M_PI / 3.0)
      {
        sharp.push_back(v);
      }
    }
  }
  double worst = 180.0;
  for (const auto& t : mesh.Triangles)
  {
    const Vec2 a = mesh.Points[t[0]];
    const Vec2 b = mesh.Points[t[1]];
    const Vec2 cc = mesh.Points[t[2]];
    const double angle = arm::minAngleDeg(a, b, cc);
    if (angle < worst)
    {
      worst = angle;
      out.WorstAt = (1.0 / 3.0) * (a + b + cc);
      const double h = (mesh.Sizes[t[0]] + mesh.Sizes[t[1]] + mesh.Sizes[t[2]]) / 3.0;
      double nearest = HUGE_VAL;
      for (Vec2 s : sharp)
      {
        nearest = std::min(nearest, arm::dist(s, out.WorstAt));
      }
      out.SizesFromSharpCorner = nearest / h;
    }
  }
  if (out.MissedBar && !out.Warned)
  {
    std::ostringstream msg;
    msg.precision(17);
    msg << "a triangle misses the angle bar by " << report.AngleShortfall
        << " degrees without a warning (smallest angle near (" << out.WorstAt.x << ", "
        << out.WorstAt.y << "), " << out.SizesFromSharpCorner << " sizes from a sharp corner)";
    out.UnwarnedMiss = msg.str();
  }
  return out;
}

std::string runBadCase(const BadCase& c)
{
  arm::MeshResult r;
  try
  {
    r = arm::generateMesh(c.Input, c.Options);
  }
  catch (const std::exception& e)
  {
    return std::string("the mesher threw: ") + e.what();
  }
  if (r.Ok || r.Error.empty())
  {
    return "the mesher accepted it (" + std::to_string(r.Triangles.size()) + " triangles)";
  }
  if (!r.Triangles.empty())
  {
    return "the mesher gave an error and triangles: " + r.Error;
  }
  return {};
}

void writeValidCase(const ValidCase& c, const std::string& path)
{
  std::ofstream f(path);
  const auto& s = c.Shape;
  f << "arm-fuzz-case valid\nkind " << c.Kind << "\noptions " << hex(c.Options.TargetSize) << " "
    << hex(c.Options.Gradation) << " " << c.Options.OptimizePasses << " "
    << (c.Options.KeepBoundaryVertices ? 1 : 0) << " " << c.Options.Front.MaxTriangles << "\n";
  auto writeLine = [&](const char* what, const std::vector<Vec2>& p, const std::vector<double>* h) {
    f << what << " " << p.size() << " " << (h ? 1 : 0) << "\n";
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      f << hex(p[i].x) << " " << hex(p[i].y);
      if (h)
      {
        f << " " << hex((*h)[i]);
      }
      f << "\n";
    }
  };
  for (std::size_t l = 0; l < s.Loops.size(); ++l)
  {
    writeLine("loop", s.Loops[l], s.Sizes.empty() ? nullptr : &s.Sizes[l]);
  }
  for (std::size_t k = 0; k < s.Constraints.size(); ++k)
  {
    writeLine("constraint", s.Constraints[k],
      k < s.ConstraintSizes.size() ? &s.ConstraintSizes[k] : nullptr);
  }
  for (std::size_t i = 0; i < s.ControlPoints.size(); ++i)
  {
    f << "control " << hex(s.ControlPoints[i].x) << " " << hex(s.ControlPoints[i].y) << " "
      << hex(s.ControlSizes[i]) << "\n";
  }
  f << "end\n";
}

void writeBadCase(const BadCase& c, const std::string& path)
{
  std::ofstream f(path);
  const auto& in = c.Input;
  f << "arm-fuzz-case bad\nkind " << c.Kind << "\noptions " << hex(c.Options.TargetSize) << " "
    << hex(c.Options.Gradation) << " " << c.Options.OptimizePasses << " "
    << (c.Options.KeepBoundaryVertices ? 1 : 0) << " " << c.Options.Front.MaxTriangles << "\n";
  f << "points " << in.Points.size() << "\n";
  for (Vec2 p : in.Points)
  {
    f << hex(p.x) << " " << hex(p.y) << "\n";
  }
  f << "sizes " << in.Sizes.size() << "\n";
  for (double h : in.Sizes)
  {
    f << hex(h) << "\n";
  }
  auto ids = [&](const char* what, const std::vector<std::int32_t>& v) {
    f << what << " " << v.size();
    for (auto i : v)
    {
      f << " " << i;
    }
    f << "\n";
  };
  for (const auto& l : in.Loops)
  {
    ids("loop", l);
  }
  for (const auto& l : in.Constraints)
  {
    ids("constraint", l);
  }
  f << "controlpoints " << in.ControlPoints.size() << "\n";
  for (Vec2 p : in.ControlPoints)
  {
    f << hex(p.x) << " " << hex(p.y) << "\n";
  }
  f << "controlsizes " << in.ControlSizes.size() << "\n";
  for (double h : in.ControlSizes)
  {
    f << hex(h) << "\n";
  }
  f << "end\n";
}

bool readCase(const std::string& path, ValidCase& valid, BadCase& bad, bool& isValid, std::string& error)
{
  std::ifstream f(path);
  std::string word;
  auto number = [&]() {
    std::string w;
    f >> w;
    return std::strtod(w.c_str(), nullptr);
  };
  auto count = [&]() -> std::size_t {
    long long n = -1;
    f >> n;
    if (!f || n < 0 || n > 100000000)
    {
      throw std::runtime_error("bad count");
    }
    return static_cast<std::size_t>(n);
  };
  try
  {
    f >> word;
    if (word != "arm-fuzz-case")
    {
      error = path + " is not an arm-fuzz-case file";
      return false;
    }
    f >> word;
    isValid = word == "valid";
    std::string kind;
    f >> word >> kind;
    arm::MesherOptions o;
    f >> word;
    o.TargetSize = number();
    o.Gradation = number();
    f >> o.OptimizePasses;
    int keep = 0;
    f >> keep >> o.Front.MaxTriangles;
    o.KeepBoundaryVertices = keep != 0;
    valid = {};
    bad = {};
    valid.Kind = bad.Kind = kind;
    valid.Options = bad.Options = o;
    while (f >> word && word != "end")
    {
      if (isValid && (word == "loop" || word == "constraint"))
      {
        const std::size_t n = count();
        int sized = 0;
        f >> sized;
        std::vector<Vec2> p(n);
        std::vector<double> h(sized ? n : 0);
        for (std::size_t i = 0; i < n; ++i)
        {
          p[i].x = number();
          p[i].y = number();
          if (sized)
          {
            h[i] = number();
          }
        }
        auto& s = valid.Shape;
        (word == "loop" ? s.Loops : s.Constraints).push_back(p);
        if (sized)
        {
          (word == "loop" ? s.Sizes : s.ConstraintSizes).push_back(h);
        }
      }
      else if (isValid && word == "control")
      {
        const double x = number();
        const double y = number();
        valid.Shape.ControlPoints.push_back({ x, y });
        valid.Shape.ControlSizes.push_back(number());
      }
      else if (!isValid && (word == "points" || word == "controlpoints"))
      {
        auto& to = word == "points" ? bad.Input.Points : bad.Input.ControlPoints;
        to.resize(count());
        for (Vec2& p : to)
        {
          p.x = number();
          p.y = number();
        }
      }
      else if (!isValid && (word == "sizes" || word == "controlsizes"))
      {
        auto& to = word == "sizes" ? bad.Input.Sizes : bad.Input.ControlSizes;
        to.resize(count());
        for (double& h : to)
        {
          h = number();
        }
      }
      else if (!isValid && (word == "loop" || word == "constraint"))
      {
        std::vector<std::int32_t> ids(count());
        for (auto& i : ids)
        {
          f >> i;
        }
        (word == "loop" ? bad.Input.Loops : bad.Input.Constraints).push_back(ids);
      }
      else
      {
        error = path + ": unexpected '" + word + "'";
        return false;
      }
    }
  }
  catch (const std::exception& e)
  {
    error = path + ": " + e.what();
    return false;
  }
  if (word != "end")
  {
    error = path + " ends early";
    return false;
  }
  return true;
}

} // namespace armfuzz
