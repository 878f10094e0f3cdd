// The advancing front's work list: faces by increasing key (the face's length,
// times four for each failed attempt, so failed faces wait for the rest).
//
// Two orders, chosen when the run starts:
// - Exact (graded size fields): shortest key first, ties by smaller face id.
//   On graded meshes the order decides where fronts of different sizes meet;
//   a coarser order (keys in buckets 4% wide, newest first) lowered the graded
//   contraction's mean quality from 0.985 to 0.982 and the graded strip's from
//   0.982 to 0.976.
// - Bucketed (sizes within a factor 2): keys in buckets 2^(1/32) wide, the newest
//   face of the lowest bucket first. In a uniform field the face lengths differ
//   little, so exact order buys nothing, while taking the newest face
//   keeps the front working where it just was, as the paper's spiral does: the
//   trees, points and faces it touches are still in cache. On the 1e6-triangle
//   square the whole run is about 1.35x faster than with the exact order (a
//   binary heap over 1.5 million faces misses the cache on every pop); the
//   uniform Data shapes' quality moves both ways by less than 0.001 in mean
//   (squares up, the circle and L-shape down).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace arm
{

class FaceQueue
{
public:
  using Work = std::pair<double, std::int32_t>;
  static constexpr double BucketsPerOctave = 32.0;

  /// Exact order, or buckets over keys in [lo, hi] (keys outside share the
  /// first or last bucket; 0 < lo < hi).
  void reset(bool bucketed, double lo = 1.0, double hi = 2.0)
  {
    this->Bucketed = bucketed;
    this->Heap.clear();
    this->Buckets.clear();
    this->Count = 0;
    if (bucketed)
    {
      this->LogLo = std::log2(lo);
      const double octaves = std::max(1.0, std::log2(hi) - this->LogLo);
      this->Buckets.resize(static_cast<std::size_t>(std::ceil(octaves * BucketsPerOctave)) + 1);
      this->Lowest = this->Buckets.size();
    }
  }

  void push(double key, std::int32_t face)
  {
    ++this->Count;
    if (!this->Bucketed)
    {
      this->Heap.emplace_back(key, face);
      std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<Work>());
      return;
    }
    const std::size_t b = this->bucketOf(key);
    this->Buckets[b].emplace_back(key, face);
    this->Lowest = std::min(this->Lowest, b);
  }

  bool empty() const { return this->Count == 0; }

  /// Removes and returns the next entry; the queue must not be empty.
  Work pop()
  {
    --this->Count;
    if (!this->Bucketed)
    {
      std::pop_heap(this->Heap.begin(), this->Heap.end(), std::greater<Work>());
      const Work w = this->Heap.back();
      this->Heap.pop_back();
      return w;
    }
    std::vector<Work>& bucket = this->lowestBucket();
    const Work w = bucket.back();
    bucket.pop_back();
    return w;
  }

  /// No entry has a smaller key (exact: the next entry's key; bucketed: the
  /// lower end of its bucket). Infinite when empty.
  double shortest()
  {
    if (this->Count == 0)
    {
      return HUGE_VAL;
    }
    if (!this->Bucketed)
    {
      return this->Heap.front().first;
    }
    this->lowestBucket();
    return this->Lowest == 0
      ? 0.0
      : std::exp2(this->LogLo + static_cast<double>(this->Lowest) / BucketsPerOctave);
  }

private:
  std::size_t bucketOf(double key) const
  {
    const double x = (std::log2(key) - this->LogLo) * BucketsPerOctave;
    const auto last = static_cast<double>(this->Buckets.size() - 1);
    // Also sends a NaN key to the first bucket.
    return !(x > 0.0) ? 0 : (x >= last ? this->Buckets.size() - 1 : static_cast<std::size_t>(x));
  }

  // Count > 0: some bucket at or above Lowest holds an entry.
  std::vector<Work>& lowestBucket()
  {
    while (this->Buckets[this->Lowest].empty())
    {
      ++this->Lowest;
    }
    return this->Buckets[this->Lowest];
  }

  bool Bucketed = false;
  std::vector<Work> Heap;
  std::vector<std::vector<Work>> Buckets;
  std::size_t Lowest = 0;
  std::size_t Count = 0;
  double LogLo = 0.0;
};

} // namespace arm
