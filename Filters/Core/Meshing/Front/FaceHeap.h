// The advancing front's work list (see FaceHeap).
#pragma once

#include "Common/LargeArray.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace arm
{

// The work list: the active faces by key, smallest first (ties by index), in
// a binary heap that holds each active face once and knows where it sits, so
// a face leaves it as soon as the front removes it. The heap thus stays as
// small as the front and in cache; a heap with lazy deletion would hold every
// face ever made, most of them removed long before they reach the top, and
// popping those is a visible share of the run (see docs/design.md).
class FaceHeap
{
public:
  void reserveFaces(std::size_t n) { this->Slot.reserve(n); }
  bool empty() const { return this->Heap.empty(); }
  std::int32_t top() const { return this->Heap[0].Face; }
  double topKey() const { return this->Heap[0].Key; }

  /// Adds face f (not in the heap) with its key.
  void push(std::int32_t f, double key)
  {
    if (static_cast<std::size_t>(f) >= this->Slot.size())
    {
      this->Slot.resize(static_cast<std::size_t>(f) + 1, -1);
    }
    this->Heap.push_back({ key, f });
    this->siftUp(this->Heap.size() - 1);
  }

  /// Removes face f, which is in the heap.
  void remove(std::int32_t f)
  {
    const auto i = static_cast<std::size_t>(this->Slot[f]);
    this->Slot[f] = -1;
    const Entry last = this->Heap.back();
    this->Heap.pop_back();
    if (i < this->Heap.size())
    {
      this->place(i, last);
      this->siftUp(i);
      this->siftDown(static_cast<std::size_t>(this->Slot[last.Face]));
    }
  }

  /// A new key for face f, which is in the heap.
  void update(std::int32_t f, double key)
  {
    const auto i = static_cast<std::size_t>(this->Slot[f]);
    this->Heap[i].Key = key;
    this->siftUp(i);
    this->siftDown(static_cast<std::size_t>(this->Slot[f]));
  }

private:
  struct Entry
  {
    double Key;
    std::int32_t Face;
  };
  static bool before(const Entry& a, const Entry& b)
  {
    return a.Key < b.Key || (a.Key == b.Key && a.Face < b.Face);
  }
  void place(std::size_t i, const Entry& e)
  {
    this->Heap[i] = e;
    this->Slot[e.Face] = static_cast<std::int32_t>(i);
  }
  void siftUp(std::size_t i)
  {
    const Entry e = this->Heap[i];
    while (i > 0 && before(e, this->Heap[(i - 1) / 2]))
    {
      this->place(i, this->Heap[(i - 1) / 2]);
      i = (i - 1) / 2;
    }
    this->place(i, e);
  }
  void siftDown(std::size_t i)
  {
    const Entry e = this->Heap[i];
    const std::size_t n = this->Heap.size();
    for (;;)
    {
      std::size_t child = 2 * i + 1;
      if (child >= n)
      {
        break;
      }
      if (child + 1 < n && before(this->Heap[child + 1], this->Heap[child]))
      {
        ++child;
      }
      if (!before(this->Heap[child], e))
      {
        break;
      }
      this->place(i, this->Heap[child]);
      i = child;
    }
    this->place(i, e);
  }

  std::vector<Entry> Heap;
  LargeArray<std::int32_t> Slot; // per face: its index in Heap, -1 when not in it
};

} // namespace arm
