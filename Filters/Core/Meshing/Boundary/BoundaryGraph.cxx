#include "Meshing/Boundary/BoundaryGraph.h"

#include <algorithm>

namespace arm
{

BoundaryChains assembleChains(
  std::int64_t pointCount, const std::vector<std::array<std::int32_t, 2>>& edges)
{
  std::vector<std::array<std::int32_t, 2>> unique;
  unique.reserve(edges.size());
  for (auto e : edges)
  {
    if (e[0] != e[1])
    {
      unique.push_back({ std::min(e[0], e[1]), std::max(e[0], e[1]) });
    }
  }
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());

  // Adjacency in compressed rows.
  std::vector<std::int32_t> start(static_cast<std::size_t>(pointCount) + 1, 0);
  for (auto e : unique)
  {
    ++start[e[0] + 1];
    ++start[e[1] + 1];
  }
  for (std::size_t i = 1; i < start.size(); ++i)
  {
    start[i] += start[i - 1];
  }
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  std::vector<std::int32_t> adjEdge(2 * unique.size());
  for (std::size_t k = 0; k < unique.size(); ++k)
  {
    adjEdge[fill[unique[k][0]]++] = static_cast<std::int32_t>(k);
    adjEdge[fill[unique[k][1]]++] = static_cast<std::int32_t>(k);
  }
  auto degree = [&](std::int32_t v) { return start[v + 1] - start[v]; };
  std::vector<char> usedEdge(unique.size(), 0);

  // Walks from vertex v along edge k until a vertex of degree != 2 or a used edge.
  auto walk = [&](std::int32_t v, std::int32_t k) {
    std::vector<std::int32_t> chain{ v };
    while (!usedEdge[k])
    {
      usedEdge[k] = 1;
      const std::int32_t w = unique[k][0] == v ? unique[k][1] : unique[k][0];
      chain.push_back(w);
      v = w;
      if (degree(v) != 2)
      {
        break;
      }
      const std::int32_t e0 = adjEdge[start[v]];
      k = (e0 == k) ? adjEdge[start[v] + 1] : e0;
    }
    return chain;
  };

  BoundaryChains out;
  for (std::int32_t v = 0; v < pointCount; ++v)
  {
    if (degree(v) == 2 || degree(v) == 0)
    {
      continue;
    }
    for (std::int32_t j = start[v]; j < start[v + 1]; ++j)
    {
      if (!usedEdge[adjEdge[j]])
      {
        auto chain = walk(v, adjEdge[j]);
        if (chain.size() > 2 && chain.front() == chain.back())
        {
          chain.pop_back(); // a cycle through a branch vertex is still a loop
          out.Loops.push_back(std::move(chain));
        }
        else
        {
          out.Chains.push_back(std::move(chain));
        }
      }
    }
  }
  // What is left are cycles of degree-2 vertices.
  for (std::size_t k = 0; k < unique.size(); ++k)
  {
    if (!usedEdge[k])
    {
      auto chain = walk(unique[k][0], static_cast<std::int32_t>(k));
      chain.pop_back();
      out.Loops.push_back(std::move(chain));
    }
  }
  return out;
}

} // namespace arm
