// splitCornerTriangles (see MeshOptimizer.h): right-angled boundary corners
// filled with one triangle get two.
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace arm
{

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
    fixed.insert(optimizer::undirected(e[0], e[1]));
  }
  std::unordered_set<std::uint64_t> kept;
  for (const auto& e : keptEdges)
  {
    kept.insert(optimizer::undirected(e[0], e[1]));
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
    if (dot(u, w) > minCos * norm(u) * norm(w) || fixed.count(optimizer::undirected(a, b)) ||
      kept.count(optimizer::undirected(a, c)) || kept.count(optimizer::undirected(b, c)))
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
