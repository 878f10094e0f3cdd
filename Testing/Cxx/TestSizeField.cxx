#include "SizeField.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

TEST(SizeField, MatchesBruteForceConeField)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<arm::Vec2> points;
  std::vector<double> sizes;
  for (int i = 0; i < 500; ++i)
  {
    // Clustered sources with sizes over three decades.
    const double x = i % 2 ? 0.1 * u(rng) : u(rng);
    points.push_back({ x, u(rng) });
    sizes.push_back(std::pow(10.0, -3.0 * u(rng)));
  }
  const double g = 1.3;
  const double hMax = 0.5;
  const arm::SizeField field(points, sizes, g, hMax);
  for (int q = 0; q < 2000; ++q)
  {
    const arm::Vec2 x{ 1.4 * u(rng) - 0.2, 1.4 * u(rng) - 0.2 };
    double expected = hMax;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      expected = std::min(expected, sizes[i] + (g - 1.0) * arm::dist(x, points[i]));
    }
    ASSERT_DOUBLE_EQ(field(x), expected) << "at (" << x.x << ", " << x.y << ")";
  }
}

TEST(SizeField, NoSourcesGivesTheCap)
{
  const arm::SizeField field({}, {}, 1.2, 0.3);
  EXPECT_EQ(field({ 5.0, -2.0 }), 0.3);
}
