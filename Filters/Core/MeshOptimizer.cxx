#include "MeshOptimizer.h"

#include <algorithm>
#include <unordered_map>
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

// Triangle t's local index of node v, or -1.
inline int slotOf(const std::array<std::int32_t, 3>& t, std::int32_t v)
{
  return t[0] == v ? 0 : (t[1] == v ? 1 : (t[2] == v ? 2 : -1));
}

class Optimizer
{
public:
  Optimizer(std::vector<Vec2>& points, std::vector<std::array<std::int32_t, 3>>& triangles,
    const std::vector<char>& fixedNodes, const std::vector<std::array<std::int32_t, 2>>& fixedEdges)
    : P(points)
    , T(triangles)
    , FixedNodes(fixedNodes)
  {
    for (const auto& e : fixedEdges)
    {
      this->FixedEdges.insert(undirected(e[0], e[1]));
    }
  }

  std::int64_t flipPass();
  std::int64_t smoothPass();

private:
  double angleOf(std::int32_t t) const
  {
    return minAngleDeg(this->P[this->T[t][0]], this->P[this->T[t][1]], this->P[this->T[t][2]]);
  }

  std::vector<Vec2>& P;
  std::vector<std::array<std::int32_t, 3>>& T;
  const std::vector<char>& FixedNodes;
  std::unordered_set<std::uint64_t> FixedEdges;
};

std::int64_t Optimizer::flipPass()
{
  // Edge -> the (up to two) triangles using it.
  std::unordered_map<std::uint64_t, std::array<std::int32_t, 2>> owners;
  owners.reserve(this->T.size() * 2);
  auto attach = [&](std::int32_t t) {
    for (int k = 0; k < 3; ++k)
    {
      auto& o = owners.try_emplace(undirected(this->T[t][k], this->T[t][(k + 1) % 3]),
        std::array<std::int32_t, 2>{ -1, -1 }).first->second;
      (o[0] < 0 ? o[0] : o[1]) = t;
    }
  };
  auto detach = [&](std::int32_t t) {
    for (int k = 0; k < 3; ++k)
    {
      auto& o = owners[undirected(this->T[t][k], this->T[t][(k + 1) % 3])];
      if (o[0] == t)
      {
        o[0] = o[1];
      }
      o[1] = -1;
    }
  };
  for (std::int32_t t = 0; t < static_cast<std::int32_t>(this->T.size()); ++t)
  {
    attach(t);
  }
  std::int64_t flips = 0;
  for (std::int32_t t = 0; t < static_cast<std::int32_t>(this->T.size()); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = this->T[t][k];
      const std::int32_t b = this->T[t][(k + 1) % 3];
      const std::uint64_t key = undirected(a, b);
      if (this->FixedEdges.count(key) != 0)
      {
        continue;
      }
      const auto& o = owners[key];
      if (o[1] < 0)
      {
        continue;
      }
      const std::int32_t u = o[0] == t ? o[1] : o[0];
      const std::int32_t c = this->T[t][(k + 2) % 3];
      // In u the edge runs b -> a; its third node d lies across the edge.
      const int sb = slotOf(this->T[u], b);
      const std::int32_t d = this->T[u][(sb + 2) % 3];
      if (this->T[u][(sb + 1) % 3] != a || c == d)
      {
        continue;
      }
      // Flip a-b to c-d: triangles (c, a, d) and (d, b, c) must stay positive.
      if (orient(this->P[c], this->P[a], this->P[d]) <= 0 ||
        orient(this->P[d], this->P[b], this->P[c]) <= 0)
      {
        continue;
      }
      const double before = std::min(this->angleOf(t), this->angleOf(u));
      const double after = std::min(minAngleDeg(this->P[c], this->P[a], this->P[d]),
        minAngleDeg(this->P[d], this->P[b], this->P[c]));
      if (after <= before + 1e-9)
      {
        continue;
      }
      detach(t);
      detach(u);
      this->T[t] = { c, a, d };
      this->T[u] = { d, b, c };
      attach(t);
      attach(u);
      ++flips;
      break; // triangle t changed: go on with the next one
    }
  }
  return flips;
}

std::int64_t Optimizer::smoothPass()
{
  // Node -> incident triangles, in compressed rows.
  const auto n = static_cast<std::int32_t>(this->P.size());
  std::vector<std::int32_t> start(n + 1, 0);
  for (const auto& t : this->T)
  {
    for (auto v : t)
    {
      ++start[v + 1];
    }
  }
  for (std::int32_t v = 0; v < n; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::int32_t> incident(start[n]);
  for (std::int32_t t = 0; t < static_cast<std::int32_t>(this->T.size()); ++t)
  {
    for (auto v : this->T[t])
    {
      incident[fill[v]++] = t;
    }
  }
  std::int64_t moves = 0;
  for (std::int32_t v = 0; v < n; ++v)
  {
    if (this->FixedNodes[v] || start[v] == start[v + 1])
    {
      continue;
    }
    Vec2 sum{ 0.0, 0.0 };
    double worst = 180.0;
    int count = 0;
    for (std::int32_t j = start[v]; j < start[v + 1]; ++j)
    {
      const auto& t = this->T[incident[j]];
      const int s = slotOf(t, v);
      sum = sum + this->P[t[(s + 1) % 3]] + this->P[t[(s + 2) % 3]];
      count += 2;
      worst = std::min(worst, this->angleOf(incident[j]));
    }
    const Vec2 old = this->P[v];
    const Vec2 target = (1.0 / count) * sum;
    // Try the centroid, then half way to it.
    for (double w : { 1.0, 0.5 })
    {
      const Vec2 candidate = old + w * (target - old);
      bool valid = true;
      double newWorst = 180.0;
      for (std::int32_t j = start[v]; j < start[v + 1] && valid; ++j)
      {
        const auto& t = this->T[incident[j]];
        const int s = slotOf(t, v);
        const Vec2 b = this->P[t[(s + 1) % 3]];
        const Vec2 c = this->P[t[(s + 2) % 3]];
        valid = orient(candidate, b, c) > 0;
        newWorst = std::min(newWorst, minAngleDeg(candidate, b, c));
      }
      if (valid && newWorst > worst + 1e-9)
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
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges, int passes)
{
  Optimizer optimizer(points, triangles, fixedNodes, fixedEdges);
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
