#include "Common/LargeArray.h"
#include "Location/SegmentTree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

namespace
{
// Boxes of very different sizes (graded), some degenerate, some sharing
// coordinates exactly, and query points on box faces and corners.
template <int Dim>
void checkAgainstBruteForce(unsigned seed, int count)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> boxes(2 * Dim * count);
  for (int c = 0; c < count; ++c)
  {
    for (int a = 0; a < Dim; ++a)
    {
      const double center = std::pow(u(rng), 3.0); // crowded near 0
      const double width = (c % 17 == 0) ? 0.0 : std::pow(10.0, -4.0 * u(rng)) * 0.05;
      double lo = center - width;
      double hi = center + width;
      if (c % 5 == 0)
      {
        lo = std::round(lo * 64) / 64; // shared coordinates
        hi = std::max(lo, std::round(hi * 64) / 64);
      }
      boxes[2 * Dim * c + 2 * a] = lo;
      boxes[2 * Dim * c + 2 * a + 1] = hi;
    }
  }
  arm::SegmentTree<Dim> tree;
  tree.build(boxes.data(), count, 0.0);
  EXPECT_GT(tree.memoryBytes(), 0u);
  for (int q = 0; q < 3000; ++q)
  {
    double p[Dim];
    if (q % 3 == 0)
    {
      // A corner or face of some box.
      const int c = static_cast<int>(rng() % count);
      for (int a = 0; a < Dim; ++a)
      {
        p[a] = boxes[2 * Dim * c + 2 * a + (rng() % 2)];
      }
    }
    else
    {
      for (int a = 0; a < Dim; ++a)
      {
        p[a] = std::pow(u(rng), 3.0) * 1.1 - 0.05;
      }
    }
    std::set<int> expected;
    for (int c = 0; c < count; ++c)
    {
      bool in = true;
      for (int a = 0; a < Dim; ++a)
      {
        in = in && p[a] >= boxes[2 * Dim * c + 2 * a] && p[a] <= boxes[2 * Dim * c + 2 * a + 1];
      }
      if (in)
      {
        expected.insert(c);
      }
    }
    std::set<int> found;
    std::vector<int> reported;
    tree.query(p, [&](std::int32_t c) {
      found.insert(c);
      reported.push_back(c);
    });
    // A visitor that returns true stops the query at once: it sees exactly the
    // first k cells of the full report, in the same order.
    if (!reported.empty())
    {
      const std::size_t k = 1 + rng() % reported.size();
      std::vector<int> stopped;
      tree.query(p, [&](std::int32_t c) {
        stopped.push_back(c);
        return stopped.size() == k;
      });
      ASSERT_EQ(stopped, std::vector<int>(reported.begin(), reported.begin() + k));
    }
    // Every box that holds p is reported; boxes grow only by float rounding,
    // so anything else reported must hold p within that rounding.
    for (int c : expected)
    {
      ASSERT_TRUE(found.count(c)) << "box " << c << " missed at query " << q;
    }
    for (int c : found)
    {
      for (int a = 0; a < Dim; ++a)
      {
        const double lo = boxes[2 * Dim * c + 2 * a];
        const double hi = boxes[2 * Dim * c + 2 * a + 1];
        const double slack = 1e-6 * (std::fabs(lo) + std::fabs(hi)) + 1e-30;
        ASSERT_TRUE(p[a] >= lo - slack && p[a] <= hi + slack) << "box " << c << " reported wrongly";
      }
    }
  }
}
} // namespace

TEST(SegmentTree, TwoDimensionsMatchesBruteForce)
{
  checkAgainstBruteForce<2>(11, 4000);
}

TEST(SegmentTree, ThreeDimensionsMatchesBruteForce)
{
  checkAgainstBruteForce<3>(12, 4000);
}

TEST(SegmentTree, SmallAndEmptyInputs)
{
  arm::SegmentTree<2> tree;
  tree.build(nullptr, 0, 0.0);
  const double p[2] = { 0.5, 0.5 };
  int hits = 0;
  tree.query(p, [&](std::int32_t) { ++hits; });
  EXPECT_EQ(hits, 0);
  const double one[4] = { 0, 1, 0, 1 };
  tree.build(one, 1, 0.0);
  tree.query(p, [&](std::int32_t c) { hits += c == 0; });
  EXPECT_EQ(hits, 1);
  const double outside[2] = { 1.5, 0.5 };
  tree.query(outside, [&](std::int32_t) { ++hits; });
  EXPECT_EQ(hits, 1);
}

TEST(SegmentTree, PaddingFindsPointsJustOutside)
{
  const double box[4] = { 0, 1, 0, 1 };
  arm::SegmentTree<2> tree;
  tree.build(box, 1, 0.01);
  const double near[2] = { 1.005, 0.5 };
  const double far[2] = { 1.02, 0.5 };
  int hits = 0;
  tree.query(near, [&](std::int32_t) { ++hits; });
  tree.query(far, [&](std::int32_t) { hits += 10; });
  EXPECT_EQ(hits, 1);
}

TEST(LargeArray, LargeBlocksAreHugePageAlignedAndReleased)
{
  arm::LargeArray<std::int32_t> small(100, 7);
  EXPECT_EQ(small[99], 7);
  arm::LargeArray<std::int32_t> large(3 << 20, 5); // 12 MB
  EXPECT_EQ(large.front(), 5);
  EXPECT_EQ(large.back(), 5);
#if defined(__linux__)
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(large.data()) % (std::uintptr_t(2) << 20), 0u);
#endif
  arm::release(large);
  EXPECT_EQ(large.capacity(), 0u); // `large = {}` would keep it
}
