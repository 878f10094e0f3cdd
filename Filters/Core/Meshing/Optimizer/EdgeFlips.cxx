// The optimizer's edge flips: flips that raise the smallest angle of the two
// triangles sharing an edge, and relaxed flips that even out the valences.
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace optimizer
{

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

// Interior nodes of valence 4, 5, 7 and 8 are where the triangles are worst
// once every angle is above the bar: five triangles at a node cannot all be
// near equilateral. A flip of a-b to c-d takes one triangle from a and b and
// gives one to c and d. It is tried where one of the four nodes is off its
// ideal count of triangles (6 inside; on the boundary, the domain's angle over
// 60 degrees, rounded) and the flip does not raise the sum of the squared
// differences over the four, so a defect may also move (a 5-7 pair walks, and
// two meet and cancel); boundary nodes count too. Fresh from a flip the
// quadrilateral is far from its best shape, so each flip is judged after the
// four nodes and their free neighbours relax: two sweeps that move each of
// them to the centroid of its neighbours (kept where its triangles stay
// positive). The flip and the moves stay when the triangles around the moved
// nodes then have a larger sum of radius ratios, a smallest angle not below
// the smaller of theirs before and 35 degrees, no more of them below 35
// degrees or below the 30-degree bar than before (the floor alone lets the
// triangles next to a sharp input corner fall toward the corner's angle), and
// edges at the four nodes no farther from their targets than sqrt 2 (or than
// before); otherwise everything is put back (see docs/design.md for what the
// relaxation gains). The nodes around a change are locked for the rest of
// the pass, so every decision reads an unchanged neighbourhood; as after
// flipPass, smoothPass rebuilds the incidence. `touched`: when not empty, only the triangles at a node it marks
// are visited (the nodes the previous pass changed); on return it marks the
// nodes this pass changed. A pass visits each edge at most twice.
std::int64_t Optimizer::relaxedFlipPass(std::vector<char>& touched)
{
  const double floorSine = std::sin(35.0 * M_PI / 180.0);
  // The 30-degree angle bar: a flip next to a sharp input corner, whose own
  // triangle is below the floor, could otherwise trade a triangle above the
  // bar for one below it and keep the count below the floor.
  const double barSine = std::sin(30.0 * M_PI / 180.0);
  // A flip whose new triangles start below 20 degrees is not tried: the
  // relaxation almost never lifts them enough to keep it (docs/design.md,
  // Optimisation, step 3).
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

} // namespace optimizer
} // namespace arm
