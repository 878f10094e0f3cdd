#include "Meshing/AdvancingFront.h"

#include "Meshing/FaceHeap.h"
#include "Meshing/Frame.h"
#include "Location/SegmentTree.h"

#include <algorithm>
#include <cmath>
#ifdef ARM_FRONT_CHECKS
#include <cstdio>
#include <cstdlib>
#endif
#include <sstream>

namespace arm
{
namespace
{

constexpr int MaxLevel = 5; // a face that fails this many times stops the run
// A point moved by moveCrowdingPoint keeps this share of the ideal point's
// clearances from the front points and faces around it.
constexpr double MoveGap = 0.7;

struct Face
{
  std::int32_t A;
  std::int32_t B;
  double MidX;
  double MidY;
  std::uint8_t Level; // failed attempts so far
  bool Active;
  bool Boundary; // an input edge: of an outer loop, a hole or a constraint
};

// Counter-clockwise by the exact test, but flat to the rounding of its nodes:
// twice its area is below 1e-13 of its longest side squared (the sine of its
// smallest angle is below about 1e-13). Three nodes that split one straight
// input edge are such a triangle, positive only by the rounding of where the
// split put them; the front took one, at its last fallback level, next to a
// 1.3 degree bend of a constraint. Boundaries 1e-12 apart on a unit domain
// still give triangles 200 times above the bound.
constexpr double RoundingSine = 1e-13;
bool flat(Vec2 a, Vec2 b, Vec2 c)
{
  const double longest = std::max({ dist2(a, b), dist2(b, c), dist2(c, a) });
  return std::fabs(cross(b - a, c - a)) <= RoundingSine * longest;
}

inline std::uint64_t edgeKey(std::int32_t a, std::int32_t b)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

class Front
{
public:
  Front(std::vector<Vec2>&& points, std::vector<double>&& sizes, const SizeField& field,
    const FrontOptions& options)
    : Points(std::move(points))
    , Sizes(std::move(sizes))
    , Field(field)
    , Options(options)
    , SurelyShortScale(LongRatio / (1.0 + 0.5 * LongRatio * field.growth()))
  {
  }

  FrontResult run(const std::vector<std::array<std::int32_t, 2>>& initial, double domainArea,
    const std::vector<std::vector<std::array<std::int32_t, 2>>>& holes,
    const std::vector<std::array<std::int32_t, 3>>& corners);

private:
  std::int32_t addFace(std::int32_t a, std::int32_t b);
  void removeFace(std::int32_t f);
  bool tryFace(std::int32_t f);
  bool fillCorner(std::int32_t apex, std::int32_t next, std::int32_t previous);
  void fanCorner(std::int32_t apex, std::int32_t next, std::int32_t previous);
  void fillCorners(const std::vector<std::array<std::int32_t, 3>>& corners);
  std::int32_t fanStep(std::int32_t f, std::int32_t apex);
  void gatherRange(const double lo[2], const double hi[2]);
  void gatherRange(const double lo[2], const double hi[2], double margin);
  Vec2 spreadIdealPoint(const Face& face, double len, Vec2 ideal, double side) const;
  void activateHoles(const double lo[2], const double hi[2]);
  bool closeSmallLoop(std::int32_t f, double h, double minimumAngle, bool anySize = false);
  bool closeCavity(std::int32_t f);
  bool moveCrowdingPoint(std::int32_t f, std::int32_t ip, Vec2 ideal, double reach, double tol,
    double toBeat, double pointGap, double faceGap);
  void addTriangle(std::int32_t a, std::int32_t b, std::int32_t c);
  bool triangleIsValid(std::int32_t ia, std::int32_t ib, std::int32_t ic, Vec2 c, double tol) const;
  bool edgeConflicts(std::int32_t ip, std::int32_t iq, Vec2 p, Vec2 q) const;
  void closeOrAdd(std::int32_t from, std::int32_t to);
#ifdef ARM_FRONT_CHECKS
  // Debug builds with -DARM_FRONT_CHECKS: the front's area plus the triangles'
  // equals the domain's after every step. O(front + mesh) per step.
  void checkInvariants(double domainArea, std::int32_t f) const
  {
    double area = 0.0;
    for (const Face& face : this->Faces)
    {
      area += face.Active ? 0.5 * cross(this->Points[face.A], this->Points[face.B]) : 0.0;
    }
    for (const auto& t : this->Triangles)
    {
      area += 0.5 * cross(this->Points[t[1]] - this->Points[t[0]], this->Points[t[2]] - this->Points[t[0]]);
    }
    for (std::size_t g = 0; g < this->Holes.size(); ++g)
    {
      for (std::size_t k = 0; !this->HoleActive[g] && k < this->Holes[g]->size(); ++k)
      {
        const auto& e = (*this->Holes[g])[k];
        area += 0.5 * cross(this->Points[e[0]], this->Points[e[1]]); // holes not yet reached
      }
    }
    // The newest triangle must not overlap any front face or contain a front point.
    const auto& t = this->Triangles.back();
    for (const Face& face : this->Faces)
    {
      if (!face.Active)
      {
        continue;
      }
      for (std::int32_t v : { face.A, face.B })
      {
        if (v != t[0] && v != t[1] && v != t[2] &&
          orient(this->Points[t[0]], this->Points[t[1]], this->Points[v]) > 0 &&
          orient(this->Points[t[1]], this->Points[t[2]], this->Points[v]) > 0 &&
          orient(this->Points[t[2]], this->Points[t[0]], this->Points[v]) > 0)
        {
          std::fprintf(stderr, "front point %d inside the new triangle %zu (%g %g) (%g %g) (%g %g) made from face %d\n", v, this->Triangles.size() - 1,
            this->Points[t[0]].x, this->Points[t[0]].y, this->Points[t[1]].x, this->Points[t[1]].y, this->Points[t[2]].x, this->Points[t[2]].y, f);
          std::abort();
        }
      }
    }
    if (std::fabs(area - domainArea) > 1e-9 * domainArea)
    {
      std::fprintf(stderr, "front invariant broken after face %d (%d -> %d), %zu triangles\n", f,
        this->Faces[f].A, this->Faces[f].B, this->Triangles.size());
      std::abort();
    }
  }
#endif

  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  const SizeField& Field;
  const FrontOptions& Options;
  FrontTree Tree;
  LargeArray<Face> Faces;
  // Holes not yet in the front, found by their bounding boxes.
  std::vector<const std::vector<std::array<std::int32_t, 2>>*> Holes;
  std::vector<char> HoleActive;
  std::vector<std::vector<std::array<std::int32_t, 3>>> HoleCorners; // filled as a hole joins
  SegmentTree<2> HoleBoxes;
  std::size_t InactiveHoles = 0;
  std::vector<std::int32_t> Reached;
  std::unordered_map<std::uint64_t, std::int32_t> Edges; // active directed face -> id
  // A range query finds a face by its mid-point, which is enough for faces
  // about as long as the size field asks near them, the range reaching a half
  // size beyond the new triangle. A face much longer than that (a hole's edge
  // next to a finer boundary, whose nodes set the field there; before kept
  // input edges put a floor under the field, also a kept edge where the sizes
  // are far smaller) can cross the new triangle with its mid-point far outside the range:
  // such "long" faces are also filed by the cells of a square grid that their
  // boxes meet, and added to every range whose box meets theirs. Without
  // this, the front left a unit square through a kept edge of length 1 whose
  // end sizes were 1e-4 and 5e-3, and never closed. (With a ratio of 1.5 the
  // Data shapes' meshes changed, so the front makes faces that long; with 2
  // they are the same.)
  static constexpr double LongRatio = 2.0;
  // A face no longer than this times the field at its larger end is not long
  // (see addFace).
  const double SurelyShortScale;
  static constexpr std::int64_t MaxLongCells = 64; // more: the face is scanned always
  double LongCell = 0.0; // the grid's side: the first long face's length (0: none yet)
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> LongGrid;
  std::vector<std::int32_t> LongFaces; // long faces that meet too many cells
  LargeArray<std::uint32_t> LongSeen; // per face: the last query that met it
  std::uint32_t LongQuery = 0;
  void fileLongFace(std::int32_t f);
  // The field at each input point (a boundary node's own size can exceed it,
  // where another boundary is closer than that size); new points have theirs
  // in Sizes.
  std::vector<double> InputField;
  void addLongFaces(const double lo[2], const double hi[2]);
  // Work list: shortest face first; a failed face gets a larger key.
  FaceHeap Queue;
  double keyOf(std::int32_t f) const;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  // The triangles at each point the front made, for moveCrowdingPoint: the
  // first corner (3 t + k) at the point and, per corner, the next (-1 ends).
  std::vector<std::int32_t> FirstCorner;
  std::vector<std::int32_t> NextCorner;
  std::vector<std::int32_t> Fan;
  std::int64_t ActiveCount = 0;
  std::vector<std::array<std::int32_t, 2>> FanEdges; // see FrontOptions::TipFans
  // Scratch space of one attempt.
  std::vector<std::int32_t> Range;
  std::vector<std::int32_t> RangePoints;
  std::vector<std::pair<double, std::int32_t>> Candidates;
};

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

namespace
{
std::uint64_t cellKey(std::int64_t ix, std::int64_t iy)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
    static_cast<std::uint32_t>(iy);
}
} // namespace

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
  // no other filling (a channel 1.2e-6 wide at size 0.005 left the triangle of
  // its mouth's two corners and the next node on the wall they lie on, twice
  // its area 3e-15 of its longest side squared).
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
  if (!(nearest > this->Options.MaxDeviation * side && nearest < side))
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

// A sharp input corner: the triangle of its apex and the first nodes on its
// two sides, when it is valid (the faces are there, it crosses no face and
// holds no front point). The front itself would take such a triangle only
// after failing the faces several times, and meanwhile it put points into
// the corner (a 10 degree corner came out as two triangles of 5 degrees).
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
  const double halfWidth = this->Options.RangeFactor * reach;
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

// The fans of a sharp corner (see FrontOptions::TipFans): from each face along
// a side of the corner on its far side (the reverses of its two sides), one
// fan step after another while they succeed, at most MaxFanSteps.
void Front::fanCorner(std::int32_t apex, std::int32_t next, std::int32_t previous)
{
  if (!this->Options.TipFans)
  {
    return;
  }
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
    this->gatherRange(lo, hi, this->Options.RangeFactor * reach);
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
  double keep = this->Options.AcceptAngle;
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

// The last resort for a face that failed twice: the closed loop of at most
// MaxLoop front faces through it, whatever their lengths, triangulated as in
// closeSmallLoop when nothing of the front lies inside. The front's own
// candidates reach only as far as the local size, so a cavity of faces far
// longer than that (left where the sizes shrink fast, next to a gap) stayed
// open (found by fuzzing: a triangle 0.0016 wide and 0.05 long, and a
// quadrilateral of faces 0.03-0.05 long where the size was 0.001, both next
// to constraints).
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
      this->gatherRange(lo, hi, this->Options.RangeFactor * longest);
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
  const double guessSide = std::clamp(hMid, 0.6 * len, this->Options.MaxStretch * len);
  const double guessHeight = std::sqrt(std::max(guessSide * guessSide - 0.25 * len * len, 0.09 * len * len));
  const double h = this->Field.uniform() ? hMid
                                          : 0.5 * (hMid + this->Field(mid + guessHeight * normal));
  const double side = std::clamp(h, 0.6 * len, this->Options.MaxStretch * len);
  const double heightScale = level >= 2 ? 0.5 : 1.0;
  const double height =
    heightScale * std::sqrt(std::max(side * side - 0.25 * len * len, 0.09 * len * len));
  Vec2 ideal = mid + height * normal;
  // The range must hold every face that could cross the new triangle, and a face
  // is found by its mid-point: so it reaches over half the longest face nearby.
  // Faces follow the size field, which changes by a bounded ratio, so the local
  // size bounds them even where the front itself has become finer.
  const double reach = std::max({ side, len, h });
  const double halfWidth = this->Options.RangeFactor * reach * (level >= 3 ? (1 << (level - 2)) : 1);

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
  if (this->closeSmallLoop(f, h, level == 0 ? this->Options.AcceptAngle : fallbackFloor[level]))
  {
    return true;
  }

  // After a failure any point in the range may be the apex, but no farther from
  // the ideal point than the range's half-width over RangeFactor: a third of
  // the half-width stays between the triangle and the range's edge. A triangle
  // to a point at the edge could cross a face whose mid-point lies just outside
  // the range, which the checks below do not see (found by a random polygon
  // with a spike 0.003 wide: the front leaked out through its wall).
  const double candidateReach = halfWidth / this->Options.RangeFactor;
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
    if (orient(a, b, q) > 0 && d <= (level > 0 ? candidateReach : this->Options.MaxDeviation * side))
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
    if (longest > 0.0 && angle >= this->Options.AcceptAngle &&
      (dist(a, c) > longest * 0.5 * (this->Sizes[face.A] + this->Sizes[ic]) ||
        dist(b, c) > longest * 0.5 * (this->Sizes[face.B] + this->Sizes[ic])))
    {
      // A fallback, ahead of every worse-shaped one (see `poor` below).
      angle = std::nextafter(this->Options.AcceptAngle, 0.0);
    }
    if (angle <= fallbackAngle && angle < this->Options.AcceptAngle)
    {
      continue;
    }
    if (this->triangleIsValid(face.A, face.B, ic, c, tol))
    {
      if (angle >= this->Options.AcceptAngle)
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
    : level == 1 ? std::min(this->Options.PointClearance, this->Options.MaxDeviation) : 0.3;
  const double faceFactor = level == 0 ? this->Options.FaceClearance
    : level == 1 ? std::min(this->Options.FaceClearance, 0.5 * this->Options.MaxDeviation) : 0.15;
  const double pointClearance = pointFactor * side;
  const double faceClearance = faceFactor * side;
  // Where the ideal point is refused, an existing point is taken below the
  // accept angle, more readily after each failure of this face. Before that,
  // the front point nearest to the ideal point may move there (see
  // moveCrowdingPoint) when that beats the fallback. A poor triangle on a
  // first attempt (DeferPoorFallbacks) is not made: the face waits for the
  // front around it to move, unless a merge gives AcceptAngle.
  const double poor = std::nextafter(this->Options.AcceptAngle, 0.0);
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
  this->Triangles.reserve(static_cast<std::size_t>(1.05 * atLargest));
  this->Faces.reserve(static_cast<std::size_t>(1.6 * atLargest));
  this->Tree.reserve(static_cast<std::size_t>(1.6 * atLargest));
  this->Points.reserve(this->Points.size() + static_cast<std::size_t>(0.55 * atLargest));
  this->Sizes.reserve(this->Points.capacity());
  if (this->Options.MoveCrowdingPoints)
  {
    this->NextCorner.reserve(3 * this->Triangles.capacity());
    this->FirstCorner.assign(this->Points.capacity(), -1);
  }
  this->Queue.reserveFaces(static_cast<std::size_t>(1.6 * atLargest));
  for (const auto& e : initial)
  {
    if (this->Edges.count(edgeKey(e[0], e[1])) != 0)
    {
      std::ostringstream msg;
      msg << "the boundary holds the edge " << e[0] << "-" << e[1] << " twice";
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
      result.Error = msg.str();
      return result;
    }
    std::int32_t f = next;
    next = -1;
    if (f < 0 || !this->Faces[f].Active)
    {
      if (this->Queue.empty())
      {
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
          if (this->keyOf(g) <= this->Options.SpiralSlack * shortest)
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
        result.Error = "meshing was aborted";
        return result;
      }
    }
  }

  if (this->InactiveHoles > 0)
  {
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

} // namespace

FrontResult advanceFront(std::vector<Vec2> points, std::vector<double> sizes,
  const std::vector<std::array<std::int32_t, 2>>& faces, const SizeField& field, double domainArea,
  const FrontOptions& options, const std::vector<std::vector<std::array<std::int32_t, 2>>>& holes,
  const std::vector<std::array<std::int32_t, 3>>& corners)
{
  Front front(std::move(points), std::move(sizes), field, options);
  return front.run(faces, domainArea, holes, corners);
}

} // namespace arm
