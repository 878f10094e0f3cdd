#include "Common/Geometry.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace arm
{
namespace
{
// Error-free transformations (Knuth two-sum and an fma two-product): the pair
// (s, e) satisfies s + e == a + b (or a * b) exactly.
inline void twoSum(double a, double b, double& s, double& e)
{
  s = a + b;
  double bv = s - a;
  double av = s - bv;
  e = (a - av) + (b - bv);
}

inline void twoProduct(double a, double b, double& p, double& e)
{
  p = a * b;
  e = std::fma(a, b, -p);
}

// Adds a double to a nonoverlapping expansion of `n` components (increasing
// magnitude, zeros dropped); returns the new component count.
int growExpansion(double* expansion, int n, double b)
{
  double q = b;
  int out = 0;
  for (int i = 0; i < n; ++i)
  {
    double sum;
    double err;
    twoSum(q, expansion[i], sum, err);
    if (err != 0.0)
    {
      expansion[out++] = err;
    }
    q = sum;
  }
  if (q != 0.0 || out == 0)
  {
    expansion[out++] = q;
  }
  return out;
}

int exactOrient(Vec2 a, Vec2 b, Vec2 c)
{
  // det = ax*by - ax*cy - cx*by - ay*bx + ay*cx + cy*bx (the cx*cy terms cancel).
  const double terms[6][2] = { { a.x, b.y }, { -a.x, c.y }, { -c.x, b.y }, { -a.y, b.x },
    { a.y, c.x }, { c.y, b.x } };
  double expansion[16]; // 12 inputs: at most 13 components
  int n = 0;
  for (const auto& t : terms)
  {
    double p;
    double e;
    twoProduct(t[0], t[1], p, e);
    n = growExpansion(expansion, n, e);
    n = growExpansion(expansion, n, p);
  }
  // The largest-magnitude component of a nonoverlapping expansion has its sign.
  for (int i = n - 1; i >= 0; --i)
  {
    if (expansion[i] != 0.0)
    {
      return expansion[i] > 0.0 ? 1 : -1;
    }
  }
  return 0;
}
} // namespace

int orient(Vec2 a, Vec2 b, Vec2 c)
{
  const double detLeft = (a.x - c.x) * (b.y - c.y);
  const double detRight = (a.y - c.y) * (b.x - c.x);
  const double det = detLeft - detRight;
  // Static filter after Shewchuk's ccwerrboundA; beyond it the exact sum decides.
  const double errBound = (3.0 * DBL_EPSILON + 16.0 * DBL_EPSILON * DBL_EPSILON) *
    (std::fabs(detLeft) + std::fabs(detRight));
  if (det > errBound)
  {
    return 1;
  }
  if (-det > errBound)
  {
    return -1;
  }
  return exactOrient(a, b, c);
}

bool onSegment(Vec2 a, Vec2 b, Vec2 c)
{
  if (orient(a, b, c) != 0)
  {
    return false;
  }
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
    c.y <= std::max(a.y, b.y);
}

bool segmentsIntersect(Vec2 p, Vec2 q, Vec2 u, Vec2 v)
{
  const int o1 = orient(p, q, u);
  const int o2 = orient(p, q, v);
  const int o3 = orient(u, v, p);
  const int o4 = orient(u, v, q);
  if (o1 * o2 < 0 && o3 * o4 < 0)
  {
    return true;
  }
  return (o1 == 0 && onSegment(p, q, u)) || (o2 == 0 && onSegment(p, q, v)) ||
    (o3 == 0 && onSegment(u, v, p)) || (o4 == 0 && onSegment(u, v, q));
}

double distToSegment(Vec2 p, Vec2 a, Vec2 b)
{
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return dist(p, a + t * ab);
}

double radiusRatio(Vec2 a, Vec2 b, Vec2 c)
{
  const double la = dist(b, c);
  const double lb = dist(c, a);
  const double lc = dist(a, b);
  const double area2 = std::fabs(cross(b - a, c - a));
  const double perimeter = la + lb + lc;
  if (area2 <= 0.0 || perimeter <= 0.0)
  {
    return 0.0;
  }
  // r = 2A / P and R = la lb lc / (4A), so 2r/R = 16 A^2 / (P la lb lc) = 4 area2^2 / (P la lb lc).
  return 4.0 * area2 * area2 / (perimeter * la * lb * lc);
}

double minAngleDeg(Vec2 a, Vec2 b, Vec2 c)
{
  // The smallest angle lies opposite the shortest side (law of sines): one
  // arctangent instead of three: the front judges every candidate triangle,
  // and the filters every output triangle, by this angle (the cost of three:
  // docs/design.md, Exact geometry).
  const double la = dist2(b, c);
  const double lb = dist2(c, a);
  const double lc = dist2(a, b);
  Vec2 at = a;
  Vec2 u = b;
  Vec2 w = c;
  if (lb < la && lb <= lc)
  {
    at = b;
    u = c;
    w = a;
  }
  else if (lc < la && lc < lb)
  {
    at = c;
    u = a;
    w = b;
  }
  const Vec2 du = u - at;
  const Vec2 dw = w - at;
  return std::atan2(std::fabs(cross(du, dw)), dot(du, dw)) * 180.0 / M_PI;
}

} // namespace arm
