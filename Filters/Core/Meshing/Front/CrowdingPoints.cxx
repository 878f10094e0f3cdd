// One of the front-alone rules (FrontOptions::MoveCrowdingPoints): a front
// point that crowds a refused ideal point moves there and becomes the apex.
#include "Meshing/Front/ActiveFront.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace front
{

// The ideal point of face f was refused and ip is the front point nearest to
// it. When the front made ip (input points never move) and ip's triangles form
// one fan between its two front faces, ip may move toward the ideal point and
// become the apex of f's triangle: the two points merge, and ip's fan and
// faces follow it. The position is the one, of four on the way to the ideal
// point and a compass search from the best of them, whose triangles (f's and
// the fan) have the largest smallest angle. It is taken when that angle beats
// `toBeat` and everything stays valid: the fan counter-clockwise and no worse
// than before (or than AcceptAngle), f's triangle valid, the moved faces
// crossing no face and sweeping over no front point, and ip keeps pointGap
// from the front's points and faceGap from its faces. Returns whether ip moved.
bool Front::moveCrowdingPoint(std::int32_t f, std::int32_t ip, Vec2 ideal, double reach,
  double tol, double toBeat, double pointGap, double faceGap)
{
  if (static_cast<std::size_t>(ip) < this->InputField.size())
  {
    return false;
  }
  // The fan as a chain of its outer nodes L0 ... Lk: triangle i is (ip, Li, Li+1).
  constexpr std::size_t MaxFan = 12;
  std::int32_t from[MaxFan];
  std::int32_t to[MaxFan];
  std::size_t k = 0;
  for (std::int32_t c = this->FirstCorner[ip]; c >= 0; c = this->NextCorner[c])
  {
    if (k == MaxFan)
    {
      return false;
    }
    const auto& t = this->Triangles[c / 3];
    from[k] = t[(c % 3 + 1) % 3];
    to[k] = t[(c % 3 + 2) % 3];
    ++k;
  }
  this->Fan.clear();
  for (std::size_t i = 0; i < k; ++i)
  {
    if (std::find(to, to + k, from[i]) == to + k)
    {
      if (!this->Fan.empty())
      {
        return false; // two chains: ip is a pinch point of the front
      }
      this->Fan.push_back(from[i]);
    }
  }
  while (!this->Fan.empty() && this->Fan.size() <= k)
  {
    const auto i = static_cast<std::size_t>(std::find(from, from + k, this->Fan.back()) - from);
    if (i == k)
    {
      break;
    }
    this->Fan.push_back(to[i]);
  }
  if (this->Fan.size() != k + 1)
  {
    return false;
  }
  const std::int32_t first = this->Fan.front();
  const std::int32_t last = this->Fan.back();
  const auto in = this->Edges.find(edgeKey(first, ip));
  const auto out = this->Edges.find(edgeKey(ip, last));
  if (in == this->Edges.end() || out == this->Edges.end())
  {
    return false;
  }
  const Face face = this->Faces[f];
  const Vec2 a = this->Points[face.A];
  const Vec2 b = this->Points[face.B];
  const Vec2 old = this->Points[ip];
  // The moved faces reach beyond the triangle: the range grows to hold every
  // face that could cross them (a superset of the last range).
  if (dist(this->Points[first], ideal) > reach || dist(this->Points[last], ideal) > reach)
  {
    double lo[2] = { ideal.x, ideal.y };
    double hi[2] = { ideal.x, ideal.y };
    for (const Vec2 p : { old, this->Points[first], this->Points[last] })
    {
      lo[0] = std::min(lo[0], p.x);
      lo[1] = std::min(lo[1], p.y);
      hi[0] = std::max(hi[0], p.x);
      hi[1] = std::max(hi[1], p.y);
    }
    this->gatherRange(lo, hi, RangeFactor * reach);
  }
  // When f's triangle closes the fan (f runs from its last node to its first),
  // ip ends inside: the angles around it add up to a full turn.
  const bool closes = first == face.B && last == face.A;
  // Whether q lies in the closed triangle u v w of either orientation.
  auto inside = [](Vec2 u, Vec2 v, Vec2 w, Vec2 q) {
    const int s = orient(u, v, w) >= 0 ? 1 : -1;
    return s * orient(u, v, q) >= 0 && s * orient(v, w, q) >= 0 && s * orient(w, u, q) >= 0;
  };
  auto valid = [&](Vec2 x) {
    this->Points[ip] = x;
    bool ok = this->triangleIsValid(face.A, face.B, ip, x, tol) &&
      !this->edgeConflicts(first, ip, this->Points[first], x) &&
      !this->edgeConflicts(ip, last, x, this->Points[last]);
    for (std::int32_t iq : this->RangePoints)
    {
      if (!ok)
      {
        break;
      }
      const Vec2 q = this->Points[iq];
      ok = iq == ip || ((iq == first || !inside(old, x, this->Points[first], q)) &&
                         (iq == last || !inside(old, x, this->Points[last], q)));
      // Clear of the front points that are not its neighbours, as the ideal point.
      ok = ok && (iq == ip || iq == face.A || iq == face.B ||
                   std::find(this->Fan.begin(), this->Fan.end(), iq) != this->Fan.end() ||
                   dist(q, x) >= pointGap);
    }
    for (std::size_t i = 0; ok && i < this->Range.size(); ++i)
    {
      const Face& other = this->Faces[this->Range[i]];
      ok = !other.Active || other.A == ip || other.B == ip || this->Range[i] == f ||
        distToSegment(x, this->Points[other.A], this->Points[other.B]) >= faceGap;
    }
    this->Points[ip] = old;
    return ok;
  };
  // The fan's triangles keep their smallest angle, or AcceptAngle: a move that
  // only passes a bad angle on to them gains nothing.
  double keep = AcceptAngle;
  for (std::size_t i = 0; i < k; ++i)
  {
    keep =
      std::min(keep, minAngleDeg(old, this->Points[this->Fan[i]], this->Points[this->Fan[i + 1]]));
  }
  // The smallest angle of f's triangle and the fan with ip at x; -1 where a
  // triangle turns, goes flat or the fan loses its angles.
  auto score = [&](Vec2 x) {
    if (orient(a, b, x) <= 0 || flat(a, b, x))
    {
      return -1.0;
    }
    double angle = minAngleDeg(a, b, x);
    double around = std::atan2(std::fabs(cross(a - x, b - x)), dot(a - x, b - x));
    for (std::size_t i = 0; i < k; ++i)
    {
      const Vec2 u = this->Points[this->Fan[i]];
      const Vec2 v = this->Points[this->Fan[i + 1]];
      const double fanAngle = minAngleDeg(x, u, v);
      if (orient(x, u, v) <= 0 || flat(x, u, v) || fanAngle < keep)
      {
        return -1.0;
      }
      angle = std::min(angle, fanAngle);
      around += std::atan2(cross(u - x, v - x), dot(u - x, v - x));
    }
    return closes || around < 2.0 * M_PI - 1e-6 ? angle : -1.0;
  };
  // Four positions on the way to the ideal point, then a compass search from
  // the best of them; the first valid position in order of score is taken.
  std::pair<double, Vec2> tried[5];
  int n = 0;
  for (double t : { 1.0, 0.75, 0.5, 0.25 })
  {
    const Vec2 x = old + t * (ideal - old);
    tried[n++] = { score(x), x };
  }
  std::sort(tried, tried + n, [](const auto& l, const auto& r) { return l.first > r.first; });
  if (tried[0].first > toBeat)
  {
    Vec2 x = tried[0].second;
    double value = tried[0].first;
    double step = 0.25 * dist(old, ideal);
    for (int iteration = 0; iteration < 12 && step > 0.02 * dist(old, ideal); ++iteration)
    {
      bool moved = false;
      const Vec2 moves[4] = { { step, 0.0 }, { -step, 0.0 }, { 0.0, step }, { 0.0, -step } };
      for (const Vec2 d : moves)
      {
        const double v = score(x + d);
        if (v > value)
        {
          value = v;
          x = x + d;
          moved = true;
          break;
        }
      }
      if (!moved)
      {
        step *= 0.5;
      }
    }
    if (value > tried[0].first)
    {
      tried[n++] = { value, x };
      std::rotate(tried, tried + n - 1, tried + n);
    }
  }
  double bestAngle = toBeat;
  Vec2 best{ 0.0, 0.0 };
  for (int i = 0; i < n && tried[i].first > toBeat; ++i)
  {
    if (valid(tried[i].second))
    {
      bestAngle = tried[i].first;
      best = tried[i].second;
      break;
    }
  }
  if (!(bestAngle > toBeat))
  {
    return false;
  }
  this->Points[ip] = best;
  this->Sizes[ip] = this->Field(best);
  this->removeFace(in->second);
  this->removeFace(out->second);
  this->addFace(first, ip);
  this->addFace(ip, last);
  return true;
}

} // namespace front
} // namespace arm
