#include "Meshing/Front/ActiveFront.h"

#include "Common/Frame.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace arm
{
namespace front
{

FrontResult Front::run(const std::vector<std::array<std::int32_t, 2>>& initial, double domainArea,
  const std::vector<std::vector<std::array<std::int32_t, 2>>>& holes,
  const std::vector<std::array<std::int32_t, 3>>& corners)
{
  FrontResult result;
  std::vector<double> boxes;
  std::size_t boundaryFaces = initial.size();
  for (const auto& hole : holes)
  {
    boundaryFaces += hole.size();
    if (hole.empty())
    {
      continue;
    }
    double box[4] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
    for (const auto& e : hole)
    {
      const Vec2 p = this->Points[e[0]];
      box[0] = std::min(box[0], p.x);
      box[1] = std::max(box[1], p.x);
      box[2] = std::min(box[2], p.y);
      box[3] = std::max(box[3], p.y);
    }
    boxes.insert(boxes.end(), box, box + 4);
    this->Holes.push_back(&hole);
  }
  this->HoleActive.assign(this->Holes.size(), 0);
  this->InactiveHoles = this->Holes.size();
  this->InputField.resize(this->Points.size());
  for (std::size_t v = 0; v < this->Points.size(); ++v)
  {
    this->InputField[v] = this->Field(this->Points[v]);
  }
  this->HoleBoxes.build(boxes.data(), static_cast<std::int32_t>(this->Holes.size()), 0.0);
  std::int64_t maxTriangles = this->Options.MaxTriangles;
  if (maxTriangles <= 0)
  {
    // An equilateral triangle of the smallest size has area 0.433 h^2; ten times
    // the count that fills the domain at that size, plus the boundary's share,
    // is far more than any run that makes progress needs.
    const double hMin = this->Field.minSize();
    const double fill = domainArea / (0.433 * hMin * hMin);
    maxTriangles = static_cast<std::int64_t>(std::min(10.0 * fill, 4e9)) +
      4 * static_cast<std::int64_t>(boundaryFaces) + 1000;
  }
  // The count at the largest size is a lower bound (exact for a uniform field):
  // reserving it spares the copies of growing arrays. A triangle makes about
  // 1.5 faces and half a point.
  const double atLargest = std::min<double>(static_cast<double>(maxTriangles),
    domainArea / (0.433 * this->Field.maxSize() * this->Field.maxSize()) + 2.0 * boundaryFaces);
  reserveLarge(this->Triangles, static_cast<std::size_t>(1.05 * atLargest));
  this->Faces.reserve(static_cast<std::size_t>(1.6 * atLargest));
  this->Tree.reserve(static_cast<std::size_t>(1.6 * atLargest));
  reserveLarge(this->Points, this->Points.size() + static_cast<std::size_t>(0.55 * atLargest));
  reserveLarge(this->Sizes, this->Points.capacity());
  if (this->Options.MoveCrowdingPoints)
  {
    reserveLarge(this->NextCorner, 3 * this->Triangles.capacity());
    this->FirstCorner.assign(this->Points.capacity(), -1);
  }
  this->Queue.reserveFaces(static_cast<std::size_t>(1.6 * atLargest));
  for (const auto& e : initial)
  {
    if (this->Edges.count(edgeKey(e[0], e[1])) != 0)
    {
      std::ostringstream msg;
      msg << "the boundary holds the edge " << e[0] << "-" << e[1] << " twice";
      result.Code = Outcome::BadInput;
      result.Error = msg.str();
      return result;
    }
    this->Faces[this->addFace(e[0], e[1])].Boundary = true;
  }
  // Sharp corners: those of holes are filled when their hole joins the front.
  {
    std::unordered_map<std::uint64_t, std::size_t> holeOf;
    for (std::size_t g = 0; g < this->Holes.size() && !corners.empty(); ++g)
    {
      for (const auto& e : *this->Holes[g])
      {
        holeOf.emplace(edgeKey(e[0], e[1]), g);
      }
    }
    this->HoleCorners.assign(this->Holes.size(), {});
    std::vector<std::array<std::int32_t, 3>> now;
    for (const auto& c : corners)
    {
      // Either side may be a hole's (the other a constraint that meets it).
      auto it = holeOf.find(edgeKey(c[0], c[1]));
      if (it == holeOf.end())
      {
        it = holeOf.find(edgeKey(c[2], c[0]));
      }
      if (it != holeOf.end())
      {
        this->HoleCorners[it->second].push_back(c);
      }
      else
      {
        now.push_back(c);
      }
    }
    // Only now, when every hole knows its corners: a corner's range may reach holes.
    this->fillCorners(now);
  }

  double meshedArea = 0.0;
  std::size_t lastReport = 0;
  std::int32_t next = -1;
  while (this->ActiveCount > 0)
  {
    if (static_cast<std::int64_t>(this->Triangles.size()) >= maxTriangles)
    {
      std::ostringstream msg;
      msg << "the front did not close within " << maxTriangles << " triangles";
      if (!this->Triangles.empty())
      {
        const auto& t = this->Triangles.back();
        const Vec2 c = (1.0 / 3.0) * (this->Points[t[0]] + this->Points[t[1]] + this->Points[t[2]]);
        msg << " (the last one at " << describePoint(c) << ")";
      }
      msg << "; the size field may be too fine for the domain, or two boundaries may lie "
             "closer together than the sizes there";
      result.Code = Outcome::TriangleLimit;
      result.Error = msg.str();
      return result;
    }
    std::int32_t f = next;
    next = -1;
    if (f < 0 || !this->Faces[f].Active)
    {
      if (this->Queue.empty())
      {
        result.Code = Outcome::Internal;
        result.Error = "internal error: active front faces are missing from the work queue";
        return result;
      }
      f = this->Queue.top();
    }
    // After two failures, the small loop of the front through the face is
    // closed whatever its size, if nothing else was found (see closeCavity).
    if (this->tryFace(f) || (this->Faces[f].Level >= 2 && this->closeCavity(f)))
    {
#ifdef ARM_FRONT_CHECKS
      this->checkInvariants(domainArea, f);
#endif
      const auto& t = this->Triangles.back();
      meshedArea += 0.5 * cross(this->Points[t[1]] - this->Points[t[0]], this->Points[t[2]] - this->Points[t[0]]);
      // As in the paper, continue with the first active face of the range, so
      // the front advances as a spiral without a search for the next face, but
      // only while that face is about as short as the shortest of the front:
      // on graded meshes shortest-first keeps fine and coarse fronts from
      // meeting at very different sizes.
      const double shortest = this->Queue.empty() ? HUGE_VAL : this->Queue.topKey();
      for (std::int32_t g : this->Range)
      {
        if (this->Faces[g].Active && this->Faces[g].Level == 0)
        {
          if (this->keyOf(g) <= SpiralSlack * shortest)
          {
            next = g;
          }
          break;
        }
      }
    }
    else
    {
      Face& face = this->Faces[f];
      if (face.Level >= MaxLevel)
      {
        const Vec2 a = this->Points[face.A];
        const Vec2 b = this->Points[face.B];
        std::ostringstream msg;
        msg.precision(17);
        msg << "the front cannot close at the face " << describePoint(a) << " - "
            << describePoint(b) << ": no valid triangle was found after " << MaxLevel + 1
            << " attempts; " << this->ActiveCount
            << " front faces remain (is a gap between boundaries there narrower than the "
               "size?)";
        result.Code = Outcome::FrontFailed;
        result.Error = msg.str();
        return result;
      }
      ++face.Level;
      this->Queue.update(f, this->keyOf(f));
    }
    if (this->Options.Progress && this->Triangles.size() - lastReport >= 8192)
    {
      lastReport = this->Triangles.size();
      if (!this->Options.Progress(std::min(1.0, meshedArea / domainArea)))
      {
        markAborted(result);
        return result;
      }
    }
  }

  if (this->InactiveHoles > 0)
  {
    result.Code = Outcome::Internal;
    result.Error = "internal error: the front closed without reaching every hole";
    return result;
  }
  // Every triangle is positive and the front closed, so the triangles cover the
  // domain a whole number of times; the area tells whether that number is one.
  double sum = 0.0;
  double compensation = 0.0;
  for (const auto& t : this->Triangles)
  {
    const double area = 0.5 *
      cross(this->Points[t[1]] - this->Points[t[0]], this->Points[t[2]] - this->Points[t[0]]);
    const double y = area - compensation;
    const double s = sum + y;
    compensation = (s - sum) - y;
    sum = s;
  }
  if (std::fabs(sum - domainArea) > 1e-9 * domainArea)
  {
    std::ostringstream msg;
    msg.precision(17);
    msg << "internal error: the triangles cover an area of " << userArea(sum)
        << " but the domain has " << userArea(domainArea);
    result.Code = Outcome::Internal;
    result.Error = msg.str();
    return result;
  }
  result.Ok = true;
  result.Points = std::move(this->Points);
  result.Sizes = std::move(this->Sizes);
  result.Triangles = std::move(this->Triangles);
  result.FanEdges = std::move(this->FanEdges);
  return result;
}

} // namespace front

namespace
{
// The front alone's clearances (see FrontOptions::PointClearance) and its
// edge bar for taking an existing point at once (sqrt 2, the edges' band).
constexpr double AlonePointClearance = 0.8;
constexpr double AloneFaceClearance = 0.5;
constexpr double AloneAcceptLength = 1.41;
} // namespace

FrontOptions FrontOptions::frontAlone() const
{
  FrontOptions alone = *this;
  alone.PointClearance = std::max(alone.PointClearance, AlonePointClearance);
  alone.FaceClearance = std::max(alone.FaceClearance, AloneFaceClearance);
  alone.MoveCrowdingPoints = true;
  alone.AcceptLength = AloneAcceptLength;
  alone.DeferPoorFallbacks = true;
  alone.SpreadBoundaryFaces = true;
  alone.CapSpreadRatio = 0.0;
  return alone;
}

FrontResult advanceFront(std::vector<Vec2> points, std::vector<double> sizes,
  const std::vector<std::array<std::int32_t, 2>>& faces, const SizeField& field, double domainArea,
  const FrontOptions& options, const std::vector<std::vector<std::array<std::int32_t, 2>>>& holes,
  const std::vector<std::array<std::int32_t, 3>>& corners)
{
  front::Front front(std::move(points), std::move(sizes), field, options);
  return front.run(faces, domainArea, holes, corners);
}

} // namespace arm
