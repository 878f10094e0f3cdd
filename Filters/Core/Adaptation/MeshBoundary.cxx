#include "Adaptation/MeshBoundary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace arm
{
namespace
{
std::string at(Vec2 p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}
} // namespace

MeshBoundary meshBoundary(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<std::int32_t>& markers,
  double featureAngleDeg, std::string& error)
{
  MeshBoundary b;
  error.clear();
  // Directed edges with their triangle on the left (triangles counter-clockwise).
  std::vector<std::array<std::int32_t, 2>> directed;
  directed.reserve(triangles.size() * 3);
  for (const auto& t : triangles)
  {
    const bool ccw = orient(points[t[0]], points[t[1]], points[t[2]]) > 0;
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = t[k], c = t[(k + 1) % 3];
      directed.push_back(ccw ? std::array<std::int32_t, 2>{ a, c } : std::array<std::int32_t, 2>{ c, a });
    }
  }
  // The directed edges leaving each vertex (a few each): a repeated one is an
  // overlap; one whose reverse leaves its end nowhere is on the boundary.
  std::vector<std::int32_t> offsets(points.size() + 1, 0);
  for (const auto& e : directed)
  {
    ++offsets[e[0] + 1];
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    offsets[i + 1] += offsets[i];
  }
  std::vector<std::int32_t> ends(directed.size());
  {
    std::vector<std::int32_t> fill(offsets.begin(), offsets.end() - 1);
    for (const auto& e : directed)
    {
      ends[fill[e[0]]++] = e[1];
    }
  }
  auto leaves = [&](std::int32_t from, std::int32_t to) {
    return std::find(ends.begin() + offsets[from], ends.begin() + offsets[from + 1], to) !=
      ends.begin() + offsets[from + 1];
  };
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    for (std::int32_t o = offsets[v]; o < offsets[v + 1]; ++o)
    {
      if (std::find(ends.begin() + o + 1, ends.begin() + offsets[v + 1], ends[o]) !=
        ends.begin() + offsets[v + 1])
      {
        error = "the edge " + at(points[v]) + " - " + at(points[ends[o]]) +
          " has more than two triangles, or triangles that overlap";
        return b;
      }
    }
  }
  std::vector<std::int32_t> next(points.size(), -1);
  std::size_t boundaryEdges = 0;
  for (const auto& e : directed)
  {
    if (!leaves(e[1], e[0]))
    {
      if (next[e[0]] >= 0)
      {
        error = "the mesh's boundary meets itself at " + at(points[e[0]]) +
          "; the new mesh needs boundaries that do not touch";
        return b;
      }
      next[e[0]] = e[1];
      ++boundaryEdges;
    }
  }
  std::vector<char> used(points.size(), 0);
  const double featureCos = std::cos(featureAngleDeg * M_PI / 180.0);
  for (std::size_t start = 0; start < points.size(); ++start)
  {
    if (next[start] < 0 || used[start])
    {
      continue;
    }
    std::vector<std::int32_t> loop;
    std::int32_t v = static_cast<std::int32_t>(start);
    // Each vertex is visited once, so the walk ends within boundaryEdges steps.
    for (std::size_t guard = 0; guard <= boundaryEdges && !used[v]; ++guard)
    {
      used[v] = 1;
      loop.push_back(v);
      v = next[v];
      if (v < 0)
      {
        error = "the mesh's boundary does not close at " + at(points[loop.back()]);
        return b;
      }
    }
    if (v != static_cast<std::int32_t>(start))
    {
      error = "the mesh's boundary meets itself at " + at(points[v]);
      return b;
    }
    std::vector<char> corners(loop.size(), 0);
    const std::size_t m = loop.size();
    for (std::size_t i = 0; i < m; ++i)
    {
      const Vec2 p = points[loop[(i + m - 1) % m]], q = points[loop[i]], r = points[loop[(i + 1) % m]];
      const Vec2 d1 = q - p, d2 = r - q;
      const double c = dot(d1, d2) / (norm(d1) * norm(d2));
      if (c < featureCos)
      {
        corners[i] = 1;
      }
      if (!markers.empty() &&
        (markers[loop[i]] != markers[loop[(i + 1) % m]] || markers[loop[i]] != markers[loop[(i + m - 1) % m]]))
      {
        corners[i] = 1;
      }
    }
    if (std::find(corners.begin(), corners.end(), 1) == corners.end())
    {
      corners[0] = 1;
    }
    b.Loops.push_back(std::move(loop));
    b.Corners.push_back(std::move(corners));
  }
  return b;
}

namespace
{
// Integral of ds / h along an edge of length L with h going linearly from h0
// to h1, up to parameter t.
double inverseSizeIntegral(double L, double h0, double h1, double t)
{
  const double dh = h1 - h0;
  if (std::fabs(dh) <= 1e-9 * h0)
  {
    return L * t / h0;
  }
  return L / dh * std::log1p(dh * t / h0);
}

// The parameter where that integral reaches F (0 <= F <= the whole edge's).
double parameterAt(double L, double h0, double h1, double F)
{
  const double dh = h1 - h0;
  if (std::fabs(dh) <= 1e-9 * h0)
  {
    return std::clamp(F * h0 / L, 0.0, 1.0);
  }
  return std::clamp(h0 * std::expm1(F * dh / L) / dh, 0.0, 1.0);
}
} // namespace

SplitBoundary splitOldBoundary(const std::vector<Vec2>& points, const MeshBoundary& boundary,
  const std::vector<double>& sizes, const std::vector<std::int32_t>& markers)
{
  SplitBoundary s;
  auto add = [&](std::int32_t from, std::int32_t to, double t, std::int32_t marker) {
    const Vec2 p = t == 0.0 ? points[from] : points[from] + t * (points[to] - points[from]);
    s.Points.push_back(p);
    s.Sizes.push_back(sizes[from] + t * (sizes[to] - sizes[from]));
    s.From.push_back(from);
    s.To.push_back(to);
    s.T.push_back(t);
    s.Markers.push_back(marker);
    return static_cast<std::int32_t>(s.Points.size() - 1);
  };
  for (std::size_t l = 0; l < boundary.Loops.size(); ++l)
  {
    const auto& loop = boundary.Loops[l];
    const auto& corner = boundary.Corners[l];
    const std::size_t m = loop.size();
    const std::size_t first = static_cast<std::size_t>(
      std::find(corner.begin(), corner.end(), 1) - corner.begin());
    std::size_t cornerCount = static_cast<std::size_t>(std::count(corner.begin(), corner.end(), 1));
    std::vector<std::int32_t> out;
    // Stretches from corner to corner, starting at the first corner.
    std::size_t i = first;
    do
    {
      const std::int32_t c = loop[i];
      out.push_back(add(c, c, 0.0, markers.empty() ? -1 : markers[c]));
      // The stretch: old vertices i, i+1, ..., j (the next corner).
      std::vector<std::size_t> stretch{ i };
      std::size_t j = (i + 1) % m;
      while (!corner[j])
      {
        stretch.push_back(j);
        j = (j + 1) % m;
      }
      stretch.push_back(j);
      std::vector<double> integral(stretch.size(), 0.0); // cumulative, at each old vertex
      for (std::size_t k = 0; k + 1 < stretch.size(); ++k)
      {
        const std::int32_t a = loop[stretch[k]], b = loop[stretch[k + 1]];
        integral[k + 1] = integral[k] + inverseSizeIntegral(dist(points[a], points[b]), sizes[a], sizes[b], 1.0);
      }
      const double total = integral.back();
      const std::size_t least = cornerCount == 1 ? 3 : 1; // a loop of one stretch needs a triangle
      const std::size_t edges = std::max<std::size_t>(least, static_cast<std::size_t>(std::lround(total)));
      std::int32_t marker = -1;
      if (!markers.empty())
      {
        marker = stretch.size() > 2 ? markers[loop[stretch[1]]] : markers[loop[stretch[0]]];
      }
      std::size_t k = 0;
      for (std::size_t e = 1; e < edges; ++e)
      {
        const double F = total * static_cast<double>(e) / static_cast<double>(edges);
        while (k + 2 < stretch.size() && integral[k + 1] < F)
        {
          ++k;
        }
        const std::int32_t a = loop[stretch[k]], b = loop[stretch[k + 1]];
        const double t = parameterAt(dist(points[a], points[b]), sizes[a], sizes[b], F - integral[k]);
        if (t >= 1.0)
        {
          out.push_back(add(b, b, 0.0, marker)); // on the old vertex itself
        }
        else
        {
          out.push_back(add(a, b, t, marker));
        }
      }
      i = j;
    } while (i != first);
    s.Loops.push_back(std::move(out));
  }
  return s;
}

} // namespace arm
