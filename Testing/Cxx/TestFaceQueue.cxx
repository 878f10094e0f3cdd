#include "FaceQueue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace
{
using Work = arm::FaceQueue::Work;

// Keys from a few values, so that ties are common, and from a continuum.
double randomKey(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return rng() % 3 == 0 ? 0.5 + 0.125 * static_cast<double>(rng() % 4) : 0.3 + u(rng);
}
} // namespace

TEST(FaceQueue, ExactOrderIsShortestFirstThenSmallestId)
{
  std::mt19937 rng(11);
  arm::FaceQueue queue;
  queue.reset(false);
  std::vector<Work> pending;
  std::int32_t id = 0;
  for (int step = 0; step < 20000; ++step)
  {
    if (pending.empty() || rng() % 3 != 0)
    {
      const Work w{ randomKey(rng), id++ };
      queue.push(w.first, w.second);
      pending.push_back(w);
      continue;
    }
    const auto smallest = std::min_element(pending.begin(), pending.end());
    EXPECT_EQ(queue.shortest(), smallest->first);
    const Work got = queue.pop();
    EXPECT_EQ(got, *smallest);
    pending.erase(smallest);
  }
  EXPECT_FALSE(queue.empty());
  while (!pending.empty())
  {
    const auto smallest = std::min_element(pending.begin(), pending.end());
    EXPECT_EQ(queue.pop(), *smallest);
    pending.erase(smallest);
  }
  EXPECT_TRUE(queue.empty());
  EXPECT_EQ(queue.shortest(), HUGE_VAL);
}

TEST(FaceQueue, BucketedOrderIsLowestBucketFirstThenNewest)
{
  std::mt19937 rng(5);
  const double lo = 0.25;
  const double hi = 64.0;
  arm::FaceQueue queue;
  queue.reset(true, lo, hi);
  auto bucket = [&](double key) {
    const double x = (std::log2(key) - std::log2(lo)) * arm::FaceQueue::BucketsPerOctave;
    const double last = std::ceil((std::log2(hi) - std::log2(lo)) * arm::FaceQueue::BucketsPerOctave);
    return static_cast<long>(std::clamp(std::floor(x), 0.0, last));
  };
  std::vector<Work> pending; // in push order
  std::int32_t id = 0;
  for (int step = 0; step < 20000; ++step)
  {
    if (pending.empty() || rng() % 3 != 0)
    {
      // Some keys outside [lo, hi]: they share the end buckets.
      const double key = step % 50 == 0 ? 1e-3 : (step % 70 == 0 ? 1e4 : randomKey(rng) * 4.0);
      queue.push(key, id);
      pending.push_back({ key, id++ });
      continue;
    }
    // Expected: of the lowest bucket, the entry pushed last.
    long lowest = bucket(pending.front().first);
    for (const Work& w : pending)
    {
      lowest = std::min(lowest, bucket(w.first));
    }
    auto expected = pending.end();
    for (auto it = pending.begin(); it != pending.end(); ++it)
    {
      if (bucket(it->first) == lowest)
      {
        expected = it;
      }
    }
    const double bound = queue.shortest();
    for (const Work& w : pending)
    {
      EXPECT_LE(bound, w.first);
    }
    const Work got = queue.pop();
    EXPECT_EQ(got, *expected) << "at step " << step;
    pending.erase(expected);
  }
  while (!pending.empty())
  {
    queue.pop();
    pending.pop_back();
  }
  EXPECT_TRUE(queue.empty());
}
