#include "SegmentTree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arm
{
namespace
{
float roundDown(double v)
{
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v)
  {
    f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  }
  return f;
}

float roundUp(double v)
{
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v)
  {
    f = std::nextafter(f, std::numeric_limits<float>::infinity());
  }
  return f;
}
} // namespace

template <int Dim>
void SegmentTree<Dim>::clear()
{
  this->Count = 0;
  this->Boxes = {};
  this->Nodes = {};
  this->Levels = {};
  this->ItemList = {};
}

template <int Dim>
std::size_t SegmentTree<Dim>::memoryBytes() const
{
  return this->Boxes.capacity() * sizeof(float) + this->Nodes.capacity() * sizeof(Node) +
    this->Levels.capacity() * sizeof(Level) +
    this->ItemList.capacity() * sizeof(std::int32_t);
}

template <int Dim>
void SegmentTree<Dim>::build(const double* boxes, std::int32_t count, double pad)
{
  this->clear();
  this->Count = count;
  this->Boxes.resize(2 * Dim * static_cast<std::size_t>(count));
  std::vector<std::int32_t> items;
  items.reserve(count);
  for (std::int32_t c = 0; c < count; ++c)
  {
    bool finite = true;
    for (int k = 0; k < 2 * Dim; ++k)
    {
      const double v = boxes[2 * Dim * static_cast<std::size_t>(c) + k];
      finite = finite && std::isfinite(v);
      this->Boxes[2 * Dim * static_cast<std::size_t>(c) + k] =
        (k % 2 == 0) ? roundDown(v - pad) : roundUp(v + pad);
    }
    if (finite)
    {
      items.push_back(c);
    }
  }
  this->Nodes.reserve(static_cast<std::size_t>(count) / 2 + 16);
  this->ItemList.reserve(2 * static_cast<std::size_t>(count));
  if (!items.empty())
  {
    this->buildLevel(0, items);
  }
  this->Nodes.shrink_to_fit();
  this->Levels.shrink_to_fit();
  this->ItemList.shrink_to_fit();
}

// Builds the segment tree of `items` on `axis`; returns the level's index.
template <int Dim>
std::int32_t SegmentTree<Dim>::buildLevel(int axis, std::vector<std::int32_t>& items)
{
  // Ranks: the sorted distinct end points on this axis.
  std::vector<float> ranks;
  ranks.reserve(2 * items.size());
  for (std::int32_t c : items)
  {
    ranks.push_back(this->Boxes[2 * Dim * static_cast<std::size_t>(c) + 2 * axis]);
    ranks.push_back(this->Boxes[2 * Dim * static_cast<std::size_t>(c) + 2 * axis + 1]);
  }
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  const auto intervals = static_cast<std::int32_t>(std::max<std::size_t>(ranks.size(), 2) - 1);
  const auto level = static_cast<std::int32_t>(this->Levels.size());
  this->Levels.push_back({ 0, ranks.front(), ranks.back() });
  const std::int32_t root = this->buildNode(axis, ranks, 0, intervals, items);
  this->Levels[level].Root = root;
  return level;
}

// Node over the rank intervals [lo, hi): the elementary intervals between
// ranks[lo] and ranks[hi]. `items` all overlap that range; it is consumed.
template <int Dim>
std::int32_t SegmentTree<Dim>::buildNode(int axis, const std::vector<float>& ranks,
  std::int32_t lo, std::int32_t hi, std::vector<std::int32_t>& items)
{
  const auto index = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.push_back({ 0.0f, 0, 0, 0 });
  const float from = ranks[std::min<std::size_t>(lo, ranks.size() - 1)];
  const float to = ranks[std::min<std::size_t>(hi, ranks.size() - 1)];
  if (hi - lo <= LeafRanks || items.size() <= static_cast<std::size_t>(ScanCutoff))
  {
    this->storeItems(axis, index, items); // a leaf: its boxes are scanned on this axis too
    return index;
  }
  const std::int32_t mid = lo + (hi - lo) / 2; // halves of equal rank count
  const float split = ranks[mid];
  std::vector<std::int32_t> here;
  std::vector<std::int32_t> left;
  std::vector<std::int32_t> right;
  for (std::int32_t c : items)
  {
    const float* b = &this->Boxes[2 * Dim * static_cast<std::size_t>(c) + 2 * axis];
    if (b[0] <= from && b[1] >= to)
    {
      here.push_back(c); // covers the whole node: stored here, not below
      continue;
    }
    if (b[0] <= split)
    {
      left.push_back(c);
    }
    if (b[1] >= split)
    {
      right.push_back(c);
    }
  }
  items.clear();
  items.shrink_to_fit();
  this->Nodes[index].Split = split;
  // Depth-first: the left child comes right after its parent; this node's own
  // subtree on the next axis goes after both children.
  this->buildNode(axis, ranks, lo, mid, left);
  const std::int32_t r = this->buildNode(axis, ranks, mid, hi, right);
  this->Nodes[index].Right = r;
  this->storeItems(axis, index, here);
  return index;
}

// The node's own boxes: a subtree on the next axis when there are many (and an
// axis is left), otherwise a list to scan.
template <int Dim>
void SegmentTree<Dim>::storeItems(int axis, std::int32_t node, std::vector<std::int32_t>& items)
{
  if (axis + 1 < Dim && items.size() > static_cast<std::size_t>(ScanCutoff))
  {
    const std::int32_t level = this->buildLevel(axis + 1, items);
    this->Nodes[node].Length = -level - 1;
    return;
  }
  this->Nodes[node].Items = static_cast<std::int32_t>(this->ItemList.size());
  this->Nodes[node].Length = static_cast<std::int32_t>(items.size());
  this->ItemList.insert(this->ItemList.end(), items.begin(), items.end());
}

template class SegmentTree<2>;
template class SegmentTree<3>;

} // namespace arm
