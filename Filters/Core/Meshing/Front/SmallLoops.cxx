// Closing small front loops: a last small cavity is triangulated at once for
// the largest smallest angle, and a face that failed twice closes its loop
// whatever its size.
#include "Meshing/Front/ActiveFront.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace front
{

// When face f belongs to a closed front loop of at most MaxLoop faces whose
// edges are not longer than about the local size, the loop is a last small
// cavity: greedy triangles would close it with whatever angles are left, so it
// is triangulated at once in the way that maximises the smallest angle, with or
// without one new point at its centroid (for the front alone, also on a
// diagonal longer than the edge bar). Faces of the loop must be in Range.
// With anySize (closeCavity's last resort) a loop of any size and of at least
// three faces is triangulated, without a new point.
bool Front::closeSmallLoop(std::int32_t f, double h, double minimumAngle, bool anySize)
{
  constexpr int MaxLoop = 8;
  std::int32_t loop[MaxLoop];
  std::int32_t faceOf[MaxLoop];
  int n = 0;
  bool closed = false;
  std::int32_t cur = f;
  while (n < MaxLoop && !closed)
  {
    loop[n] = this->Faces[cur].A;
    faceOf[n] = cur;
    ++n;
    const std::int32_t tip = this->Faces[cur].B;
    closed = (tip == this->Faces[f].A);
    if (closed)
    {
      break;
    }
    std::int32_t next = -1;
    for (std::int32_t g : this->Range)
    {
      if (this->Faces[g].Active && this->Faces[g].A == tip)
      {
        if (next >= 0)
        {
          return false; // a pinch point: the loop is not simple here
        }
        next = g;
      }
    }
    if (next < 0)
    {
      return false;
    }
    cur = next;
  }
  // A triangle closes by itself, except for the last resort (see closeCavity).
  if (!closed || n < (anySize ? 3 : 4))
  {
    return false;
  }
  Vec2 p[MaxLoop];
  double longest = 0.0;
  for (int i = 0; i < n; ++i)
  {
    p[i] = this->Points[loop[i]];
  }
  for (int i = 0; i < n; ++i)
  {
    longest = std::max(longest, dist(p[i], p[(i + 1) % n]));
  }
  double twiceArea = 0.0;
  for (int i = 0; i < n; ++i)
  {
    twiceArea += cross(p[i], p[(i + 1) % n]);
  }
  // A clockwise loop surrounds a hole, not a cavity of the domain.
  if ((!anySize && longest > 1.5 * h) || twiceArea <= 0.0)
  {
    return false;
  }
  // Nothing else of the front may lie inside the loop.
  for (std::int32_t iq : this->RangePoints)
  {
    if (std::find(loop, loop + n, iq) != loop + n)
    {
      continue;
    }
    const Vec2 q = this->Points[iq];
    bool inside = false;
    for (int i = 0; i < n; ++i)
    {
      const Vec2 u = p[i];
      const Vec2 v = p[(i + 1) % n];
      if ((u.y > q.y) != (v.y > q.y))
      {
        const int o = orient(u, v, q);
        inside ^= (v.y > u.y && o > 0) || (v.y < u.y && o < 0);
      }
      if (onSegment(u, v, q))
      {
        return false;
      }
    }
    if (inside)
    {
      return false;
    }
  }

  // Max-min-angle triangulation of the polygon by dynamic programming over
  // sub-chains i..j; a triangle is usable when counter-clockwise and empty.
  // The last resort also takes triangles flat to rounding: they fill the whole
  // loop, so no cavity is left behind them, and a loop that is flat itself has
  // no other filling (at the mouth of a channel far narrower than the size,
  // the mouth's two corners and the next node on their wall make such a
  // triangle).
  auto usable = [&](int i, int k, int j) {
    if (orient(p[i], p[k], p[j]) <= 0 || (!anySize && flat(p[i], p[k], p[j])))
    {
      return false;
    }
    for (int m = 0; m < n; ++m)
    {
      if (m != i && m != j && m != k && orient(p[i], p[k], p[m]) >= 0 &&
        orient(p[k], p[j], p[m]) >= 0 && orient(p[j], p[i], p[m]) >= 0)
      {
        return false;
      }
    }
    return true;
  };
  double best[MaxLoop][MaxLoop];
  int split[MaxLoop][MaxLoop];
  for (int gap = 1; gap < n; ++gap)
  {
    for (int i = 0; i + gap < n; ++i)
    {
      const int j = i + gap;
      best[i][j] = gap == 1 ? 180.0 : -1.0;
      split[i][j] = -1;
      for (int k = i + 1; k < j; ++k)
      {
        if (best[i][k] < 0.0 || best[k][j] < 0.0 || !usable(i, k, j))
        {
          continue;
        }
        const double v = std::min({ best[i][k], best[k][j], minAngleDeg(p[i], p[k], p[j]) });
        if (v > best[i][j])
        {
          best[i][j] = v;
          split[i][j] = k;
        }
      }
    }
  }
  const double withoutPoint = best[0][n - 1];

  // The fan around the centroid, when the cavity is big enough for a point.
  Vec2 centroid{ 0.0, 0.0 };
  for (int i = 0; i < n; ++i)
  {
    centroid = centroid + (1.0 / n) * p[i];
  }
  double withPoint = -1.0;
  double shortestSpoke = HUGE_VAL;
  for (int i = 0; i < n; ++i)
  {
    shortestSpoke = std::min(shortestSpoke, dist(centroid, p[i]));
  }
  if (!anySize && shortestSpoke > 0.6 * h)
  {
    withPoint = 180.0;
    for (int i = 0; i < n && withPoint > 0.0; ++i)
    {
      withPoint = orient(p[i], p[(i + 1) % n], centroid) > 0
        ? std::min(withPoint, minAngleDeg(p[i], p[(i + 1) % n], centroid))
        : -1.0;
    }
  }
  // Take the cavity's best when it is good, or after this face has failed.
  if (std::max(withoutPoint, withPoint) < minimumAngle)
  {
    return false;
  }
  // The triangulation without a point, as triangles of loop positions.
  int triangles[MaxLoop][3];
  int count = 0;
  if (withoutPoint >= 0.0)
  {
    std::pair<int, int> stack[2 * MaxLoop];
    int top = 0;
    stack[top++] = { 0, n - 1 };
    while (top > 0)
    {
      const auto [i, j] = stack[--top];
      if (j - i < 2)
      {
        continue;
      }
      const int k = split[i][j];
      triangles[count][0] = i;
      triangles[count][1] = k;
      triangles[count][2] = j;
      ++count;
      stack[top++] = { i, k };
      stack[top++] = { k, j };
    }
  }
  // The front alone (AcceptLength set) keeps the edges of a cavity within the
  // edge bar where it can: a closing gap about two sizes wide otherwise leaves
  // a seam of diagonals 1.4-1.7 sizes long between points that each served
  // two faces of both sides. Its longest diagonal (i, j) above the bar,
  // shared by the counter-clockwise triangles (i, j, k) and (j, i, o).
  const double bar = this->Options.AcceptLength;
  auto within = [&](Vec2 u, double su, Vec2 v, double sv) {
    const double d = dist(u, v);
    return d * bar >= 0.5 * (su + sv) && d <= 0.5 * bar * (su + sv);
  };
  int longI = -1;
  int longJ = -1;
  int longK = -1;
  int longO = -1;
  if (bar > 0.0 && !anySize && withoutPoint >= minimumAngle)
  {
    double longestRatio = 1.0;
    for (int t = 0; t < count; ++t)
    {
      for (int e = 0; e < 3; ++e)
      {
        const int i = triangles[t][e];
        const int j = triangles[t][(e + 1) % 3];
        if ((j + 1) % n == i || (i + 1) % n == j)
        {
          continue; // an edge of the loop, not a diagonal
        }
        const double ratio =
          dist(p[i], p[j]) / (0.5 * bar * (this->Sizes[loop[i]] + this->Sizes[loop[j]]));
        if (ratio > longestRatio)
        {
          // The other triangle on the diagonal has it as (j, i).
          for (int u = 0; u < count; ++u)
          {
            for (int g = 0; g < 3; ++g)
            {
              if (triangles[u][g] == j && triangles[u][(g + 1) % 3] == i)
              {
                longestRatio = ratio;
                longI = i;
                longJ = j;
                longK = triangles[t][(e + 2) % 3];
                longO = triangles[u][(g + 2) % 3];
              }
            }
          }
        }
      }
    }
  }
  // The fan around the centroid replaces it when every spoke is within the bar.
  bool usePoint = withPoint > withoutPoint;
  if (!usePoint && longI >= 0 && withPoint >= minimumAngle)
  {
    const double centroidSize = this->Field(centroid);
    usePoint = true;
    for (int i = 0; i < n && usePoint; ++i)
    {
      usePoint = within(centroid, centroidSize, p[i], this->Sizes[loop[i]]);
    }
  }
  // Otherwise the diagonal's mid-point splits its two triangles in two each,
  // when their halves keep the angle and the new edges are within the bar.
  bool splitDiagonal = false;
  Vec2 middle{ 0.0, 0.0 };
  if (!usePoint && longI >= 0)
  {
    middle = 0.5 * (p[longI] + p[longJ]);
    const double middleSize = this->Field(middle);
    splitDiagonal = within(middle, middleSize, p[longK], this->Sizes[loop[longK]]) &&
      within(middle, middleSize, p[longO], this->Sizes[loop[longO]]) &&
      within(middle, middleSize, p[longI], this->Sizes[loop[longI]]) &&
      std::min({ minAngleDeg(p[longI], p[longK], middle), minAngleDeg(p[longK], p[longJ], middle),
        minAngleDeg(p[longJ], p[longO], middle), minAngleDeg(p[longO], p[longI], middle) }) >=
        minimumAngle;
  }
  for (int i = 0; i < n; ++i)
  {
    this->removeFace(faceOf[i]);
  }
  if (usePoint || splitDiagonal)
  {
    const auto ic = static_cast<std::int32_t>(this->Points.size());
    const Vec2 at = usePoint ? centroid : middle;
    this->Points.push_back(at);
    this->Sizes.push_back(this->Field(at));
    if (usePoint)
    {
      for (int i = 0; i < n; ++i)
      {
        this->addTriangle(loop[i], loop[(i + 1) % n], ic);
      }
      return true;
    }
    this->addTriangle(ic, loop[longJ], loop[longK]);
    this->addTriangle(loop[longI], ic, loop[longK]);
    this->addTriangle(ic, loop[longI], loop[longO]);
    this->addTriangle(loop[longJ], ic, loop[longO]);
  }
  for (int t = 0; t < count; ++t)
  {
    const int* v = triangles[t];
    const bool onDiagonal = splitDiagonal &&
      std::count_if(v, v + 3, [&](int x) { return x == longI || x == longJ; }) == 2;
    if (!onDiagonal)
    {
      this->addTriangle(loop[v[0]], loop[v[1]], loop[v[2]]);
    }
  }
  return true;
}

// The last resort for a face that failed twice: the closed loop of at most
// MaxLoop front faces through it, whatever their lengths, triangulated as in
// closeSmallLoop when nothing of the front lies inside. The front's own
// candidates reach only as far as the local size, so they cannot close a
// cavity of faces far longer than that (left where the sizes shrink fast,
// next to a gap or a constraint: a sliver of faces 30-50 sizes long); this
// closes it, so such a cavity does not stop the run.
bool Front::closeCavity(std::int32_t f)
{
  constexpr int MaxLoop = 8;
  double lo[2] = { HUGE_VAL, HUGE_VAL };
  double hi[2] = { -HUGE_VAL, -HUGE_VAL };
  double longest = 0.0;
  std::int32_t cur = f;
  for (int n = 0; n < MaxLoop; ++n)
  {
    const Vec2 from = this->Points[this->Faces[cur].A];
    const Vec2 tip = this->Points[this->Faces[cur].B];
    lo[0] = std::min(lo[0], tip.x);
    lo[1] = std::min(lo[1], tip.y);
    hi[0] = std::max(hi[0], tip.x);
    hi[1] = std::max(hi[1], tip.y);
    longest = std::max(longest, dist(from, tip));
    if (this->Faces[cur].B == this->Faces[f].A)
    {
      // The loop is closed: gather every face around it, then triangulate it.
      this->gatherRange(lo, hi, RangeFactor * longest);
      return this->closeSmallLoop(f, 0.0, 0.0, true);
    }
    // The face leaving the tip: within twice the size there, or a long face.
    const double at[2] = { tip.x, tip.y };
    this->gatherRange(at, at, 2.0 * std::max(dist(from, tip), this->Field(tip)));
    std::int32_t next = -1;
    for (std::int32_t g : this->Range)
    {
      if (this->Faces[g].Active && this->Faces[g].A == this->Faces[cur].B)
      {
        if (next >= 0)
        {
          return false; // a pinch point
        }
        next = g;
      }
    }
    if (next < 0)
    {
      return false;
    }
    cur = next;
  }
  return false;
}

} // namespace front
} // namespace arm
