// The optimizer's collapses of interior edges far below their target size.
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace optimizer
{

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
  // edges may reach 1.3 (the bar is sqrt 2). 0.75 keeps the most edges in
  // range on the graded Data shapes.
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

} // namespace optimizer
} // namespace arm
