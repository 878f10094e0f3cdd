#include "Location/SegmentTree.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace arm
{
namespace
{
// Maps a float (no NaN) to an unsigned integer of the same order.
std::uint32_t orderedBits(float f)
{
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

// Sorts keys[0, n) by a stable LSD radix sort, 8 bits a pass, carrying
// payload[0, n) along when it is given. keys2 and payload2 are scratch of n
// each; after the four passes the result is back in keys and payload.
void radixSort(std::uint32_t* keys, std::uint32_t* keys2, std::uint32_t* payload,
  std::uint32_t* payload2, std::size_t n)
{
  for (int shift = 0; shift < 32; shift += 8)
  {
    std::size_t count[257] = { 0 };
    for (std::size_t i = 0; i < n; ++i)
    {
      ++count[((keys[i] >> shift) & 0xFFu) + 1];
    }
    for (int d = 0; d < 256; ++d)
    {
      count[d + 1] += count[d];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t to = count[(keys[i] >> shift) & 0xFFu]++;
      keys2[to] = keys[i];
      if (payload)
      {
        payload2[to] = payload[i];
      }
    }
    std::swap(keys, keys2);
    std::swap(payload, payload2);
  }
}

// Sorts floats (no NaN) by a radix sort on their bits: several times faster
// than std::sort on the thousands of end points of a level. Small runs use
// std::sort.
void sortFloats(float* data, std::size_t n, LargeArray<std::uint32_t>& scratch)
{
  if (n < 256)
  {
    std::sort(data, data + n);
    return;
  }
  scratch.resize(2 * n);
  std::uint32_t* a = scratch.data();
  for (std::size_t i = 0; i < n; ++i)
  {
    a[i] = orderedBits(data[i]);
  }
  radixSort(a, a + n, nullptr, nullptr, n);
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
  if (Dim > 1)
  {
    this->orderByLowEnd(items, 1);
  }
  // Room for what a tree needs (docs/design.md, Segment tree), so the build
  // does not reallocate.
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
  release(this->MergeScratch);
  // Trimmed: the reserve above is for graded meshes, a uniform grid needs less.
  this->Nodes.shrink_to_fit();
  this->ItemList.shrink_to_fit();
  this->Levels.shrink_to_fit();
}

// Sorts the items by the low end of their boxes on `axis` (a stable LSD radix
// sort on the ends' bits), so that the levels on that axis get their low ends
// in order.
template <int Dim>
void SegmentTree<Dim>::orderByLowEnd(LargeArray<WorkItem>& items, int axis)
{
  const std::size_t n = items.size();
  this->SortScratch.resize(4 * n);
  std::uint32_t* keys = this->SortScratch.data();
  std::uint32_t* order = keys + n;
  std::uint32_t* keys2 = order + n;
  std::uint32_t* order2 = keys2 + n;
  for (std::size_t i = 0; i < n; ++i)
  {
    keys[i] = orderedBits(this->Boxes[2 * Dim * static_cast<std::size_t>(items[i].Cell) + 2 * axis]);
    order[i] = static_cast<std::uint32_t>(i);
  }
  radixSort(keys, keys2, order, order2, n);
  LargeArray<WorkItem> sorted(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    sorted[i] = items[order[i]];
  }
  sorted.reserve(items.capacity());
  items.swap(sorted);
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
  // The partitions keep the items' order, and build() orders them by their low
  // end on axis 1, so on that axis the low ends come sorted: then only the
  // high ends are sorted and merged with them, half the sorting.
  const std::size_t n = end - begin;
  const std::size_t rankBase = this->RankWork.size();
  this->RankWork.resize(rankBase + 2 * n);
  bool lowSorted = axis > 0;
  for (std::size_t k = begin + 1; k < end && lowSorted; ++k)
  {
    lowSorted = this->Work[k - 1].Lo <= this->Work[k].Lo;
  }
  if (lowSorted)
  {
    this->MergeScratch.resize(2 * n);
    float* lows = this->MergeScratch.data();
    float* highs = lows + n;
    for (std::size_t k = 0; k < n; ++k)
    {
      lows[k] = this->Work[begin + k].Lo;
      highs[k] = this->Work[begin + k].Hi;
    }
    sortFloats(highs, n, this->SortScratch);
    std::merge(lows, highs, highs, highs + n, this->RankWork.data() + rankBase);
  }
  else
  {
    float* ranks = this->RankWork.data() + rankBase;
    for (std::size_t k = begin; k < end; ++k)
    {
      *ranks++ = this->Work[k].Lo;
      *ranks++ = this->Work[k].Hi;
    }
    sortFloats(this->RankWork.data() + rankBase, 2 * n, this->SortScratch);
  }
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
  // Partition: boxes covering the whole node move to the front of the range;
  // the left and right lists go on top of the stack. One pass counts, a second
  // writes; both keep the items' order, so a level's items stay sorted by
  // their low end on the next axis (see buildLevel).
  auto covers = [from, to](const WorkItem& item) { return item.Lo <= from && item.Hi >= to; };
  std::size_t leftCount = 0;
  std::size_t rightCount = 0;
  for (std::size_t k = begin; k < end; ++k)
  {
    const WorkItem item = this->Work[k];
    const bool passed = !covers(item);
    leftCount += passed && item.Lo <= split;
    rightCount += passed && item.Hi >= split;
  }
  // The lists are written without a branch: every passed item goes to the
  // next slot of both, and a slot counts only if the item belongs there, so
  // each list is followed by one spare slot that the last items may overwrite.
  const std::size_t leftBegin = this->Work.size();
  const std::size_t rightBegin = leftBegin + leftCount + 1;
  const std::size_t rightEnd = rightBegin + rightCount;
  this->Work.resize(rightEnd + 1);
  std::size_t keep = begin;
  {
    WorkItem* w = this->Work.data();
    WorkItem* left = w + leftBegin;
    WorkItem* right = w + rightBegin;
    for (std::size_t k = begin; k < end; ++k)
    {
      const WorkItem item = w[k];
      if (covers(item))
      {
        w[keep++] = item; // stored here, not below; keep <= k
        continue;
      }
      *left = item;
      left += item.Lo <= split;
      *right = item;
      right += item.Hi >= split;
    }
  }
  // Depth-first: the left child comes right after its parent; this node's own
  // subtree on the next axis goes after both children.
  this->buildNode(axis, rankCount, lo, mid, leftBegin, leftBegin + leftCount, partial);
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
