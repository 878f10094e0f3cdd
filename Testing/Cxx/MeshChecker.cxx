#include "MeshChecker.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <cfloat>
#include <set>
#include <sstream>

namespace armtest
{
namespace
{
std::string at(arm::Vec2 p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

bool lessXY(arm::Vec2 a, arm::Vec2 b)
{
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// Whether edge [p,q] lies on segment [a,b]: both end points within 1e-12 of its
// length from it, plus the rounding of coordinates as large as a's and b's.
// Points that split a segment are rounded to doubles, so they cannot lie on it
// exactly; the input vertices themselves are checked exactly.
bool edgeOnSegment(arm::Vec2 p, arm::Vec2 q, arm::Vec2 a, arm::Vec2 b)
{
  const double magnitude = std::max({ std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y) });
  const double tol = 1e-12 * arm::dist(a, b) + 4.0 * DBL_EPSILON * magnitude;
  return arm::distToSegment(p, a, b) <= tol && arm::distToSegment(q, a, b) <= tol;
}
} // namespace

double polygonArea(const std::vector<arm::Vec2>& loop)
{
  // About the first vertex, so coordinates far from the origin keep their digits.
  double s = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    s += arm::cross(loop[i] - loop[0], loop[(i + 1) % loop.size()] - loop[0]);
  }
  return std::fabs(0.5 * s);
}

std::string checkMesh(const CheckInput& in)
{
  std::ostringstream err;
  const auto& P = in.Points;
  if (in.Triangles.empty())
  {
    return "the mesh has no triangles";
  }
  // 1. Counter-clockwise, positive area (exact orientation).
  long double area = 0.0L;
  for (std::size_t t = 0; t < in.Triangles.size(); ++t)
  {
    const auto& tri = in.Triangles[t];
    for (auto v : tri)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= P.size())
      {
        err << "triangle " << t << " refers to a missing point " << v;
        return err.str();
      }
    }
    if (arm::orient(P[tri[0]], P[tri[1]], P[tri[2]]) <= 0)
    {
      err << "triangle " << t << " at " << at(P[tri[0]]) << " is not counter-clockwise";
      return err.str();
    }
    area += 0.5L *
      ((static_cast<long double>(P[tri[1]].x) - P[tri[0]].x) * (static_cast<long double>(P[tri[2]].y) - P[tri[0]].y) -
        (static_cast<long double>(P[tri[1]].y) - P[tri[0]].y) * (static_cast<long double>(P[tri[2]].x) - P[tri[0]].x));
  }
  // 2. Total area.
  if (std::fabs(static_cast<double>(area) - in.DomainArea) > 1e-12 * in.DomainArea)
  {
    err.precision(17);
    err << "the triangles' area " << static_cast<double>(area) << " differs from the domain's "
        << in.DomainArea;
    return err.str();
  }
  // 3. Edge use: directed edges unique; an edge used once lies on the boundary.
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (const auto& tri : in.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto key = std::make_pair(tri[k], tri[(k + 1) % 3]);
      if (++directed[key] > 1)
      {
        err << "the directed edge " << at(P[key.first]) << " - " << at(P[key.second])
            << " is used by two triangles (overlap)";
        return err.str();
      }
    }
  }
  std::vector<double> covered(in.BoundaryEdges.size(), 0.0);
  std::vector<double> coveredConstraint(in.ConstraintEdges.size(), 0.0);
  for (const auto& entry : directed)
  {
    const auto [a, b] = entry.first;
    const bool paired = directed.count({ b, a }) != 0;
    const arm::Vec2 p = P[a];
    const arm::Vec2 q = P[b];
    if (!paired)
    {
      bool found = false;
      for (std::size_t s = 0; s < in.BoundaryEdges.size() && !found; ++s)
      {
        if (edgeOnSegment(p, q, in.BoundaryEdges[s][0], in.BoundaryEdges[s][1]))
        {
          covered[s] += arm::dist(p, q);
          found = true;
        }
      }
      if (!found)
      {
        err << "the edge " << at(p) << " - " << at(q)
            << " belongs to one triangle but lies on no boundary edge (a gap)";
        return err.str();
      }
    }
    else if (a < b)
    {
      for (std::size_t s = 0; s < in.ConstraintEdges.size(); ++s)
      {
        if (edgeOnSegment(p, q, in.ConstraintEdges[s][0], in.ConstraintEdges[s][1]))
        {
          coveredConstraint[s] += arm::dist(p, q);
          break;
        }
      }
    }
  }
  for (std::size_t s = 0; s < in.BoundaryEdges.size(); ++s)
  {
    const double len = arm::dist(in.BoundaryEdges[s][0], in.BoundaryEdges[s][1]);
    if (std::fabs(covered[s] - len) > 1e-9 * len)
    {
      err << "the boundary edge " << at(in.BoundaryEdges[s][0]) << " - "
          << at(in.BoundaryEdges[s][1]) << " is not covered by mesh edges";
      return err.str();
    }
  }
  for (std::size_t s = 0; s < in.ConstraintEdges.size(); ++s)
  {
    const double len = arm::dist(in.ConstraintEdges[s][0], in.ConstraintEdges[s][1]);
    if (std::fabs(coveredConstraint[s] - len) > 1e-9 * len)
    {
      err << "the constraint edge " << at(in.ConstraintEdges[s][0]) << " - "
          << at(in.ConstraintEdges[s][1]) << " is not covered by interior mesh edges";
      return err.str();
    }
  }
  // 4. No duplicate points; 5. every input vertex present.
  std::vector<arm::Vec2> sorted = P;
  std::sort(sorted.begin(), sorted.end(), lessXY);
  for (std::size_t i = 1; i < sorted.size(); ++i)
  {
    if (sorted[i].x == sorted[i - 1].x && sorted[i].y == sorted[i - 1].y)
    {
      err << "the point " << at(sorted[i]) << " appears twice";
      return err.str();
    }
  }
  for (const arm::Vec2& v : in.InputVertices)
  {
    if (!std::binary_search(sorted.begin(), sorted.end(), v, lessXY))
    {
      err << "the input vertex " << at(v) << " is missing from the mesh";
      return err.str();
    }
  }
  return {};
}

QualityStats qualityOf(
  const std::vector<arm::Vec2>& points, const std::vector<std::array<std::int64_t, 3>>& triangles)
{
  QualityStats s;
  s.Triangles = triangles.size();
  double sum = 0.0;
  for (const auto& t : triangles)
  {
    sum += arm::radiusRatio(points[t[0]], points[t[1]], points[t[2]]);
    s.MinAngle = std::min(s.MinAngle, arm::minAngleDeg(points[t[0]], points[t[1]], points[t[2]]));
  }
  s.MeanQuality = triangles.empty() ? 0.0 : sum / triangles.size();
  return s;
}

EdgeSizeStats edgeSizeStats(const std::vector<arm::Vec2>& points, const std::vector<double>& sizes,
  const std::vector<std::array<std::int64_t, 3>>& triangles)
{
  std::set<std::pair<std::int64_t, std::int64_t>> edges;
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.insert({ std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]) });
    }
  }
  EdgeSizeStats stats;
  if (edges.empty())
  {
    return stats;
  }
  std::size_t inBand = 0;
  double deviation = 0.0;
  for (const auto& e : edges)
  {
    const double target = 0.5 * (sizes[e.first] + sizes[e.second]);
    const double ratio = arm::dist(points[e.first], points[e.second]) / target;
    // The relative 1e-12 absorbs the rounding of a ratio of exactly sqrt 2 (the
    // hypotenuse of a right-angled corner's triangle with legs of the size).
    inBand += ratio * (1.0 + 1e-12) >= std::sqrt(0.5) && ratio <= std::sqrt(2.0) * (1.0 + 1e-12);
    deviation += std::fabs(std::log(ratio));
  }
  stats.FractionInBand = static_cast<double>(inBand) / edges.size();
  stats.MeanLogDeviation = deviation / static_cast<double>(edges.size());
  return stats;
}

} // namespace armtest
