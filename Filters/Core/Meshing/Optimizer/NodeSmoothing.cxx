// The optimizer's node moves: centroid smoothing kept only where the smallest
// angle around the node grows, and optimal-Delaunay-triangulation smoothing.
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace optimizer
{
namespace
{
// Nodes whose every angle is above 50 degrees are not smoothed: moving them
// would cost time and lift no smallest angle (see docs/design.md).
const double GoodStarSine = std::sin(50.0 * M_PI / 180.0);

// Stars whose every angle is within 5 degrees of 60 are left to themselves by
// odtPass.
const double NearEquilateralSine = std::sin(55.0 * M_PI / 180.0);
} // namespace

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

// Optimal-Delaunay-triangulation smoothing (Chen and Xu's ODT): a node moves
// to the average of its triangles' circumcentres weighted by area times the
// density 1/h^2 of the size field, the point that best fits the star to the
// sizes. Only nodes of stars with an angle below 55 degrees are tried, and a
// move is kept only when it raises the star's sum of radius ratios without
// lowering its smallest angle or moving its edges farther from their targets
// (as in meanPass). One pass is run: more gain little.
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

} // namespace optimizer
} // namespace arm
