#include "Meshing/Sizes/BackgroundSizes.h"

#include <algorithm>
#include <cmath>

namespace arm
{

BackgroundSizes::BackgroundSizes(std::vector<Vec2> points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, std::vector<double> sizes)
  : Points(std::move(points))
  , Triangles(triangles)
  , Sizes(std::move(sizes))
{
  this->build();
}

void BackgroundSizes::build()
{
  this->Smallest = this->Sizes.empty() ? 0.0 : *std::min_element(this->Sizes.begin(), this->Sizes.end());
  std::vector<double> xy;
  xy.reserve(2 * this->Points.size());
  for (const Vec2& p : this->Points)
  {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  std::vector<std::int32_t> corners;
  corners.reserve(3 * this->Triangles.size());
  for (const auto& t : this->Triangles)
  {
    corners.insert(corners.end(), t.begin(), t.end());
  }
  this->Locator.build(std::move(xy), std::move(corners), 0.0);
  this->Locator.buildNeighbors();
  this->Hint = -1;
}

double BackgroundSizes::operator()(Vec2 x) const
{
  const double p[2] = { x.x, x.y };
  double w[3];
  const std::int32_t c = this->Locator.locate(p, 0.0, this->Hint, w);
  if (c < 0)
  {
    return HUGE_VAL;
  }
  this->Hint = c;
  const std::int32_t* v = this->Locator.corners(c);
  return w[0] * this->Sizes[v[0]] + w[1] * this->Sizes[v[1]] + w[2] * this->Sizes[v[2]];
}

BackgroundSizes BackgroundSizes::transformed(Vec2 origin, double scale) const
{
  BackgroundSizes b;
  b.Points.reserve(this->Points.size());
  for (const Vec2& p : this->Points)
  {
    b.Points.push_back((1.0 / scale) * (p - origin));
  }
  b.Triangles = this->Triangles;
  b.Sizes.reserve(this->Sizes.size());
  for (double h : this->Sizes)
  {
    b.Sizes.push_back(h / scale);
  }
  b.build();
  return b;
}

} // namespace arm
