// Sharp corners for generateMesh. A corner sharper than SharpCorner inside the
// domain is a gap that narrows to nothing: its two sides face each other
// across the domain. Sized to its width all the way, the sides would be split
// ever finer toward the corner (and the field's cones, reaching back from the
// first sources, split a wedge's sides finer than their width near the
// corner). So each side keeps its first stretch whole, a guard as long as the
// corner's size (at most half the side), ending at one node: one triangle,
// with the corner's angle, fills the corner, and from the guards on the gap
// pass sizes the sides to the width between them. A corner is any sector
// between two neighbouring segments around a vertex that lies in the domain:
// a loop's corner, either side of a constraint's bend, or the angle between a
// constraint and a loop (or another constraint) that it meets; a corner with
// the domain beyond a side too is guarded below bothSidesLimit.
#include "Meshing/MesherStages.h"

#include "Location/SegmentTree.h"

#include <algorithm>

namespace arm
{
namespace mesher
{
namespace
{
// A corner with another segment closer than twice its guard gets a shorter
// guard, half that distance, when that is at least this share of it; below,
// it is left unguarded, since shorter guards leave faces the front cannot
// close (docs/design.md, Sharp corners and constraint corners).
constexpr double MinGuardShare = 0.25;
} // namespace

std::vector<SharpCornerAt> guardSharpCorners(const std::vector<Vec2>& pts,
  std::vector<Segment>& segs, std::int32_t nLoops, const std::vector<double>& area,
  const std::vector<int>& depth, const std::vector<double>& inputSize,
  double bothSidesLimit)
{
  // Each segment seen from each of its ends, as a ray from that vertex, with
  // the sides of the ray the domain lies on (a constraint has it on both).
  struct Ray
  {
    std::int32_t Vertex;
    double Angle;
    std::size_t Seg;
    bool DomainCcw; // the domain lies counter-clockwise of the ray, near the vertex
    bool DomainCw;
  };
  std::vector<Ray> rays;
  rays.reserve(2 * segs.size());
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Segment& sg = segs[k];
    const bool loop = sg.Owner < nLoops;
    const bool left = !loop || domainLeftOf(area, depth, sg.Owner);
    const bool right = !loop || !left;
    const Vec2 d = pts[sg.V] - pts[sg.U];
    // From U the ray runs along U -> V, whose left is its counter-clockwise
    // side; from V it runs back, and the sides swap.
    rays.push_back({ sg.U, std::atan2(d.y, d.x), k, left, right });
    rays.push_back({ sg.V, std::atan2(-d.y, -d.x), k, right, left });
  }
  std::sort(rays.begin(), rays.end(), [](const Ray& r, const Ray& s) {
    return r.Vertex < s.Vertex || (r.Vertex == s.Vertex && r.Angle < s.Angle);
  });
  // The segments' boxes: a guard stays whole, so it must stay clear of every
  // other part of the boundary (a whole guard next to another vertex, as
  // where a constraint zigzags back next to its own corner, leaves faces the
  // front cannot close).
  std::vector<double> boxes(4 * segs.size());
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    segmentBox(pts[segs[k].U], pts[segs[k].V], &boxes[4 * k]);
  }
  SegmentTree<2> segmentBoxes;
  segmentBoxes.build(boxes.data(), static_cast<std::int32_t>(segs.size()), 0.0);
  std::vector<SharpCornerAt> corners;
  auto setGuard = [&](std::size_t k, std::int32_t v, double guard) {
    double& g = segs[k].U == v ? segs[k].GuardU : segs[k].GuardV;
    g = g > 0.0 ? std::min(g, guard) : guard;
  };
  for (std::size_t first = 0; first < rays.size();)
  {
    std::size_t end = first;
    while (end < rays.size() && rays[end].Vertex == rays[first].Vertex)
    {
      ++end;
    }
    const std::size_t n = end - first;
    // The sector from each ray counter-clockwise to the next one around the vertex.
    for (std::size_t i = 0; n >= 2 && i < n; ++i)
    {
      const Ray& out = rays[first + i];
      const Ray& in = rays[first + (i + 1) % n];
      const double angle = in.Angle - out.Angle + (i + 1 == n ? 2.0 * M_PI : 0.0);
      const bool bothSides = out.DomainCw || in.DomainCcw;
      if (!(out.DomainCcw && in.DomainCw) ||
        !(angle < (bothSides ? bothSidesLimit : SharpCorner)) || segs[out.Seg].Keep ||
        segs[in.Seg].Keep)
      {
        continue;
      }
      const std::int32_t v = out.Vertex;
      const Segment& a = segs[out.Seg];
      const Segment& b = segs[in.Seg];
      double guard = std::min({ inputSize[v], 0.5 * dist(pts[a.U], pts[a.V]),
        0.5 * dist(pts[b.U], pts[b.V]) });
      // Only a corner with no other segment within twice the guard: the
      // guards then stay at least as far from the rest of the boundary as they
      // are long. A both-sided corner nearer to one gets a guard of half that
      // distance (see MinGuardShare); other corners are left as they were
      // before guards.
      const Vec2 c = pts[v];
      const double lo[2] = { c.x - 2.0 * guard, c.y - 2.0 * guard };
      const double hi[2] = { c.x + 2.0 * guard, c.y + 2.0 * guard };
      double nearestOther = HUGE_VAL;
      segmentBoxes.queryBox(lo, hi, [&](std::int32_t m) {
        const Segment& other = segs[m];
        if (other.U != v && other.V != v)
        {
          nearestOther = std::min(nearestOther, distToSegment(c, pts[other.U], pts[other.V]));
        }
      });
      if (!(nearestOther >= 2.0 * guard))
      {
        if (!bothSides || !(0.5 * nearestOther >= MinGuardShare * guard))
        {
          continue;
        }
        guard = 0.5 * nearestOther;
      }
      setGuard(out.Seg, v, guard);
      setGuard(in.Seg, v, guard);
      corners.push_back({ v, out.Seg, in.Seg });
    }
    first = end;
  }
  return corners;
}

std::vector<std::array<std::int32_t, 3>> frontCorners(
  const std::vector<SharpCornerAt>& sharpCorners,
  const std::vector<std::vector<std::int32_t>>& chains,
  const std::vector<std::int32_t>& inputToMesh)
{
  std::vector<std::array<std::int32_t, 3>> corners;
  for (const SharpCornerAt& c : sharpCorners)
  {
    const std::int32_t apex = inputToMesh[c.Apex];
    // The node that ends the guard of segment k at the apex.
    auto guardNode = [&](std::size_t k) {
      const auto& chain = chains[k];
      if (chain.size() < 3)
      {
        return std::int32_t{ -1 }; // no guard node on that side
      }
      return chain.front() == apex ? chain[1] : chain[chain.size() - 2];
    };
    const std::int32_t next = guardNode(c.Next);
    const std::int32_t previous = guardNode(c.Previous);
    if (next >= 0 && previous >= 0)
    {
      corners.push_back({ apex, next, previous });
    }
  }
  return corners;
}

} // namespace mesher
} // namespace arm
