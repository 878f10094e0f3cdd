// The rules that place the apex of a face's triangle: the ideal point, the
// front points near it, the clearances and fallbacks, and the exact checks
// that a candidate triangle is valid.
#include "Meshing/Front/ActiveFront.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace front
{

bool Front::tryFace(std::int32_t f)
{
  const Face face = this->Faces[f];
  const int level = face.Level;
  const Vec2 a = this->Points[face.A];
  const Vec2 b = this->Points[face.B];
  const Vec2 ab = b - a;
  const double len = norm(ab);
  const Vec2 mid{ face.MidX, face.MidY };
  const Vec2 normal{ -ab.y / len, ab.x / len };

  // Side length of the ideal triangle: the local size, kept within a factor of
  // the base so the triangle stays well shaped.
  // The size where the new point will go, not only at the base: first guess
  // the apex from the base's size, then average the two sizes.
  const double hMid = this->Field(mid);
  const double guessSide = std::clamp(hMid, 0.6 * len, MaxStretch * len);
  const double guessHeight = std::sqrt(std::max(guessSide * guessSide - 0.25 * len * len, 0.09 * len * len));
  const double h = this->Field.uniform() ? hMid
                                          : 0.5 * (hMid + this->Field(mid + guessHeight * normal));
  const double side = std::clamp(h, 0.6 * len, MaxStretch * len);
  const double heightScale = level >= 2 ? 0.5 : 1.0;
  const double height =
    heightScale * std::sqrt(std::max(side * side - 0.25 * len * len, 0.09 * len * len));
  Vec2 ideal = mid + height * normal;
  // The range must hold every face that could cross the new triangle, and a face
  // is found by its mid-point: so it reaches over half the longest face nearby.
  // Faces follow the size field, which changes by a bounded ratio, so the local
  // size bounds them even where the front itself has become finer.
  const double reach = std::max({ side, len, h });
  const double halfWidth = RangeFactor * reach * (level >= 3 ? (1 << (level - 2)) : 1);

  const double rangeLo[2] = { ideal.x - halfWidth, ideal.y - halfWidth };
  const double rangeHi[2] = { ideal.x + halfWidth, ideal.y + halfWidth };
  this->gatherRange(rangeLo, rangeHi);

  // Where the field has reached its cap at the face and at its apex, the rows
  // no longer need to grow and a face shorter than the cap would stay short:
  // there it is spread up to CapSpreadRatio (see there).
  const double capped = 0.999 * this->Field.maxSize();
  const double spreadRatio = hMid >= capped && h >= capped && this->Options.SpreadRatio > 0.0
    ? std::max(this->Options.SpreadRatio, this->Options.CapSpreadRatio)
    : this->Options.SpreadRatio;
  if (level == 0 && !this->Field.uniform() && len < spreadRatio * side &&
    (this->Options.SpreadBoundaryFaces || !face.Boundary))
  {
    ideal = this->spreadIdealPoint(face, len, ideal, side);
  }

  static const double fallbackFloor[MaxLevel + 1] = { 20.0, 15.0, 10.0, 0.0, 0.0, 0.0 };
  if (this->closeSmallLoop(f, h, level == 0 ? AcceptAngle : fallbackFloor[level]))
  {
    return true;
  }

  // After a failure any point in the range may be the apex, but no farther from
  // the ideal point than the range's half-width over RangeFactor: a third of
  // the half-width stays between the triangle and the range's edge. A triangle
  // to a point at the edge could cross a face whose mid-point lies just outside
  // the range, which the checks below do not see, and take the front out of
  // the domain through the wall of a spike thinner than the range.
  const double candidateReach = halfWidth / RangeFactor;
  this->Candidates.clear();
  double nearest = HUGE_VAL;
  std::int32_t nearestPoint = -1;
  for (std::int32_t iq : this->RangePoints)
  {
    if (iq == face.A || iq == face.B)
    {
      continue;
    }
    const Vec2 q = this->Points[iq];
    const double d = dist(q, ideal);
    if (d < nearest)
    {
      nearest = d;
      nearestPoint = iq;
    }
    if (orient(a, b, q) > 0 && d <= (level > 0 ? candidateReach : MaxDeviation * side))
    {
      this->Candidates.emplace_back(d, iq);
    }
  }
  std::sort(this->Candidates.begin(), this->Candidates.end());

  // After two failures only a point within rounding of the triangle counts as
  // inside (it would leave a cavity flat to rounding, which nothing can fill).
  const double tol = level >= 2 ? RoundingSine : this->Options.SineTolerance;
  auto accept = [&](std::int32_t ic) {
    this->addTriangle(face.A, face.B, ic);
    this->removeFace(f);
    this->closeOrAdd(face.A, ic);
    this->closeOrAdd(ic, face.B);
    return true;
  };
  // Existing points by increasing distance from the ideal point: the first that
  // makes a valid triangle with no angle below AcceptAngle is taken. The best
  // of the rest is kept for a fallback.
  std::int32_t fallback = -1;
  double fallbackAngle = -1.0;
  for (const auto& candidate : this->Candidates)
  {
    const std::int32_t ic = candidate.second;
    const Vec2 c = this->Points[ic];
    double angle = minAngleDeg(a, b, c);
    const double longest = this->Options.AcceptLength;
    if (longest > 0.0 && angle >= AcceptAngle &&
      (dist(a, c) > longest * 0.5 * (this->Sizes[face.A] + this->Sizes[ic]) ||
        dist(b, c) > longest * 0.5 * (this->Sizes[face.B] + this->Sizes[ic])))
    {
      // A fallback, ahead of every worse-shaped one (see `poor` below).
      angle = std::nextafter(AcceptAngle, 0.0);
    }
    if (angle <= fallbackAngle && angle < AcceptAngle)
    {
      continue;
    }
    if (this->triangleIsValid(face.A, face.B, ic, c, tol))
    {
      if (angle >= AcceptAngle)
      {
        return accept(ic);
      }
      fallback = ic;
      fallbackAngle = angle;
    }
  }
  // The ideal point is made last, unless it would crowd an existing front
  // point or face. Each failure eases the clearances: after one, to at most
  // the deviation (and half of it for faces), after two to 0.3 and 0.15.
  const double pointFactor = level == 0 ? this->Options.PointClearance
    : level == 1 ? std::min(this->Options.PointClearance, MaxDeviation) : 0.3;
  const double faceFactor = level == 0 ? this->Options.FaceClearance
    : level == 1 ? std::min(this->Options.FaceClearance, 0.5 * MaxDeviation) : 0.15;
  const double pointClearance = pointFactor * side;
  const double faceClearance = faceFactor * side;
  // Where the ideal point is refused, an existing point is taken below the
  // accept angle, more readily after each failure of this face. Before that,
  // the front point nearest to the ideal point may move there (see
  // moveCrowdingPoint) when that beats the fallback. A poor triangle on a
  // first attempt (DeferPoorFallbacks) is not made: the face waits for the
  // front around it to move, unless a merge gives AcceptAngle.
  const double poor = std::nextafter(AcceptAngle, 0.0);
  const bool defer = this->Options.DeferPoorFallbacks && level == 0;
  auto useFallback = [&]() {
    const double toBeat =
      std::max({ fallback >= 0 ? fallbackAngle : -1.0, fallbackFloor[level], defer ? poor : -1.0 });
    if (this->Options.MoveCrowdingPoints && level <= 1 && nearestPoint >= 0 &&
      orient(a, b, this->Points[nearestPoint]) > 0 &&
      this->moveCrowdingPoint(f, nearestPoint, ideal, candidateReach, tol, toBeat,
        MoveGap * pointClearance, MoveGap * faceClearance))
    {
      return accept(nearestPoint);
    }
    if (defer && fallbackAngle < poor)
    {
      return false;
    }
    return fallback >= 0 && fallbackAngle > fallbackFloor[level] ? accept(fallback) : false;
  };

  if (nearest < pointClearance)
  {
    return useFallback();
  }
  for (std::int32_t g : this->Range)
  {
    const Face& other = this->Faces[g];
    if (g != f && distToSegment(ideal, this->Points[other.A], this->Points[other.B]) < faceClearance)
    {
      return useFallback();
    }
  }
  if (!this->triangleIsValid(face.A, face.B, -1, ideal, tol))
  {
    return useFallback();
  }
  const auto ic = static_cast<std::int32_t>(this->Points.size());
  this->Points.push_back(ideal);
  this->Sizes.push_back(this->Field(ideal));
  this->addTriangle(face.A, face.B, ic);
  this->removeFace(f);
  this->addFace(face.A, ic);
  this->addFace(ic, face.B);
  return true;
}

// A face much shorter than the size asked for its apex belongs to a row the
// field wants wider. Each apex above such a row would sit one face length from
// the last, so the rows above would keep the spacing of the finest one and the
// field's growth would only stretch the triangles (on the graded contraction,
// six rows of 48-degree apexes along each wall). Pushing the ideal point along
// the face, away from the nearest front point on its side that is not yet a
// candidate, until the two are `side` apart (at most half the face) spreads the
// new row; where the pushes add up to a whole face, a neighbouring point comes
// within the candidate radius and the row loses a point.
Vec2 Front::spreadIdealPoint(const Face& face, double len, Vec2 ideal, double side) const
{
  const Vec2 a = this->Points[face.A];
  const Vec2 b = this->Points[face.B];
  double nearest = HUGE_VAL;
  Vec2 q{ 0.0, 0.0 };
  for (std::int32_t iq : this->RangePoints)
  {
    const Vec2 p = this->Points[iq];
    const double d = dist(p, ideal);
    if (d < nearest && iq != face.A && iq != face.B && orient(a, b, p) > 0)
    {
      nearest = d;
      q = p;
    }
  }
  if (!(nearest > MaxDeviation * side && nearest < side))
  {
    return ideal; // a candidate already, or far enough
  }
  const Vec2 along = (1.0 / len) * (b - a);
  const double offset = dot(ideal - q, along);
  if (std::fabs(offset) <= 0.5 * nearest)
  {
    return ideal; // q lies ahead of the face rather than beside the apex
  }
  const double shift = std::min(side - nearest, 0.5 * len);
  return ideal + (offset > 0.0 ? shift : -shift) * along;
}

// Whether the new edge p-q (indices -1 for a point not yet in the mesh) meets a
// face of the current range anywhere but at a shared end point.
bool Front::edgeConflicts(std::int32_t ip, std::int32_t iq, Vec2 p, Vec2 q) const
{
  for (std::int32_t g : this->Range)
  {
    const Face& face = this->Faces[g];
    if (!face.Active)
    {
      continue;
    }
    const std::int32_t u = face.A;
    const std::int32_t v = face.B;
    const bool sharesU = (u == ip || u == iq);
    const bool sharesV = (v == ip || v == iq);
    if (sharesU && sharesV)
    {
      continue; // the same edge: closing it is handled by the caller
    }
    const Vec2 pu = this->Points[u];
    const Vec2 pv = this->Points[v];
    if (sharesU || sharesV)
    {
      // One shared end point: a conflict only when the two overlap along a line.
      const Vec2 other = sharesU ? pv : pu;
      const Vec2 otherNew = (sharesU ? (u == ip) : (v == ip)) ? q : p;
      const Vec2 shared = sharesU ? pu : pv;
      if (onSegment(shared, otherNew, other) || onSegment(shared, other, otherNew))
      {
        return true;
      }
      continue;
    }
    if (segmentsIntersect(p, q, pu, pv))
    {
      return true;
    }
  }
  return false;
}

bool Front::triangleIsValid(
  std::int32_t ia, std::int32_t ib, std::int32_t ic, Vec2 c, double tol) const
{
  const Vec2 a = this->Points[ia];
  const Vec2 b = this->Points[ib];
  if (orient(a, b, c) <= 0 || flat(a, b, c))
  {
    return false;
  }
  // A new side is added as a face unless its reverse is in the front (then
  // the triangle closes that face), so it duplicates a face only when the same
  // direction is there without the reverse. Both directions are there along a
  // constraint meshed on neither side yet: a triangle on either side closes it.
  auto duplicates = [this](std::int32_t from, std::int32_t to) {
    return this->Edges.count(edgeKey(from, to)) != 0 && this->Edges.count(edgeKey(to, from)) == 0;
  };
  if (ic >= 0 && (duplicates(ia, ic) || duplicates(ic, ib)))
  {
    return false;
  }
  const Vec2 corners[3] = { a, b, c };
  double lengths[3];
  for (int e = 0; e < 3; ++e)
  {
    lengths[e] = dist(corners[(e + 1) % 3], corners[e]);
  }
  for (std::int32_t iq : this->RangePoints)
  {
    if (iq == ia || iq == ib || iq == ic)
    {
      continue;
    }
    const Vec2 q = this->Points[iq];
    // Exact inclusion, closed triangle.
    if (orient(a, b, q) >= 0 && orient(b, c, q) >= 0 && orient(c, a, q) >= 0)
    {
      return false;
    }
    if (tol > 0.0)
    {
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e)
      {
        const Vec2 origin = corners[e];
        const Vec2 edge = corners[(e + 1) % 3] - origin;
        const Vec2 toQ = q - origin;
        const double lq = norm(toQ);
        inside = lq > 0.0 && cross(edge, toQ) > -tol * lengths[e] * lq;
      }
      if (inside)
      {
        return false;
      }
    }
  }
  return !this->edgeConflicts(ia, ic, a, c) && !this->edgeConflicts(ic, ib, c, b);
}

} // namespace front
} // namespace arm
