#include "Meshing/MeshOptimizer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace arm
{
namespace
{
inline std::uint64_t undirected(std::int32_t a, std::int32_t b)
{
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// Sine of the smallest angle of (a, b, c), negative when the triangle is
// clockwise. The smallest angle is below 60 degrees and lies opposite the
// shortest edge, so its sine orders triangles as the angle does, without atan2.
inline double minAngleSine(Vec2 a, Vec2 b, Vec2 c)
{
  const double ab = dist2(a, b);
  const double bc = dist2(b, c);
  const double ca = dist2(c, a);
  const double twiceArea = cross(b - a, c - a);
  // The two edges around the smallest angle are the two longest.
  const double shortest = std::min({ ab, bc, ca });
  const double product = shortest == ab ? bc * ca : (shortest == bc ? ab * ca : ab * bc);
  return product > 0.0 ? twiceArea / std::sqrt(product) : -1.0;
}

// The smallest-angle sine of (p[0], p[1], p[2]) over the angles whose bit is
// not set in `frozen`: an angle between two input edges (a sharp corner's own
// triangle) belongs to the input, and no move or flip changes it. The
// smallest of the other two is below 90 degrees, so the sines order them as
// the angles do. Negative when the triangle is clockwise.
inline double freeMinSine(Vec2 a, Vec2 b, Vec2 c, int frozen)
{
  if (frozen == 0 || frozen == 7)
  {
    return minAngleSine(a, b, c);
  }
  const double twiceArea = cross(b - a, c - a);
  const double ab = dist(a, b);
  const double bc = dist(b, c);
  const double ca = dist(c, a);
  double sine = 1.0;
  if (!(frozen & 1))
  {
    sine = std::min(sine, twiceArea / (ab * ca));
  }
  if (!(frozen & 2))
  {
    sine = std::min(sine, twiceArea / (ab * bc));
  }
  if (!(frozen & 4))
  {
    sine = std::min(sine, twiceArea / (bc * ca));
  }
  return twiceArea > 0.0 && std::isfinite(sine) ? sine : -1.0;
}

// `frozen` of a triangle seen from its corner s: bit i for its corner s + i.
inline int rotateMask(int frozen, int s)
{
  return s == 0 ? frozen : (((frozen >> s) | (frozen << (3 - s))) & 7);
}

// Nodes whose every angle is above 50 degrees are not smoothed: moving them
// changes the smallest angle of no mesh in Data/ and costs a third of the pass
// on uniform meshes (measured at 1e6 triangles; 45 and 55 were tried too).
const double GoodStarSine = std::sin(50.0 * M_PI / 180.0);

// Stars whose every angle is within 5 degrees of 60 are left to themselves by
// odtPass.
const double NearEquilateralSine = std::sin(55.0 * M_PI / 180.0);

// Moves for shape alone (meanPass, odtPass) would stretch edges where sizes
// change fast: they may not leave an edge of the moved node farther from its
// target than this factor either way (or than it already was).
const double MaxSpread = 1.15;

// At most this many passes of relaxed valence flips (relaxedFlipPass).
const int ValenceRounds = 8;

class Optimizer
{
public:
  Optimizer(std::vector<Vec2>& points, std::vector<std::array<std::int32_t, 3>>& triangles,
    const std::vector<char>& fixedNodes, const std::vector<std::array<std::int32_t, 2>>& fixedEdges,
    const std::vector<Vec2>& slide, std::vector<double>& sizes)
    : P(points)
    , T(triangles)
    , FixedNodes(fixedNodes)
    , Slide(slide)
    , Sizes(sizes)
    , Removed(points.size(), 0)
    , Anchor(points.begin(),
        points.begin() + static_cast<std::ptrdiff_t>(std::min(slide.size(), points.size())))
  {
    for (const auto& e : fixedEdges)
    {
      this->FixedSet.insert(undirected(e[0], e[1]));
    }
    this->buildAdjacency();
  }

  std::int64_t collapsePass(const std::function<double(Vec2)>& sizeAt);
  std::int64_t flipPass();
  std::int64_t relaxedFlipPass(std::vector<char>& touched);
  void flip(std::int32_t t, int k, std::int32_t u, int ku, double qt, double qu);
  std::int64_t smoothPass();
  std::int64_t searchPass(double angle);
  std::int64_t meanPass();
  std::int64_t odtPass();
  /// Drops the nodes removed by collapses and renumbers the triangles.
  void compact();


private:
  void buildIncidence();
  void buildAdjacency();
  int edgeIndex(std::int32_t t, std::int32_t a, std::int32_t b) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (this->T[t][k] == a && this->T[t][(k + 1) % 3] == b)
      {
        return k;
      }
    }
    return -1;
  }
  double starWorst(std::int32_t v, Vec2 x) const;
  /// A fixed node that splits a straight input edge: it may move along it.
  bool slides(std::int32_t v) const
  {
    return this->FixedNodes[v] && static_cast<std::size_t>(v) < this->Slide.size() &&
      (this->Slide[v].x != 0.0 || this->Slide[v].y != 0.0);
  }
  /// The point of a sliding node's line nearest x, measured from where the
  /// node started: every position is one rounding away from the line. (Moves
  /// added to the last position drifted: a node moved thousands of times by
  /// steps of 1e-5 ended 3.6e-12 off its constraint, more than the checker's
  /// tolerance of 1e-12 of the constraint's length.)
  Vec2 onSlide(std::int32_t v, Vec2 x) const
  {
    const Vec2 a = this->Anchor[v];
    return a + dot(x - a, this->Slide[v]) * this->Slide[v];
  }
  /// The mean of the other corners of the triangles [first, last) around v.
  template <class Iterator>
  Vec2 ringCentroid(std::int32_t v, Iterator first, Iterator last) const
  {
    Vec2 sum{ 0.0, 0.0 };
    int corners = 0;
    for (; first != last; ++first)
    {
      for (const auto w : this->T[*first])
      {
        if (w != v)
        {
          sum = sum + this->P[w];
          ++corners;
        }
      }
    }
    return (1.0 / corners) * sum;
  }
  double starRatio(std::int32_t v, Vec2 x, double& worst, double& spread) const;
  double starScore(std::int32_t v, Vec2 x, double floor, double spreadLimit) const;
  template <class Score>
  bool compassSearch(
    std::int32_t v, bool slides, double stepShare, int trials, double current, Score&& score);
  /// Bit k: the angle at corner k of t lies between two fixed edges (the
  /// edges into and out of that corner), an input corner's own angle.
  int frozenMask(std::int32_t t) const
  {
    const char* f = &this->Fixed[3 * static_cast<std::size_t>(t)];
    return (f[2] && f[0] ? 1 : 0) | (f[0] && f[1] ? 2 : 0) | (f[1] && f[2] ? 4 : 0);
  }
  /// frozenMask of the two triangles (c, a, d) and (d, b, c) that flipping
  /// edge k of t (a -> b, edge ku of u) would make: only a's angle in the
  /// first and b's in the second can lie between two fixed edges.
  void flippedMasks(std::int32_t t, int k, std::int32_t u, int ku, int& ft, int& fu) const
  {
    const char fBC = this->Fixed[3 * t + (k + 1) % 3];
    const char fCA = this->Fixed[3 * t + (k + 2) % 3];
    const char fAD = this->Fixed[3 * u + (ku + 1) % 3];
    const char fDB = this->Fixed[3 * u + (ku + 2) % 3];
    ft = fCA && fAD ? 2 : 0;
    fu = fDB && fBC ? 2 : 0;
  }
  /// The smallest-angle sine of t, leaving out input corners' own angles.
  double quality(std::int32_t t) const
  {
    return freeMinSine(this->P[this->T[t][0]], this->P[this->T[t][1]], this->P[this->T[t][2]],
      this->frozenMask(t));
  }
  /// The smallest cached quality (smallest-angle sine) of the triangles around v.
  double cachedStarWorst(std::int32_t v) const
  {
    double worst = 1.0;
    for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
    {
      worst = std::min(worst, this->Q[this->Incident[j]]);
    }
    return worst;
  }
  /// Recomputes the cached quality of the triangles around v after v moved.
  void refreshStar(std::int32_t v)
  {
    for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
    {
      this->Q[this->Incident[j]] = this->quality(this->Incident[j]);
    }
  }

  std::vector<Vec2>& P;
  std::vector<std::array<std::int32_t, 3>>& T;
  const std::vector<char>& FixedNodes;
  const std::vector<Vec2>& Slide;
  std::vector<double>& Sizes;
  std::vector<char> Removed;
  std::vector<Vec2> Anchor; // where each node that may slide started
  std::vector<int> IdealCount; // triangles a node wants around it (relaxedFlipPass)
  std::unordered_set<std::uint64_t> FixedSet;
  std::vector<double> Q; // cached quality (smallest-angle sine) of each triangle
  std::vector<std::int32_t> Across;
  std::vector<char> Fixed;
  std::vector<std::int32_t> Start;    // node -> incident triangles (rows)
  std::vector<std::int32_t> Incident;
};

void Optimizer::buildAdjacency()
{
  this->buildIncidence();
  // Neighbour across each triangle edge k (t[k] -> t[k+1]), or -1 on the boundary.
  const std::size_t nt = this->T.size();
  this->Across.assign(3 * nt, -1);
  this->Fixed.assign(3 * nt, 0);
  for (std::size_t t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = this->T[t][k];
      const std::int32_t b = this->T[t][(k + 1) % 3];
      for (std::int32_t j = this->Start[b]; j < this->Start[b + 1]; ++j)
      {
        const std::int32_t u = this->Incident[j];
        const auto& tu = this->T[u];
        if (u != static_cast<std::int32_t>(t) &&
          ((tu[0] == b && tu[1] == a) || (tu[1] == b && tu[2] == a) || (tu[2] == b && tu[0] == a)))
        {
          this->Across[3 * t + k] = u;
          break;
        }
      }
      const bool boundary = this->Across[3 * t + k] < 0;
      this->Fixed[3 * t + k] = boundary ||
        (this->FixedNodes[a] && this->FixedNodes[b] && this->FixedSet.count(undirected(a, b)) != 0);
    }
  }
  this->Q.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
  {
    this->Q[t] = this->quality(static_cast<std::int32_t>(t));
  }
}

void Optimizer::buildIncidence()
{
  const auto n = static_cast<std::int32_t>(this->P.size());
  this->Start.assign(n + 1, 0);
  for (const auto& t : this->T)
  {
    for (auto v : t)
    {
      ++this->Start[v + 1];
    }
  }
  for (std::int32_t v = 0; v < n; ++v)
  {
    this->Start[v + 1] += this->Start[v];
  }
  std::vector<std::int32_t> fill(this->Start.begin(), this->Start.end() - 1);
  this->Incident.resize(this->Start[n]);
  for (std::int32_t t = 0; t < static_cast<std::int32_t>(this->T.size()); ++t)
  {
    for (auto v : this->T[t])
    {
      this->Incident[fill[v]++] = t;
    }
  }
}

// The front cannot widen its spacing along itself as fast as a graded size
// field grows away from a fine boundary, so graded regions keep rows of edges
// well below their target. Each collapse removes one interior node (moved onto
// the other end, or both to the mid-point) when the triangles around it stay
// positive, none gets worse than the floor, and no new edge gets too long. The
// nodes around a collapse are locked for the rest of the pass, so every decision
// reads an unchanged neighbourhood; the adjacency is rebuilt after the pass.
std::int64_t Optimizer::collapsePass(const std::function<double(Vec2)>& sizeAt)
{
  // Edges below 0.75 of their target go (the bar is 1/sqrt 2 = 0.707); new
  // edges may reach 1.3 (the bar is sqrt 2). 0.707 and 0.8 were measured too:
  // 0.75 keeps the most edges in range on the graded Data shapes.
  const double shortEdge = 0.75;
  const double longEdge = 1.3;
  const double floorSine = std::sin(30.0 * M_PI / 180.0);
  struct Candidate
  {
    double Ratio;
    std::int32_t A;
    std::int32_t B;
  };
  std::vector<Candidate> candidates;
  const auto nt = static_cast<std::int32_t>(this->T.size());
  for (std::int32_t t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t u = this->Across[3 * t + k];
      const std::int32_t a = this->T[t][k];
      const std::int32_t b = this->T[t][(k + 1) % 3];
      if (this->Fixed[3 * t + k] || u < t || (this->FixedNodes[a] && this->FixedNodes[b]))
      {
        continue;
      }
      const double ratio = dist(this->P[a], this->P[b]) / (0.5 * (this->Sizes[a] + this->Sizes[b]));
      if (ratio < shortEdge)
      {
        candidates.push_back({ ratio, a, b });
      }
    }
  }
  if (candidates.empty())
  {
    return 0;
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.Ratio < y.Ratio || (x.Ratio == y.Ratio && (x.A < y.A || (x.A == y.A && x.B < y.B)));
  });
  std::vector<char> locked(this->P.size(), 0);
  std::vector<char> dead(this->T.size(), 0);
  std::vector<std::int32_t> neighboursA;
  std::int64_t collapses = 0;
  for (const Candidate& c : candidates)
  {
    std::int32_t a = c.A;
    std::int32_t b = c.B;
    if (locked[a] || locked[b])
    {
      continue;
    }
    if (this->FixedNodes[b])
    {
      std::swap(a, b); // b is the node that goes
    }
    const bool keepA = this->FixedNodes[a] != 0;
    const Vec2 pos = keepA ? this->P[a] : 0.5 * (this->P[a] + this->P[b]);
    const double hNew = keepA ? this->Sizes[a] : sizeAt(pos);
    // Link condition: a and b share exactly the two apexes of the triangles on a-b,
    // otherwise the collapse would fold the mesh or duplicate an edge.
    neighboursA.clear();
    for (std::int32_t j = this->Start[a]; j < this->Start[a + 1]; ++j)
    {
      for (auto w : this->T[this->Incident[j]])
      {
        if (w != a)
        {
          neighboursA.push_back(w);
        }
      }
    }
    std::sort(neighboursA.begin(), neighboursA.end());
    neighboursA.erase(std::unique(neighboursA.begin(), neighboursA.end()), neighboursA.end());
    int common = 0;
    int shared = 0; // triangles holding both a and b
    double oldWorst = 1.0;
    double newWorst = 1.0;
    double longest = 0.0;
    bool valid = true;
    std::vector<std::int32_t> seenB;
    for (std::int32_t j = this->Start[b]; j < this->Start[b + 1]; ++j)
    {
      for (auto w : this->T[this->Incident[j]])
      {
        if (w != b && w != a && std::binary_search(neighboursA.begin(), neighboursA.end(), w) &&
          std::find(seenB.begin(), seenB.end(), w) == seenB.end())
        {
          seenB.push_back(w);
          ++common;
        }
      }
    }
    // Every triangle of the two stars, with a or b moved to pos; those holding
    // both disappear.
    for (std::int32_t end : { a, b })
    {
      for (std::int32_t j = this->Start[end]; j < this->Start[end + 1] && valid; ++j)
      {
        const std::int32_t t = this->Incident[j];
        const auto& tri = this->T[t];
        const bool both = (tri[0] == a || tri[1] == a || tri[2] == a) &&
          (tri[0] == b || tri[1] == b || tri[2] == b);
        if (both)
        {
          if (end == a)
          {
            ++shared;
            oldWorst = std::min(oldWorst, this->Q[t]);
          }
          continue;
        }
        oldWorst = std::min(oldWorst, this->Q[t]);
        const int s = tri[0] == end ? 0 : (tri[1] == end ? 1 : 2);
        const std::int32_t v1 = tri[(s + 1) % 3];
        const std::int32_t v2 = tri[(s + 2) % 3];
        if (orient(pos, this->P[v1], this->P[v2]) <= 0)
        {
          valid = false;
          break;
        }
        newWorst = std::min(newWorst, minAngleSine(pos, this->P[v1], this->P[v2]));
        for (auto w : { v1, v2 })
        {
          longest = std::max(longest, dist(pos, this->P[w]) / (0.5 * (hNew + this->Sizes[w])));
        }
      }
    }
    if (!valid || shared != 2 || common != 2 || longest > longEdge ||
      newWorst < std::min(oldWorst, floorSine))
    {
      continue;
    }
    for (std::int32_t end : { a, b })
    {
      for (std::int32_t j = this->Start[end]; j < this->Start[end + 1]; ++j)
      {
        for (auto w : this->T[this->Incident[j]])
        {
          locked[w] = 1;
        }
      }
    }
    for (std::int32_t j = this->Start[b]; j < this->Start[b + 1]; ++j)
    {
      auto& tri = this->T[this->Incident[j]];
      if (tri[0] == a || tri[1] == a || tri[2] == a)
      {
        dead[this->Incident[j]] = 1;
      }
      else
      {
        for (auto& w : tri)
        {
          w = w == b ? a : w;
        }
      }
    }
    this->P[a] = pos;
    this->Sizes[a] = hNew;
    this->Removed[b] = 1;
    ++collapses;
  }
  if (collapses > 0)
  {
    std::size_t kept = 0;
    for (std::size_t t = 0; t < this->T.size(); ++t)
    {
      if (!dead[t])
      {
        this->T[kept++] = this->T[t];
      }
    }
    this->T.resize(kept);
    this->buildAdjacency();
  }
  return collapses;
}

// The worst smallest angle of the triangles around v with v at x, or -1 when
// one of them would turn clockwise.
double Optimizer::starWorst(std::int32_t v, Vec2 x) const
{
  double worst = 1.0;
  for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
  {
    const auto& t = this->T[this->Incident[j]];
    const int s = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    const Vec2 b = this->P[t[(s + 1) % 3]];
    const Vec2 c = this->P[t[(s + 2) % 3]];
    if (orient(x, b, c) <= 0)
    {
      return -1.0;
    }
    worst = std::min(worst, freeMinSine(x, b, c, rotateMask(this->frozenMask(this->Incident[j]), s)));
  }
  return worst;
}

// Moves v by a compass search to raise score(x) above `current`: four
// directions (two along the edge for a node that slides on the boundary), a
// first step of `stepShare` of the mean edge length around v, halved when no
// direction helps; at most `trials` evaluations. True when v moved.
template <class Score>
bool Optimizer::compassSearch(
  std::int32_t v, bool slides, double stepShare, int trials, double current, Score&& score)
{
  double length = 0.0;
  for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
  {
    for (auto w : this->T[this->Incident[j]])
    {
      length += dist(this->P[v], this->P[w]); // v itself adds 0
    }
  }
  double step = stepShare * length / (2.0 * (this->Start[v + 1] - this->Start[v]));
  const Vec2 u = slides ? this->Slide[v] : Vec2{ 1.0, 0.0 };
  const Vec2 w = slides ? Vec2{ 0.0, 0.0 } : Vec2{ 0.0, 1.0 };
  const Vec2 directions[4] = { u, -1.0 * u, w, -1.0 * w };
  const int count = slides ? 2 : 4;
  bool moved = false;
  for (int trial = 0; trial < trials && step > 0.0;)
  {
    bool improved = false;
    for (int d = 0; d < count && trial < trials; ++d, ++trial)
    {
      const Vec2 trialPoint = this->P[v] + step * directions[d];
      const Vec2 x = slides ? this->onSlide(v, trialPoint) : trialPoint;
      const double q = score(x);
      if (q > current * (1.0 + 1e-12))
      {
        this->P[v] = x;
        current = q;
        improved = true;
        moved = true;
        break;
      }
    }
    if (!improved)
    {
      step *= 0.5;
    }
  }
  if (moved)
  {
    this->refreshStar(v);
  }
  return moved;
}

// Centroid smoothing leaves a few nodes where no average position helps the
// worst triangle. Around every node of a triangle below the search angle, a
// compass search moves the node to raise the smallest angle of its star (a
// max-min problem, which has no useful gradient). At most 40 trials per node.
std::int64_t Optimizer::searchPass(double angle)
{
  const double searchSine = std::sin(angle * M_PI / 180.0);
  std::int64_t moves = 0;
  std::vector<std::int32_t> nodes;
  for (std::size_t t = 0; t < this->T.size(); ++t)
  {
    if (this->Q[t] < searchSine)
    {
      nodes.insert(nodes.end(), this->T[t].begin(), this->T[t].end());
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  for (const std::int32_t v : nodes)
  {
    const bool slides = this->slides(v);
    if (this->FixedNodes[v] && !slides)
    {
      continue;
    }
    double worst = this->starWorst(v, this->P[v]);
    if (worst >= searchSine || worst < 0.0)
    {
      continue;
    }
    if (this->compassSearch(v, slides, 0.1, 40, worst,
          [this, v](Vec2 x) { return this->starWorst(v, x); }))
    {
      ++moves;
    }
  }
  return moves;
}

// The sum of the radius ratios of the triangles around v with v at x; in
// `worst` their smallest-angle sine and in `spread` the largest deviation of
// v's edges from their targets (length over target, or its inverse); -1 when
// one of the triangles would turn clockwise.
double Optimizer::starRatio(std::int32_t v, Vec2 x, double& worst, double& spread) const
{
  double sum = 0.0;
  worst = 1.0;
  spread = 1.0;
  for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
  {
    const auto& t = this->T[this->Incident[j]];
    const int s = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    const std::int32_t ib = t[(s + 1) % 3];
    const Vec2 b = this->P[ib];
    const Vec2 c = this->P[t[(s + 2) % 3]];
    if (orient(x, b, c) <= 0)
    {
      return -1.0;
    }
    sum += radiusRatio(x, b, c);
    worst = std::min(worst, freeMinSine(x, b, c, rotateMask(this->frozenMask(this->Incident[j]), s)));
    const double r = dist(x, b) / (0.5 * (this->Sizes[v] + this->Sizes[ib]));
    spread = std::max({ spread, r, 1.0 / r });
  }
  return sum;
}

// The star's sum of radius ratios with v at x, or -1 when that would lower its
// smallest angle below `floor` or move one of v's edges farther from its target
// than `spreadLimit` (see starRatio).
double Optimizer::starScore(std::int32_t v, Vec2 x, double floor, double spreadLimit) const
{
  double worst = 0.0;
  double spread = 0.0;
  const double sum = this->starRatio(v, x, worst, spread);
  return sum >= 0.0 && worst >= floor && spread <= spreadLimit ? sum : -1.0;
}

// The passes before raise the smallest angles; this one raises the mean
// quality (the radius ratio, which the bars and Gmsh's report use). Around
// every node whose star averages below 0.999, a compass search like
// searchPass's moves it to raise the star's sum of radius ratios without
// lowering its smallest angle; a second round revisits the nodes next to
// those that moved. At most 12 trials per node.
//
// Measured (mean quality, square at 1e3 / 1e4 / 1e6 triangles, benchmark
// contraction): the former limit of 0.97, with the stars whose angles are all
// within 5 degrees of 60 skipped, gave 0.99334 / 0.99769 / 0.99964 / 0.98904;
// this pass gives 0.99365 / 0.99786 / 0.99971 / 0.98948. What stayed was the
// 90-degree seams where the lattices grown from two walls meet: there every
// angle is near 60 degrees but the sum still gains. The cost was about 5% of
// the mesher's time at 1e6 triangles.
std::int64_t Optimizer::meanPass()
{
  const double limit = 0.999;
  const double sin59 = std::sin(59.0 * M_PI / 180.0);
  const int trials = 12;
  std::int64_t moves = 0;
  const auto n = static_cast<std::int32_t>(this->P.size());
  // Bit 1: visit in this round; bit 2: visit in the next one.
  std::vector<unsigned char> visit(static_cast<std::size_t>(n), 1);
  for (int round = 0; round < 2; ++round)
  {
    for (std::int32_t v = 0; v < n; ++v)
    {
      if (!(visit[v] & 1))
      {
        continue;
      }
      const bool slides = this->slides(v);
      const int count = this->Start[v + 1] - this->Start[v];
      // Every angle of the star at 59 degrees or more: each radius ratio is at
      // least 0.9991 (angles 59, 59, 62), above the limit; the cached smallest
      // angles spare the lattice's stars their radius ratios.
      if ((this->FixedNodes[v] && !slides) || count == 0 || this->cachedStarWorst(v) >= sin59)
      {
        continue;
      }
      double floor = 0.0;
      double spread = 0.0;
      const double best = this->starRatio(v, this->P[v], floor, spread);
      if (best < 0.0 || best >= limit * count)
      {
        continue;
      }
      const double spreadLimit = std::max(spread, MaxSpread);
      auto score = [&](Vec2 x) { return this->starScore(v, x, floor, spreadLimit); };
      if (this->compassSearch(v, slides, 0.05, trials, best, score))
      {
        ++moves;
        for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
        {
          for (const std::int32_t w : this->T[this->Incident[j]])
          {
            visit[w] |= 2;
          }
        }
      }
    }
    for (auto& flag : visit)
    {
      flag = static_cast<unsigned char>(flag >> 1);
    }
  }
  return moves;
}

// Optimal-Delaunay-triangulation smoothing (Chen and Xu's ODT): a node moves
// to the average of its triangles' circumcentres weighted by area times the
// density 1/h^2 of the size field, the point that best fits the star to the
// sizes. Only nodes of stars with an angle below 55 degrees are tried, and a
// move is kept only when it raises the star's sum of radius ratios without
// lowering its smallest angle or moving its edges farther from their targets
// (as in meanPass). One pass gains 0.0005-0.0015 in mean quality on the Data
// shapes for about 1% of the time at 1e6 triangles; more passes gain little.
std::int64_t Optimizer::odtPass()
{
  std::int64_t moves = 0;
  const auto n = static_cast<std::int32_t>(this->P.size());
  for (std::int32_t v = 0; v < n; ++v)
  {
    const int count = this->Start[v + 1] - this->Start[v];
    if (this->FixedNodes[v] || count == 0)
    {
      continue;
    }
    if (this->cachedStarWorst(v) >= NearEquilateralSine)
    {
      continue; // every angle around v within 5 degrees of 60
    }
    double floor = 0.0;
    double spread = 0.0;
    const double before = this->starRatio(v, this->P[v], floor, spread);
    if (before < 0.0)
    {
      continue;
    }
    Vec2 sum{ 0.0, 0.0 };
    double weight = 0.0;
    bool flat = false;
    for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
    {
      const auto& t = this->T[this->Incident[j]];
      const Vec2 a = this->P[t[0]];
      const Vec2 ab = this->P[t[1]] - a;
      const Vec2 ac = this->P[t[2]] - a;
      const double d = 2.0 * cross(ab, ac);
      flat = flat || !(d > 0.0);
      const Vec2 centre{ a.x + (ac.y * dot(ab, ab) - ab.y * dot(ac, ac)) / d,
        a.y + (ab.x * dot(ac, ac) - ac.x * dot(ab, ab)) / d };
      const double h = (this->Sizes[t[0]] + this->Sizes[t[1]] + this->Sizes[t[2]]) / 3.0;
      const double w = 0.25 * d / (h * h);
      sum = sum + w * centre;
      weight += w;
    }
    const Vec2 target = (1.0 / weight) * sum;
    if (flat || !std::isfinite(target.x) || !std::isfinite(target.y))
    {
      continue;
    }
    if (this->starScore(v, target, floor, std::max(spread, MaxSpread)) > before * (1.0 + 1e-12))
    {
      this->P[v] = target;
      this->refreshStar(v);
      ++moves;
    }
  }
  return moves;
}

void Optimizer::compact()
{
  std::vector<std::int32_t> index(this->P.size(), -1);
  std::int32_t next = 0;
  for (std::size_t v = 0; v < this->P.size(); ++v)
  {
    if (!this->Removed[v])
    {
      index[v] = next;
      this->P[next] = this->P[v];
      this->Sizes[next] = this->Sizes[v];
      ++next;
    }
  }
  if (next == static_cast<std::int32_t>(this->P.size()))
  {
    return;
  }
  this->P.resize(next);
  this->Sizes.resize(next);
  for (auto& tri : this->T)
  {
    for (auto& w : tri)
    {
      w = index[w];
    }
  }
}

// Replaces edge k of t (a->b), shared with edge ku of u, by the edge c-d of
// the two apexes; qt and qu are the new triangles' qualities.
void Optimizer::flip(std::int32_t t, int k, std::int32_t u, int ku, double qt, double qu)
{
  const std::int32_t a = this->T[t][k];
  const std::int32_t b = this->T[t][(k + 1) % 3];
  const std::int32_t c = this->T[t][(k + 2) % 3];
  const std::int32_t d = this->T[u][(ku + 2) % 3];
  // Outer edges and their neighbours: t had b->c, c->a; u had a->d, d->b.
  const std::int32_t nBC = this->Across[3 * t + (k + 1) % 3];
  const std::int32_t nCA = this->Across[3 * t + (k + 2) % 3];
  const std::int32_t nAD = this->Across[3 * u + (ku + 1) % 3];
  const std::int32_t nDB = this->Across[3 * u + (ku + 2) % 3];
  const char fBC = this->Fixed[3 * t + (k + 1) % 3];
  const char fCA = this->Fixed[3 * t + (k + 2) % 3];
  const char fAD = this->Fixed[3 * u + (ku + 1) % 3];
  const char fDB = this->Fixed[3 * u + (ku + 2) % 3];
  // New t = (c, a, d): edges c->a, a->d, d->c. New u = (d, b, c): d->b, b->c, c->d.
  this->T[t] = { c, a, d };
  this->T[u] = { d, b, c };
  this->Q[t] = qt;
  this->Q[u] = qu;
  auto set = [&](std::int32_t tri, int e, std::int32_t across, char fixed) {
    this->Across[3 * tri + e] = across;
    this->Fixed[3 * tri + e] = fixed;
    if (across >= 0)
    {
      // Point the neighbour's matching edge back at tri.
      const std::int32_t from = this->T[tri][e];
      const std::int32_t to = this->T[tri][(e + 1) % 3];
      const int back = this->edgeIndex(across, to, from);
      this->Across[3 * across + back] = tri;
    }
  };
  set(t, 0, nCA, fCA);
  set(t, 1, nAD, fAD);
  set(t, 2, u, 0);
  set(u, 0, nDB, fDB);
  set(u, 1, nBC, fBC);
  set(u, 2, t, 0);
}

// Interior nodes of valence 4, 5, 7 and 8 are where the triangles are worst
// once every angle is above the bar: five triangles at a node cannot all be
// near equilateral. A flip of a-b to c-d takes one triangle from a and b and
// gives one to c and d. It is tried where one of the four nodes is off its
// ideal count of triangles (6 inside; on the boundary, the domain's angle over
// 60 degrees, rounded) and the flip does not raise the sum of the squared
// differences over the four, so a defect may also move (a 5-7 pair walks, and
// two meet and cancel). Counting the boundary nodes too raised the perforated
// plate from mean quality 0.9677 to 0.9693 and its smallest angle from 37.3 to
// 37.9 degrees; the contraction and the squares did not change. Fresh
// from a flip the quadrilateral is far from its best shape, so each flip is
// judged after the four nodes and their free neighbours relax: two sweeps that
// move each of them to the centroid of its neighbours (kept where its
// triangles stay positive). The flip and the moves stay when the triangles
// around the moved nodes then have a larger sum of radius ratios, a smallest
// angle not below the smaller of theirs before and 35 degrees, no more of
// them below 35 degrees or below the 30-degree bar than before (next to a
// sharp input corner the floor alone let the triangles fall toward the
// corner's angle: 0.5 degrees above the bar next to a 10-degree constraint
// bend, where the margin had been 5), and edges at the four nodes no farther from their
// targets than sqrt 2 (or than before); otherwise everything is put back.
// (Judged without the relaxation, 30 degrees and 1.4 times the target for
// the new edge, the flips left the contraction at mean quality 0.9844;
// relaxing the four nodes alone gave 0.9862, with their neighbours 0.9874,
// for 20-40% more post-pass time than the four alone.) The nodes around a
// change are locked for the rest of the pass, so every decision reads an
// unchanged neighbourhood; as after flipPass, smoothPass rebuilds the
// incidence. `touched`: when not empty, only the triangles at a node it marks
// are visited (the nodes the previous pass changed); on return it marks the
// nodes this pass changed. A pass visits each edge at most twice.
std::int64_t Optimizer::relaxedFlipPass(std::vector<char>& touched)
{
  const double floorSine = std::sin(35.0 * M_PI / 180.0);
  // The 30-degree bar: a flip next to a sharp input corner, whose own
  // triangle is below the floor, could otherwise trade a triangle above the
  // bar for one below it and keep the count below the floor.
  const double barSine = std::sin(30.0 * M_PI / 180.0);
  // A flip whose new triangles start below 20 degrees was kept after the
  // relaxation about once in 450 tries (contraction and perforated plate).
  const double startSine = std::sin(20.0 * M_PI / 180.0);
  const int sweeps = 2;
  const bool everywhere = touched.empty();
  std::vector<int> valence(this->P.size(), 0);
  for (const auto& tri : this->T)
  {
    for (auto v : tri)
    {
      ++valence[v];
    }
  }
  // A node on the boundary wants as many triangles as 60-degree angles fit
  // into the domain's angle there (3 on a straight wall; 6 on a constraint).
  // That angle does not change: boundary nodes stay or slide along straight
  // edges, and no collapse runs between these passes.
  if (this->IdealCount.size() != this->P.size())
  {
    std::vector<double> angle(this->P.size(), 0.0);
    for (const auto& tri : this->T)
    {
      for (int e = 0; e < 3; ++e)
      {
        if (this->FixedNodes[tri[e]])
        {
          const Vec2 p = this->P[tri[e]];
          const Vec2 q = this->P[tri[(e + 1) % 3]] - p;
          const Vec2 r = this->P[tri[(e + 2) % 3]] - p;
          angle[tri[e]] += std::atan2(cross(q, r), dot(q, r));
        }
      }
    }
    this->IdealCount.assign(this->P.size(), 6);
    for (std::size_t v = 0; v < this->P.size(); ++v)
    {
      if (this->FixedNodes[v])
      {
        this->IdealCount[v] = std::max(1, static_cast<int>(std::lround(angle[v] * 3.0 / M_PI)));
      }
    }
  }
  auto deviation = [&](std::int32_t v, int change) {
    const int x = valence[v] + change - this->IdealCount[v];
    return x * x;
  };
  std::vector<char> locked(this->P.size(), 0);
  std::vector<std::int32_t> region; // the triangles around the nodes that relax
  std::vector<std::uint32_t> nodeStamp(this->P.size(), 0);
  std::vector<std::uint32_t> triangleStamp(this->T.size(), 0);
  std::uint32_t stamp = 0;
  std::vector<std::int32_t> movable;  // the nodes that relax (the four first)
  std::vector<Vec2> saved;            // their positions before
  std::vector<std::vector<std::int32_t>> stars; // their triangles after the flip
  // Over the region: the smallest-angle sine, the numbers of triangles below
  // the floor and below the bar, the sum of radius ratios and the largest
  // deviation (either way) of an edge at one of `nodes` from its target.
  // While a flip is tried, its two triangles' frozen angles (see freeMinSine)
  // are read from flipT and flipU, whose Fixed flags still describe the edge
  // before the flip.
  std::int32_t flipT = -1;
  std::int32_t flipU = -1;
  int maskT = 0;
  int maskU = 0;
  auto measure = [&](const std::int32_t nodes[4], double& worst, int& below, int& belowBar,
                   double& sum, double& spread) {
    worst = 1.0;
    below = 0;
    belowBar = 0;
    sum = 0.0;
    spread = 1.0;
    for (auto r : region)
    {
      const auto& tr = this->T[r];
      const int frozen = r == flipT ? maskT : (r == flipU ? maskU : this->frozenMask(r));
      const double sine = freeMinSine(this->P[tr[0]], this->P[tr[1]], this->P[tr[2]], frozen);
      worst = std::min(worst, sine);
      below += sine < floorSine;
      belowBar += sine < barSine;
      sum += radiusRatio(this->P[tr[0]], this->P[tr[1]], this->P[tr[2]]);
      for (int e = 0; e < 3; ++e)
      {
        const std::int32_t v = tr[e];
        const std::int32_t w = tr[(e + 1) % 3];
        if (v == nodes[0] || v == nodes[1] || v == nodes[2] || v == nodes[3] || w == nodes[0] ||
          w == nodes[1] || w == nodes[2] || w == nodes[3])
        {
          const double r = dist(this->P[v], this->P[w]) / (0.5 * (this->Sizes[v] + this->Sizes[w]));
          spread = std::max({ spread, r, 1.0 / r });
        }
      }
    }
  };
  // The triangles to visit: all, or those at a touched node (an edge with a
  // touched node among its four is seen from one of them), in the same order.
  std::vector<std::int32_t> visit;
  if (!everywhere)
  {
    for (std::size_t v = 0; v < touched.size(); ++v)
    {
      if (touched[v])
      {
        visit.insert(visit.end(), this->Incident.begin() + this->Start[v],
          this->Incident.begin() + this->Start[v + 1]);
      }
    }
    std::sort(visit.begin(), visit.end());
    visit.erase(std::unique(visit.begin(), visit.end()), visit.end());
  }
  std::int64_t flips = 0;
  const auto count = static_cast<std::int32_t>(everywhere ? this->T.size() : visit.size());
  for (std::int32_t i = 0; i < count; ++i)
  {
    const std::int32_t t = everywhere ? i : visit[i];
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t u = this->Across[3 * t + k];
      if (this->Fixed[3 * t + k] || u < 0)
      {
        continue;
      }
      const std::int32_t a = this->T[t][k];
      const std::int32_t b = this->T[t][(k + 1) % 3];
      const std::int32_t c = this->T[t][(k + 2) % 3];
      const int ku = this->edgeIndex(u, b, a);
      const std::int32_t d = this->T[u][(ku + 2) % 3];
      if (locked[a] || locked[b] || locked[c] || locked[d])
      {
        continue;
      }
      const int before = deviation(a, 0) + deviation(b, 0) + deviation(c, 0) + deviation(d, 0);
      const int after = deviation(a, -1) + deviation(b, -1) + deviation(c, 1) + deviation(d, 1);
      int newT = 0;
      int newU = 0;
      this->flippedMasks(t, k, u, ku, newT, newU);
      if (before == 0 || after > before ||
        std::min(freeMinSine(this->P[c], this->P[a], this->P[d], newT),
          freeMinSine(this->P[d], this->P[b], this->P[c], newU)) < startSine)
      {
        continue; // freeMinSine is negative for a clockwise triangle
      }
      const std::int32_t nodes[4] = { a, b, c, d };
      // The nodes that relax: the four, and their free neighbours (whose
      // incidence is still the pass's own: they are not locked, and the flip
      // changes no triangle of theirs).
      auto starOf = [this](std::int32_t v) {
        return std::make_pair(
          this->Incident.begin() + this->Start[v], this->Incident.begin() + this->Start[v + 1]);
      };
      // Stamps keep each node and triangle once, in the order first met.
      ++stamp;
      auto addStar = [&](std::int32_t v) {
        for (auto it = starOf(v).first; it != starOf(v).second; ++it)
        {
          if (triangleStamp[*it] != stamp)
          {
            triangleStamp[*it] = stamp;
            region.push_back(*it);
          }
        }
      };
      movable.assign(nodes, nodes + 4);
      region.clear();
      for (const std::int32_t v : nodes)
      {
        nodeStamp[v] = stamp;
        addStar(v);
      }
      for (std::size_t j = 0, inner = region.size(); j < inner; ++j)
      {
        for (const auto w : this->T[region[j]])
        {
          if (nodeStamp[w] != stamp && !this->FixedNodes[w] && !locked[w])
          {
            nodeStamp[w] = stamp;
            movable.push_back(w);
          }
        }
      }
      for (std::size_t i = 4; i < movable.size(); ++i)
      {
        addStar(movable[i]);
      }
      double worst0 = 0.0;
      double sum0 = 0.0;
      double spread0 = 0.0;
      int below0 = 0;
      int belowBar0 = 0;
      measure(nodes, worst0, below0, belowBar0, sum0, spread0);
      saved.clear();
      for (const auto v : movable)
      {
        saved.push_back(this->P[v]);
      }
      const std::array<std::int32_t, 3> oldT = this->T[t];
      const std::array<std::int32_t, 3> oldU = this->T[u];
      this->T[t] = { c, a, d };
      this->T[u] = { d, b, c };
      flipT = t;
      flipU = u;
      maskT = newT;
      maskU = newU;
      if (stars.size() < movable.size())
      {
        stars.resize(movable.size());
      }
      for (std::size_t i = 0; i < movable.size(); ++i)
      {
        stars[i].clear();
        if (i >= 4)
        {
          stars[i].assign(starOf(movable[i]).first, starOf(movable[i]).second);
          continue;
        }
        for (auto r : region)
        {
          const auto& tr = this->T[r];
          if (tr[0] == nodes[i] || tr[1] == nodes[i] || tr[2] == nodes[i])
          {
            stars[i].push_back(r);
          }
        }
      }
      for (int sweep = 0; sweep < sweeps; ++sweep)
      {
        for (std::size_t i = 0; i < movable.size(); ++i)
        {
          const std::int32_t v = movable[i];
          if (this->FixedNodes[v])
          {
            continue;
          }
          const Vec2 target = this->ringCentroid(v, stars[i].begin(), stars[i].end());
          bool positive = true;
          for (auto r : stars[i])
          {
            const auto& tr = this->T[r];
            const int s = tr[0] == v ? 0 : (tr[1] == v ? 1 : 2);
            positive =
              positive && orient(target, this->P[tr[(s + 1) % 3]], this->P[tr[(s + 2) % 3]]) > 0;
          }
          if (positive)
          {
            this->P[v] = target;
          }
        }
      }
      double worst1 = 0.0;
      double sum1 = 0.0;
      double spread1 = 0.0;
      int below1 = 0;
      int belowBar1 = 0;
      measure(nodes, worst1, below1, belowBar1, sum1, spread1);
      bool positive = true;
      for (auto r : region)
      {
        const auto& tr = this->T[r];
        positive = positive && orient(this->P[tr[0]], this->P[tr[1]], this->P[tr[2]]) > 0;
      }
      this->T[t] = oldT;
      this->T[u] = oldU;
      flipT = -1;
      flipU = -1;
      if (!positive || worst1 < std::min(worst0, floorSine) || below1 > below0 ||
        belowBar1 > belowBar0 ||
        !(sum1 > sum0 + 1e-9) ||
        spread1 > std::max(spread0, M_SQRT2))
      {
        for (std::size_t i = 0; i < movable.size(); ++i)
        {
          this->P[movable[i]] = saved[i];
        }
        continue;
      }
      this->flip(t, k, u, ku, 0.0, 0.0);
      for (auto r : region)
      {
        this->Q[r] = this->quality(r);
        for (auto w : this->T[r])
        {
          locked[w] = 1;
        }
      }
      --valence[a];
      --valence[b];
      ++valence[c];
      ++valence[d];
      ++flips;
      break; // triangle t changed: go on with the next one
    }
  }
  touched.swap(locked);
  return flips;
}

std::int64_t Optimizer::flipPass()
{
  std::int64_t flips = 0;
  const auto nt = static_cast<std::int32_t>(this->T.size());
  for (std::int32_t t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t u = this->Across[3 * t + k];
      if (this->Fixed[3 * t + k] || u < t)
      {
        continue; // fixed, or seen from the other side
      }
      const std::int32_t a = this->T[t][k];
      const std::int32_t b = this->T[t][(k + 1) % 3];
      const std::int32_t c = this->T[t][(k + 2) % 3];
      const int ku = this->edgeIndex(u, b, a);
      const std::int32_t d = this->T[u][(ku + 2) % 3];
      // Flip a-b to c-d when that raises the worse of the two smallest angles;
      // triangles (c, a, d) and (d, b, c) must stay positive (exact test).
      const double before = std::min(this->Q[t], this->Q[u]);
      int frozenT = 0;
      int frozenU = 0;
      this->flippedMasks(t, k, u, ku, frozenT, frozenU);
      const double qt = freeMinSine(this->P[c], this->P[a], this->P[d], frozenT);
      const double qu = freeMinSine(this->P[d], this->P[b], this->P[c], frozenU);
      if (std::min(qt, qu) <= before * (1.0 + 1e-12) ||
        orient(this->P[c], this->P[a], this->P[d]) <= 0 ||
        orient(this->P[d], this->P[b], this->P[c]) <= 0)
      {
        continue;
      }
      this->flip(t, k, u, ku, qt, qu);
      ++flips;
      break; // triangle t changed: go on with the next one
    }
  }
  return flips;
}

std::int64_t Optimizer::smoothPass()
{
  this->buildIncidence(); // flips changed which triangles touch which nodes
  std::int64_t moves = 0;
  const auto n = static_cast<std::int32_t>(this->P.size());
  for (std::int32_t v = 0; v < n; ++v)
  {
    const bool slides = this->slides(v);
    if ((this->FixedNodes[v] && !slides) || this->Start[v] == this->Start[v + 1])
    {
      continue;
    }
    const double worst = this->cachedStarWorst(v);
    if (worst >= GoodStarSine)
    {
      continue; // every angle around v is within a few degrees of 60 already
    }
    const Vec2 old = this->P[v];
    const Vec2 target = this->ringCentroid(v, this->Incident.begin() + this->Start[v],
      this->Incident.begin() + this->Start[v + 1]);
    // Try the centroid of the neighbours, then half way to it; a node on an
    // input edge moves along it only, so the boundary stays where it was.
    for (double w : { 1.0, 0.5 })
    {
      const Vec2 step = old + w * (target - old);
      const Vec2 candidate = slides ? this->onSlide(v, step) : step;
      // starWorst is -1 when a triangle would turn, below any worst (> 0).
      if (this->starWorst(v, candidate) > worst * (1.0 + 1e-12))
      {
        this->P[v] = candidate;
        this->refreshStar(v);
        ++moves;
        break;
      }
    }
  }
  return moves;
}
} // namespace

OptimizeStats optimizeMesh(std::vector<Vec2>& points,
  std::vector<std::array<std::int32_t, 3>>& triangles, std::vector<double>& sizes,
  const std::function<double(Vec2)>& sizeAt, const std::vector<char>& fixedNodes,
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges, int passes,
  const std::vector<Vec2>& slide, const std::function<bool(double)>& progress)
{
  Optimizer optimizer(points, triangles, fixedNodes, fixedEdges, slide, sizes);
  OptimizeStats stats;
  // Steps: the rounds, the last search, the valence rounds, the mean pass.
  const double steps = passes + 2.0 + ValenceRounds;
  double done = 0.0;
  auto carryOn = [&](double step) {
    done += step;
    stats.Aborted = stats.Aborted || (progress && !progress(std::min(1.0, done / steps)));
    return !stats.Aborted;
  };
  for (int pass = 0; pass < passes; ++pass)
  {
    if (pass > 0 && !carryOn(1.0))
    {
      break;
    }
    const std::int64_t collapses = sizeAt ? optimizer.collapsePass(sizeAt) : 0;
    const std::int64_t flips = optimizer.flipPass();
    const std::int64_t moves = optimizer.smoothPass() + optimizer.searchPass(35.0);
    stats.Collapses += collapses;
    stats.Flips += flips;
    stats.Moves += moves;
    if (collapses == 0 && flips == 0 && moves == 0)
    {
      break;
    }
  }
  done = passes - 1.0; // rounds that stopped early count as done
  if (passes > 0 && carryOn(1.0))
  {
    // A last search over every triangle below 45 degrees: it never lowers the
    // smallest angle and lifts it by 2-4 degrees on uniform squares, at the price
    // of about 0.003 in mean quality on graded meshes (measured on Data shapes).
    stats.Moves += optimizer.searchPass(45.0);
    // Relaxed valence flips, each pass followed by smoothing and the search
    // below 35 degrees, while they still find work (on the graded
    // contraction: 176, 118, 82, 37, 6 and 3 flips; the later passes try only
    // edges next to the earlier flips). A search below 45 degrees here lifts
    // the smallest angle on the graded contraction by 4 more degrees but costs
    // as much as the front's whole post-pass did before.
    std::vector<char> touched;
    for (int round = 0; round < ValenceRounds && carryOn(1.0); ++round)
    {
      const std::int64_t flips = optimizer.relaxedFlipPass(touched);
      stats.Flips += flips;
      stats.Moves += optimizer.smoothPass() + optimizer.searchPass(35.0);
      if (flips * 10000 < static_cast<std::int64_t>(triangles.size()))
      {
        break;
      }
    }
    done = passes + 1.0 + ValenceRounds;
    if (carryOn(1.0))
    {
      stats.Moves += optimizer.odtPass();
      stats.Moves += optimizer.meanPass();
    }
  }
  optimizer.compact();
  return stats;
}

std::int64_t splitCornerTriangles(std::vector<Vec2>& points,
  std::vector<std::array<std::int32_t, 3>>& triangles, std::vector<double>& sizes,
  const std::function<double(Vec2)>& sizeAt, std::size_t boundaryNodes,
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges,
  const std::vector<std::array<std::int32_t, 2>>& keptEdges)
{
  // The one triangle of each boundary node that has one (-1: none or more).
  std::vector<std::int32_t> only(boundaryNodes, -1);
  std::vector<int> count(boundaryNodes, 0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (const auto v : triangles[t])
    {
      if (static_cast<std::size_t>(v) < boundaryNodes && ++count[v] == 1)
      {
        only[v] = static_cast<std::int32_t>(t);
      }
    }
  }
  std::vector<std::int32_t> corners;
  for (std::size_t v = 0; v < boundaryNodes; ++v)
  {
    if (count[v] == 1)
    {
      corners.push_back(static_cast<std::int32_t>(v));
    }
  }
  if (corners.empty())
  {
    return 0;
  }
  // Directed edge -> triangle, for the edges across from those corners only.
  std::unordered_map<std::uint64_t, std::int32_t> across;
  auto key = [](std::int32_t a, std::int32_t b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
      static_cast<std::uint32_t>(b);
  };
  for (const auto c : corners)
  {
    const auto& tr = triangles[only[c]];
    const int k = tr[0] == c ? 0 : (tr[1] == c ? 1 : 2);
    across.emplace(key(tr[(k + 2) % 3], tr[(k + 1) % 3]), -1);
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      auto it = across.find(key(triangles[t][k], triangles[t][(k + 1) % 3]));
      if (it != across.end())
      {
        it->second = static_cast<std::int32_t>(t);
      }
    }
  }
  std::unordered_set<std::uint64_t> fixed;
  for (const auto& e : fixedEdges)
  {
    fixed.insert(undirected(e[0], e[1]));
  }
  std::unordered_set<std::uint64_t> kept;
  for (const auto& e : keptEdges)
  {
    kept.insert(undirected(e[0], e[1]));
  }
  const double minCos = std::cos(CornerSplitAngle * M_PI / 180.0);
  std::vector<char> changed(triangles.size(), 0);
  std::int64_t splits = 0;
  for (const auto c : corners)
  {
    const auto tc = only[c];
    const auto& tr = triangles[tc];
    if (changed[tc])
    {
      continue; // split as the triangle beyond another corner's
    }
    const int k = tr[0] == c ? 0 : (tr[1] == c ? 1 : 2);
    const std::int32_t a = tr[(k + 1) % 3];
    const std::int32_t b = tr[(k + 2) % 3];
    const Vec2 u = points[a] - points[c];
    const Vec2 w = points[b] - points[c];
    // The corner's angle is this triangle's (below 180 degrees).
    if (dot(u, w) > minCos * norm(u) * norm(w) || fixed.count(undirected(a, b)) ||
      kept.count(undirected(a, c)) || kept.count(undirected(b, c)))
    {
      continue;
    }
    const auto found = across.find(key(b, a));
    const std::int32_t tq = found == across.end() ? -1 : found->second;
    if (tq < 0 || changed[tq])
    {
      continue; // a - b is on the boundary, or its triangle was split already
    }
    const auto& other = triangles[tq];
    const int kb = other[0] == b ? 0 : (other[1] == b ? 1 : 2);
    const std::int32_t q = other[(kb + 2) % 3];
    // Only where a side's far end has a triangle more than a straight wall's
    // three: that surplus is what the post-pass moves to the corner.
    if (count[a] + count[b] <= 6)
    {
      continue;
    }
    // And where the sides have about the size asked (kept edges far longer
    // than it keep their triangle) and the edge across is long for it.
    const Vec2 m = 0.5 * (points[a] + points[b]);
    const double h = sizeAt ? sizeAt(m) : 0.5 * (sizes[a] + sizes[b]);
    if (dist(points[a], points[b]) < CornerSplitLength * h || dist(points[c], points[a]) > 1.5 * h ||
      dist(points[c], points[b]) > 1.5 * h)
    {
      continue;
    }
    if (!(orient(points[c], points[a], m) > 0 && orient(points[c], m, points[b]) > 0 &&
          orient(points[b], m, points[q]) > 0 && orient(m, points[a], points[q]) > 0))
    {
      continue;
    }
    const auto mi = static_cast<std::int32_t>(points.size());
    points.push_back(m);
    sizes.push_back(h);
    triangles[tc] = { c, a, mi };
    triangles[tq] = { b, mi, q };
    triangles.push_back({ c, mi, b });
    triangles.push_back({ mi, a, q });
    changed[tc] = changed[tq] = 1;
    ++splits;
  }
  return splits;
}

} // namespace arm
