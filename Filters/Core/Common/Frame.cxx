#include "Common/Frame.h"

#include <cmath>
#include <sstream>

namespace arm
{
namespace
{
thread_local Frame CurrentFrame;
}

Frame frameFor(Vec2 lo, Vec2 hi)
{
  Frame f;
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(extent > 0.0) || !std::isfinite(extent))
  {
    return f;
  }
  int e = 0;
  std::frexp(extent, &e); // extent = m * 2^e, 0.5 <= m < 1
  f.Scale = std::ldexp(1.0, e);
  // The origin is the mid-point rounded to a multiple of 16 extents: input
  // within about 8 extents of the origin is only scaled (exactly, so its
  // meshes are those of the input as given), input farther away is moved to
  // within 8 extents of it, so at most 4 bits of the coordinates' precision
  // go to the offset however far the input lies.
  const double grid = std::ldexp(1.0, e + 4);
  const Vec2 mid = 0.5 * (lo + hi);
  f.Origin = { grid * std::round(mid.x / grid), grid * std::round(mid.y / grid) };
  return f;
}

FrameScope::FrameScope(const Frame& frame)
  : Saved(CurrentFrame)
{
  CurrentFrame = frame;
}

FrameScope::~FrameScope()
{
  CurrentFrame = this->Saved;
}

std::string describePoint(Vec2 local)
{
  const Vec2 p = CurrentFrame.toUser(local);
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

double userLength(double local)
{
  return CurrentFrame.Scale * local;
}

double userArea(double local)
{
  return CurrentFrame.Scale * CurrentFrame.Scale * local;
}

} // namespace arm
