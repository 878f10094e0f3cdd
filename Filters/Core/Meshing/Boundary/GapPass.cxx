// The narrow gap pass of generateMesh: where two boundaries, or two parts of
// one far apart along it, face each other closer than the sizes there, the
// gap's width caps the size, so that a thin channel gets triangles as wide as
// itself instead of slivers.
//
// The boundary is split with the field of `sourcePoints` and `sourceSizes`
// (`askedField`, their field, at first), each node's nearest facing edge is
// found (a segment tree over the split edges' boxes), and a source of the
// gap's width is appended where that is below the node's size. The new
// sources split the walls finer, so this repeats, at most GapRounds times.
// Gaps narrower than MinGapFraction of askedField are left to the front,
// whatever the rounds made of the sizes, and a node near one gets no source
// either; `unresolved` gets the narrowest of them. Last, two walls that face
// each other across the gap along most of their length get
// Segment::HalfShift on one of them.
#include "Common/Frame.h"
#include "Meshing/MesherStages.h"

#include "Location/SegmentTree.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace arm
{
namespace mesher
{
namespace
{
// A wall is split at the half-way crossings (staggered against the wall it
// faces) only with at least this many nodes facing that wall: the shift puts
// a half-length edge at each end of the wall, which halves every edge of a
// polygon of short edges.
constexpr int StaggerMinNodes = 8;

std::string addGapSources(const std::vector<Vec2>& pts, std::vector<Segment>& segs,
  std::int32_t nLoops, std::size_t nConstraints, const std::vector<double>& area,
  const std::vector<int>& depth, const std::vector<double>& inputSize,
  const SizeField& askedField, std::vector<Vec2>& sourcePoints, std::vector<double>& sourceSizes,
  UnresolvedGap& unresolved)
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
      const double ha = std::min(inputSize[sg.U], roundField(a));
      const double hb = std::min(inputSize[sg.V], roundField(b));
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
        if (gap < unresolved.Width)
        {
          unresolved.Width = gap;
          unresolved.At = n.P;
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

} // namespace

void segmentBox(Vec2 a, Vec2 b, double* box)
{
  box[0] = std::min(a.x, b.x);
  box[1] = std::max(a.x, b.x);
  box[2] = std::min(a.y, b.y);
  box[3] = std::max(a.y, b.y);
}

std::string narrowGapPass(const BoundaryInput& in, const MesherOptions& options,
  CheckedBoundary& boundary, const LoopNesting& nesting, BoundarySources& sources, SizeField& field,
  UnresolvedGap& unresolved)
{
  const std::size_t asked = sources.Points.size();
  const std::string error = addGapSources(in.Points, boundary.Segments, boundary.LoopCount,
    in.Constraints.size(), nesting.Area, nesting.Depth, sources.InputSize, field, sources.Points,
    sources.Sizes, unresolved);
  if (error.empty() && sources.Points.size() > asked)
  {
    field = boundaryField(sources, options.Gradation);
  }
  return error;
}

std::string unresolvedGapWarning(const UnresolvedGap& gap)
{
  if (!(gap.Width < HUGE_VAL))
  {
    return {};
  }
  std::ostringstream msg;
  msg << "two boundaries " << userLength(gap.Width) << " apart near " << where(gap.At)
      << " are closer than " << MinGapFraction
      << " times the size asked there, so the triangles across that gap are thin; give sizes "
         "near the gap's width there to resolve it";
  return msg.str();
}

std::string unresolvedGapAdvice(const UnresolvedGap& gap)
{
  if (!(gap.Width < HUGE_VAL))
  {
    return {};
  }
  std::ostringstream msg;
  msg << "; two boundaries " << userLength(gap.Width) << " apart near " << where(gap.At)
      << " are closer than " << MinGapFraction << " times the size asked there: sizes of at most "
      << userLength(gap.Width / MinGapFraction) << " there resolve that gap";
  return msg.str();
}

} // namespace mesher
} // namespace arm
