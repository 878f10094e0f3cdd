#include "Meshing/Front/FaceHeap.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <utility>

// Random pushes of new faces, removals and key updates of faces in the heap,
// with many equal keys: after every step the top is the smallest (key, face)
// pair of a brute-force set of the faces in the heap.
TEST(FaceHeap, TopIsTheSmallestKeyAfterRandomPushesRemovalsAndUpdates)
{
  std::mt19937 rng(7);
  arm::FaceHeap heap;
  std::set<std::pair<double, std::int32_t>> reference;
  std::map<std::int32_t, double> keyOf;
  std::int32_t nextFace = 0;
  for (int step = 0; step < 200000; ++step)
  {
    const unsigned op = rng() % 10;
    if (op < 5 || keyOf.empty())
    {
      const double key = static_cast<double>(rng() % 50); // ties are common
      heap.push(nextFace, key);
      reference.insert({ key, nextFace });
      keyOf[nextFace] = key;
      ++nextFace;
    }
    else
    {
      // A face in the heap: the top one or one picked at random.
      auto it = keyOf.begin();
      std::advance(it, static_cast<long>(rng() % std::min<std::size_t>(keyOf.size(), 64)));
      const std::int32_t f = op == 9 ? reference.begin()->second : it->first;
      reference.erase({ keyOf[f], f });
      if (op < 8)
      {
        heap.remove(f);
        keyOf.erase(f);
      }
      else
      {
        const double key = keyOf[f] * 4.0 + 1.0; // as a failed face's key grows
        heap.update(f, key);
        reference.insert({ key, f });
        keyOf[f] = key;
      }
    }
    ASSERT_EQ(heap.empty(), reference.empty()) << "step " << step;
    if (!reference.empty())
    {
      ASSERT_EQ(heap.top(), reference.begin()->second) << "step " << step;
      ASSERT_EQ(heap.topKey(), reference.begin()->first) << "step " << step;
    }
  }
  // Draining by removing the top yields the faces in order.
  while (!reference.empty())
  {
    ASSERT_EQ(heap.top(), reference.begin()->second);
    heap.remove(heap.top());
    reference.erase(reference.begin());
  }
  EXPECT_TRUE(heap.empty());
}
