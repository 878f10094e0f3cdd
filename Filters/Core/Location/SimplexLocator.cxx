#include "Location/SimplexLocator.h"

#include "Common/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arm
{

void TriangleLocator::clear()
{
  release(this->XY);
  release(this->Corners);
  release(this->Orientation);
  release(this->Neighbors);
  this->Tree.clear();
}

std::size_t TriangleLocator::memoryBytes() const
{
  return this->XY.capacity() * sizeof(double) + this->Corners.capacity() * sizeof(std::int32_t) +
    this->Orientation.capacity() + this->Neighbors.capacity() * sizeof(std::int32_t) +
    this->Tree.memoryBytes();
}

void TriangleLocator::build(std::vector<double> xy, std::vector<std::int32_t> corners, double pad)
{
  this->clear();
  this->XY.assign(xy.begin(), xy.end());
  this->Corners.assign(corners.begin(), corners.end());
  const auto n = static_cast<std::int32_t>(this->Corners.size() / 3);
  LargeArray<double> boxes(4 * static_cast<std::size_t>(n));
  this->Orientation.resize(n);
  for (std::int32_t c = 0; c < n; ++c)
  {
    const Vec2 a = this->corner(c, 0);
    const Vec2 b = this->corner(c, 1);
    const Vec2 d = this->corner(c, 2);
    double* box = &boxes[4 * static_cast<std::size_t>(c)];
    box[0] = std::min({ a.x, b.x, d.x });
    box[1] = std::max({ a.x, b.x, d.x });
    box[2] = std::min({ a.y, b.y, d.y });
    box[3] = std::max({ a.y, b.y, d.y });
    this->Orientation[c] = static_cast<signed char>(orient(a, b, d));
  }
  this->Tree.build(boxes.data(), n, pad);
}

void TriangleLocator::buildNeighbors()
{
  if (!this->Neighbors.empty())
  {
    return;
  }
  const auto nCells = static_cast<std::int32_t>(this->Corners.size() / 3);
  const auto nPoints = static_cast<std::int32_t>(this->XY.size() / 2);
  // Node -> incident triangles, then for each edge the other triangle on it.
  LargeArray<std::int32_t> start(static_cast<std::size_t>(nPoints) + 1, 0);
  for (std::int32_t id : this->Corners)
  {
    ++start[id + 1];
  }
  for (std::int32_t v = 0; v < nPoints; ++v)
  {
    start[v + 1] += start[v];
  }
  LargeArray<std::int32_t> fill(start.begin(), start.end() - 1);
  LargeArray<std::int32_t> incident(this->Corners.size());
  for (std::int32_t c = 0; c < nCells; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      incident[fill[this->Corners[3 * c + k]]++] = c;
    }
  }
  this->Neighbors.assign(this->Corners.size(), -1);
  for (std::int32_t c = 0; c < nCells; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = this->Corners[3 * c + k];
      const std::int32_t b = this->Corners[3 * c + (k + 1) % 3];
      for (std::int32_t j = start[a]; j < start[a + 1]; ++j)
      {
        const std::int32_t u = incident[j];
        const std::int32_t* t = this->corners(u);
        if (u != c && (t[0] == b || t[1] == b || t[2] == b))
        {
          this->Neighbors[3 * c + k] = u;
          break;
        }
      }
    }
  }
}

// Whether a walk from c can reach p in a few steps: p within four times c's
// longest edge of its first corner. A far hint (queries in no coherent order)
// then costs three distances instead of a failed walk.
bool TriangleLocator::near(std::int32_t c, Vec2 p) const
{
  const Vec2 a = this->corner(c, 0);
  const double longest = std::max({ dist2(a, this->corner(c, 1)),
    dist2(this->corner(c, 1), this->corner(c, 2)), dist2(this->corner(c, 2), a) });
  return dist2(a, p) <= 16.0 * longest;
}

bool TriangleLocator::holds(std::int32_t c, Vec2 p, bool strict) const
{
  const int s = this->Orientation[c];
  if (s == 0)
  {
    return false;
  }
  const int least = strict ? 1 : 0;
  return orient(this->corner(c, 0), this->corner(c, 1), p) * s >= least &&
    orient(this->corner(c, 1), this->corner(c, 2), p) * s >= least &&
    orient(this->corner(c, 2), this->corner(c, 0), p) * s >= least;
}

std::int32_t TriangleLocator::locate(
  const double x[2], double tol, std::int32_t hint, double weights[3]) const
{
  const Vec2 p{ x[0], x[1] };
  std::int32_t found = -1;
  if (hint >= 0 && hint < this->size() && this->near(hint, p))
  {
    std::int32_t c = hint;
    const int steps = this->Neighbors.empty() ? 1 : 12;
    for (int step = 0; step < steps && c >= 0; ++step)
    {
      if (this->holds(c, p, true))
      {
        found = c;
        break;
      }
      if (this->Neighbors.empty() || this->Orientation[c] == 0)
      {
        break;
      }
      // Across the first edge that p lies beyond.
      int beyond = -1;
      for (int k = 0; k < 3 && beyond < 0; ++k)
      {
        if (orient(this->corner(c, k), this->corner(c, (k + 1) % 3), p) * this->Orientation[c] < 0)
        {
          beyond = k;
        }
      }
      c = beyond < 0 ? -1 : this->Neighbors[3 * static_cast<std::size_t>(c) + beyond];
    }
  }
  std::int32_t nearest = -1;
  if (found < 0)
  {
    double nearestDist = std::numeric_limits<double>::infinity();
    const double lo[2] = { x[0] - tol, x[1] - tol };
    const double hi[2] = { x[0] + tol, x[1] + tol };
    this->Tree.queryBox(lo, hi, [&](std::int32_t c) {
      if (this->holds(c, p, false))
      {
        found = c;
        return true; // the first holder in the tree's order: stop
      }
      if (tol > 0.0 && this->Orientation[c] != 0)
      {
        const Vec2 a = this->corner(c, 0);
        const Vec2 b = this->corner(c, 1);
        const Vec2 d = this->corner(c, 2);
        const double e = std::min({ distToSegment(p, a, b), distToSegment(p, b, d), distToSegment(p, d, a) });
        if (e <= tol && e < nearestDist)
        {
          nearestDist = e;
          nearest = c;
        }
      }
      return false;
    });
  }
  const std::int32_t c = found >= 0 ? found : nearest;
  if (c >= 0)
  {
    const Vec2 a = this->corner(c, 0);
    const Vec2 b = this->corner(c, 1);
    const Vec2 d = this->corner(c, 2);
    const double area = cross(b - a, d - a);
    const double r = cross(p - a, d - a) / area;
    const double t = cross(b - a, p - a) / area;
    weights[0] = 1.0 - r - t;
    weights[1] = r;
    weights[2] = t;
  }
  return c;
}

void TetrahedronLocator::clear()
{
  release(this->XYZ);
  release(this->Corners);
  this->Tree.clear();
}

std::size_t TetrahedronLocator::memoryBytes() const
{
  return this->XYZ.capacity() * sizeof(double) + this->Corners.capacity() * sizeof(std::int32_t) +
    this->Tree.memoryBytes();
}

void TetrahedronLocator::build(std::vector<double> xyz, std::vector<std::int32_t> corners, double pad)
{
  this->clear();
  this->XYZ.assign(xyz.begin(), xyz.end());
  this->Corners.assign(corners.begin(), corners.end());
  const auto n = static_cast<std::int32_t>(this->Corners.size() / 4);
  LargeArray<double> boxes(6 * static_cast<std::size_t>(n));
  for (std::int32_t c = 0; c < n; ++c)
  {
    double* b = &boxes[6 * static_cast<std::size_t>(c)];
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = std::numeric_limits<double>::infinity();
      b[2 * a + 1] = -std::numeric_limits<double>::infinity();
    }
    for (int k = 0; k < 4; ++k)
    {
      const double* v = &this->XYZ[3 * static_cast<std::size_t>(this->Corners[4 * static_cast<std::size_t>(c) + k])];
      for (int a = 0; a < 3; ++a)
      {
        b[2 * a] = std::min(b[2 * a], v[a]);
        b[2 * a + 1] = std::max(b[2 * a + 1], v[a]);
      }
    }
  }
  this->Tree.build(boxes.data(), n, pad);
}

std::int32_t TetrahedronLocator::locate(const double x[3], double weights[4]) const
{
  auto det3 = [](const double* u, const double* v, const double* w) {
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
      u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  std::int32_t found = -1;
  this->Tree.query(x, [&](std::int32_t c) {
    const std::int32_t* ids = this->corners(c);
    const double* a = &this->XYZ[3 * static_cast<std::size_t>(ids[0])];
    double e[3][3];
    double q[3];
    for (int k = 0; k < 3; ++k)
    {
      const double* v = &this->XYZ[3 * static_cast<std::size_t>(ids[k + 1])];
      for (int i = 0; i < 3; ++i)
      {
        e[k][i] = v[i] - a[i];
      }
      q[k] = x[k] - a[k];
    }
    const double volume = det3(e[0], e[1], e[2]);
    if (volume == 0.0)
    {
      return false; // a flat tetrahedron holds no volume; its neighbours do
    }
    const double l1 = det3(q, e[1], e[2]) / volume;
    const double l2 = det3(e[0], q, e[2]) / volume;
    const double l3 = det3(e[0], e[1], q) / volume;
    const double l0 = 1.0 - l1 - l2 - l3;
    constexpr double slack = -1e-12;
    if (l0 >= slack && l1 >= slack && l2 >= slack && l3 >= slack)
    {
      found = c;
      weights[0] = l0;
      weights[1] = l1;
      weights[2] = l2;
      weights[3] = l3;
      return true;
    }
    return false;
  });
  return found;
}

} // namespace arm
