// The bad fuzz inputs: a valid domain from randomValidCase broken in one of
// 22 ways (open or crossing loops, bad numbers, sizes and indices, constraints
// outside), each of which the mesher must refuse.
#include "FuzzCases.h"
#include "FuzzDraw.h"

#include <algorithm>
#include <limits>

namespace armfuzz
{
namespace
{
using arm::Vec2;
} // namespace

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

} // namespace armfuzz
