// The advancing front's state and steps behind advanceFront, one part a
// file: FrontFaces.cxx (the faces, the range queries and holes joining),
// FrontPlacement.cxx (the rules that place a face's apex), SmallLoops.cxx
// (closing the last small cavities), CornerFans.cxx (sharp corners and their
// fans), CrowdingPoints.cxx (moving a crowding point for the front alone);
// AdvancingFront.cxx runs the front. Internal to Meshing.
#pragma once

#include "Meshing/Front/AdvancingFront.h"

#include "Meshing/Front/FaceHeap.h"
#include "Location/SegmentTree.h"

#include <algorithm>
#include <cmath>
#ifdef ARM_FRONT_CHECKS
#include <cstdio>
#include <cstdlib>
#endif

namespace arm
{
namespace front
{

constexpr int MaxLevel = 5; // a face that fails this many times stops the run
// The front's fixed rules (see docs/design.md, "Advancing front"):
constexpr double MaxDeviation = 0.7; // first attempt: front points this near the ideal (sides)
constexpr double AcceptAngle = 30.0; // smallest angle (degrees) to take a front point at once
constexpr double MaxStretch = 2.0;   // the ideal triangle's sides are at most this times its base
constexpr double RangeFactor = 1.5;  // a range's half-width around the ideal point (local sizes)
constexpr double SpiralSlack = 1.1;  // next face from the last range while this near the shortest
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
// split put them. The front's last fallback level can reach one (next to a
// sharp constraint bend), which would cover that edge twice: it is refused.
// Boundaries 1e-12 apart on a unit domain still give triangles 200 times
// above the bound.
constexpr double RoundingSine = 1e-13;
inline bool flat(Vec2 a, Vec2 b, Vec2 c)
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
  // next to a finer boundary, whose nodes set the field there) can cross the
  // new triangle with its mid-point far outside the range, and a triangle
  // over it would take the front out of the domain. So such "long" faces are
  // also filed by the cells of a square grid that their boxes meet, and added
  // to every range whose box meets theirs: every face that can cross a new
  // triangle is in its range. A face longer than LongRatio times the field at
  // its mid-point is long; the ratio lies above the faces the front makes
  // itself, so the grid leaves the Data shapes' meshes as they are
  // (docs/design.md, Advancing front).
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
  LargeArray<std::int32_t> FirstCorner;
  LargeArray<std::int32_t> NextCorner;
  std::vector<std::int32_t> Fan;
  std::int64_t ActiveCount = 0;
  std::vector<std::array<std::int32_t, 2>> FanEdges; // see fanCorner
  // Scratch space of one attempt.
  std::vector<std::int32_t> Range;
  std::vector<std::int32_t> RangePoints;
  std::vector<std::pair<double, std::int32_t>> Candidates;
};

} // namespace front
} // namespace arm
