#include "SizeField.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arm
{

SizeField::SizeField(
  std::vector<Vec2> points, std::vector<double> sizes, double gradation, double hMax)
  : Points(std::move(points))
  , Sizes(std::move(sizes))
  , Growth(gradation - 1.0)
  , HMax(hMax)
  , HMin(hMax)
{
  for (double h : this->Sizes)
  {
    this->HMin = std::min(this->HMin, h);
  }
  if (this->Points.empty())
  {
    return;
  }
  Vec2 lo = this->Points[0];
  Vec2 hi = this->Points[0];
  for (const Vec2& p : this->Points)
  {
    lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
    hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
  }
  const double w = std::max(hi.x - lo.x, 1e-300);
  const double hgt = std::max(hi.y - lo.y, 1e-300);
  // About one source per cell, at most 4096 cells a side.
  const double n = static_cast<double>(this->Points.size());
  this->Cell = std::max(std::sqrt(w * hgt / n), std::max(w, hgt) / 4096.0);
  this->NX = std::max(1, std::min(4096, static_cast<int>(w / this->Cell) + 1));
  this->NY = std::max(1, std::min(4096, static_cast<int>(hgt / this->Cell) + 1));
  this->Origin = lo;
  std::vector<std::int32_t> counts(static_cast<std::size_t>(this->NX) * this->NY + 1, 0);
  std::vector<std::int32_t> cellOf(this->Points.size());
  for (std::size_t i = 0; i < this->Points.size(); ++i)
  {
    const int ix = std::min(this->NX - 1, static_cast<int>((this->Points[i].x - lo.x) / this->Cell));
    const int iy = std::min(this->NY - 1, static_cast<int>((this->Points[i].y - lo.y) / this->Cell));
    cellOf[i] = iy * this->NX + ix;
    ++counts[cellOf[i] + 1];
  }
  for (std::size_t c = 1; c < counts.size(); ++c)
  {
    counts[c] += counts[c - 1];
  }
  this->CellStart = counts;
  this->CellItems.resize(this->Points.size());
  for (std::size_t i = 0; i < this->Points.size(); ++i)
  {
    this->CellItems[counts[cellOf[i]]++] = static_cast<std::int32_t>(i);
  }
}

double SizeField::operator()(Vec2 x) const
{
  double best = this->HMax;
  if (this->Points.empty() || this->HMin >= this->HMax)
  {
    return best; // no source, or none below the cap: one size everywhere
  }
  const int cx = static_cast<int>(std::floor((x.x - this->Origin.x) / this->Cell));
  const int cy = static_cast<int>(std::floor((x.y - this->Origin.y) / this->Cell));
  const int maxRing = std::max({ std::abs(cx), std::abs(cx - this->NX + 1), std::abs(cy),
                        std::abs(cy - this->NY + 1) }) + 1;
  auto visit = [&](int ix, int iy) {
    const int cell = iy * this->NX + ix;
    for (std::int32_t k = this->CellStart[cell]; k < this->CellStart[cell + 1]; ++k)
    {
      const std::int32_t i = this->CellItems[k];
      best = std::min(best, this->Sizes[i] + this->Growth * dist(x, this->Points[i]));
    }
  };
  for (int ring = 0; ring <= maxRing; ++ring)
  {
    // Every source in ring r is at least (r - 1) cells away from x.
    const double reach = this->HMin + this->Growth * std::max(0, ring - 1) * this->Cell;
    if (reach >= best)
    {
      break;
    }
    const int x0 = std::max(0, cx - ring);
    const int x1 = std::min(this->NX - 1, cx + ring);
    const int y0 = std::max(0, cy - ring);
    const int y1 = std::min(this->NY - 1, cy + ring);
    // Visit only the cells at Chebyshev distance exactly `ring` from (cx, cy).
    for (int iy = y0; iy <= y1; ++iy)
    {
      if (iy == cy - ring || iy == cy + ring)
      {
        for (int ix = x0; ix <= x1; ++ix)
        {
          visit(ix, iy);
        }
      }
      else
      {
        if (cx - ring >= 0 && cx - ring < this->NX)
        {
          visit(cx - ring, iy);
        }
        if (ring > 0 && cx + ring >= 0 && cx + ring < this->NX)
        {
          visit(cx + ring, iy);
        }
      }
    }
  }
  return best;
}

} // namespace arm
