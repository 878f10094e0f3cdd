#include "Meshing/Sizes/SizeField.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arm
{
namespace
{
constexpr double UniformTolerance = 0.01;
}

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
  // Sources within 1% of the cap are one size: splitting a boundary into a
  // whole number n of edges makes them up to 1/(2n) shorter than asked, and
  // the front's uniform path (one size, no second lookup toward the apex),
  // which is clearly faster than the graded one, cannot tell 1% apart.
  if (this->HMin >= (1.0 - UniformTolerance) * this->HMax)
  {
    this->HMin = this->HMax;
  }
  if (this->Points.empty())
  {
    return;
  }
  this->buildTree();
  // Drop the sources whose cone lies above another's everywhere (h_i >= h_j +
  // (g - 1) |x_i - x_j|): they never give the minimum. A boundary graded by the
  // field itself is made of such sources (each node's size is on its finer
  // neighbour's cone), thousands near its finest point, and with them every box
  // there bounds below the best cone, so the tree prunes nothing (230 boxes a
  // query on a square graded 1000 times toward a corner at gradation 1.005).
  // A source tied with another within 1e-9 goes only when that one comes first
  // in tree order, so two tied sources never remove each other; each removal
  // moves the field by at most 1e-9 of the size there.
  std::vector<Vec2> keptPoints;
  std::vector<double> keptSizes;
  for (std::size_t k = 0; k < this->Points.size(); ++k)
  {
    std::int32_t by = -1;
    const double others = this->coneMin(this->Points[k], static_cast<std::int32_t>(k), &by);
    const double h = this->Sizes[k];
    const bool dominated = others < h - 1e-12 * std::abs(h) ||
      (others <= h + 1e-9 * std::abs(h) && by >= 0 && by < static_cast<std::int32_t>(k));
    if (!dominated)
    {
      keptPoints.push_back(this->Points[k]);
      keptSizes.push_back(h);
    }
  }
  if (keptPoints.size() < this->Points.size())
  {
    this->Points = std::move(keptPoints);
    this->Sizes = std::move(keptSizes);
    this->buildTree();
  }
}

void SizeField::buildTree()
{
  // Sources in tree order: each subtree owns a contiguous range.
  std::vector<std::int32_t> order(this->Points.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    order[k] = static_cast<std::int32_t>(k);
  }
  this->Nodes.clear();
  this->Nodes.reserve(2 * this->Points.size() / LeafSize + 2);
  this->build(order, 0, static_cast<std::int32_t>(this->Points.size()), 0);
  std::vector<Vec2> sortedPoints(this->Points.size());
  std::vector<double> sortedSizes(this->Sizes.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    sortedPoints[k] = this->Points[order[k]];
    sortedSizes[k] = this->Sizes[order[k]];
  }
  this->Points = std::move(sortedPoints);
  this->Sizes = std::move(sortedSizes);
}

// Split at the median of the box's longer side, so the depth is at most log2
// of the count over LeafSize.
std::int32_t SizeField::build(std::vector<std::int32_t>& order, std::int32_t begin, std::int32_t end, int depth)
{
  const auto index = static_cast<std::int32_t>(this->Nodes.size());
  Node node{ { HUGE_VAL, HUGE_VAL }, { -HUGE_VAL, -HUGE_VAL }, HUGE_VAL, begin, end, 0 };
  for (std::int32_t k = begin; k < end; ++k)
  {
    const Vec2 p = this->Points[order[k]];
    node.Lo[0] = std::min(node.Lo[0], p.x);
    node.Lo[1] = std::min(node.Lo[1], p.y);
    node.Hi[0] = std::max(node.Hi[0], p.x);
    node.Hi[1] = std::max(node.Hi[1], p.y);
    node.MinSize = std::min(node.MinSize, this->Sizes[order[k]]);
  }
  this->Nodes.push_back(node);
  if (end - begin <= LeafSize || depth >= MaxDepth)
  {
    return index;
  }
  const int axis = node.Hi[0] - node.Lo[0] >= node.Hi[1] - node.Lo[1] ? 0 : 1;
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
    [&](std::int32_t a, std::int32_t b) {
      const Vec2 pa = this->Points[a];
      const Vec2 pb = this->Points[b];
      return axis == 0 ? pa.x < pb.x : pa.y < pb.y;
    });
  this->build(order, begin, mid, depth + 1);
  const std::int32_t right = this->build(order, mid, end, depth + 1);
  this->Nodes[index].Right = right;
  return index;
}

void SizeField::setFloor(std::vector<Vec2> points, std::vector<double> sizes)
{
  this->Floor.reset();
  this->FloorMax = 0.0;
  if (points.empty())
  {
    return;
  }
  for (double& f : sizes)
  {
    this->FloorMax = std::max(this->FloorMax, f);
    f = -f;
  }
  this->Floor = std::make_unique<SizeField>(std::move(points), std::move(sizes), this->Growth + 1.0, 0.0);
}

double SizeField::floorAt(Vec2 x) const
{
  return this->Floor ? -this->Floor->coneMin(x, -1, nullptr) : 0.0;
}

void SizeField::setBackground(std::shared_ptr<const BackgroundSizes> background)
{
  this->Background = std::move(background);
  if (this->Background)
  {
    this->HMin = std::min(this->HMin, this->Background->minSize());
  }
}

double SizeField::operator()(Vec2 x) const
{
  double h = this->HMax; // no source, or none below the cap: one size everywhere
  if (!this->Nodes.empty() && this->HMin < this->HMax)
  {
    h = this->coneMin(x, -1, nullptr);
  }
  if (this->Background)
  {
    h = std::min(h, (*this->Background)(x));
  }
  return this->Floor ? std::max(h, this->floorAt(x)) : h;
}

double SizeField::coneMin(Vec2 x, std::int32_t skip, std::int32_t* argmin) const
{
  double best = this->HMax;
  // The smallest cone any source below the node can give at x.
  auto bound = [&](const Node& n) {
    const double dx = std::max({ n.Lo[0] - x.x, 0.0, x.x - n.Hi[0] });
    const double dy = std::max({ n.Lo[1] - x.y, 0.0, x.y - n.Hi[1] });
    return n.MinSize + this->Growth * std::sqrt(dx * dx + dy * dy);
  };
  // Depth-first, the nearer child first; MaxDepth bounds the stack.
  std::int32_t stack[2 * MaxDepth + 2];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const std::int32_t index = stack[--top];
    const Node& n = this->Nodes[index];
    if (bound(n) >= best)
    {
      continue;
    }
    if (n.Right == 0)
    {
      for (std::int32_t k = n.Begin; k < n.End; ++k)
      {
        const double cone = this->Sizes[k] + this->Growth * dist(x, this->Points[k]);
        if (k != skip && cone < best)
        {
          best = cone;
          if (argmin)
          {
            *argmin = k;
          }
        }
      }
      continue;
    }
    const std::int32_t left = index + 1;
    if (bound(this->Nodes[left]) <= bound(this->Nodes[n.Right]))
    {
      stack[top++] = n.Right;
      stack[top++] = left;
    }
    else
    {
      stack[top++] = left;
      stack[top++] = n.Right;
    }
  }
  return best;
}

} // namespace arm
