#include "SegmentTree.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace arm
{
namespace
{
// Sorts floats (no NaN) by an LSD radix sort on their bits, mapped so that
// unsigned order is float order: several times faster than std::sort on the
// thousands of end points of a level. Small runs use std::sort.
void sortFloats(float* data, std::size_t n, LargeArray<std::uint32_t>& scratch)
{
  if (n < 256)
  {
    std::sort(data, data + n);
    return;
  }
  scratch.resize(2 * n);
  std::uint32_t* a = scratch.data();
  std::uint32_t* b = a + n;
  for (std::size_t i = 0; i < n; ++i)
  {
    std::uint32_t u;
    std::memcpy(&u, &data[i], sizeof u);
    a[i] = (u & 0x80000000u) ? ~u : (u | 0x80000000u);
  }
  for (int shift = 0; shift < 32; shift += 8)
  {
    std::size_t count[257] = { 0 };
    for (std::size_t i = 0; i < n; ++i)
    {
      ++count[((a[i] >> shift) & 0xFFu) + 1];
    }
    for (int d = 0; d < 256; ++d)
    {
      count[d + 1] += count[d];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      b[count[(a[i] >> shift) & 0xFFu]++] = a[i];
    }
    std::swap(a, b);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint32_t u = (a[i] & 0x80000000u) ? (a[i] & 0x7FFFFFFFu) : ~a[i];
    std::memcpy(&data[i], &u, sizeof u);
  }
}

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
  release(this->Boxes);
  release(this->Nodes);
  release(this->Levels);
  release(this->ItemList);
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
  LargeArray<WorkItem> items;
  items.reserve(4 * static_cast<std::size_t>(count) + 16);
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
      items.push_back({ c, this->Boxes[2 * Dim * static_cast<std::size_t>(c)],
        this->Boxes[2 * Dim * static_cast<std::size_t>(c) + 1] });
    }
  }
  // Measured on graded meshes: 1.55 nodes and 10.3 list entries per cell.
  this->Nodes.reserve(2 * static_cast<std::size_t>(count) + 16);
  this->ItemList.reserve(12 * static_cast<std::size_t>(count) + 16);
  this->Work = std::move(items);
  if (!this->Work.empty())
  {
    this->buildLevel(0, 0, this->Work.size(), false);
  }
  release(this->Work);
  release(this->RankWork);
  release(this->SortScratch);
  // Trimmed: the reserve above is for graded meshes, a uniform grid needs less.
  this->Nodes.shrink_to_fit();
  this->ItemList.shrink_to_fit();
  this->Levels.shrink_to_fit();
}

// Builds the segment tree of the items Work[begin, end) on `axis`; returns the
// level's index.
template <int Dim>
std::int32_t SegmentTree<Dim>::buildLevel(int axis, std::size_t begin, std::size_t end, bool partial)
{
  // The items' extents on this axis (the first axis's come with the items).
  if (axis > 0)
  {
    for (std::size_t k = begin; k < end; ++k)
    {
      const float* b = &this->Boxes[2 * Dim * static_cast<std::size_t>(this->Work[k].Cell) + 2 * axis];
      this->Work[k].Lo = b[0];
      this->Work[k].Hi = b[1];
    }
  }
  // Ranks: the sorted distinct end points on this axis, on top of RankWork.
  const std::size_t rankBase = this->RankWork.size();
  this->RankWork.resize(rankBase + 2 * (end - begin));
  float* ranks = this->RankWork.data() + rankBase;
  for (std::size_t k = begin; k < end; ++k)
  {
    *ranks++ = this->Work[k].Lo;
    *ranks++ = this->Work[k].Hi;
  }
  sortFloats(this->RankWork.data() + rankBase, this->RankWork.size() - rankBase, this->SortScratch);
  const auto last = std::unique(this->RankWork.begin() + static_cast<std::ptrdiff_t>(rankBase), this->RankWork.end());
  this->RankWork.erase(last, this->RankWork.end());
  const auto rankCount = static_cast<std::int32_t>(this->RankWork.size() - rankBase);
  const std::int32_t intervals = std::max<std::int32_t>(rankCount, 2) - 1;
  const auto level = static_cast<std::int32_t>(this->Levels.size());
  this->Levels.push_back(
    { 0, this->RankWork[rankBase], this->RankWork[rankBase + rankCount - 1] });
  // The ranks stay in RankWork while this level is built; levels below append
  // theirs after them, so copy the few needed at each node by value.
  const std::int32_t root = this->buildNode(axis, rankCount, 0, intervals, begin, end, partial);
  this->Levels[level].Root = root;
  this->RankWork.resize(rankBase);
  return level;
}

// Node over the rank intervals [lo, hi): the elementary intervals between
// rank lo and rank hi. Its items, Work[begin, end), all overlap that range.
template <int Dim>
std::int32_t SegmentTree<Dim>::buildNode(int axis, std::int32_t rankCount, std::int32_t lo,
  std::int32_t hi, std::size_t begin, std::size_t end, bool partial)
{
  // This level's ranks are the last rankCount entries below any deeper level's:
  // their base is found from the level record being built.
  const std::size_t rankBase = this->RankWork.size() - static_cast<std::size_t>(rankCount);
  auto rank = [&](std::int32_t r) {
    return this->RankWork[rankBase + static_cast<std::size_t>(std::min(r, rankCount - 1))];
  };
  const auto index = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.push_back({ 0.0f, 0, 0, 0 });
  const float from = rank(lo);
  const float to = rank(hi);
  if (hi - lo <= LeafRanks || end - begin <= static_cast<std::size_t>(ScanCutoff))
  {
    this->storeItems(axis, index, begin, end, true, partial); // a leaf
    return index;
  }
  const std::int32_t mid = lo + (hi - lo) / 2; // halves of equal rank count
  const float split = rank(mid);
  this->Nodes[index].Split = split;
  // Partition: boxes covering the whole node stay in place at the front of the
  // range; the left and right lists go on top of the stack.
  std::size_t keep = begin;
  for (std::size_t k = begin; k < end; ++k)
  {
    const WorkItem item = this->Work[k];
    if (item.Lo <= from && item.Hi >= to)
    {
      this->Work[k] = this->Work[keep];
      this->Work[keep++] = item; // covers the whole node: stored here, not below
    }
  }
  const std::size_t leftBegin = this->Work.size();
  for (std::size_t k = keep; k < end; ++k)
  {
    const WorkItem item = this->Work[k]; // a copy: push_back may reallocate
    if (item.Lo <= split)
    {
      this->Work.push_back(item);
    }
  }
  const std::size_t rightBegin = this->Work.size();
  for (std::size_t k = keep; k < end; ++k)
  {
    const WorkItem item = this->Work[k];
    if (item.Hi >= split)
    {
      this->Work.push_back(item);
    }
  }
  const std::size_t rightEnd = this->Work.size();
  // Depth-first: the left child comes right after its parent; this node's own
  // subtree on the next axis goes after both children.
  this->buildNode(axis, rankCount, lo, mid, leftBegin, rightBegin, partial);
  const std::int32_t r = this->buildNode(axis, rankCount, mid, hi, rightBegin, rightEnd, partial);
  this->Nodes[index].Right = r;
  this->Work.resize(leftBegin);
  this->storeItems(axis, index, begin, keep, false, partial);
  return index;
}

// The node's own boxes: a subtree on the next axis when there are many (and an
// axis is left), otherwise a list to scan.
template <int Dim>
void SegmentTree<Dim>::storeItems(
  int axis, std::int32_t node, std::size_t begin, std::size_t end, bool leaf, bool partial)
{
  if (axis + 1 < Dim && end - begin > static_cast<std::size_t>(ScanCutoff))
  {
    const std::int32_t level = this->buildLevel(axis + 1, begin, end, partial || leaf);
    this->Nodes[node].Length = -level - 1;
    return;
  }
  this->Nodes[node].Items = static_cast<std::int32_t>(this->ItemList.size());
  this->Nodes[node].Length = static_cast<std::int32_t>(end - begin);
  for (std::size_t k = begin; k < end; ++k)
  {
    this->ItemList.push_back(this->Work[k].Cell);
  }
}

template class SegmentTree<2>;
template class SegmentTree<3>;

} // namespace arm
