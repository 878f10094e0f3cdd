// The optimizer's compass searches: node moves that raise the smallest angle
// around the worst triangles' nodes (searchPass), and moves that raise the
// stars' mean radius ratio (meanPass).
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace optimizer
{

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

// The passes before raise the smallest angles; this one raises the mean
// quality (the radius ratio, which the bars and Gmsh's report use). Around
// every node whose star averages below 0.999, a compass search like
// searchPass's moves it to raise the star's sum of radius ratios without
// lowering its smallest angle; a second round revisits the nodes next to
// those that moved. At most 12 trials per node. Near-equilateral stars are
// visited too: the seams where the lattices grown from two walls meet have
// every angle near 60 degrees, and their sum still gains.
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

} // namespace optimizer
} // namespace arm
