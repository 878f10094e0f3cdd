// Mends of the angle bar after the post-pass. The post-pass moves, flips and
// collapses but never adds a point, so where the front joined two walls
// about 1.6 sizes apart directly, or closed a small loop with one point
// (a fan of thirteen or more triangles), no move can reach the bar. Here the
// longest inner edge of each triangle below the bar, when longer than the
// size at its mid-point, is split there, and one more round of the post-pass
// (without collapses, which would undo the splits) settles the new points.
// A round that raises the worst shortfall, or does not lower their sum, is
// undone, and at most MendRounds are made, only while few triangles miss (a
// local defect, not a gap the mesh cannot resolve).
#include "Meshing/MesherStages.h"
#include "Meshing/Optimizer/OptimizerPasses.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>
#include <unordered_set>

namespace arm
{
namespace mesher
{
namespace
{
constexpr int MendRounds = 3;
constexpr std::size_t MendMostMisses = 64;

struct Misses
{
  std::size_t Count = 0;
  double Worst = 0.0; // largest bar - angle, degrees
  double Sum = 0.0;   // of bar - angle over the triangles below the bar
};

// cos 30 degrees less a margin: a triangle whose smallest angle has a
// smaller cosine meets every bar, and most triangles are told so without an
// arctangent.
const double ClearlyMet = std::cos(30.5 * M_PI / 180.0);

Misses missesOf(const std::vector<double>& corner, const MeshResult& mesh)
{
  Misses m;
  for (const auto& t : mesh.Triangles)
  {
    const Vec2 a = mesh.Points[t[0]], b = mesh.Points[t[1]], c = mesh.Points[t[2]];
    // The smallest angle, opposite the shortest side s with the others p
    // and q: cos = (p^2 + q^2 - s^2) / (2 p q), compared squared (it is
    // positive).
    const double l0 = dist2(b, c), l1 = dist2(c, a), l2 = dist2(a, b);
    const double s2 = std::min({ l0, l1, l2 });
    const double pq = l0 * l1 * l2 / s2; // p^2 q^2
    const double num = l0 + l1 + l2 - 2.0 * s2;
    if (s2 > 0.0 && num * num < 4.0 * ClearlyMet * ClearlyMet * pq)
    {
      continue;
    }
    const double shortfall = triangleBar(corner, t) - minAngleDeg(a, b, c);
    if (shortfall > 1e-9)
    {
      ++m.Count;
      m.Worst = std::max(m.Worst, shortfall);
      m.Sum += shortfall;
    }
  }
  return m;
}

} // namespace

bool mendBarMisses(const std::vector<double>& corner, const SizeField& field,
  std::size_t boundaryNodes, const std::vector<std::array<std::int32_t, 2>>& boundaryFaces,
  const std::vector<std::pair<std::int32_t, Vec2>>& fans, const std::vector<Vec2>& slide,
  const std::function<bool(double)>& progress, MeshResult& result)
{
  Misses before = missesOf(corner, result);
  if (before.Count == 0 || before.Count > MendMostMisses)
  {
    return true;
  }
  // The nodes and edges the post-pass keeps: the boundary's, and the sharp
  // corners' fans, whose points the post-pass neither moves nor removes, so
  // they are found where they were (its collapses renumbered them).
  std::vector<char> fixedNodes(result.Points.size(), 0);
  std::fill(fixedNodes.begin(), fixedNodes.begin() + static_cast<std::ptrdiff_t>(boundaryNodes), 1);
  std::vector<std::array<std::int32_t, 2>> fixedEdges = boundaryFaces;
  if (!fans.empty())
  {
    std::unordered_multimap<std::size_t, std::int32_t> at;
    auto key = [](Vec2 p) { return std::hash<double>()(p.x) * 31u + std::hash<double>()(p.y); };
    for (std::size_t i = boundaryNodes; i < result.Points.size(); ++i)
    {
      at.emplace(key(result.Points[i]), static_cast<std::int32_t>(i));
    }
    for (const auto& [cornerNode, p] : fans)
    {
      std::int32_t node = -1;
      const auto range = at.equal_range(key(p));
      for (auto it = range.first; it != range.second; ++it)
      {
        const Vec2 q = result.Points[it->second];
        node = q.x == p.x && q.y == p.y ? it->second : node;
      }
      if (node < 0)
      {
        return true; // not found as it was: the mesh stays as the post-pass made it
      }
      fixedNodes[node] = 1;
      fixedEdges.push_back({ cornerNode, node });
    }
  }
  using optimizer::undirected;
  std::unordered_set<std::uint64_t> fixed;
  for (const auto& e : fixedEdges)
  {
    fixed.insert(undirected(e[0], e[1]));
  }
  for (int round = 0; round < MendRounds && before.Count > 0; ++round)
  {
    // The two triangles on each edge (the second -1 on the boundary).
    std::unordered_map<std::uint64_t, std::array<std::int32_t, 2>> sides;
    sides.reserve(3 * result.Triangles.size());
    for (std::size_t t = 0; t < result.Triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        auto found = sides.emplace(
          undirected(result.Triangles[t][k], result.Triangles[t][(k + 1) % 3]),
          std::array<std::int32_t, 2>{ static_cast<std::int32_t>(t), -1 });
        if (!found.second)
        {
          found.first->second[1] = static_cast<std::int32_t>(t);
        }
      }
    }
    MeshResult saved = result;
    const std::size_t fixedCount = fixedNodes.size();
    std::vector<char> touched(result.Triangles.size(), 0);
    bool split = false;
    const std::size_t nt = result.Triangles.size();
    for (std::size_t t = 0; t < nt; ++t)
    {
      const auto tri = result.Triangles[t];
      const Vec2 p[3] = { result.Points[tri[0]], result.Points[tri[1]], result.Points[tri[2]] };
      if (touched[t] || triangleBar(corner, tri) - minAngleDeg(p[0], p[1], p[2]) <= 1e-9)
      {
        continue;
      }
      int longest = -1;
      double length = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const std::int32_t a = tri[k], b = tri[(k + 1) % 3];
        const auto& s = sides.at(undirected(a, b));
        const double len = dist(p[k], p[(k + 1) % 3]);
        if (s[1] >= 0 && !fixed.count(undirected(a, b)) && len > length &&
          len > field(0.5 * (p[k] + p[(k + 1) % 3])))
        {
          longest = k;
          length = len;
        }
      }
      if (longest < 0)
      {
        continue;
      }
      const std::int32_t a = tri[longest], b = tri[(longest + 1) % 3];
      const auto& s = sides.at(undirected(a, b));
      const std::int32_t u = s[0] == static_cast<std::int32_t>(t) ? s[1] : s[0];
      if (touched[u])
      {
        continue;
      }
      // t = (a, b, c) and u holds b -> a with its apex d, both
      // counter-clockwise; the mid-point m of a-b splits each in two.
      const std::int32_t c = tri[(longest + 2) % 3];
      const auto& tu = result.Triangles[u];
      std::int32_t d = -1;
      for (std::int32_t w : tu)
      {
        d = w != a && w != b ? w : d;
      }
      const auto m = static_cast<std::int32_t>(result.Points.size());
      const Vec2 mid = 0.5 * (result.Points[a] + result.Points[b]);
      result.Points.push_back(mid);
      result.Sizes.push_back(field(mid));
      fixedNodes.push_back(0);
      result.Triangles[t] = { a, m, c };
      result.Triangles.push_back({ m, b, c });
      result.Triangles[u] = { b, m, d };
      result.Triangles.push_back({ m, a, d });
      touched[t] = touched[u] = 1;
      split = true;
    }
    if (!split)
    {
      return true;
    }
    // No collapses (an empty size function): they would undo the splits, and
    // they renumber the nodes that fixedNodes and fixedEdges name.
    if (optimizeMesh(result.Points, result.Triangles, result.Sizes, {}, fixedNodes, fixedEdges, 1, slide,
          progress)
          .Aborted)
    {
      return false;
    }
    const Misses after = missesOf(corner, result);
    if (!(after.Worst <= before.Worst + 1e-9 && after.Sum < before.Sum - 1e-9))
    {
      result = std::move(saved);
      fixedNodes.resize(fixedCount);
      return true;
    }
    before = after;
  }
  return true;
}

} // namespace mesher
} // namespace arm
