#include "Adaptation/BoundaryCurves.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace arm
{

BoundaryCurves::BoundaryCurves(const std::vector<std::vector<Vec2>>& polylines)
{
  for (const auto& line : polylines)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      if (line[i].x != line[i + 1].x || line[i].y != line[i + 1].y)
      {
        this->Segments.push_back({ line[i], line[i + 1] });
      }
    }
  }
  if (this->Segments.empty())
  {
    return;
  }
  // Cells as wide as the median segment: a segment covers a few cells, and a
  // query within a quarter of an old edge visits a few.
  std::vector<double> lengths;
  lengths.reserve(this->Segments.size());
  Vec2 lo = this->Segments[0][0];
  for (const auto& s : this->Segments)
  {
    lengths.push_back(dist(s[0], s[1]));
    for (const Vec2& p : s)
    {
      lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
    }
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  this->Cell = lengths[lengths.size() / 2];
  this->Origin = lo;
  for (std::size_t k = 0; k < this->Segments.size(); ++k)
  {
    const auto& s = this->Segments[k];
    const auto i0 = static_cast<std::int64_t>(std::floor((std::min(s[0].x, s[1].x) - lo.x) / this->Cell));
    const auto i1 = static_cast<std::int64_t>(std::floor((std::max(s[0].x, s[1].x) - lo.x) / this->Cell));
    const auto j0 = static_cast<std::int64_t>(std::floor((std::min(s[0].y, s[1].y) - lo.y) / this->Cell));
    const auto j1 = static_cast<std::int64_t>(std::floor((std::max(s[0].y, s[1].y) - lo.y) / this->Cell));
    // A segment much longer than the median covers many cells; cap the work
    // by putting it in every cell of its box only up to 4096 cells.
    if ((i1 - i0 + 1) * (j1 - j0 + 1) > 4096)
    {
      this->Long.push_back(static_cast<std::int32_t>(k)); // searched by every query
      continue;
    }
    for (std::int64_t i = i0; i <= i1; ++i)
    {
      for (std::int64_t j = j0; j <= j1; ++j)
      {
        this->Grid[this->key(i, j)].push_back(static_cast<std::int32_t>(k));
      }
    }
  }
}

std::uint64_t BoundaryCurves::key(std::int64_t i, std::int64_t j) const
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

bool BoundaryCurves::nearest(Vec2 p, double reach, Vec2& onCurve) const
{
  if (this->Segments.empty() || !(reach > 0.0))
  {
    return false;
  }
  double best = reach * reach;
  bool found = false;
  auto test = [&](std::int32_t k) {
    const Vec2 a = this->Segments[k][0], b = this->Segments[k][1];
    const Vec2 d = b - a;
    const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
    const Vec2 q = a + t * d;
    const double d2 = dist2(p, q);
    if (d2 <= best)
    {
      best = d2;
      onCurve = q;
      found = true;
    }
  };
  const auto i0 = static_cast<std::int64_t>(std::floor((p.x - reach - this->Origin.x) / this->Cell));
  const auto i1 = static_cast<std::int64_t>(std::floor((p.x + reach - this->Origin.x) / this->Cell));
  const auto j0 = static_cast<std::int64_t>(std::floor((p.y - reach - this->Origin.y) / this->Cell));
  const auto j1 = static_cast<std::int64_t>(std::floor((p.y + reach - this->Origin.y) / this->Cell));
  for (std::int32_t k : this->Long)
  {
    test(k);
  }
  // The reach is a quarter of an old edge; the cap keeps a reach far larger
  // than the curves' segments from visiting a huge block of empty cells.
  if ((i1 - i0 + 1) * (j1 - j0 + 1) > 4096)
  {
    for (std::size_t k = 0; k < this->Segments.size(); ++k)
    {
      test(static_cast<std::int32_t>(k));
    }
    return found;
  }
  for (std::int64_t i = i0; i <= i1; ++i)
  {
    for (std::int64_t j = j0; j <= j1; ++j)
    {
      const auto cell = this->Grid.find(this->key(i, j));
      if (cell != this->Grid.end())
      {
        for (std::int32_t k : cell->second)
        {
          test(k);
        }
      }
    }
  }
  return found;
}

std::size_t projectOntoCurves(
  SplitBoundary& split, const std::vector<Vec2>& oldPoints, const BoundaryCurves& curves)
{
  std::size_t moved = 0;
  for (std::size_t i = 0; i < split.Points.size(); ++i)
  {
    if (split.From[i] < 0 || split.From[i] == split.To[i])
    {
      continue; // a corner: an old point, already on its curve
    }
    const double reach = 0.25 * dist(oldPoints[split.From[i]], oldPoints[split.To[i]]);
    Vec2 q;
    if (curves.nearest(split.Points[i], reach, q))
    {
      split.Points[i] = q;
      ++moved;
    }
  }
  return moved;
}

std::string checkCurves(const std::vector<std::vector<Vec2>>& polylines)
{
  for (std::size_t l = 0; l < polylines.size(); ++l)
  {
    if (polylines[l].size() < 2)
    {
      std::ostringstream msg;
      msg << "boundary curve " << l << " has " << polylines[l].size() << " point(s); a curve needs two";
      return msg.str();
    }
    for (std::size_t i = 0; i < polylines[l].size(); ++i)
    {
      if (!std::isfinite(polylines[l][i].x) || !std::isfinite(polylines[l][i].y))
      {
        std::ostringstream msg;
        msg << "point " << i << " of boundary curve " << l << " has a non-finite coordinate";
        return msg.str();
      }
    }
  }
  return {};
}

} // namespace arm
