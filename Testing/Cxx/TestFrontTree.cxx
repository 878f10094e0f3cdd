#include "Meshing/Front/FrontTree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

TEST(FrontTree, RangeQueryMatchesBruteForceUnderInsertAndErase)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 1.0);
  arm::FrontTree tree;
  struct Item
  {
    double X, Y;
    bool Live;
  };
  std::vector<Item> items;
  std::vector<std::int32_t> answer;
  for (int step = 0; step < 20000; ++step)
  {
    const int action = static_cast<int>(rng() % 3);
    if (action < 2 || items.empty())
    {
      // Coordinates on a coarse lattice too, so ties on x or y are common.
      const double x = (step % 5 == 0) ? std::floor(coord(rng) * 10) / 10 : coord(rng);
      const double y = (step % 7 == 0) ? std::floor(coord(rng) * 10) / 10 : coord(rng);
      tree.insert(static_cast<std::int32_t>(items.size()), x, y);
      items.push_back({ x, y, true });
    }
    else
    {
      // Erasing a face that is gone already must change nothing.
      const auto k = rng() % items.size();
      tree.erase(static_cast<std::int32_t>(k));
      items[k].Live = false;
    }
    if (step % 50 == 0)
    {
      const double x0 = coord(rng), y0 = coord(rng);
      const double x1 = x0 + 0.2 * coord(rng), y1 = y0 + 0.2 * coord(rng);
      tree.rangeQuery(x0, x1, y0, y1, answer);
      std::vector<std::int32_t> expected;
      for (std::size_t k = 0; k < items.size(); ++k)
      {
        if (items[k].Live && items[k].X >= x0 && items[k].X <= x1 && items[k].Y >= y0 &&
          items[k].Y <= y1)
        {
          expected.push_back(static_cast<std::int32_t>(k));
        }
      }
      ASSERT_EQ(answer, expected) << "at step " << step;
    }
  }
  const auto live = std::count_if(items.begin(), items.end(), [](const Item& i) { return i.Live; });
  EXPECT_EQ(tree.size(), static_cast<std::size_t>(live));
}

// Faces inserted in sorted order, the worst case for a tree that does not
// rebalance (it would become a list as deep as the front), then half erased:
// both trees stay within the AVL bound of 1.44 log2(n + 2), and queries still
// match a brute force.
TEST(FrontTree, StaysBalancedUnderSortedInsertsAndErases)
{
  arm::FrontTree tree;
  const int n = 100000;
  for (int f = 0; f < n; ++f)
  {
    tree.insert(f, f * 1e-5, 1.0 - f * 1e-5);
  }
  auto bound = [](std::size_t count) { return 1.4405 * std::log2(static_cast<double>(count) + 2.0); };
  EXPECT_LE(tree.height(), bound(tree.size()));
  EXPECT_GE(tree.height(), std::log2(static_cast<double>(n)));
  for (int f = 0; f < n; f += 2)
  {
    tree.erase(f);
  }
  EXPECT_EQ(tree.size(), static_cast<std::size_t>(n / 2));
  EXPECT_LE(tree.height(), bound(tree.size()));
  std::vector<std::int32_t> answer;
  tree.rangeQuery(0.1, 0.2, 0.0, 1.0, answer);
  std::vector<std::int32_t> expected;
  for (int f = 1; f < n; f += 2)
  {
    if (f * 1e-5 >= 0.1 && f * 1e-5 <= 0.2)
    {
      expected.push_back(f);
    }
  }
  EXPECT_EQ(answer, expected);
  for (int f = 1; f < n; f += 2)
  {
    tree.erase(f);
  }
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_EQ(tree.height(), 0);
  tree.rangeQuery(0.0, 1.0, 0.0, 1.0, answer);
  EXPECT_TRUE(answer.empty());
}

// Each face next to the one before, as the front makes them: insertion walks
// the thread from the last inserted node, either way, through ties on the
// lattice, and falls back to a descent from the root when the walk is long.
TEST(FrontTree, InsertsNearTheLastOneMatchBruteForce)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(-0.02, 0.02);
  arm::FrontTree tree;
  std::vector<std::array<double, 2>> at;
  std::vector<char> live;
  double x = 0.5, y = 0.5;
  std::vector<std::int32_t> answer;
  for (int k = 0; k < 30000; ++k)
  {
    x = std::clamp(x + step(rng), 0.0, 1.0);
    y = std::clamp(y + step(rng), 0.0, 1.0);
    if (k % 97 == 0)
    {
      x = std::uniform_real_distribution<double>(0.0, 1.0)(rng); // a jump
    }
    const double qx = (k % 3 == 0) ? std::round(x * 50) / 50 : x; // ties
    tree.insert(static_cast<std::int32_t>(at.size()), qx, y);
    at.push_back({ qx, y });
    live.push_back(1);
    if (k % 2 == 1)
    {
      const auto gone = rng() % at.size();
      tree.erase(static_cast<std::int32_t>(gone));
      live[gone] = 0;
    }
    if (k % 100 == 0)
    {
      const double x0 = x - 0.05, y0 = y - 0.05;
      tree.rangeQuery(x0, x0 + 0.1, y0, y0 + 0.1, answer);
      std::vector<std::int32_t> expected;
      for (std::size_t f = 0; f < at.size(); ++f)
      {
        if (live[f] && at[f][0] >= x0 && at[f][0] <= x0 + 0.1 && at[f][1] >= y0 && at[f][1] <= y0 + 0.1)
        {
          expected.push_back(static_cast<std::int32_t>(f));
        }
      }
      ASSERT_EQ(answer, expected) << "after " << k << " inserts";
    }
  }
  EXPECT_LE(tree.height(), 1.4405 * std::log2(static_cast<double>(tree.size()) + 2.0));
}
