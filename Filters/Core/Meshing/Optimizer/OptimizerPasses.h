// The optimizer behind optimizeMesh and its passes, one file each:
// EdgeCollapses.cxx, EdgeFlips.cxx (flips that raise the smallest angle and
// relaxed valence flips), NodeSmoothing.cxx (centroid and ODT smoothing),
// CompassSearch.cxx (the searches for the smallest angle and the mean
// quality); MeshOptimizer.cxx holds the adjacency, the star measures and the
// order of the passes. Internal to Meshing.
#pragma once

#include "Common/LargeArray.h"
#include "Meshing/Optimizer/MeshOptimizer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

namespace arm
{
namespace optimizer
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

// Moves for shape alone (meanPass, odtPass) would stretch edges where sizes
// change fast: they may not leave an edge of the moved node farther from its
// target than this factor either way (or than it already was).
const double MaxSpread = 1.15;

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
  LargeArray<char> Removed;
  LargeArray<Vec2> Anchor; // where each node that may slide started
  LargeArray<int> IdealCount; // triangles a node wants around it (relaxedFlipPass)
  std::unordered_set<std::uint64_t> FixedSet;
  LargeArray<double> Q; // cached quality (smallest-angle sine) of each triangle
  LargeArray<std::int32_t> Across;
  LargeArray<char> Fixed;
  LargeArray<std::int32_t> Start;    // node -> incident triangles (rows)
  LargeArray<std::int32_t> Incident;
};

} // namespace optimizer
} // namespace arm
