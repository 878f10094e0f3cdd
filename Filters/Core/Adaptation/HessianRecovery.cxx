#include "Adaptation/HessianRecovery.h"

#include <algorithm>
#include <cmath>

namespace arm
{

MeshNeighbours meshNeighbours(
  std::size_t pointCount, const std::vector<std::array<std::int32_t, 3>>& triangles)
{
  // The triangles at each node, then each node's neighbours from them in
  // ascending order (linear time, where a sort of all edges is not): an edge
  // met in one triangle only is on the boundary.
  std::vector<std::int32_t> cellOffsets(pointCount + 1, 0);
  for (const auto& t : triangles)
  {
    for (std::int32_t v : t)
    {
      ++cellOffsets[v + 1];
    }
  }
  for (std::size_t i = 0; i < pointCount; ++i)
  {
    cellOffsets[i + 1] += cellOffsets[i];
  }
  std::vector<std::int32_t> cells(cellOffsets[pointCount]);
  {
    std::vector<std::int32_t> fill(cellOffsets.begin(), cellOffsets.end() - 1);
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      for (std::int32_t v : triangles[t])
      {
        cells[fill[v]++] = static_cast<std::int32_t>(t);
      }
    }
  }
  MeshNeighbours n;
  n.OnBoundary.assign(pointCount, 0);
  n.Offsets.assign(pointCount + 1, 0);
  n.Ids.reserve(cells.size() + pointCount);
  std::vector<std::array<std::int32_t, 2>> around; // neighbour, triangles seen on the edge
  for (std::size_t a = 0; a < pointCount; ++a)
  {
    around.clear();
    for (std::int32_t o = cellOffsets[a]; o < cellOffsets[a + 1]; ++o)
    {
      for (std::int32_t b : triangles[cells[o]])
      {
        if (b == static_cast<std::int32_t>(a))
        {
          continue;
        }
        auto it = std::find_if(
          around.begin(), around.end(), [b](const std::array<std::int32_t, 2>& e) { return e[0] == b; });
        if (it == around.end())
        {
          around.push_back({ b, 1 });
        }
        else
        {
          ++(*it)[1];
        }
      }
    }
    std::sort(around.begin(), around.end());
    for (const auto& e : around)
    {
      n.Ids.push_back(e[0]);
      if (e[1] == 1)
      {
        n.OnBoundary[a] = 1;
      }
    }
    n.Offsets[a + 1] = static_cast<std::int32_t>(n.Ids.size());
  }
  return n;
}

namespace
{
constexpr int Unknowns = 6; // 1, x, y, x^2, xy, y^2
constexpr int MaxRings = 4;

// Least squares by Householder QR of the m x 6 matrix A (row-major) against b;
// false when A's columns are (numerically) dependent.
bool solveLeastSquares(std::vector<double>& A, std::vector<double>& b, std::size_t m, double* x)
{
  double diag[Unknowns];
  for (int c = 0; c < Unknowns; ++c)
  {
    double norm2 = 0.0;
    for (std::size_t r = c; r < m; ++r)
    {
      norm2 += A[r * Unknowns + c] * A[r * Unknowns + c];
    }
    const double norm = std::sqrt(norm2);
    // Columns are scaled to unit size (patch coordinates in [-1, 1]), so an
    // absolute threshold detects a rank-deficient patch (all points on a line
    // or a conic through too few of them).
    if (!(norm > 1e-8))
    {
      return false;
    }
    const double alpha = A[c * Unknowns + c] > 0.0 ? -norm : norm;
    // v = column c below the diagonal with v[c] -= alpha; H = I - 2 v v^T / v^T v.
    A[c * Unknowns + c] -= alpha;
    double vv = 0.0;
    for (std::size_t r = c; r < m; ++r)
    {
      vv += A[r * Unknowns + c] * A[r * Unknowns + c];
    }
    for (int k = c + 1; k < Unknowns; ++k)
    {
      double s = 0.0;
      for (std::size_t r = c; r < m; ++r)
      {
        s += A[r * Unknowns + c] * A[r * Unknowns + k];
      }
      s *= 2.0 / vv;
      for (std::size_t r = c; r < m; ++r)
      {
        A[r * Unknowns + k] -= s * A[r * Unknowns + c];
      }
    }
    double s = 0.0;
    for (std::size_t r = c; r < m; ++r)
    {
      s += A[r * Unknowns + c] * b[r];
    }
    s *= 2.0 / vv;
    for (std::size_t r = c; r < m; ++r)
    {
      b[r] -= s * A[r * Unknowns + c];
    }
    diag[c] = alpha;
  }
  // The smallest diagonal against the largest: a patch whose points nearly lie
  // on one conic gives a fit that amplifies noise without bound.
  double big = 0.0, small = HUGE_VAL;
  for (double d : diag)
  {
    big = std::max(big, std::fabs(d));
    small = std::min(small, std::fabs(d));
  }
  if (!(small > 1e-6 * big))
  {
    return false;
  }
  for (int c = Unknowns - 1; c >= 0; --c)
  {
    double s = b[c];
    for (int k = c + 1; k < Unknowns; ++k)
    {
      s -= A[c * Unknowns + k] * x[k];
    }
    x[c] = s / diag[c];
  }
  return true;
}
} // namespace

std::vector<Sym2> recoverHessians(const std::vector<Vec2>& points, const MeshNeighbours& neighbours,
  const std::vector<double>& u, std::vector<std::int32_t>* unfitted)
{
  const std::size_t n = points.size();
  std::vector<Sym2> hessians(n, Sym2{ 0.0, 0.0, 0.0 });
  std::vector<std::int32_t> mark(n, -1); // last node whose patch holds the point
  std::vector<std::int32_t> patch;
  std::vector<double> A, b;
  for (std::size_t i = 0; i < n; ++i)
  {
    patch.assign(1, static_cast<std::int32_t>(i));
    mark[i] = static_cast<std::int32_t>(i);
    std::size_t ringBegin = 0;
    bool fitted = false;
    for (int ring = 1; ring <= MaxRings && !fitted; ++ring)
    {
      const std::size_t ringEnd = patch.size();
      for (std::size_t k = ringBegin; k < ringEnd; ++k)
      {
        const std::int32_t p = patch[k];
        for (std::int32_t o = neighbours.Offsets[p]; o < neighbours.Offsets[p + 1]; ++o)
        {
          const std::int32_t q = neighbours.Ids[o];
          if (mark[q] != static_cast<std::int32_t>(i))
          {
            mark[q] = static_cast<std::int32_t>(i);
            patch.push_back(q);
          }
        }
      }
      ringBegin = ringEnd;
      if (patch.size() == ringEnd)
      {
        break; // the patch cannot grow
      }
      // Boundary nodes see only half a ring: they take two at least.
      if ((ring < 2 && neighbours.OnBoundary[i]) || patch.size() < Unknowns + 1)
      {
        continue;
      }
      double radius = 0.0;
      for (std::int32_t q : patch)
      {
        radius = std::max(radius, dist(points[q], points[i]));
      }
      const std::size_t m = patch.size();
      A.assign(m * Unknowns, 0.0);
      b.assign(m, 0.0);
      for (std::size_t r = 0; r < m; ++r)
      {
        const Vec2 d = (1.0 / radius) * (points[patch[r]] - points[i]);
        double* row = &A[r * Unknowns];
        row[0] = 1.0;
        row[1] = d.x;
        row[2] = d.y;
        row[3] = d.x * d.x;
        row[4] = d.x * d.y;
        row[5] = d.y * d.y;
        b[r] = u[patch[r]];
      }
      double c[Unknowns];
      if (solveLeastSquares(A, b, m, c))
      {
        const double s = 1.0 / (radius * radius);
        hessians[i] = { 2.0 * c[3] * s, c[4] * s, 2.0 * c[5] * s };
        fitted = true;
      }
    }
    if (!fitted && unfitted)
    {
      unfitted->push_back(static_cast<std::int32_t>(i));
    }
  }
  return hessians;
}

void eigenSym2(const Sym2& m, double& l1, double& l2, Vec2& v1)
{
  const double mean = 0.5 * (m[0] + m[2]);
  const double half = 0.5 * (m[0] - m[2]);
  const double r = std::hypot(half, m[1]);
  l1 = mean - r;
  l2 = mean + r;
  // The eigenvector of l1: (m01, l1 - m00) or (l1 - m11, m01), the larger one.
  Vec2 a{ m[1], l1 - m[0] };
  Vec2 b{ l1 - m[2], m[1] };
  Vec2 v = dot(a, a) >= dot(b, b) ? a : b;
  const double len = norm(v);
  v1 = len > 0.0 ? (1.0 / len) * v : Vec2{ 1.0, 0.0 };
}

} // namespace arm
