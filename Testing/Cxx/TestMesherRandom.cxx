// Hundreds of random star-shaped polygons with random circular holes and random
// vertex sizes; every mesh must pass the validity checker.
#include "MesherCases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <string>

namespace
{
armtest::Shape randomShape(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  armtest::Shape s;
  // Either angles jittered around an even spacing, or fully random angles that
  // give thin spikes and gaps wider than pi (the polygon is still simple: its
  // vertices are sorted by angle around the origin).
  const int n = 5 + static_cast<int>(rng() % 40);
  const bool spiky = rng() % 2 == 0;
  const std::vector<double> angles = armtest::starAngles(n, spiky, [&] { return u(rng); });
  std::vector<arm::Vec2> outer;
  std::vector<double> sizes;
  const double hBase = 0.03 + 0.1 * u(rng);
  for (double a : angles)
  {
    const double r = 0.6 + 0.4 * u(rng);
    outer.push_back({ r * std::cos(a), r * std::sin(a) });
    sizes.push_back(hBase * (0.3 + 0.7 * u(rng)));
  }
  s.Loops.push_back(outer);
  s.Sizes.push_back(sizes);
  // Holes inside the disc of radius 0.5, which the star always contains when
  // its angular gaps are small; keep them apart from each other.
  bool convexEnough = true;
  for (std::size_t i = 0; i < angles.size(); ++i)
  {
    const double gap = (i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2.0 * M_PI) - angles[i];
    convexEnough = convexEnough && gap < 2.0 * std::acos(0.5 / 0.6);
  }
  if (convexEnough)
  {
    for (const armtest::RandomHole& hole : armtest::randomHoles(rng, hBase))
    {
      s.Loops.push_back(hole.Loop);
      s.Sizes.push_back(std::vector<double>(hole.Loop.size(), hole.Size));
    }
  }
  return s;
}

// The checker's verdict on the mesh of the random shape drawn from `seed`.
std::string validityOfSeed(unsigned seed)
{
  std::mt19937 rng(seed);
  const armtest::Shape shape = randomShape(rng);
  arm::MesherOptions o;
  o.TargetSize = 0.1;
  return armtest::meshAndCheck(shape, o).Validity;
}
} // namespace

TEST(MesherRandom, RandomPolygonsWithHolesAreValid)
{
  const unsigned base = 20261213;
  int failures = 0;
  const char* only = std::getenv("ARM_SEED"); // re-run one case: ARM_SEED=<seed>
#ifndef ARM_RANDOM_CASES
#define ARM_RANDOM_CASES 300
#endif
  for (unsigned k = 0; k < ARM_RANDOM_CASES && failures < 5; ++k)
  {
    const unsigned seed = only ? static_cast<unsigned>(std::atoi(only)) : base + k;
    if (only && k > 0)
    {
      break;
    }
    const std::string validity = validityOfSeed(seed);
    if (!validity.empty())
    {
      ++failures;
      ADD_FAILURE() << "seed " << seed << ": " << validity;
    }
  }
  EXPECT_EQ(failures, 0);
}

// Seeds kept from longer runs of the test above with other bases, each a case
// the front must handle: 779590 is a star with a spike 0.003 wide, whose wall
// a triangle to a candidate far outside the range could cross unseen; the
// candidates stay within the range (Front::tryFace), so none does.
TEST(MesherRandom, HardSeedsFromLongerRunsAreValid)
{
  for (const unsigned seed : { 779590u })
  {
    EXPECT_EQ(validityOfSeed(seed), "") << "seed " << seed;
  }
}

namespace
{
// Near-degenerate input, the kind a fuzzer makes: walls, holes and constraints
// 1e-2 to 1e-12 apart, near-collinear vertices, thin slots, and boundaries kept
// whole whose end sizes are far smaller than their edges. Each case must end
// with a valid mesh or with the front's error naming a face; never with an
// invalid mesh, nor by running to the triangle bound (where a front that
// leaves the domain or crosses a face would spend tens of seconds).
armtest::Shape degenerateShape(std::mt19937& rng, arm::MesherOptions& o)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double gap = std::pow(10.0, -(2.0 + 10.0 * u(rng)));
  armtest::Shape s;
  std::vector<arm::Vec2> outer{ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  switch (rng() % 5)
  {
    case 0: // near-collinear vertices along the bottom
    {
      outer = { { 0, 0 } };
      const int n = 3 + static_cast<int>(rng() % 20);
      for (int i = 1; i < n; ++i)
      {
        outer.push_back({ static_cast<double>(i) / n, (u(rng) - 0.5) * gap });
      }
      outer.insert(outer.end(), { { 1, 0 }, { 1, 1 }, { 0, 1 } });
      break;
    }
    case 1: // a hole next to a wall
      s.Loops.push_back(armtest::rectLoop(gap, 0.3, 0.4, 0.6, true));
      break;
    case 2: // two holes next to each other
      s.Loops.push_back(armtest::rectLoop(0.2, 0.2, 0.5, 0.8, true));
      s.Loops.push_back(armtest::rectLoop(0.5 + gap, 0.3, 0.8, 0.7, true));
      break;
    case 3: // constraints next to a wall and to each other
      s.Constraints = { { { 0.1, gap }, { 0.9, gap } },
        { { 0.2, 0.5 }, { 0.8, 0.5 + gap * u(rng) } }, { { 0.5, 0.5 + 2 * gap }, { 0.5, 0.9 } } };
      break;
    default: // a thin slot
    {
      const double w = std::pow(10.0, -(1.0 + 3.0 * u(rng)));
      outer = { { 0, 0 }, { 1, 0 }, { 1, 0.5 - w }, { 0.3, 0.5 - w }, { 0.3, 0.5 + w },
        { 1, 0.5 + w }, { 1, 1 }, { 0, 1 } };
    }
  }
  s.Loops.insert(s.Loops.begin(), outer);
  o.TargetSize = 0.02 + 0.08 * u(rng);
  o.Gradation = u(rng) < 0.3 ? 1.05 + 0.45 * u(rng) : 1.25;
  o.KeepBoundaryVertices = u(rng) < 0.25;
  if (u(rng) < 0.4)
  {
    for (const auto& loop : s.Loops)
    {
      std::vector<double> sizes;
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        sizes.push_back(o.TargetSize * std::pow(10.0, -u(rng)));
      }
      s.Sizes.push_back(sizes);
    }
  }
  o.Front.MaxTriangles = 400000;
  return s;
}
} // namespace

// With the post-pass and with the front alone. Seed 91 has a constraint
// 1.2e-12 above a wall, a gap too narrow to resolve: walls across such a gap
// are not staggered (docs/design.md, Narrow gaps); staggered, they would make
// the front alone put a point within half the gap of the constraint.
TEST(MesherRandom, NearDegenerateInputMeshesOrStopsAtAFace)
{
  for (const int passes : { 2, 0 })
  {
    int meshed = 0;
    int stopped = 0;
    for (unsigned seed = 1; seed <= 150; ++seed)
    {
      std::mt19937 rng(seed);
      arm::MesherOptions o;
      const armtest::Shape s = degenerateShape(rng, o);
      o.OptimizePasses = passes;
      const armtest::Report r = armtest::meshAndCheck(s, o);
      if (r.Validity.empty())
      {
        ++meshed;
        continue;
      }
      ++stopped;
      EXPECT_NE(r.Validity.find("the mesher failed: the front cannot close at the face ("),
        std::string::npos)
        << "seed " << seed << ", " << passes << " passes: " << r.Validity;
    }
    std::printf("  %d passes: %d meshed, %d stopped at a face\n", passes, meshed, stopped);
    EXPECT_GT(meshed, 100);
  }
}

namespace
{
// A constraint polyline of two to five segments, 0.08-0.28 long, turning by
// bends of 0.3-34 degrees, in the unit square (with a circular hole half the
// time) at random corner, hole and target sizes; empty when it would leave
// the square, cross itself or come within 0.01 of an earlier segment.
armtest::Shape bentConstraintShape(std::mt19937& rng, arm::MesherOptions& o)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  armtest::Shape s;
  s.Loops = { armtest::rectLoop(0, 0, 1, 1, false) };
  s.Sizes = { { 0.02 + 0.08 * u(rng), 0.02 + 0.08 * u(rng), 0.02 + 0.08 * u(rng),
    0.02 + 0.08 * u(rng) } };
  const arm::Vec2 holeCentre{ 0.75, 0.75 };
  const bool hole = u(rng) < 0.5;
  if (hole)
  {
    s.Loops.push_back(armtest::circleLoop(holeCentre.x, holeCentre.y, 0.1, 24, true));
    s.Sizes.push_back(std::vector<double>(24, 0.03 + 0.05 * u(rng)));
  }
  std::vector<arm::Vec2> line{ { 0.15 + 0.3 * u(rng), 0.15 + 0.3 * u(rng) } };
  double direction = 2.0 * M_PI * u(rng);
  const int segments = 2 + static_cast<int>(rng() % 4);
  auto side = [](arm::Vec2 a, arm::Vec2 b, arm::Vec2 c) { return arm::cross(b - a, c - a); };
  for (int k = 0; k < segments; ++k)
  {
    const double length = 0.08 + 0.2 * u(rng);
    const arm::Vec2 p = line.back();
    const arm::Vec2 q{ p.x + length * std::cos(direction), p.y + length * std::sin(direction) };
    bool refused = q.x < 0.05 || q.x > 0.95 || q.y < 0.05 || q.y > 0.95 ||
      (hole && arm::dist(q, holeCentre) < 0.16);
    for (std::size_t i = 0; !refused && i + 2 < line.size(); ++i)
    {
      const arm::Vec2 a = line[i];
      const arm::Vec2 b = line[i + 1];
      refused = (side(a, b, p) * side(a, b, q) <= 0.0 && side(p, q, a) * side(p, q, b) <= 0.0) ||
        arm::distToSegment(q, a, b) < 0.01;
    }
    if (refused)
    {
      break;
    }
    line.push_back(q);
    const double bend = (0.3 + 33.7 * u(rng)) * M_PI / 180.0;
    direction += (u(rng) < 0.5 ? 1.0 : -1.0) * (M_PI - bend);
  }
  if (line.size() >= 2)
  {
    s.Constraints = { line };
  }
  o.TargetSize = 0.03 + 0.07 * u(rng);
  return s;
}
} // namespace

// Sharp bends of cracks are where the post-pass works hardest (corner guards,
// input corners' own angles left out of its smallest angles, nodes sliding
// on the constraint), so every mesh of hundreds of them must be valid, with
// the post-pass and, for every fourth, with the front alone. (The angle bar
// is not asked: hairpin bends below about 3 degrees and features nearer than
// the size miss it, as the README's limits say.)
TEST(MesherRandom, RandomBentConstraintsGiveValidMeshes)
{
  int meshed = 0;
  for (unsigned seed = 1; seed <= 400; ++seed)
  {
    std::mt19937 rng(seed);
    arm::MesherOptions o;
    const armtest::Shape s = bentConstraintShape(rng, o);
    if (s.Constraints.empty())
    {
      continue;
    }
    for (const int passes : { 2, 0 })
    {
      if (passes == 0 && seed % 4 != 0)
      {
        continue;
      }
      o.OptimizePasses = passes;
      const armtest::Report r = armtest::meshAndCheck(s, o);
      EXPECT_EQ(r.Validity, "") << "seed " << seed << ", " << passes << " passes";
      meshed += passes == 2;
    }
  }
  std::printf("  %d constraints meshed\n", meshed);
  EXPECT_GT(meshed, 300);
}
