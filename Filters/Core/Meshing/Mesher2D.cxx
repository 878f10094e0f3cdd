#include "Meshing/Mesher2D.h"
#include "Meshing/BackgroundSizes.h"
#include "Meshing/Frame.h"

#include "Meshing/MeshOptimizer.h"
#include "Location/SegmentTree.h"
#include "Meshing/SizeField.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

namespace arm
{
namespace
{

// A kept input edge longer than this many times the smaller size at its ends
// puts a floor under the field next to it (see generateMesh).
constexpr double KeptEdgeFloorRatio = 1.5;

// The front's clearances when it makes the mesh alone (see
// FrontOptions::PointClearance): on the test shapes its smallest angles went
// from 17-31 to 21-30 degrees with 0.8 and 0.5 (0.7 and 0.35 with the
// post-pass); 0.9 reached 32.5 on some shapes but coarsened the graded ones
// (840 -> 740 triangles on the contraction at size 0.5).
constexpr double AlonePointClearance = 0.8;
constexpr double AloneFaceClearance = 0.5;
// With the three rules of the front alone (see FrontOptions::MoveCrowdingPoints):
// existing points are taken at once only up to the edge bar, sqrt 2.
constexpr double AloneAcceptLength = 1.41;

// Narrow gaps (see addGapSources): a node's size becomes the width of the gap
// it faces when that is below GapShrink times its size, and not below
// MinGapFraction of it (narrower gaps are left to the front); a point nearer
// along the boundary than SameFeatureArc times its distance is not across a
// gap; GapRounds bounds the rounds of splitting and capping.
constexpr double GapShrink = 0.8;
constexpr double MinGapFraction = 1e-2;
constexpr double SameFeatureArc = 3.0;
constexpr int GapRounds = 6;
// A wall is split at the half-way crossings (staggered against the wall it
// faces) only with at least this many nodes facing that wall: the shift puts
// a half-length edge at each end of the wall, which on a polygon of short
// edges (a thin ring of 200-gons, 3 nodes an edge) halved every edge (mean
// quality 0.939 -> 0.909).
constexpr int StaggerMinNodes = 8;
// A corner sharper than this inside the domain is guarded (see
// guardSharpCorners): below it, points on the corner's two sides are farther
// apart along the boundary than SameFeatureArc times their distance, so the
// gap pass sees the sides as facing each other.
const double SharpCorner = 2.0 * std::atan(1.0 / SameFeatureArc); // 36.87 degrees
// A corner whose sides have the domain beyond them too (a constraint's bend,
// or a constraint meeting a wall) is guarded only below this. The guard, a
// face as long as the corner's size next to faces as short as the width,
// leaves a jump in the sizes on the sides' far side: measured on a bend and on
// a constraint meeting a wall at size 0.05, guarded corners give 31.5 degrees
// away from the corner at 8 degrees (25.7 unguarded) and 34.6 at 10 (30.0),
// but unguarded ones give 33.8 at 12 and 36.9 at 15 with 15% fewer triangles.
// (The far side's jump is now taken by the corners' fans, FrontOptions::TipFans.)
// Those were measured at the corner's own sides; the tests' present checker
// also holds a constraint's free end to 30 degrees, and there the unguarded
// corners failed: an unguarded bend's sides never face each other in the gap
// pass, so a V whose free ends lie within a size of the other side (a wedge
// 0.55 sizes wide at a free end, next to a bend of 15 degrees) kept the sizes
// asked and got 27-29.9 degrees at the ends. Guarding up to 20 degrees took
// the fuzzed constraints below the bar from 14 to 9 of 261 (56 to 46 of 870),
// with 5.6% more triangles and the mean of the mean qualities 0.0008 lower;
// 30 degrees gave 8 and 44 at 9.9% more triangles.
// The front alone guards them up to SharpCorner: unguarded bends of 12.5-25
// degrees gave it triangles of 12-21 degrees off the corner, guarded ones meet
// the bar, and of 261 fuzzed constraints 60 missed it where 174 did (counted
// with the tests' former checker, which exempted constraints' vertices).
const double SharpCornerBothSides = 20.0 * M_PI / 180.0;
// A corner with another segment closer than twice its guard gets a shorter
// guard, half that distance, when that is at least this share of it; below,
// it is left unguarded (a corner 0.001 from another segment at size 0.023 had
// left faces the front could not close, and 0.05 made 2 of 261 fuzzed
// constraints fail to close where 0.1 and 0.25 made none).
constexpr double MinGuardShare = 0.25;

struct Segment
{
  std::int32_t U;
  std::int32_t V;
  std::int32_t Owner; // loop index, or loop count + constraint index
  bool Keep = false;  // never split
  // Stretches next to U and V left whole, each ending at one node: the guards
  // of a sharp corner (see guardSharpCorners).
  double GuardU = 0.0;
  double GuardV = 0.0;
  // Split at the half-way crossings, staggered against the wall it faces
  // across a gap (set at the end of addGapSources).
  bool HalfShift = false;
};

// Whether the domain lies left of loop l's edges in their input order: an
// outer loop (even nesting depth) drawn counter-clockwise, or a hole drawn
// clockwise.
bool domainLeftOf(const std::vector<double>& area, const std::vector<int>& depth, std::int32_t l)
{
  return (area[l] > 0.0) == (depth[l] % 2 == 0);
}

// Writes the bounding box of segment a-b (x min, x max, y min, y max) to box,
// as SegmentTree<2> reads its boxes.
void segmentBox(Vec2 a, Vec2 b, double* box)
{
  box[0] = std::min(a.x, b.x);
  box[1] = std::max(a.x, b.x);
  box[2] = std::min(a.y, b.y);
  box[3] = std::max(a.y, b.y);
}

std::string where(Vec2 p)
{
  return describePoint(p);
}

double signedArea(const std::vector<Vec2>& pts, const std::vector<std::int32_t>& loop)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 a = pts[loop[i]];
    const Vec2 b = pts[loop[(i + 1) % loop.size()]];
    sum += cross(a, b);
  }
  return 0.5 * sum;
}

// Exact crossing-number test; p must not lie on the loop.
bool insideLoop(const std::vector<Vec2>& pts, const std::vector<std::int32_t>& loop, Vec2 p)
{
  bool inside = false;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 u = pts[loop[i]];
    const Vec2 v = pts[loop[(i + 1) % loop.size()]];
    if ((u.y > p.y) != (v.y > p.y))
    {
      const int o = orient(u, v, p);
      if ((v.y > u.y && o > 0) || (v.y < u.y && o < 0))
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

// Checks every pair of segments that share a bucket of a uniform grid.
std::string findCrossing(const std::vector<Vec2>& pts, const std::vector<Segment>& segs)
{
  if (segs.empty())
  {
    return {};
  }
  Vec2 lo = pts[segs[0].U];
  Vec2 hi = lo;
  double totalLength = 0.0;
  for (const Segment& s : segs)
  {
    for (Vec2 p : { pts[s.U], pts[s.V] })
    {
      lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
      hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
    }
    totalLength += dist(pts[s.U], pts[s.V]);
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double cell = std::max(totalLength / segs.size(), extent / 1024.0);
  const int nx = std::max(1, static_cast<int>((hi.x - lo.x) / cell) + 1);
  const int ny = std::max(1, static_cast<int>((hi.y - lo.y) / cell) + 1);
  std::vector<std::pair<std::int64_t, std::int32_t>> entries;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Vec2 a = pts[segs[k].U];
    const Vec2 b = pts[segs[k].V];
    const int x0 = std::min(nx - 1, static_cast<int>((std::min(a.x, b.x) - lo.x) / cell));
    const int x1 = std::min(nx - 1, static_cast<int>((std::max(a.x, b.x) - lo.x) / cell));
    const int y0 = std::min(ny - 1, static_cast<int>((std::min(a.y, b.y) - lo.y) / cell));
    const int y1 = std::min(ny - 1, static_cast<int>((std::max(a.y, b.y) - lo.y) / cell));
    for (int iy = y0; iy <= y1; ++iy)
    {
      for (int ix = x0; ix <= x1; ++ix)
      {
        entries.emplace_back(static_cast<std::int64_t>(iy) * nx + ix, static_cast<std::int32_t>(k));
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  for (std::size_t i = 0; i < entries.size();)
  {
    std::size_t j = i;
    while (j < entries.size() && entries[j].first == entries[i].first)
    {
      ++j;
    }
    for (std::size_t m = i; m < j; ++m)
    {
      for (std::size_t n = m + 1; n < j; ++n)
      {
        const Segment& s = segs[entries[m].second];
        const Segment& t = segs[entries[n].second];
        const int shared = (s.U == t.U || s.U == t.V) + (s.V == t.U || s.V == t.V);
        const Vec2 p = pts[s.U];
        const Vec2 q = pts[s.V];
        const Vec2 u = pts[t.U];
        const Vec2 v = pts[t.V];
        bool bad = false;
        if (shared == 2)
        {
          bad = true;
        }
        else if (shared == 1)
        {
          const std::int32_t common = (s.U == t.U || s.U == t.V) ? s.U : s.V;
          const Vec2 c = pts[common];
          const Vec2 sOther = common == s.U ? q : p;
          const Vec2 tOther = common == t.U ? v : u;
          bad = onSegment(c, sOther, tOther) || onSegment(c, tOther, sOther);
        }
        else
        {
          bad = segmentsIntersect(p, q, u, v);
        }
        if (bad)
        {
          std::ostringstream msg;
          msg << "boundary edges cross or overlap: " << where(p) << " - " << where(q) << " and "
              << where(u) << " - " << where(v);
          return msg.str();
        }
      }
    }
    i = j;
  }
  return {};
}

const char* const TooManyBoundaryNodes =
  "the boundary would need more than ten million nodes; check the sizes";

// Splits segments so that their edge lengths follow the size: interpolated
// between the end sizes and limited by the field, n = round(integral of 1/h)
// edges of equal share of that integral.
class SegmentSplitter
{
public:
  /// Fills Params (in (0, 1)) and Sizes of the split points of a-b. False when
  /// that would take more than 10 million nodes.
  bool split(Vec2 a, Vec2 b, double ha, double hb, const SizeField& field, bool halfShift = false)
  {
    this->Params.clear();
    this->Sizes.clear();
    const double len = dist(a, b);
    auto sizeAt = [&](double t) { return sizeAlong(a, b, ha, hb, field, t); };
    this->Cumulative.assign(1, 0.0);
    this->Steps.assign(1, 0.0);
    double t = 0.0;
    while (t < 1.0)
    {
      const double step = std::min(1.0 - t, 0.2 * sizeAt(t) / len);
      const double tm = t + 0.5 * step;
      t = (1.0 - t - step <= 1e-12) ? 1.0 : t + step;
      this->Cumulative.push_back(this->Cumulative.back() + step * len / sizeAt(tm));
      this->Steps.push_back(t);
      if (this->Cumulative.size() > 50000000)
      {
        return false;
      }
    }
    const double total = this->Cumulative.back();
    const auto n = static_cast<std::size_t>(std::max(1.0, std::round(total)));
    // Shifted by half an edge, the nodes sit at 1.5, 2.5, ... n - 1.5 edges:
    // end edges of half a step would make 27-degree triangles with the
    // facing wall's end node, edges of one and a half make 45-degree ones.
    const bool shifted = halfShift && n >= 3;
    std::size_t j = 0;
    for (std::size_t i = shifted ? 2 : 1; i < n; ++i)
    {
      const double target = total * (static_cast<double>(i) - (shifted ? 0.5 : 0.0)) / static_cast<double>(n);
      while (this->Cumulative[j + 1] < target)
      {
        ++j;
      }
      const double w = (target - this->Cumulative[j]) / (this->Cumulative[j + 1] - this->Cumulative[j]);
      const double tt = this->Steps[j] + w * (this->Steps[j + 1] - this->Steps[j]);
      this->Params.push_back(tt);
      this->Sizes.push_back(sizeAt(tt));
    }
    return true;
  }

  /// As split, for segment sg from a to b: a guard at either end is left
  /// whole, with one node where it ends, and the rest is split.
  bool split(const Segment& sg, Vec2 a, Vec2 b, double ha, double hb, const SizeField& field)
  {
    if (sg.GuardU <= 0.0 && sg.GuardV <= 0.0)
    {
      return this->split(a, b, ha, hb, field, sg.HalfShift);
    }
    const double len = dist(a, b);
    const double t0 = sg.GuardU / len;
    const double t1 = 1.0 - sg.GuardV / len;
    const double h0 = sizeAlong(a, b, ha, hb, field, t0);
    const double h1 = sizeAlong(a, b, ha, hb, field, t1);
    std::vector<double> params;
    std::vector<double> sizes;
    if (t0 > 0.0)
    {
      params.push_back(t0);
      sizes.push_back(h0);
    }
    if (t1 - t0 > 1e-9)
    {
      const Vec2 a0 = a + t0 * (b - a);
      if (!this->split(a0, a + t1 * (b - a), h0, h1, field, sg.HalfShift))
      {
        return false;
      }
      for (std::size_t i = 0; i < this->Params.size(); ++i)
      {
        params.push_back(t0 + this->Params[i] * (t1 - t0));
        sizes.push_back(this->Sizes[i]);
      }
      if (t1 < 1.0)
      {
        params.push_back(t1);
        sizes.push_back(h1);
      }
    }
    this->Params = std::move(params);
    this->Sizes = std::move(sizes);
    return true;
  }

  std::vector<double> Params;
  std::vector<double> Sizes;

private:
  // The size at a + t (b - a): the end sizes interpolated, limited by the field.
  static double sizeAlong(Vec2 a, Vec2 b, double ha, double hb, const SizeField& field, double t)
  {
    return std::min(ha + (hb - ha) * t, field(a + t * (b - a)));
  }

  std::vector<double> Cumulative; // integral of 1/h up to each step
  std::vector<double> Steps;      // the steps' parameters
};

struct SharpCornerAt
{
  std::int32_t Apex;     // the input vertex at the corner
  std::size_t Next;      // the segment the front leaves the corner along, domain on its left
  std::size_t Previous;  // the segment it comes in along
};

// A corner sharper than SharpCorner inside the domain is a gap that narrows to
// nothing: its two sides face each other across the domain. Sized to its width
// all the way, the sides would be split ever finer toward the corner (and the
// field's cones, reaching back from the first sources, made sides of a 5
// degree wedge split finer than their width near the corner: triangles of 13
// degrees). So each side keeps its first stretch whole, a guard as long as the
// corner's size (at most half the side), ending at one node: one triangle,
// with the corner's angle, fills the corner, and from the guards on the gap
// pass sizes the sides to the width between them. A corner is any sector
// between two neighbouring segments around a vertex that lies in the domain:
// a loop's corner, either side of a constraint's bend, or the angle between a
// constraint and a loop (or another constraint) that it meets; a corner with
// the domain beyond a side too is guarded below bothSidesLimit. Returns the
// corners guarded.
std::vector<SharpCornerAt> guardSharpCorners(const std::vector<Vec2>& pts,
  std::vector<Segment>& segs, std::int32_t nLoops, const std::vector<double>& area,
  const std::vector<int>& depth, const std::function<double(std::int32_t)>& inputSize,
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
  // other part of the boundary (a constraint zigzagging back next to its own
  // corner left a whole guard 0.003 from a vertex, and the front could not
  // close there).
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
      double guard = std::min({ inputSize(v), 0.5 * dist(pts[a.U], pts[a.V]),
        0.5 * dist(pts[b.U], pts[b.V]) });
      // (Both-sided corners whose sides are shorter than twice their size
      // were left unguarded before the fans: guarding them only split their
      // sides finer. With the fans, guarding them and shortening guards near
      // other segments (below) took the fuzzed constraints below the bar from
      // 47 to 10 of 261 under the tests' former checker; under the present one,
      // 83 before the fans to 14 with both, at 24% more triangles; 9 with
      // both-sided corners guarded up to 20 degrees, see SharpCornerBothSides.)
      //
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

// Narrow gaps: where two boundaries, or two parts of one far apart along it,
// face each other closer than the sizes there, the gap's width caps the size,
// so that a thin channel gets triangles as wide as itself instead of slivers.
// The boundary is split with the field of `sourcePoints` and `sourceSizes`
// (`askedField`, their field, at first), each node's nearest facing edge is
// found (a segment tree over the split edges' boxes), and a source of the
// gap's width is appended where that is below the node's size. The new sources
// split the walls finer, so this repeats, at most GapRounds times. Gaps
// narrower than MinGapFraction of askedField are left to the front, whatever
// the rounds made of the sizes, and a node near one gets no source either. `unresolvedGap` and `unresolvedAt` get the
// narrowest gap left to the front. Last, two walls that face each other
// across the gap along most of their length get Segment::HalfShift on one of
// them. Returns an error, or an empty string.
std::string addGapSources(const std::vector<Vec2>& pts, std::vector<Segment>& segs,
  std::int32_t nLoops, std::size_t nConstraints, const std::vector<double>& area,
  const std::vector<int>& depth, const std::function<double(std::int32_t)>& inputSize,
  const SizeField& askedField, std::vector<Vec2>& sourcePoints, std::vector<double>& sourceSizes,
  double& unresolvedGap, Vec2& unresolvedAt)
{
  const std::size_t nSegs = segs.size();
  std::vector<double> segLength(nSegs);
  std::vector<double> arcStart(nSegs);
  std::vector<double> ownerLength(nLoops + nConstraints, 0.0);
  std::vector<std::int32_t> prevSeg(nSegs, -1);
  std::vector<char> domainLeft(nSegs, 1); // loops: the domain lies left of U -> V
  for (std::size_t k = 0; k < nSegs; ++k)
  {
    const Segment& sg = segs[k];
    segLength[k] = dist(pts[sg.U], pts[sg.V]);
    arcStart[k] = ownerLength[sg.Owner];
    ownerLength[sg.Owner] += segLength[k];
    if (sg.Owner < nLoops)
    {
      domainLeft[k] = domainLeftOf(area, depth, sg.Owner);
    }
    if (k > 0 && segs[k - 1].Owner == sg.Owner)
    {
      prevSeg[k] = static_cast<std::int32_t>(k - 1);
    }
  }
  for (std::size_t k = 0; k < nSegs; ++k)
  {
    if (segs[k].Owner < nLoops && prevSeg[k] < 0) // a loop's first segment
    {
      std::size_t last = k;
      while (last + 1 < nSegs && segs[last + 1].Owner == segs[k].Owner)
      {
        ++last;
      }
      prevSeg[k] = static_cast<std::int32_t>(last);
    }
  }
  // The segment's ends ordered so that the domain lies on their left.
  auto leftOrdered = [&](std::size_t k) {
    const Segment& sg = segs[k];
    return domainLeft[k] ? std::array<Vec2, 2>{ pts[sg.U], pts[sg.V] }
                         : std::array<Vec2, 2>{ pts[sg.V], pts[sg.U] };
  };
  // Whether q lies on the domain's side at a node of segment k at t: across
  // the segment inside it, within the domain's angle at its first vertex.
  auto facesDomainFrom = [&](std::size_t k, double t, Vec2 q) {
    if (segs[k].Owner >= nLoops)
    {
      return true; // a constraint has the domain on both sides
    }
    const auto e = leftOrdered(k);
    if (t > 0.0)
    {
      return orient(e[0], e[1], q) > 0;
    }
    const auto before = leftOrdered(static_cast<std::size_t>(prevSeg[k]));
    // The vertex U with its two edges in the domain-left order a -> c -> b.
    const Vec2 c = pts[segs[k].U];
    const Vec2 a = domainLeft[k] ? before[0] : e[0];
    const Vec2 b = domainLeft[k] ? e[1] : before[1];
    const bool leftOfIn = orient(a, c, q) > 0;
    const bool leftOfOut = orient(c, b, q) > 0;
    return orient(a, c, b) > 0 ? (leftOfIn && leftOfOut) : (leftOfIn || leftOfOut);
  };
  auto shareVertex = [&](std::size_t k, std::size_t m) {
    return segs[k].U == segs[m].U || segs[k].U == segs[m].V || segs[k].V == segs[m].U ||
      segs[k].V == segs[m].V;
  };
  auto sharedVertex = [&](std::size_t k, std::size_t m) {
    return (segs[k].U == segs[m].U || segs[k].U == segs[m].V) ? segs[k].U : segs[k].V;
  };
  auto guardedAt = [&](std::size_t k, std::int32_t v) {
    return v == segs[k].U ? segs[k].GuardU > 0.0 : segs[k].GuardV > 0.0;
  };
  struct Node
  {
    Vec2 P;
    double H;
    std::int32_t Seg;
    double T;
  };
  std::vector<Node> nodes;
  std::vector<std::array<std::int32_t, 2>> edges; // node pairs along one segment
  std::vector<double> boxes;
  SegmentSplitter splitter;
  std::vector<double> gaps;
  std::vector<std::int32_t> partner; // each node's nearest facing segment
  std::vector<char> tooNarrow;       // its gap is below MinGapFraction of the size asked
  std::unique_ptr<SizeField> grown; // the field with the sources added so far
  for (int round = 0; round < GapRounds; ++round)
  {
    if (round > 0)
    {
      grown = std::make_unique<SizeField>(
        sourcePoints, sourceSizes, askedField.growth() + 1.0, askedField.maxSize());
    }
    const SizeField& roundField = round == 0 ? askedField : *grown;
    nodes.clear();
    edges.clear();
    for (std::size_t k = 0; k < nSegs; ++k)
    {
      const Segment& sg = segs[k];
      const Vec2 a = pts[sg.U];
      const Vec2 b = pts[sg.V];
      const double ha = std::min(inputSize(sg.U), roundField(a));
      const double hb = std::min(inputSize(sg.V), roundField(b));
      const auto first = static_cast<std::int32_t>(nodes.size());
      nodes.push_back({ a, ha, static_cast<std::int32_t>(k), 0.0 });
      if (!sg.Keep)
      {
        if (!splitter.split(sg, a, b, ha, hb, roundField))
        {
          return TooManyBoundaryNodes;
        }
        for (std::size_t i = 0; i < splitter.Params.size(); ++i)
        {
          const double t = splitter.Params[i];
          nodes.push_back({ a + t * (b - a), splitter.Sizes[i], static_cast<std::int32_t>(k), t });
        }
      }
      nodes.push_back({ b, hb, static_cast<std::int32_t>(k), 1.0 });
      for (auto i = first; i + 1 < static_cast<std::int32_t>(nodes.size()); ++i)
      {
        edges.push_back({ i, i + 1 });
      }
    }
    boxes.resize(4 * edges.size());
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      segmentBox(nodes[edges[e][0]].P, nodes[edges[e][1]].P, &boxes[4 * e]);
    }
    SegmentTree<2> tree;
    tree.build(boxes.data(), static_cast<std::int32_t>(edges.size()), 0.0);
    // Each node's nearest facing edge, then the sources: a gap that narrows
    // to one too narrow to resolve (a hole almost touching a wall) is left
    // to the front within the size asked of it, or the walls next to it
    // would be split ever finer toward a slit the front must then close
    // with faces far shorter than ever before.
    gaps.assign(nodes.size(), HUGE_VAL);
    partner.assign(nodes.size(), -1);
    tooNarrow.assign(nodes.size(), 0);
    std::vector<double> unresolvedBoxes;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const Node& n = nodes[i];
      const auto k = static_cast<std::size_t>(n.Seg);
      // A kept edge cannot follow a gap; a loop's vertex is also the first
      // node of its next segment, which knows the domain's angle there.
      const bool repeated = n.T == 1.0 && segs[k].Owner < nLoops;
      if (segs[k].Keep || repeated)
      {
        continue;
      }
      double& gap = gaps[i]; // the nearest facing edge's distance
      const double lo[2] = { n.P.x - n.H, n.P.y - n.H };
      const double hi[2] = { n.P.x + n.H, n.P.y + n.H };
      tree.queryBox(lo, hi, [&](std::int32_t e) {
        const auto m = static_cast<std::size_t>(nodes[edges[e][0]].Seg);
        if (m == k)
        {
          return; // the same input edge
        }
        const Vec2 a = nodes[edges[e][0]].P;
        const Vec2 b = nodes[edges[e][1]].P;
        const double along = std::clamp(dot(n.P - a, b - a) / dot(b - a, b - a), 0.0, 1.0);
        const Vec2 q = a + along * (b - a);
        if (shareVertex(k, m))
        {
          // Edges meeting at a corner face each other only at a guarded
          // sharp corner, and not at the corner itself.
          const std::int32_t v = sharedVertex(k, m);
          if (!guardedAt(k, v) || !guardedAt(m, v) || !(dist(q, pts[v]) > 0.0))
          {
            return;
          }
        }
        const double d = dist(n.P, q);
        if (!(d < gap))
        {
          return;
        }
        if (segs[m].Owner == segs[k].Owner)
        {
          // Along the boundary, a point this near is part of the same
          // feature (a bend, a wedge), not across a gap.
          const Vec2 um = pts[segs[m].U];
          const double tq = dot(q - um, pts[segs[m].V] - um) / (segLength[m] * segLength[m]);
          double apart = std::fabs(arcStart[k] + n.T * segLength[k] - arcStart[m] - tq * segLength[m]);
          if (segs[k].Owner < nLoops)
          {
            apart = std::min(apart, ownerLength[segs[k].Owner] - apart);
          }
          if (apart <= SameFeatureArc * d)
          {
            return;
          }
        }
        if (segs[m].Owner < nLoops)
        {
          const auto em = leftOrdered(m);
          if (orient(em[0], em[1], n.P) <= 0)
          {
            return; // the node is behind that edge
          }
        }
        if (!facesDomainFrom(k, n.T, q))
        {
          return; // across the outside of the domain
        }
        gap = d;
        partner[i] = static_cast<std::int32_t>(m);
      });
      const double asked = askedField(n.P);
      if (gap < MinGapFraction * asked)
      {
        // Too narrow to resolve: left to the front, and reported.
        tooNarrow[i] = 1;
        if (gap < unresolvedGap)
        {
          unresolvedGap = gap;
          unresolvedAt = n.P;
        }
        unresolvedBoxes.insert(
          unresolvedBoxes.end(), { n.P.x - asked, n.P.x + asked, n.P.y - asked, n.P.y + asked });
      }
    }
    SegmentTree<2> unresolved;
    unresolved.build(unresolvedBoxes.data(), static_cast<std::int32_t>(unresolvedBoxes.size() / 4), 0.0);
    std::size_t added = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const Node& n = nodes[i];
      if (!(gaps[i] < GapShrink * n.H) || tooNarrow[i])
      {
        continue;
      }
      bool nearUnresolved = false;
      const double at[2] = { n.P.x, n.P.y };
      unresolved.query(at, [&](std::int32_t) {
        nearUnresolved = true;
        return true;
      });
      if (!nearUnresolved)
      {
        sourcePoints.push_back(n.P);
        sourceSizes.push_back(gaps[i]);
        ++added;
      }
    }
    if (added == 0)
    {
      break;
    }
  }
  // Two walls that face each other across a gap about as wide as their
  // sizes, each mostly facing the other, are split alike (the same sizes
  // from both sides), so their nodes face each other in pairs and the gap
  // fills with right triangles (quality 0.83). One of them is split at the
  // half-way crossings instead, so its nodes sit between the other's.
  {
    std::vector<std::int32_t> inner(nSegs, 0);
    std::vector<std::map<std::int32_t, std::int32_t>> facing(nSegs);
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const Node& n = nodes[i];
      if (n.T <= 0.0 || n.T >= 1.0)
      {
        continue;
      }
      ++inner[n.Seg];
      // A gap too narrow to resolve keeps the walls' sizes (see above): it is
      // left to the front, which closes it with slivers whatever the nodes.
      if (partner[i] >= 0 && gaps[i] <= 1.5 * n.H && !tooNarrow[i])
      {
        ++facing[n.Seg][partner[i]];
      }
    }
    std::vector<std::int32_t> mostly(nSegs, -1);
    for (std::size_t k = 0; k < nSegs; ++k)
    {
      for (const auto& entry : facing[k])
      {
        if (entry.second >= StaggerMinNodes && 2 * entry.second >= inner[k])
        {
          mostly[k] = entry.first;
        }
      }
    }
    for (std::size_t k = 0; k < nSegs; ++k)
    {
      const std::int32_t m = mostly[k];
      if (m >= 0 && static_cast<std::size_t>(m) < k && mostly[m] == static_cast<std::int32_t>(k))
      {
        segs[k].HalfShift = true;
      }
    }
  }
  return {};
}

// The angle bar the mesh is held to: a smallest angle of 30 degrees, or half
// the corner's own angle at a triangle's vertex that is an input corner
// sharper than 60 degrees (the smallest sector between neighbouring input
// edges there, inside the domain). The corner's angle at each mesh point, in
// degrees (360 away from the input's vertices).
constexpr double AngleBar = 30.0;
constexpr double SharpBelow = 60.0;
std::vector<double> cornerAngles(const BoundaryInput& in, const std::vector<double>& area,
  const std::vector<int>& depth, const std::vector<std::int32_t>& inputToMesh, std::size_t nPoints)
{
  auto direction = [](Vec2 from, Vec2 to) { return std::atan2(to.y - from.y, to.x - from.x); };
  const std::vector<Vec2>& pts = in.Points;
  std::map<std::int32_t, std::vector<double>> rays;
  std::map<std::int32_t, std::pair<double, double>> loopSector; // from, width (radians)
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    const bool left = domainLeftOf(area, depth, static_cast<std::int32_t>(l));
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 v = pts[loop[i]];
      Vec2 u = pts[loop[(i + loop.size() - 1) % loop.size()]];
      Vec2 w = pts[loop[(i + 1) % loop.size()]];
      if (!left)
      {
        std::swap(u, w);
      }
      double width = std::atan2(cross(w - v, u - v), dot(w - v, u - v));
      width = width < 0.0 ? width + 2.0 * M_PI : width;
      loopSector[loop[i]] = { direction(v, w), width };
      rays[loop[i]].insert(rays[loop[i]].end(), { direction(v, w), direction(v, u) });
    }
  }
  for (const auto& line : in.Constraints)
  {
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      auto& around = rays[line[i]];
      if (i > 0)
      {
        around.push_back(direction(pts[line[i]], pts[line[i - 1]]));
      }
      if (i + 1 < line.size())
      {
        around.push_back(direction(pts[line[i]], pts[line[i + 1]]));
      }
    }
  }
  std::vector<double> corner(nPoints, 360.0);
  for (auto& [id, around] : rays)
  {
    std::sort(around.begin(), around.end());
    const auto sector = loopSector.find(id);
    double smallest = 2.0 * M_PI;
    for (std::size_t k = 0; k < around.size() && around.size() > 1; ++k)
    {
      const double from = around[k];
      const double width = (k + 1 < around.size() ? around[k + 1] : around[0] + 2.0 * M_PI) - from;
      if (sector != loopSector.end())
      {
        double offset = from - sector->second.first; // inside the loop's angle only
        while (offset < -1e-12)
        {
          offset += 2.0 * M_PI;
        }
        if (offset + width > sector->second.second + 1e-9)
        {
          continue;
        }
      }
      smallest = std::min(smallest, width);
    }
    if (inputToMesh[id] >= 0)
    {
      corner[inputToMesh[id]] = smallest * 180.0 / M_PI;
    }
  }
  return corner;
}

// A warning naming the worst triangle below the bar and the sharp corner
// nearest to it, or an empty string, for a mesh in the user's coordinates
// (where the angles are judged): the mesher cannot meet the bar everywhere
// (next to sharp corners, narrow gaps, kept edges), and then it says so.
std::string angleBarWarning(const std::vector<double>& corner, const MeshResult& mesh)
{
  std::size_t below = 0;
  double worstShortfall = 0.0;
  double worstAngle = 0.0;
  double worstBar = AngleBar;
  double worstSize = 0.0;
  Vec2 worstAt{ 0.0, 0.0 };
  for (const auto& t : mesh.Triangles)
  {
    double bar = AngleBar;
    for (const std::int32_t v : t)
    {
      if (corner[v] < SharpBelow)
      {
        bar = std::min(bar, 0.5 * corner[v]);
      }
    }
    const Vec2 a = mesh.Points[t[0]];
    const Vec2 b = mesh.Points[t[1]];
    const Vec2 c = mesh.Points[t[2]];
    const double angle = minAngleDeg(a, b, c);
    // 1e-9 degrees: the rounding of an exact 30-degree angle.
    if (angle < bar - 1e-9)
    {
      ++below;
      if (bar - angle > worstShortfall)
      {
        worstShortfall = bar - angle;
        worstAngle = angle;
        worstBar = bar;
        worstAt = (1.0 / 3.0) * (a + b + c);
        worstSize = (mesh.Sizes[t[0]] + mesh.Sizes[t[1]] + mesh.Sizes[t[2]]) / 3.0;
      }
    }
  }
  if (below == 0)
  {
    return {};
  }
  auto at = [](Vec2 p) {
    std::ostringstream s;
    s.precision(17);
    s << "(" << p.x << ", " << p.y << ")";
    return s.str();
  };
  std::ostringstream msg;
  msg.precision(3);
  msg << below << " triangle" << (below == 1 ? " has" : "s have")
      << " a smallest angle below the bar of " << AngleBar
      << " degrees (half the corner's angle at input corners sharper than " << SharpBelow
      << "): the worst, " << worstAngle << " degrees where " << worstBar << " is asked, lies near "
      << at(worstAt);
  double nearest = HUGE_VAL;
  std::int32_t nearestPoint = -1;
  for (std::size_t v = 0; v < corner.size(); ++v)
  {
    if (corner[v] < SharpBelow && dist(mesh.Points[v], worstAt) < nearest)
    {
      nearest = dist(mesh.Points[v], worstAt);
      nearestPoint = static_cast<std::int32_t>(v);
    }
  }
  if (nearestPoint >= 0)
  {
    msg << ", " << nearest / worstSize << " sizes from the input corner of " << corner[nearestPoint]
        << " degrees at " << at(mesh.Points[nearestPoint]);
  }
  else
  {
    msg << ", with no input corner sharper than " << SharpBelow << " degrees";
  }
  return msg.str();
}

// What is wrong with the background mesh (empty when fine).
std::string checkBackground(const BoundaryInput& in)
{
  const std::size_t n = in.BackgroundPoints.size();
  if (in.BackgroundPointSizes.size() != n)
  {
    return "the background mesh needs one size per point";
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const double h = in.BackgroundPointSizes[i];
    if (!(h > 0.0) || !std::isfinite(h) || !std::isfinite(in.BackgroundPoints[i].x) ||
      !std::isfinite(in.BackgroundPoints[i].y))
    {
      std::ostringstream msg;
      msg << "background point " << i << " " << where(in.BackgroundPoints[i]) << " has size " << userLength(h)
          << "; it needs finite coordinates and a positive finite size";
      return msg.str();
    }
  }
  for (const auto& t : in.BackgroundTriangles)
  {
    for (std::int32_t v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        return "a background triangle refers to a point that does not exist";
      }
    }
  }
  return {};
}

MeshResult fail(const std::string& message)
{
  MeshResult r;
  r.Error = message;
  return r;
}

} // namespace

// generateMesh in the frame it chose: the input's coordinates and lengths
// are local ones here. `cornerAngle` gets the input corners' angles at the mesh
// points (see cornerAngles).
MeshResult generateMeshInFrame(
  const BoundaryInput& in, const MesherOptions& options, std::vector<double>& cornerAngle)
{
  const std::vector<Vec2>& pts = in.Points;
  const bool hasSizes = !in.Sizes.empty();
  if (!(options.TargetSize > 0.0) || !std::isfinite(options.TargetSize))
  {
    return fail("the target size must be a positive finite number");
  }
  if (!(options.Gradation > 1.0) || !std::isfinite(options.Gradation))
  {
    return fail("the gradation must be a finite number larger than 1");
  }
  if (hasSizes && in.Sizes.size() != pts.size())
  {
    return fail("the size array must have one value per point");
  }
  if (in.Loops.empty())
  {
    return fail("the input has no closed boundary loop");
  }
  if (in.ControlSizes.size() != in.ControlPoints.size())
  {
    return fail("each control point needs one size");
  }

  // Which points are used, by which loop, and the segments.
  std::vector<std::int32_t> loopOf(pts.size(), -1);
  std::vector<char> used(pts.size(), 0);
  std::vector<Segment> segs;
  const auto nLoops = static_cast<std::int32_t>(in.Loops.size());
  auto checkIndex = [&](std::int32_t id, const char* what, std::size_t which) -> std::string {
    if (id < 0 || static_cast<std::size_t>(id) >= pts.size())
    {
      std::ostringstream msg;
      msg << what << " " << which << " refers to point " << id << ", which does not exist";
      return msg.str();
    }
    return {};
  };
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    if (loop.size() < 3)
    {
      std::ostringstream msg;
      msg << "loop " << l << " has " << loop.size() << " vertices; a closed loop needs at least 3";
      return fail(msg.str());
    }
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const std::string bad = checkIndex(loop[i], "loop", l);
      if (!bad.empty())
      {
        return fail(bad);
      }
      if (loopOf[loop[i]] >= 0)
      {
        std::ostringstream msg;
        msg << "the point " << where(pts[loop[i]]) << " is used twice by loops " << loopOf[loop[i]]
            << " and " << l << "; loops must be simple and must not touch";
        return fail(msg.str());
      }
      loopOf[loop[i]] = static_cast<std::int32_t>(l);
      used[loop[i]] = 1;
    }
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const bool keep = l < in.KeptLoopEdges.size() && i < in.KeptLoopEdges[l].size() &&
        in.KeptLoopEdges[l][i] != 0;
      segs.push_back({ loop[i], loop[(i + 1) % loop.size()], static_cast<std::int32_t>(l), keep });
    }
  }
  for (std::size_t c = 0; c < in.Constraints.size(); ++c)
  {
    const auto& line = in.Constraints[c];
    if (line.size() < 2)
    {
      std::ostringstream msg;
      msg << "constraint polyline " << c << " has fewer than 2 vertices";
      return fail(msg.str());
    }
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const std::string bad = checkIndex(line[i], "constraint", c);
      if (!bad.empty())
      {
        return fail(bad);
      }
      used[line[i]] = 1;
      if (i + 1 < line.size())
      {
        if (line[i] == line[i + 1])
        {
          std::ostringstream msg;
          msg << "constraint " << c << " has a zero-length edge at " << where(pts[line[i]]);
          return fail(msg.str());
        }
        segs.push_back({ line[i], line[i + 1], nLoops + static_cast<std::int32_t>(c) });
      }
    }
  }

  // Coordinates and sizes of every used point.
  std::vector<std::int32_t> usedIds;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    if (!used[i])
    {
      continue;
    }
    usedIds.push_back(static_cast<std::int32_t>(i));
    if (!std::isfinite(pts[i].x) || !std::isfinite(pts[i].y))
    {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate " << where(pts[i]);
      return fail(msg.str());
    }
    if (hasSizes && (!(in.Sizes[i] > 0.0) || !std::isfinite(in.Sizes[i])))
    {
      std::ostringstream msg;
      msg << "the size at point " << i << " " << where(pts[i]) << " is " << in.Sizes[i]
          << "; sizes must be positive and finite";
      return fail(msg.str());
    }
  }
  for (std::size_t i = 0; i < in.ControlPoints.size(); ++i)
  {
    const Vec2 p = in.ControlPoints[i];
    const double h = in.ControlSizes[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !(h > 0.0) || !std::isfinite(h))
    {
      std::ostringstream msg;
      msg << "control point " << i << " " << where(p) << " with size " << h
          << " needs finite coordinates and a positive finite size";
      return fail(msg.str());
    }
  }
  {
    std::vector<std::int32_t> order = usedIds;
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
      return pts[a].x < pts[b].x || (pts[a].x == pts[b].x && pts[a].y < pts[b].y);
    });
    for (std::size_t k = 1; k < order.size(); ++k)
    {
      const Vec2 a = pts[order[k - 1]];
      const Vec2 b = pts[order[k]];
      if (a.x == b.x && a.y == b.y)
      {
        std::ostringstream msg;
        msg << "points " << order[k - 1] << " and " << order[k] << " coincide at " << where(a);
        return fail(msg.str());
      }
    }
  }
  {
    const std::string crossing = findCrossing(pts, segs);
    if (!crossing.empty())
    {
      return fail(crossing);
    }
  }

  // Nesting decides which loops are holes: a loop inside an even number of
  // other loops bounds the domain from outside, one inside an odd number is a hole.
  // A loop's bounding box rules most pairs out at once.
  std::vector<std::array<double, 4>> loopBox(in.Loops.size(), { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL });
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    for (std::int32_t id : in.Loops[l])
    {
      auto& b = loopBox[l];
      b = { std::min(b[0], pts[id].x), std::max(b[1], pts[id].x), std::min(b[2], pts[id].y),
        std::max(b[3], pts[id].y) };
    }
  }
  std::vector<int> depth(in.Loops.size(), 0);
  std::vector<double> area(in.Loops.size());
  double domainArea = 0.0;
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    area[l] = signedArea(pts, in.Loops[l]);
    const Vec2 probe = pts[in.Loops[l][0]];
    for (std::size_t m = 0; m < in.Loops.size(); ++m)
    {
      const auto& b = loopBox[m];
      const bool inBox = probe.x >= b[0] && probe.x <= b[1] && probe.y >= b[2] && probe.y <= b[3];
      if (m != l && inBox && insideLoop(pts, in.Loops[m], probe))
      {
        ++depth[l];
      }
    }
    domainArea += (depth[l] % 2 == 0 ? 1.0 : -1.0) * std::fabs(area[l]);
  }
  if (!(domainArea > 0.0))
  {
    return fail("the loops enclose no area");
  }
  auto insideDomain = [&](Vec2 p) {
    int count = 0;
    for (const auto& loop : in.Loops)
    {
      count += insideLoop(pts, loop, p) ? 1 : 0;
    }
    return count % 2 == 1;
  };
  for (std::size_t c = 0; c < in.Constraints.size(); ++c)
  {
    const auto& line = in.Constraints[c];
    Vec2 probe = 0.5 * (pts[line[0]] + pts[line[1]]);
    for (std::int32_t id : line)
    {
      if (loopOf[id] < 0)
      {
        probe = pts[id];
        break;
      }
    }
    if (!insideDomain(probe))
    {
      std::ostringstream msg;
      msg << "constraint polyline " << c << " lies outside the domain near " << where(probe);
      return fail(msg.str());
    }
  }

  Vec2 lo = pts[usedIds[0]];
  Vec2 hi = lo;
  for (std::int32_t id : usedIds)
  {
    lo = { std::min(lo.x, pts[id].x), std::min(lo.y, pts[id].y) };
    hi = { std::max(hi.x, pts[id].x), std::max(hi.y, pts[id].y) };
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);

  // The size field of the boundary: input vertices and control points. An
  // input vertex stays, so the mesh next to it can be no coarser than its
  // shortest input edge: its size is at most that edge's length (a short edge
  // at the bottom of a thin slot, a small step in a wall), and the field grades
  // away from there.
  std::vector<double> shortestEdge(pts.size(), HUGE_VAL);
  for (const Segment& sg : segs)
  {
    const double len = dist(pts[sg.U], pts[sg.V]);
    shortestEdge[sg.U] = std::min(shortestEdge[sg.U], len);
    shortestEdge[sg.V] = std::min(shortestEdge[sg.V], len);
  }
  auto inputSize = [&](std::int32_t id) {
    const double h = hasSizes ? in.Sizes[id] : options.TargetSize;
    return std::min(h, shortestEdge[id]);
  };
  double hMax = hasSizes ? 0.0 : options.TargetSize;
  std::vector<Vec2> sourcePoints;
  std::vector<double> sourceSizes;
  for (std::int32_t id : usedIds)
  {
    sourcePoints.push_back(pts[id]);
    sourceSizes.push_back(inputSize(id));
    hMax = std::max(hMax, hasSizes ? in.Sizes[id] : options.TargetSize);
  }
  for (std::size_t i = 0; i < in.ControlPoints.size(); ++i)
  {
    sourcePoints.push_back(in.ControlPoints[i]);
    sourceSizes.push_back(in.ControlSizes[i]);
  }
  if (!hasSizes && options.TargetSize > extent)
  {
    std::ostringstream msg;
    msg << "the target size " << userLength(options.TargetSize)
        << " is larger than the domain, which spans " << userLength(extent);
    return fail(msg.str());
  }
  SizeField boundaryField(sourcePoints, sourceSizes, options.Gradation, hMax);
  std::shared_ptr<const BackgroundSizes> background;
  if (!in.BackgroundTriangles.empty())
  {
    const std::string bad = checkBackground(in);
    if (!bad.empty())
    {
      return fail(bad);
    }
    background = std::make_shared<const BackgroundSizes>(
      in.BackgroundPoints, in.BackgroundTriangles, in.BackgroundPointSizes);
    boundaryField.setBackground(background);
  }
  // Narrow gaps cap the sizes (see addGapSources); not with kept vertices,
  // where no edge can follow a gap.
  double unresolvedGap = HUGE_VAL;
  Vec2 unresolvedAt{ 0.0, 0.0 };
  std::vector<SharpCornerAt> sharpCorners;
  if (!options.KeepBoundaryVertices)
  {
    sharpCorners = guardSharpCorners(pts, segs, nLoops, area, depth, inputSize,
      options.OptimizePasses == 0 ? SharpCorner : SharpCornerBothSides);
    const std::size_t asked = sourcePoints.size();
    const std::string error = addGapSources(pts, segs, nLoops, in.Constraints.size(), area, depth,
      inputSize, boundaryField, sourcePoints, sourceSizes, unresolvedGap, unresolvedAt);
    if (!error.empty())
    {
      return fail(error);
    }
    if (sourcePoints.size() > asked)
    {
      boundaryField = SizeField(sourcePoints, sourceSizes, options.Gradation, hMax);
      boundaryField.setBackground(background);
    }
  }
  if (!(boundaryField.minSize() > 1e-9 * extent))
  {
    return fail("the smallest size is below 1e-9 of the domain's extent");
  }

  MeshResult result;
  result.DomainArea = domainArea;
  if (unresolvedGap < HUGE_VAL)
  {
    std::ostringstream msg;
    msg << "two boundaries " << userLength(unresolvedGap) << " apart near " << where(unresolvedAt)
        << " are closer than " << MinGapFraction
        << " times the size asked there, so the triangles across that gap are thin; give sizes "
           "near the gap's width there to resolve it";
    result.Warning = msg.str();
  }
  result.InputToMesh.assign(pts.size(), -1);
  auto nodeSizeAtInput = [&](std::int32_t id) {
    return std::min(inputSize(id), boundaryField(pts[id]));
  };
  for (std::int32_t id : usedIds)
  {
    result.InputToMesh[id] = static_cast<std::int32_t>(result.Points.size());
    result.Points.push_back(pts[id]);
    result.Sizes.push_back(nodeSizeAtInput(id));
    result.Markers.push_back(loopOf[id] >= 0 ? loopOf[id] : -2);
  }

  // Split each segment so that edge lengths follow the size, interpolated
  // between the end sizes and limited by the field: n = round(integral of 1/h).
  std::vector<std::vector<std::int32_t>> chains(segs.size());
  SegmentSplitter splitter;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Segment& s = segs[k];
    const std::int32_t mu = result.InputToMesh[s.U];
    const std::int32_t mv = result.InputToMesh[s.V];
    if (result.Markers[mu] == -2)
    {
      result.Markers[mu] = s.Owner;
    }
    if (result.Markers[mv] == -2)
    {
      result.Markers[mv] = s.Owner;
    }
    chains[k] = { mu };
    if (!options.KeepBoundaryVertices && !s.Keep)
    {
      const Vec2 a = pts[s.U];
      const Vec2 b = pts[s.V];
      if (!splitter.split(s, a, b, result.Sizes[mu], result.Sizes[mv], boundaryField))
      {
        return fail(TooManyBoundaryNodes);
      }
      for (std::size_t i = 0; i < splitter.Params.size(); ++i)
      {
        chains[k].push_back(static_cast<std::int32_t>(result.Points.size()));
        result.Points.push_back(a + splitter.Params[i] * (b - a));
        result.Sizes.push_back(splitter.Sizes[i]);
        result.Markers.push_back(s.Owner);
      }
    }
    chains[k].push_back(mv);
  }

  // Input vertices stay where they are, so where they are closer together than
  // the size asks, the boundary's own spacing is the size there: each boundary
  // node takes at most the mean length of its boundary edges, and the interior
  // field grades away from that (a cosine-spaced airfoil's trailing edge).
  {
    std::vector<double> lengthSum(result.Points.size(), 0.0);
    std::vector<int> edgeCount(result.Points.size(), 0);
    for (const auto& chain : chains)
    {
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
      {
        const double len = dist(result.Points[chain[i]], result.Points[chain[i + 1]]);
        for (std::int32_t v : { chain[i], chain[i + 1] })
        {
          lengthSum[v] += len;
          ++edgeCount[v];
        }
      }
    }
    for (std::size_t v = 0; v < result.Points.size(); ++v)
    {
      if (edgeCount[v] > 0)
      {
        result.Sizes[v] = std::min(result.Sizes[v], lengthSum[v] / edgeCount[v]);
      }
    }
  }

  // The initial front: outer loops counter-clockwise and holes clockwise, so
  // the domain lies on the left of every face; constraints in both directions.
  // Holes join the front when it reaches them.
  std::vector<std::array<std::int32_t, 2>> faces;
  std::vector<std::array<std::int32_t, 2>> frontFaces;
  std::vector<std::vector<std::array<std::int32_t, 2>>> holeFaces(nLoops);
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const auto& chain = chains[k];
    const Segment& s = segs[k];
    bool forward = true;
    bool backward = false;
    if (s.Owner < nLoops)
    {
      forward = domainLeftOf(area, depth, s.Owner);
      backward = !forward;
    }
    else
    {
      backward = true;
    }
    auto& to = s.Owner < nLoops && depth[s.Owner] % 2 == 1 ? holeFaces[s.Owner] : frontFaces;
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    {
      if (forward)
      {
        faces.push_back({ chain[i], chain[i + 1] });
        to.push_back(faces.back());
      }
      if (backward)
      {
        faces.push_back({ chain[i + 1], chain[i] });
        to.push_back(faces.back());
      }
    }
  }

  // The interior size field: every boundary node and the control points.
  std::vector<Vec2> nodePoints = result.Points;
  std::vector<double> nodeSizes = result.Sizes;
  nodePoints.insert(nodePoints.end(), in.ControlPoints.begin(), in.ControlPoints.end());
  nodeSizes.insert(nodeSizes.end(), in.ControlSizes.begin(), in.ControlSizes.end());
  SizeField field(std::move(nodePoints), std::move(nodeSizes), options.Gradation, hMax);
  field.setBackground(background);

  // An input edge that stays whole (kept boundary vertices, or a loop kept as
  // it is) although it is much longer than the sizes at its ends carries
  // triangles as long as itself, so next to it the field may not go below its
  // length: a floor source of that size at its mid-point (see SizeField.h).
  // The field then grades down to the sizes asked away from the edge. Without
  // it the front builds slivers on such an edge, or cannot close next to it.
  {
    std::vector<Vec2> floorPoints;
    std::vector<double> floorSizes;
    std::size_t longest = 0;
    for (std::size_t k = 0; k < segs.size(); ++k)
    {
      if (chains[k].size() != 2 || !(options.KeepBoundaryVertices || segs[k].Keep))
      {
        continue;
      }
      const Vec2 a = result.Points[chains[k][0]];
      const Vec2 b = result.Points[chains[k][1]];
      const double len = dist(a, b);
      if (len > KeptEdgeFloorRatio * std::min(result.Sizes[chains[k][0]], result.Sizes[chains[k][1]]))
      {
        if (floorSizes.empty() || len > floorSizes[longest])
        {
          longest = floorSizes.size();
        }
        floorPoints.push_back(0.5 * (a + b));
        floorSizes.push_back(len);
      }
    }
    if (!floorPoints.empty())
    {
      std::ostringstream msg;
      msg << floorPoints.size() << " kept input edge" << (floorPoints.size() == 1 ? " is" : "s are")
          << " longer than " << KeptEdgeFloorRatio
          << " times the sizes asked at their ends (the longest, " << userLength(floorSizes[longest])
          << " long, has its mid-point at " << where(floorPoints[longest])
          << "): the mesh next to them is as coarse as those edges and grades down to the sizes "
             "asked away from them";
      result.Warning = result.Warning.empty() ? msg.str() : result.Warning + "; " + msg.str();
      field.setFloor(std::move(floorPoints), std::move(floorSizes));
      for (std::size_t v = 0; v < result.Points.size(); ++v)
      {
        result.Sizes[v] = std::max(result.Sizes[v], field.floorAt(result.Points[v]));
      }
    }
  }

  const std::size_t boundaryNodes = result.Points.size();
  // With the post-pass the front reports the first 85% of the progress (the
  // post-pass takes about 15% of the time at 1e6 triangles).
  const double frontShare = options.OptimizePasses > 0 ? 0.85 : 1.0;
  // The caller's progress callback for a part of the work spanning [from, to].
  auto progressPart = [&options](double from, double to) -> std::function<bool(double)> {
    if (!options.Front.Progress)
    {
      return {};
    }
    return [&options, from, to](double fraction) {
      return options.Front.Progress(from + (to - from) * fraction);
    };
  };
  FrontOptions frontOptions = options.Front;
  frontOptions.Progress = progressPart(0.0, frontShare);
  if (options.OptimizePasses == 0)
  {
    // The front alone: new points farther from a closing front (see
    // FrontOptions::PointClearance), its three rules for the front alone, its
    // first row spread where the sizes grow and no more spread under the cap
    // (no flips will mend the defects).
    frontOptions.PointClearance = std::max(frontOptions.PointClearance, AlonePointClearance);
    frontOptions.FaceClearance = std::max(frontOptions.FaceClearance, AloneFaceClearance);
    frontOptions.MoveCrowdingPoints = true;
    frontOptions.AcceptLength = AloneAcceptLength;
    frontOptions.DeferPoorFallbacks = true;
    frontOptions.SpreadBoundaryFaces = true;
    frontOptions.CapSpreadRatio = 0.0;
  }
  // Sharp corners (apex, next, previous) in the front's order: domain on the left.
  std::vector<std::array<std::int32_t, 3>> corners;
  for (const SharpCornerAt& c : sharpCorners)
  {
    const std::int32_t apex = result.InputToMesh[c.Apex];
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
  FrontResult front = advanceFront(std::move(result.Points), std::move(result.Sizes), frontFaces,
    field, domainArea, frontOptions, holeFaces, corners);
  if (!front.Ok)
  {
    // The front's failure next to a gap left to it names the gap and the
    // size that would have the gap resolved instead.
    std::ostringstream msg;
    msg << front.Error;
    if (unresolvedGap < HUGE_VAL)
    {
      msg << "; two boundaries " << userLength(unresolvedGap) << " apart near "
          << where(unresolvedAt) << " are closer than " << MinGapFraction
          << " times the size asked there: sizes of at most "
          << userLength(unresolvedGap / MinGapFraction) << " there resolve that gap";
    }
    return fail(msg.str());
  }
  result.Points = std::move(front.Points);
  result.Sizes = std::move(front.Sizes);
  result.Triangles = std::move(front.Triangles);
  result.Markers.resize(result.Points.size(), -1);
  if (options.OptimizePasses > 0)
  {
    // Right-angled corners get two triangles (see splitCornerTriangles), but
    // not where a side is an edge kept whole.
    std::vector<std::array<std::int32_t, 2>> keptEdges;
    for (std::size_t k = 0; k < segs.size(); ++k)
    {
      if (chains[k].size() == 2 && (options.KeepBoundaryVertices || segs[k].Keep))
      {
        keptEdges.push_back({ chains[k][0], chains[k][1] });
      }
    }
    // The fans at sharp corners stay as the front made them (see
    // FrontOptions::TipFans): the post-pass, which judges each triangle by
    // its smallest angle, would move their points toward the corner (the
    // 3-degree bend: 30 degrees off the corner from the front alone, 20 after
    // the post-pass). Their points stay and their edges to the corner are
    // fixed, so a fan's triangles keep their thin angle there, as a corner's
    // own.
    std::vector<std::array<std::int32_t, 2>> fixedEdges = faces;
    fixedEdges.insert(fixedEdges.end(), front.FanEdges.begin(), front.FanEdges.end());
    splitCornerTriangles(result.Points, result.Triangles, result.Sizes,
      [&field](Vec2 x) { return field(x); }, boundaryNodes, fixedEdges, keptEdges);
    result.Markers.resize(result.Points.size(), -1);
    std::vector<char> fixedNodes(result.Points.size(), 0);
    std::fill(fixedNodes.begin(), fixedNodes.begin() + static_cast<std::ptrdiff_t>(boundaryNodes), 1);
    for (const auto& e : front.FanEdges)
    {
      fixedNodes[e[1]] = 1;
    }
    // Nodes that split an input edge may slide along it; input vertices stay.
    std::vector<Vec2> slide(boundaryNodes, Vec2{ 0.0, 0.0 });
    for (std::size_t k = 0; k < segs.size(); ++k)
    {
      const Vec2 d = pts[segs[k].V] - pts[segs[k].U];
      const double len = norm(d);
      for (std::size_t i = 1; i + 1 < chains[k].size(); ++i)
      {
        slide[chains[k][i]] = (1.0 / len) * d;
      }
    }
    const OptimizeStats stats = optimizeMesh(result.Points, result.Triangles, result.Sizes,
      [&field](Vec2 x) { return field(x); }, fixedNodes, fixedEdges, options.OptimizePasses, slide,
      progressPart(frontShare, 1.0));
    if (stats.Aborted)
    {
      return fail("meshing was aborted");
    }
    result.Markers.resize(result.Points.size()); // only interior nodes were removed
    // Moved nodes: the size reported is the field's where the node ended up.
    for (std::size_t i = boundaryNodes; i < result.Points.size(); ++i)
    {
      result.Sizes[i] = field(result.Points[i]);
    }
  }
  cornerAngle = cornerAngles(in, area, depth, result.InputToMesh, result.Points.size());
  result.Ok = true;
  return result;
}

namespace
{
// The frame for the input's used points, or the identity where the input is
// bad (the checks then name its own values) or empty.
Frame inputFrame(const BoundaryInput& in, const MesherOptions& options)
{
  const std::int32_t n = static_cast<std::int32_t>(in.Points.size());
  bool any = false;
  Vec2 lo{ HUGE_VAL, HUGE_VAL };
  Vec2 hi{ -HUGE_VAL, -HUGE_VAL };
  auto take = [&](const std::vector<std::int32_t>& ids) {
    for (std::int32_t id : ids)
    {
      if (id < 0 || id >= n || !std::isfinite(in.Points[id].x) || !std::isfinite(in.Points[id].y))
      {
        return false;
      }
      lo = { std::min(lo.x, in.Points[id].x), std::min(lo.y, in.Points[id].y) };
      hi = { std::max(hi.x, in.Points[id].x), std::max(hi.y, in.Points[id].y) };
      any = true;
    }
    return true;
  };
  for (const auto& loop : in.Loops)
  {
    if (!take(loop))
    {
      return {};
    }
  }
  for (const auto& line : in.Constraints)
  {
    if (!take(line))
    {
      return {};
    }
  }
  auto finitePositive = [](double h) { return h > 0.0 && std::isfinite(h); };
  bool sizesOk = finitePositive(options.TargetSize) &&
    (in.Sizes.empty() || in.Sizes.size() == in.Points.size()) &&
    in.ControlSizes.size() == in.ControlPoints.size();
  for (double h : in.Sizes)
  {
    sizesOk = sizesOk && finitePositive(h);
  }
  for (std::size_t i = 0; i < in.ControlPoints.size() && sizesOk; ++i)
  {
    sizesOk = finitePositive(in.ControlSizes[i]) && std::isfinite(in.ControlPoints[i].x) &&
      std::isfinite(in.ControlPoints[i].y);
  }
  if (!any || !sizesOk)
  {
    return {};
  }
  return frameFor(lo, hi);
}
} // namespace

MeshResult generateMesh(const BoundaryInput& in, const MesherOptions& options)
{
  const Frame frame = inputFrame(in, options);
  BoundaryInput local = in;
  for (Vec2& p : local.Points)
  {
    p = frame.toLocal(p);
  }
  for (Vec2& p : local.ControlPoints)
  {
    p = frame.toLocal(p);
  }
  for (double& h : local.Sizes)
  {
    h /= frame.Scale;
  }
  for (double& h : local.ControlSizes)
  {
    h /= frame.Scale;
  }
  for (Vec2& p : local.BackgroundPoints)
  {
    p = frame.toLocal(p);
  }
  for (double& h : local.BackgroundPointSizes)
  {
    h /= frame.Scale;
  }
  MesherOptions localOptions = options;
  localOptions.TargetSize /= frame.Scale;
  const FrameScope scope(frame);
  std::vector<double> cornerAngle;
  MeshResult result = generateMeshInFrame(local, localOptions, cornerAngle);
  if (!result.Ok)
  {
    return result;
  }
  for (Vec2& p : result.Points)
  {
    p = frame.toUser(p);
  }
  // The input's own vertices keep their coordinates to the last bit.
  for (std::size_t i = 0; i < result.InputToMesh.size(); ++i)
  {
    if (result.InputToMesh[i] >= 0)
    {
      result.Points[result.InputToMesh[i]] = in.Points[i];
    }
  }
  for (double& h : result.Sizes)
  {
    h *= frame.Scale;
  }
  result.DomainArea *= frame.Scale * frame.Scale;
  // The angle bar is judged in the user's coordinates, where the mesh is
  // delivered (far from the origin their rounding moves angles by 1e-9 degrees).
  const std::string bar = angleBarWarning(cornerAngle, result);
  if (!bar.empty())
  {
    result.Warning = result.Warning.empty() ? bar : result.Warning + "; " + bar;
  }
  return result;
}

} // namespace arm
