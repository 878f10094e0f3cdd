// optimizeMesh: the order of the passes (see MeshOptimizer.h), and the
// optimizer's adjacency and star measures that the passes share.
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace arm
{
namespace optimizer
{
namespace
{
// At most this many passes of relaxed valence flips (relaxedFlipPass).
const int ValenceRounds = 8;
} // namespace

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


} // namespace optimizer

OptimizeStats optimizeMesh(std::vector<Vec2>& points,
  std::vector<std::array<std::int32_t, 3>>& triangles, std::vector<double>& sizes,
  const std::function<double(Vec2)>& sizeAt, const std::vector<char>& fixedNodes,
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges, int passes,
  const std::vector<Vec2>& slide, const std::function<bool(double)>& progress)
{
  optimizer::Optimizer optimizer(points, triangles, fixedNodes, fixedEdges, slide, sizes);
  OptimizeStats stats;
  // Steps: the rounds, the last search, the valence rounds, the mean pass.
  const double steps = passes + 2.0 + optimizer::ValenceRounds;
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
    // smallest angle and lifts it on uniform meshes.
    stats.Moves += optimizer.searchPass(45.0);
    // Relaxed valence flips, each pass followed by smoothing and the search
    // below 35 degrees, while they still find work (the later passes try only
    // edges next to the earlier flips). The search stays below 35 degrees
    // here: below 45 it costs far more than it gains (see docs/design.md).
    std::vector<char> touched;
    for (int round = 0; round < optimizer::ValenceRounds && carryOn(1.0); ++round)
    {
      const std::int64_t flips = optimizer.relaxedFlipPass(touched);
      stats.Flips += flips;
      stats.Moves += optimizer.smoothPass() + optimizer.searchPass(35.0);
      if (flips * 10000 < static_cast<std::int64_t>(triangles.size()))
      {
        break;
      }
    }
    done = passes + 1.0 + optimizer::ValenceRounds;
    if (carryOn(1.0))
    {
      stats.Moves += optimizer.odtPass();
      stats.Moves += optimizer.meanPass();
    }
  }
  optimizer.compact();
  return stats;
}

} // namespace arm
