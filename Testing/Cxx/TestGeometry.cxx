#include "Common/Geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace
{
// Exact reference: every coordinate used below is an integer multiple of 2^-53
// below 32, so scaled to integers the determinant fits in 128 bits.
int referenceOrient(arm::Vec2 a, arm::Vec2 b, arm::Vec2 c)
{
  auto scaled = [](double v) { return static_cast<__int128>(std::ldexp(v, 53)); };
  const __int128 ax = scaled(a.x), ay = scaled(a.y), bx = scaled(b.x), by = scaled(b.y),
                 cx = scaled(c.x), cy = scaled(c.y);
  const __int128 det = (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}
} // namespace

TEST(Geometry, OrientIsExactNearCollinearPoints)
{
  // Kettner et al.'s classic failure case for naive orientation: a point within
  // a few ulps of the line through (12, 12) and (24, 24).
  const double ulp = std::ldexp(1.0, -53);
  int mismatches = 0;
  int zeros = 0;
  for (int i = 0; i < 64; ++i)
  {
    for (int j = 0; j < 64; ++j)
    {
      const arm::Vec2 p{ 0.5 + i * ulp, 0.5 + j * ulp };
      const arm::Vec2 q{ 12.0, 12.0 };
      const arm::Vec2 r{ 24.0, 24.0 };
      const int expected = referenceOrient(p, q, r);
      zeros += expected == 0;
      mismatches += arm::orient(p, q, r) != expected;
      mismatches += arm::orient(q, r, p) != expected;
      mismatches += arm::orient(r, q, p) != -expected;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(zeros, 0); // the grid does contain exactly collinear points
}

TEST(Geometry, OrientBasicCases)
{
  EXPECT_EQ(arm::orient({ 0, 0 }, { 1, 0 }, { 0, 1 }), 1);
  EXPECT_EQ(arm::orient({ 0, 0 }, { 1, 0 }, { 0, -1 }), -1);
  EXPECT_EQ(arm::orient({ 0, 0 }, { 1, 1 }, { 3, 3 }), 0);
  EXPECT_EQ(arm::orient({ 0.1, 0.1 }, { 0.3, 0.3 }, { 0.7, 0.7 }),
    referenceOrient({ 0.1, 0.1 }, { 0.3, 0.3 }, { 0.7, 0.7 }));
}

TEST(Geometry, SegmentIntersection)
{
  EXPECT_TRUE(arm::segmentsIntersect({ 0, 0 }, { 1, 1 }, { 0, 1 }, { 1, 0 }));
  EXPECT_FALSE(arm::segmentsIntersect({ 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 }));
  // Touching at an end point and collinear overlap count as intersecting.
  EXPECT_TRUE(arm::segmentsIntersect({ 0, 0 }, { 1, 0 }, { 0.5, 0 }, { 0.5, 1 }));
  EXPECT_TRUE(arm::segmentsIntersect({ 0, 0 }, { 2, 0 }, { 1, 0 }, { 3, 0 }));
  EXPECT_FALSE(arm::segmentsIntersect({ 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }));
  // A point one ulp off the segment does not touch it.
  const double y = std::nextafter(0.0, 1.0);
  EXPECT_FALSE(arm::segmentsIntersect({ 0, 0 }, { 1, 0 }, { 0.5, y }, { 0.5, 1 }));
}

TEST(Geometry, QualityMeasures)
{
  const double s = std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(arm::radiusRatio({ 0, 0 }, { 1, 0 }, { 0.5, s }), 1.0, 1e-12);
  EXPECT_NEAR(arm::minAngleDeg({ 0, 0 }, { 1, 0 }, { 0.5, s }), 60.0, 1e-9);
  EXPECT_NEAR(arm::minAngleDeg({ 0, 0 }, { 1, 0 }, { 0, 1 }), 45.0, 1e-9);
  // Right isosceles: r = (2 - sqrt 2)/2, R = sqrt(2)/2.
  EXPECT_NEAR(arm::radiusRatio({ 0, 0 }, { 1, 0 }, { 0, 1 }), 2.0 * (2.0 - std::sqrt(2.0)) / 2.0 / (std::sqrt(2.0) / 2.0), 1e-12);
  EXPECT_EQ(arm::radiusRatio({ 0, 0 }, { 1, 0 }, { 2, 0 }), 0.0);
}

// minAngleDeg takes the angle opposite the shortest side only; on random
// triangles, flat ones and ones with a repeated point it must agree with the
// smallest of the three angles, each from its law-of-cosines value.
TEST(Geometry, MinAngleIsTheSmallestOfTheThree)
{
  auto angleAt = [](arm::Vec2 p, arm::Vec2 q, arm::Vec2 r) {
    const double a = arm::dist(q, r);
    const double b = arm::dist(p, r);
    const double c = arm::dist(p, q);
    if (b == 0.0 || c == 0.0)
    {
      return 0.0;
    }
    return std::acos(std::clamp((b * b + c * c - a * a) / (2.0 * b * c), -1.0, 1.0)) * 180.0 / M_PI;
  };
  std::uint64_t state = 12345;
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 20000; ++k)
  {
    const arm::Vec2 a{ next(), next() };
    const arm::Vec2 b{ next(), next() };
    arm::Vec2 c{ next(), next() };
    if (k % 4 == 1)
    {
      c = a + next() * (b - a) + arm::Vec2{ 1e-3 * next(), 0.0 }; // nearly flat
    }
    const double expected = std::min({ angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b) });
    EXPECT_NEAR(arm::minAngleDeg(a, b, c), expected, 1e-6) << k;
  }
  EXPECT_EQ(arm::minAngleDeg({ 0, 0 }, { 0, 0 }, { 1, 1 }), 0.0);
  EXPECT_EQ(arm::minAngleDeg({ 0, 0 }, { 1, 0 }, { 3, 0 }), 0.0);
}
