#include "Meshing/Sizes/SizeField.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
// The field's definition, source by source: min(hMax, min_i h_i + (g - 1) d_i).
double bruteForceCones(const std::vector<arm::Vec2>& points, const std::vector<double>& sizes,
  double g, double hMax, arm::Vec2 x)
{
  double h = hMax;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    h = std::min(h, sizes[i] + (g - 1.0) * arm::dist(x, points[i]));
  }
  return h;
}
} // namespace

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
    ASSERT_DOUBLE_EQ(field(x), bruteForceCones(points, sizes, g, hMax, x))
      << "at (" << x.x << ", " << x.y << ")";
  }
}

// With floor sources the field is max(the cone field, max_j F_j - (g - 1) d_j).
TEST(SizeField, FloorMatchesBruteForce)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<arm::Vec2> points;
  std::vector<double> sizes;
  for (int i = 0; i < 300; ++i)
  {
    points.push_back({ u(rng), u(rng) });
    sizes.push_back(std::pow(10.0, -3.0 * u(rng)));
  }
  std::vector<arm::Vec2> floorPoints;
  std::vector<double> floorSizes;
  for (int i = 0; i < 100; ++i)
  {
    floorPoints.push_back({ u(rng), 0.2 * u(rng) }); // along one side
    floorSizes.push_back(0.3 * u(rng));
  }
  const double g = 1.25;
  const double hMax = 0.2;
  arm::SizeField field(points, sizes, g, hMax);
  field.setFloor(floorPoints, floorSizes);
  EXPECT_FALSE(field.uniform());
  EXPECT_DOUBLE_EQ(field.maxSize(), *std::max_element(floorSizes.begin(), floorSizes.end()));
  int raised = 0;
  for (int q = 0; q < 2000; ++q)
  {
    const arm::Vec2 x{ 1.4 * u(rng) - 0.2, 1.4 * u(rng) - 0.2 };
    const double cone = bruteForceCones(points, sizes, g, hMax, x);
    double floor = 0.0;
    for (std::size_t j = 0; j < floorPoints.size(); ++j)
    {
      floor = std::max(floor, floorSizes[j] - (g - 1.0) * arm::dist(x, floorPoints[j]));
    }
    raised += floor > cone ? 1 : 0;
    ASSERT_DOUBLE_EQ(field.floorAt(x), floor) << "at (" << x.x << ", " << x.y << ")";
    ASSERT_DOUBLE_EQ(field(x), std::max(cone, floor)) << "at (" << x.x << ", " << x.y << ")";
  }
  EXPECT_GT(raised, 100); // the floor matters at many of the points
}

TEST(SizeField, NoSourcesGivesTheCap)
{
  const arm::SizeField field({}, {}, 1.2, 0.3);
  EXPECT_EQ(field({ 5.0, -2.0 }), 0.3);
}

// A boundary graded by the field itself: each node's size lies on its finer
// neighbour's cone (the sources the field drops), plus coincident sources of
// one size (which must not remove each other) and a corner of two such edges.
TEST(SizeField, GradedChainsAndCoincidentSourcesMatchBruteForce)
{
  const double g = 1.005;
  const double hMax = 0.01;
  std::vector<arm::Vec2> points;
  std::vector<double> sizes;
  for (const arm::Vec2 direction : { arm::Vec2{ 1.0, 0.0 }, arm::Vec2{ 0.0, 1.0 } })
  {
    double s = 4e-6;
    for (double d = 0.0; d < 1.0; d += s, s = std::min(s * g, hMax))
    {
      points.push_back(d * direction);
      sizes.push_back(s);
    }
  }
  // The corner is in both chains already; two more copies at another point.
  points.push_back({ 0.7, 0.7 });
  sizes.push_back(1e-4);
  points.push_back({ 0.7, 0.7 });
  sizes.push_back(1e-4);
  const arm::SizeField field(points, sizes, g, hMax);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int q = 0; q < 2000; ++q)
  {
    // Half the points near the corner, where the chains are finest.
    const double scale = q % 2 ? 0.01 : 1.0;
    const arm::Vec2 x{ scale * u(rng), scale * u(rng) };
    const double expected = bruteForceCones(points, sizes, g, hMax, x);
    ASSERT_NEAR(field(x), expected, 1e-6 * expected) << "at (" << x.x << ", " << x.y << ")";
  }
  EXPECT_NEAR(field({ 0.7, 0.7 }), 1e-4, 1e-12);
}

// A boundary split into a whole number of edges has sizes a little below the
// one asked: within 1% the field is that one size everywhere (the front's
// uniform path); 2% below it, the sources shape the field.
TEST(SizeField, SourcesWithinOnePercentOfTheCapAreOneSize)
{
  const std::vector<arm::Vec2> points = { { 0.0, 0.0 }, { 1.0, 0.0 } };
  const arm::SizeField nearly(points, { 0.0998, 0.1 }, 1.25, 0.1);
  EXPECT_TRUE(nearly.uniform());
  EXPECT_EQ(nearly({ 0.0, 0.0 }), 0.1);
  EXPECT_EQ(nearly.minSize(), 0.1);
  const arm::SizeField graded(points, { 0.098, 0.1 }, 1.25, 0.1);
  EXPECT_FALSE(graded.uniform());
  EXPECT_DOUBLE_EQ(graded({ 0.0, 0.0 }), 0.098);
}
