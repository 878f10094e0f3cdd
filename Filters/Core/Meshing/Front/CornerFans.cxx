// Sharp input corners: each gets the triangle of its apex and its guards'
// end nodes before the front moves, and the far side of a corner with the
// domain beyond its sides gets a fan of thin triangles at the corner.
#include "Meshing/Front/ActiveFront.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace front
{

// A sharp input corner: the triangle of its apex and the first nodes on its
// two sides, when it is valid (the faces are there, it crosses no face and
// holds no front point). The front itself would take such a triangle only
// after failing the faces several times, and meanwhile put points into the
// corner, cutting it into triangles of half its angle.
bool Front::fillCorner(std::int32_t apex, std::int32_t next, std::int32_t previous)
{
  const auto it = this->Edges.find(edgeKey(apex, next));
  if (it == this->Edges.end() || this->Edges.count(edgeKey(previous, apex)) == 0)
  {
    return false;
  }
  const std::int32_t f = it->second;
  const Vec2 a = this->Points[apex];
  const Vec2 b = this->Points[next];
  const Vec2 c = this->Points[previous];
  const Vec2 centre = (1.0 / 3.0) * (a + b + c);
  // As in tryFace: the range reaches over half the longest face nearby.
  const double reach = std::max({ dist(a, b), dist(b, c), dist(c, a), this->Field(centre) });
  const double halfWidth = RangeFactor * reach;
  const double lo[2] = { centre.x - halfWidth, centre.y - halfWidth };
  const double hi[2] = { centre.x + halfWidth, centre.y + halfWidth };
  this->gatherRange(lo, hi);
  if (!this->triangleIsValid(apex, next, previous, c, 0.0))
  {
    return false;
  }
  this->addTriangle(apex, next, previous);
  this->removeFace(f);
  this->closeOrAdd(apex, previous);
  this->closeOrAdd(previous, next);
  return true;
}

// Sharp corners (apex, next, previous): each one's own triangle, then, once
// all are filled, their fans.
void Front::fillCorners(const std::vector<std::array<std::int32_t, 3>>& corners)
{
  for (const auto& c : corners)
  {
    this->fillCorner(c[0], c[1], c[2]);
  }
  for (const auto& c : corners)
  {
    this->fanCorner(c[0], c[1], c[2]);
  }
}

// The fans of a sharp corner. At a corner whose sides have the domain beyond
// them too (a constraint's bend, a constraint meeting a wall or a hole's
// vertex), the far side's faces along the guards are as long as the corner's
// size while the nodes after them are as far apart as the wedge is wide: a
// jump of 1 / angle that no triangle of 30 degrees can bridge. A fan takes
// the jump with thin triangles at the corner itself, where the angle bar is
// half the corner's angle, and its nodes grow with the field: from each face
// along a side of the corner on its far side (the reverses of its two sides),
// one fan step after another while they succeed, at most MaxFanSteps.
void Front::fanCorner(std::int32_t apex, std::int32_t next, std::int32_t previous)
{
  constexpr int MaxFanSteps = 256;
  for (const std::uint64_t key : { edgeKey(next, apex), edgeKey(apex, previous) })
  {
    const auto it = this->Edges.find(key);
    std::int32_t f = it == this->Edges.end() ? -1 : it->second;
    for (int step = 0; step < MaxFanSteps && f >= 0; ++step)
    {
      f = this->fanStep(f, apex);
    }
  }
}

// One step of a fan about `apex`: face f runs between the apex and a point o
// farther from it than FanLengths sizes at o. The triangle on f gets o turned
// about the apex, toward the face's left, by the size s at o (an existing
// front point within s / 2 of there, or a new point), so its sides at the
// apex are as long as f and its third side about s. Returns the new face
// between the apex and that point, or -1 when f is not such a face or the
// triangle would not be valid (checked exactly: the fan's triangles are
// thinner than the sine tolerance).
std::int32_t Front::fanStep(std::int32_t f, std::int32_t apex)
{
  constexpr double FanLengths = 3.0;
  const Face face = this->Faces[f];
  if (!face.Active || (face.A != apex && face.B != apex))
  {
    return -1;
  }
  const std::int32_t other = face.A == apex ? face.B : face.A;
  const Vec2 t = this->Points[apex];
  const Vec2 o = this->Points[other];
  const double len = dist(t, o);
  const double s = std::min(this->Sizes[other], this->Field(o));
  if (!(FanLengths * s < len))
  {
    return -1;
  }
  const Vec2 a = this->Points[face.A];
  const Vec2 b = this->Points[face.B];
  const double phi = s / len;
  const double c = std::cos(phi);
  const double sn = std::sin(phi);
  const Vec2 r = o - t;
  const Vec2 turned[2] = { { t.x + c * r.x - sn * r.y, t.y + sn * r.x + c * r.y },
    { t.x + c * r.x + sn * r.y, t.y - sn * r.x + c * r.y } };
  const Vec2 p = orient(a, b, turned[0]) > 0 ? turned[0] : turned[1];
  if (!(orient(a, b, p) > 0))
  {
    return -1;
  }
  const double lo[2] = { std::min({ a.x, b.x, p.x }), std::min({ a.y, b.y, p.y }) };
  const double hi[2] = { std::max({ a.x, b.x, p.x }), std::max({ a.y, b.y, p.y }) };
  this->gatherRange(lo, hi, len + 2.0 * s);
  std::int32_t apexOf = -1; // the triangle's third point
  double nearest = HUGE_VAL;
  for (const std::int32_t iq : this->RangePoints)
  {
    const double d = dist(this->Points[iq], p);
    if (iq != face.A && iq != face.B && d < nearest)
    {
      nearest = d;
      apexOf = iq;
    }
  }
  if (nearest < 0.5 * s)
  {
    if (!this->triangleIsValid(face.A, face.B, apexOf, this->Points[apexOf], RoundingSine))
    {
      return -1;
    }
  }
  else
  {
    for (const std::int32_t g : this->Range)
    {
      const Face& near = this->Faces[g];
      if (g != f && near.A != other && near.B != other &&
        distToSegment(p, this->Points[near.A], this->Points[near.B]) < 0.3 * s)
      {
        return -1;
      }
    }
    if (!this->triangleIsValid(face.A, face.B, -1, p, RoundingSine))
    {
      return -1;
    }
    apexOf = static_cast<std::int32_t>(this->Points.size());
    this->Points.push_back(p);
    this->Sizes.push_back(this->Field(p));
  }
  this->addTriangle(face.A, face.B, apexOf);
  this->removeFace(f);
  this->closeOrAdd(face.A, apexOf);
  this->closeOrAdd(apexOf, face.B);
  this->FanEdges.push_back({ apex, apexOf });
  const auto it = this->Edges.find(face.A == apex ? edgeKey(apex, apexOf) : edgeKey(apexOf, apex));
  return it == this->Edges.end() ? -1 : it->second;
}

} // namespace front
} // namespace arm
