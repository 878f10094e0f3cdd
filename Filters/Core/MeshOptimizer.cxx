#include "MeshOptimizer.h"

#include <algorithm>
#include <unordered_set>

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

class Optimizer
{
public:
  Optimizer(std::vector<Vec2>& points, std::vector<std::array<std::int32_t, 3>>& triangles,
    const std::vector<char>& fixedNodes, const std::vector<std::array<std::int32_t, 2>>& fixedEdges,
    const std::vector<Vec2>& slide)
    : P(points)
    , T(triangles)
    , FixedNodes(fixedNodes)
    , Slide(slide)
  {
    std::unordered_set<std::uint64_t> fixedSet;
    for (const auto& e : fixedEdges)
    {
      fixedSet.insert(undirected(e[0], e[1]));
    }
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
          (this->FixedNodes[a] && this->FixedNodes[b] && fixedSet.count(undirected(a, b)) != 0);
      }
    }
  }

  std::int64_t flipPass();
  std::int64_t smoothPass();

private:
  void buildIncidence();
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
  double quality(std::int32_t t) const
  {
    return minAngleSine(this->P[this->T[t][0]], this->P[this->T[t][1]], this->P[this->T[t][2]]);
  }

  std::vector<Vec2>& P;
  std::vector<std::array<std::int32_t, 3>>& T;
  const std::vector<char>& FixedNodes;
  const std::vector<Vec2>& Slide;
  std::vector<std::int32_t> Across;
  std::vector<char> Fixed;
  std::vector<std::int32_t> Start;    // node -> incident triangles (rows)
  std::vector<std::int32_t> Incident;
};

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
      // Flip a-b to c-d: triangles (c, a, d) and (d, b, c) must stay positive.
      if (orient(this->P[c], this->P[a], this->P[d]) <= 0 ||
        orient(this->P[d], this->P[b], this->P[c]) <= 0)
      {
        continue;
      }
      const double before = std::min(this->quality(t), this->quality(u));
      const double after = std::min(minAngleSine(this->P[c], this->P[a], this->P[d]),
        minAngleSine(this->P[d], this->P[b], this->P[c]));
      if (after <= before * (1.0 + 1e-12))
      {
        continue;
      }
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
    const bool slides = this->FixedNodes[v] && static_cast<std::size_t>(v) < this->Slide.size() &&
      (this->Slide[v].x != 0.0 || this->Slide[v].y != 0.0);
    if ((this->FixedNodes[v] && !slides) || this->Start[v] == this->Start[v + 1])
    {
      continue;
    }
    Vec2 sum{ 0.0, 0.0 };
    double worst = 1.0;
    int count = 0;
    for (std::int32_t j = this->Start[v]; j < this->Start[v + 1]; ++j)
    {
      const auto& t = this->T[this->Incident[j]];
      for (auto w : t)
      {
        if (w != v)
        {
          sum = sum + this->P[w];
          ++count;
        }
      }
      worst = std::min(worst, this->quality(this->Incident[j]));
    }
    const Vec2 old = this->P[v];
    Vec2 target = (1.0 / count) * sum;
    if (slides)
    {
      // Along its input edge only: the boundary stays where it was.
      const Vec2 d = this->Slide[v];
      target = old + dot(target - old, d) * d;
    }
    // Try the centroid of the neighbours, then half way to it.
    for (double w : { 1.0, 0.5 })
    {
      const Vec2 candidate = old + w * (target - old);
      bool valid = true;
      double newWorst = 1.0;
      for (std::int32_t j = this->Start[v]; j < this->Start[v + 1] && valid; ++j)
      {
        const auto& t = this->T[this->Incident[j]];
        const int s = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        const Vec2 b = this->P[t[(s + 1) % 3]];
        const Vec2 c = this->P[t[(s + 2) % 3]];
        valid = orient(candidate, b, c) > 0;
        newWorst = std::min(newWorst, minAngleSine(candidate, b, c));
      }
      if (valid && newWorst > worst * (1.0 + 1e-12))
      {
        this->P[v] = candidate;
        ++moves;
        break;
      }
    }
  }
  return moves;
}
} // namespace

OptimizeStats optimizeMesh(std::vector<Vec2>& points,
  std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<char>& fixedNodes,
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges, int passes,
  const std::vector<Vec2>& slide)
{
  Optimizer optimizer(points, triangles, fixedNodes, fixedEdges, slide);
  OptimizeStats stats;
  for (int pass = 0; pass < passes; ++pass)
  {
    const std::int64_t flips = optimizer.flipPass();
    const std::int64_t moves = optimizer.smoothPass();
    stats.Flips += flips;
    stats.Moves += moves;
    if (flips == 0 && moves == 0)
    {
      break;
    }
  }
  return stats;
}

} // namespace arm
