#include "Parallel/WorkEstimate.h"

#include "Meshing/MesherStages.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace arm
{
namespace parallel
{
std::string buildDomain(const BoundaryInput& in, const MesherOptions& options, Domain& d)
{
  d.In = &in;
  const std::vector<Vec2>& pts = in.Points;
  const bool hasSizes = !in.Sizes.empty();
  d.NLoops = static_cast<std::int32_t>(in.Loops.size());
  d.Used.assign(pts.size(), 0);
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const bool keep = options.KeepBoundaryVertices ||
        (l < in.KeptLoopEdges.size() && i < in.KeptLoopEdges[l].size() && in.KeptLoopEdges[l][i] != 0);
      d.Segs.push_back({ loop[i], loop[(i + 1) % loop.size()], static_cast<std::int32_t>(l), keep });
      d.Used[loop[i]] = 1;
    }
  }
  for (std::size_t c = 0; c < in.Constraints.size(); ++c)
  {
    const auto& line = in.Constraints[c];
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      d.Used[line[i]] = 1;
      if (i + 1 < line.size())
      {
        d.Segs.push_back({ line[i], line[i + 1], d.NLoops + static_cast<std::int32_t>(c),
          options.KeepBoundaryVertices });
      }
    }
  }
  d.InputSize.assign(pts.size(), HUGE_VAL);
  for (const Segment& s : d.Segs)
  {
    const double len = dist(pts[s.U], pts[s.V]);
    d.InputSize[s.U] = std::min(d.InputSize[s.U], len);
    d.InputSize[s.V] = std::min(d.InputSize[s.V], len);
  }
  d.HMax = hasSizes ? 0.0 : options.TargetSize;
  bool first = true;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    if (!d.Used[i])
    {
      continue;
    }
    d.UsedIds.push_back(static_cast<std::int32_t>(i));
    const double asked = hasSizes ? in.Sizes[i] : options.TargetSize;
    d.InputSize[i] = std::min(d.InputSize[i], asked);
    d.HMax = std::max(d.HMax, asked);
    d.Lo = first ? pts[i] : Vec2{ std::min(d.Lo.x, pts[i].x), std::min(d.Lo.y, pts[i].y) };
    d.Hi = first ? pts[i] : Vec2{ std::max(d.Hi.x, pts[i].x), std::max(d.Hi.y, pts[i].y) };
    first = false;
  }
  if (d.UsedIds.empty())
  {
    return "the input has no loop";
  }
  d.DomainLeft = mesher::domainLeftOfLoops(in);
  d.Corner = mesher::inputCornerDegrees(in, d.DomainLeft);

  // The field: the input's vertices and control points, then samples along
  // the edges at the sizes the boundary is split by (interpolated between
  // the ends, limited by the field), as the serial mesher's boundary nodes.
  std::vector<Vec2> sourcePoints;
  std::vector<double> sourceSizes;
  for (std::int32_t id : d.UsedIds)
  {
    sourcePoints.push_back(pts[id]);
    sourceSizes.push_back(d.InputSize[id]);
  }
  sourcePoints.insert(sourcePoints.end(), in.ControlPoints.begin(), in.ControlPoints.end());
  sourceSizes.insert(sourceSizes.end(), in.ControlSizes.begin(), in.ControlSizes.end());
  if (!in.BackgroundTriangles.empty())
  {
    d.Background = std::make_shared<const BackgroundSizes>(
      in.BackgroundPoints, in.BackgroundTriangles, in.BackgroundPointSizes);
  }
  SizeField vertexField(sourcePoints, sourceSizes, options.Gradation, d.HMax);
  vertexField.setBackground(d.Background);
  for (const Segment& s : d.Segs)
  {
    if (s.Keep)
    {
      continue;
    }
    const Vec2 a = pts[s.U];
    const Vec2 b = pts[s.V];
    const double len = dist(a, b);
    const double ha = std::min(d.InputSize[s.U], vertexField(a));
    const double hb = std::min(d.InputSize[s.V], vertexField(b));
    double t = 0.0;
    for (std::size_t step = 0; t < 1.0; ++step)
    {
      const Vec2 p = a + t * (b - a);
      const double h = std::min(ha + (hb - ha) * t, vertexField(p));
      if (step > 0)
      {
        sourcePoints.push_back(p);
        sourceSizes.push_back(h);
      }
      if (sourcePoints.size() > MaxSamples)
      {
        return "the boundary would need more than twenty million nodes";
      }
      t += 0.5 * h / len;
    }
  }
  d.Field = std::make_unique<SizeField>(sourcePoints, sourceSizes, options.Gradation, d.HMax);
  d.Field->setBackground(d.Background);
  d.PointSize.assign(pts.size(), 0.0);
  for (std::int32_t id : d.UsedIds)
  {
    d.PointSize[id] = (*d.Field)(pts[id]);
  }
  return {};
}

void WorkGrid::build(const Domain& d, int cells)
{
  const double extent = std::max(d.Hi.x - d.Lo.x, d.Hi.y - d.Lo.y);
  this->Lo = d.Lo;
  this->Cell = extent / cells;
  this->Nx = std::max(1, static_cast<int>(std::ceil((d.Hi.x - d.Lo.x) / this->Cell)));
  this->Ny = std::max(1, static_cast<int>(std::ceil((d.Hi.y - d.Lo.y) / this->Cell)));
  this->Work.assign(static_cast<std::size_t>(this->Nx) * this->Ny, 0.0);
  const std::vector<Vec2>& pts = d.In->Points;
  const SizeField& field = *d.Field;
  std::vector<double> xs;
  for (int j = 0; j < this->Ny; ++j)
  {
    const double yc = this->Lo.y + (j + 0.5) * this->Cell;
    xs.clear();
    for (const Segment& s : d.Segs)
    {
      const Vec2 u = pts[s.U];
      const Vec2 v = pts[s.V];
      if (s.Owner < d.NLoops && (u.y > yc) != (v.y > yc))
      {
        xs.push_back(u.x + (yc - u.y) * (v.x - u.x) / (v.y - u.y));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
    {
      const int i0 = std::clamp(static_cast<int>((xs[k] - this->Lo.x) / this->Cell), 0, this->Nx - 1);
      const int i1 = std::clamp(static_cast<int>((xs[k + 1] - this->Lo.x) / this->Cell), 0, this->Nx - 1);
      for (int i = i0; i <= i1; ++i)
      {
        const double x0 = std::max(xs[k], this->Lo.x + i * this->Cell);
        const double x1 = std::min(xs[k + 1], this->Lo.x + (i + 1) * this->Cell);
        if (x1 <= x0)
        {
          continue;
        }
        const Vec2 mid{ 0.5 * (x0 + x1), yc };
        const double h = field(mid);
        double inverse = 1.0 / (h * h);
        if (h < 2.0 * this->Cell)
        {
          // The mean of 1/h^2 over the piece of the cell: on 3 x 3 points,
          // and where those differ by more than twice, on 12 x 12 (a field
          // graded within one cell, next to a fine feature, holds most of
          // its work in a corner of the cell).
          auto mean = [&](int n, double& lo, double& hi) {
            double sum = 0.0;
            lo = HUGE_VAL;
            hi = 0.0;
            for (int a = 0; a < n; ++a)
            {
              for (int b = 0; b < n; ++b)
              {
                const double hh = field({ x0 + (a + 0.5) * (x1 - x0) / n, yc + ((b + 0.5) / n - 0.5) * this->Cell });
                const double w = 1.0 / (hh * hh);
                sum += w;
                lo = std::min(lo, w);
                hi = std::max(hi, w);
              }
            }
            return sum / (n * n);
          };
          double lo = 0.0;
          double hi = 0.0;
          inverse = mean(3, lo, hi);
          if (hi > 2.0 * lo)
          {
            inverse = mean(12, lo, hi);
          }
        }
        this->Work[static_cast<std::size_t>(j) * this->Nx + i] += (x1 - x0) * this->Cell * inverse;
      }
    }
  }
  this->Total = 0.0;
  for (double w : this->Work)
  {
    this->Total += w;
  }
}

double WorkGrid::in(const std::array<double, 4>& box) const
{
  const int i0 = std::clamp(static_cast<int>(std::floor((box[0] - this->Lo.x) / this->Cell)), 0, this->Nx - 1);
  const int i1 = std::clamp(static_cast<int>(std::floor((box[1] - this->Lo.x) / this->Cell)), 0, this->Nx - 1);
  const int j0 = std::clamp(static_cast<int>(std::floor((box[2] - this->Lo.y) / this->Cell)), 0, this->Ny - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor((box[3] - this->Lo.y) / this->Cell)), 0, this->Ny - 1);
  double sum = 0.0;
  for (int j = j0; j <= j1; ++j)
  {
    const double y0 = this->Lo.y + j * this->Cell;
    const double fy = (std::min(box[3], y0 + this->Cell) - std::max(box[2], y0)) / this->Cell;
    if (fy <= 0.0)
    {
      continue;
    }
    for (int i = i0; i <= i1; ++i)
    {
      const double x0 = this->Lo.x + i * this->Cell;
      const double fx = (std::min(box[1], x0 + this->Cell) - std::max(box[0], x0)) / this->Cell;
      if (fx > 0.0)
      {
        sum += this->Work[static_cast<std::size_t>(j) * this->Nx + i] * fx * std::min(1.0, fy);
      }
    }
  }
  return sum;
}

} // namespace parallel
} // namespace arm
