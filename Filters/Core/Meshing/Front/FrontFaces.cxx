// The front's faces: adding and removing them (with the long faces' grid),
// the triangles made, the range queries around a new triangle and the holes
// that join the front when a range first reaches them.
#include "Meshing/Front/ActiveFront.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace front
{
namespace
{
std::uint64_t cellKey(std::int64_t ix, std::int64_t iy)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
    static_cast<std::uint32_t>(iy);
}
} // namespace

std::int32_t Front::addFace(std::int32_t a, std::int32_t b)
{
  const Vec2 pa = this->Points[a];
  const Vec2 pb = this->Points[b];
  const auto id = static_cast<std::int32_t>(this->Faces.size());
  this->Faces.push_back({ a, b, 0.5 * (pa.x + pb.x), 0.5 * (pa.y + pb.y), 0, true, false });
  // The field at the mid-point only where the field at the ends leaves the
  // face in doubt: it changes by at most (g - 1) |x - y|, so a face with
  // len <= LongRatio h_end / (1 + LongRatio (g - 1) / 2) is not long.
  const double len = dist(pa, pb);
  auto fieldAt = [this](std::int32_t v) {
    const bool input = static_cast<std::size_t>(v) < this->InputField.size();
    return input ? this->InputField[v] : this->Sizes[v];
  };
  const double surelyShort = this->SurelyShortScale * std::max(fieldAt(a), fieldAt(b));
  if (len > surelyShort &&
    len > LongRatio * this->Field({ this->Faces.back().MidX, this->Faces.back().MidY }))
  {
    this->fileLongFace(id);
  }
  this->Tree.insert(id, this->Faces.back().MidX, this->Faces.back().MidY);
  this->Edges.emplace(edgeKey(a, b), id);
  this->Queue.push(id, this->keyOf(id));
  ++this->ActiveCount;
  return id;
}

double Front::keyOf(std::int32_t f) const
{
  const Face& face = this->Faces[f];
  // Each failure quadruples the key so the rest of the front moves first.
  return dist(this->Points[face.A], this->Points[face.B]) * (1 << (2 * face.Level));
}

void Front::removeFace(std::int32_t f)
{
  Face& face = this->Faces[f];
  face.Active = false;
  this->Tree.erase(f);
  this->Edges.erase(edgeKey(face.A, face.B));
  this->Queue.remove(f);
  --this->ActiveCount;
}

void Front::fileLongFace(std::int32_t f)
{
  const Vec2 a = this->Points[this->Faces[f].A];
  const Vec2 b = this->Points[this->Faces[f].B];
  if (this->LongCell == 0.0)
  {
    this->LongCell = std::max(dist(a, b), 1e-300);
  }
  const double x0 = std::floor(std::min(a.x, b.x) / this->LongCell);
  const double x1 = std::floor(std::max(a.x, b.x) / this->LongCell);
  const double y0 = std::floor(std::min(a.y, b.y) / this->LongCell);
  const double y1 = std::floor(std::max(a.y, b.y) / this->LongCell);
  constexpr double limit = 2.0e9; // cell indices stay within 32 bits
  if (!(std::fabs(x0) < limit && std::fabs(x1) < limit && std::fabs(y0) < limit &&
        std::fabs(y1) < limit) ||
    (x1 - x0 + 1.0) * (y1 - y0 + 1.0) > static_cast<double>(MaxLongCells))
  {
    this->LongFaces.push_back(f);
    return;
  }
  for (auto ix = static_cast<std::int64_t>(x0); ix <= static_cast<std::int64_t>(x1); ++ix)
  {
    for (auto iy = static_cast<std::int64_t>(y0); iy <= static_cast<std::int64_t>(y1); ++iy)
    {
      this->LongGrid[cellKey(ix, iy)].push_back(f);
    }
  }
}

// Adds to Range the long faces whose bounding box meets [lo, hi] that it does
// not hold yet, keeping it in increasing face order; forgets removed ones.
void Front::addLongFaces(const double lo[2], const double hi[2])
{
  if (++this->LongQuery == 0)
  {
    std::fill(this->LongSeen.begin(), this->LongSeen.end(), 0u);
    this->LongQuery = 1;
  }
  if (this->LongSeen.size() < this->Faces.size())
  {
    this->LongSeen.resize(this->Faces.capacity(), 0u);
  }
  const std::size_t found = this->Range.size();
  auto consider = [&](std::int32_t g) {
    if (this->LongSeen[g] == this->LongQuery)
    {
      return;
    }
    this->LongSeen[g] = this->LongQuery;
    const Face& face = this->Faces[g];
    const Vec2 a = this->Points[face.A];
    const Vec2 b = this->Points[face.B];
    const auto first = this->Range.begin();
    if (std::max(a.x, b.x) >= lo[0] && std::min(a.x, b.x) <= hi[0] &&
      std::max(a.y, b.y) >= lo[1] && std::min(a.y, b.y) <= hi[1] &&
      !std::binary_search(first, first + static_cast<std::ptrdiff_t>(found), g))
    {
      this->Range.push_back(g);
    }
  };
  // Drops the removed faces from a list, then considers the rest.
  auto visit = [&](std::vector<std::int32_t>& list) {
    std::size_t kept = 0;
    for (std::int32_t g : list)
    {
      if (this->Faces[g].Active)
      {
        list[kept++] = g;
        consider(g);
      }
    }
    list.resize(kept);
  };
  visit(this->LongFaces);
  const double x0 = std::floor(lo[0] / this->LongCell);
  const double x1 = std::floor(hi[0] / this->LongCell);
  const double y0 = std::floor(lo[1] / this->LongCell);
  const double y1 = std::floor(hi[1] / this->LongCell);
  if ((x1 - x0 + 1.0) * (y1 - y0 + 1.0) <= static_cast<double>(this->LongGrid.size()))
  {
    for (auto ix = static_cast<std::int64_t>(x0); ix <= static_cast<std::int64_t>(x1); ++ix)
    {
      for (auto iy = static_cast<std::int64_t>(y0); iy <= static_cast<std::int64_t>(y1); ++iy)
      {
        const auto it = this->LongGrid.find(cellKey(ix, iy));
        if (it != this->LongGrid.end())
        {
          visit(it->second);
        }
      }
    }
  }
  else
  {
    for (auto& cell : this->LongGrid) // a range wider than the grid's filled cells
    {
      visit(cell.second);
    }
  }
  if (this->Range.size() > found)
  {
    const auto middle = this->Range.begin() + static_cast<std::ptrdiff_t>(found);
    std::sort(middle, this->Range.end());
    std::inplace_merge(this->Range.begin(), middle, this->Range.end());
  }
}

void Front::closeOrAdd(std::int32_t from, std::int32_t to)
{
  auto it = this->Edges.find(edgeKey(to, from));
  if (it != this->Edges.end())
  {
    this->removeFace(it->second);
  }
  else
  {
    this->addFace(from, to);
  }
}

void Front::addTriangle(std::int32_t a, std::int32_t b, std::int32_t c)
{
  const auto t = static_cast<std::int32_t>(this->Triangles.size());
  this->Triangles.push_back({ a, b, c });
  if (!this->Options.MoveCrowdingPoints)
  {
    return;
  }
  if (this->FirstCorner.size() < this->Points.size())
  {
    this->FirstCorner.resize(this->Points.capacity(), -1);
  }
  const std::int32_t corners[3] = { a, b, c };
  for (int k = 0; k < 3; ++k)
  {
    const std::int32_t v = corners[k];
    std::int32_t next = -1;
    if (static_cast<std::size_t>(v) >= this->InputField.size())
    {
      next = this->FirstCorner[v];
      this->FirstCorner[v] = 3 * t + k;
    }
    this->NextCorner.push_back(next);
  }
}

// Holes whose bounding box meets [lo, hi] join the front. A new triangle lies
// inside its face's range box, so a hole is in the front before any triangle
// can reach it.
void Front::activateHoles(const double lo[2], const double hi[2])
{
  if (this->InactiveHoles == 0)
  {
    return;
  }
  this->Reached.clear();
  this->HoleBoxes.queryBox(lo, hi, [this](std::int32_t g) { this->Reached.push_back(g); });
  std::vector<std::array<std::int32_t, 3>> corners;
  for (std::int32_t g : this->Reached)
  {
    if (this->HoleActive[g])
    {
      continue; // in the front already, or reported twice
    }
    this->HoleActive[g] = 1;
    --this->InactiveHoles;
    for (const auto& e : *this->Holes[g])
    {
      this->Faces[this->addFace(e[0], e[1])].Boundary = true;
    }
    corners.insert(corners.end(), this->HoleCorners[g].begin(), this->HoleCorners[g].end());
  }
  // After the loop: filling a corner gathers a range, which may reach more
  // holes and so reuses Reached.
  this->fillCorners(corners);
}

// The faces (Range) and their points (RangePoints) that a new triangle
// inside [lo, hi] must be checked against; holes there join the front first.
void Front::gatherRange(const double lo[2], const double hi[2])
{
  this->activateHoles(lo, hi);
  this->Tree.rangeQuery(lo[0], hi[0], lo[1], hi[1], this->Range);
  if (this->LongCell > 0.0)
  {
    this->addLongFaces(lo, hi);
  }
  this->RangePoints.clear();
  for (std::int32_t g : this->Range)
  {
    this->RangePoints.push_back(this->Faces[g].A);
    this->RangePoints.push_back(this->Faces[g].B);
  }
  std::sort(this->RangePoints.begin(), this->RangePoints.end());
  this->RangePoints.erase(
    std::unique(this->RangePoints.begin(), this->RangePoints.end()), this->RangePoints.end());
}

// gatherRange for the box [lo, hi] grown by margin on every side.
void Front::gatherRange(const double lo[2], const double hi[2], double margin)
{
  const double grownLo[2] = { lo[0] - margin, lo[1] - margin };
  const double grownHi[2] = { hi[0] + margin, hi[1] + margin };
  this->gatherRange(grownLo, grownHi);
}

} // namespace front
} // namespace arm
