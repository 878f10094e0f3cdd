// The mesher at sharp corners, narrow gaps and constraints: the angle bars at
// wedges, hole corners and constraint bends, gaps too narrow to resolve,
// cavities, and constraints that almost touch a wall.
#include "MesherBars.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using armtest::circleLoop;
using armtest::expectGoodMesh;
using armtest::rectLoop;
using armtest::Shape;
using armtest::square;
using armtest::withSize;

namespace
{
// Two blocks joined by a channel 0.6 long and w wide, meshed at 0.1: no input
// edge is short, so only the distance across the channel tells the size.
Shape channel(double w)
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 0.2, 0 }, { 0.2, 0.5 - w / 2 }, { 0.8, 0.5 - w / 2 }, { 0.8, 0 },
    { 1, 0 }, { 1, 1 }, { 0.8, 1 }, { 0.8, 0.5 + w / 2 }, { 0.2, 0.5 + w / 2 }, { 0.2, 1 },
    { 0, 1 } } };
  return s;
}
} // namespace

// The walls of a channel 20 times narrower than the size are split to the
// channel's width, as the gap pass sizes them; split at the size asked, the
// channel would hold one row of triangles 20 times longer than high
// (docs/design.md, Narrow gaps).
TEST(Mesher, NarrowChannelIsMeshedAcrossItsWidth)
{
  expectGoodMesh(channel(0.005), withSize(0.1));
}

// Wedges of 10, 5 and 2 degrees, 1 long, at size 0.05: the corner's sides
// face each other across the domain, so from a guard next to the corner on
// the sides are sized to the width between them, and one triangle fills the
// corner; sides that keep the size asked until the width is far below it
// get triangles far below the bar next to the corner (docs/design.md, Sharp
// corners and constraint corners).
TEST(Mesher, SharpWedgesMeetTheAngleBars)
{
  for (const double degrees : { 10.0, 5.0, 2.0 })
  {
    const double t = std::tan(0.5 * degrees * M_PI / 180.0);
    Shape s;
    s.Loops = { { { 0, 0 }, { 1, -t }, { 1.5, -t }, { 1.5, t }, { 1, t } } };
    for (const int passes : { 2, 0 })
    {
      arm::MesherOptions o = withSize(0.05);
      o.OptimizePasses = passes;
      const armtest::Report r = armtest::meshAndCheck(s, o);
      ASSERT_EQ(r.Validity, "") << degrees << " degrees";
      std::printf("  %g degrees, %d passes: %zu triangles, min angle %.2f (shortfall %.2f), "
                  "mean quality %.4f\n",
        degrees, passes, r.Triangles, r.Quality.MinAngle, r.AngleShortfall, r.Quality.MeanQuality);
      // The front alone misses them at 5 degrees (see the README's limits).
      // At 2 degrees it meets them because the wedge's sides are staggered
      // inside their guards too (docs/design.md, Narrow gaps).
      if (passes > 0 || degrees != 5.0)
      {
        EXPECT_LE(r.AngleShortfall, 0.0) << degrees << " degrees";
        EXPECT_GE(r.Quality.MeanQuality, 0.90) << degrees << " degrees";
      }
    }
  }
}

// The same for a hole's corner: a notch of 5 degrees cut into a square hole,
// so the domain reaches into the hole as a sharp wedge. A hole joins the front
// only when the front reaches it, and its corner is filled then; unfilled,
// the front would cut the corner into two triangles of half its angle.
TEST(Mesher, SharpCornerOfAHoleMeetsTheAngleBar)
{
  const double t = 0.3 * std::tan(0.5 * 5.0 * M_PI / 180.0);
  std::vector<arm::Vec2> hole = { { 0.3, 0.3 }, { 0.7, 0.3 }, { 0.7, 0.7 }, { 0.5 + t, 0.7 },
    { 0.5, 0.4 }, { 0.5 - t, 0.7 }, { 0.3, 0.7 } };
  std::reverse(hole.begin(), hole.end());
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), hole };
  for (const int passes : { 2, 0 })
  {
    arm::MesherOptions o = withSize(0.05);
    o.OptimizePasses = passes;
    const armtest::Report r = armtest::meshAndCheck(s, o);
    ASSERT_EQ(r.Validity, "");
    std::printf("  %d passes: min angle %.2f (shortfall %.2f), mean quality %.4f\n", passes,
      r.Quality.MinAngle, r.AngleShortfall, r.Quality.MeanQuality);
    EXPECT_LT(r.AngleShortfall, -1.0) << passes << " passes, min angle " << r.Quality.MinAngle;
    EXPECT_GE(r.Quality.MeanQuality, 0.90) << passes << " passes";
  }
}

// Constraints have the domain on both sides, and their corners are guarded
// too: a bend of a crack, a crack meeting a wall and one meeting a hole's
// corner, each at 10, 8, 5, 3 and 2 degrees. Unguarded, the sides would keep
// the size asked until they are far closer together than that. Guarded, the
// far side's faces along the guards are 1 / angle times longer than the nodes
// after them are apart, a jump the corners' fans (Meshing/Front/CornerFans.cxx)
// take, so the triangles beyond them meet the bar (docs/design.md, Sharp
// corners and constraint corners). With the post-pass every triangle clears
// its bar by 3 degrees, or by 45% of the corner's angle below 6.7 degrees (the
// triangles at the corner, whose bar is half its angle, have about the
// corner's angle; the fans' thin triangles there too): the post-pass's
// smallest angles leave out the corners' own (see MeshOptimizer.h), so the
// triangles around a corner still move.
TEST(Mesher, SharpCornersOfConstraintsMeetTheAngleBars)
{
  for (const double degrees : { 10.0, 8.0, 5.0, 3.0, 2.0 })
  {
    const double t = degrees * M_PI / 180.0;
    Shape bend;
    bend.Loops = { rectLoop(0, 0, 1, 1, false) };
    bend.Constraints = { { { 0.3 + 0.5 * std::cos(t / 2), 0.5 + 0.5 * std::sin(t / 2) },
      { 0.3, 0.5 }, { 0.3 + 0.5 * std::cos(t / 2), 0.5 - 0.5 * std::sin(t / 2) } } };
    Shape wall;
    wall.Loops = { { { 0, 0 }, { 0.2, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } };
    wall.Constraints = { { { 0.2, 0 }, { 0.2 + 0.6 * std::cos(t), 0.6 * std::sin(t) } } };
    Shape hole;
    hole.Loops = { rectLoop(0, 0, 1, 1, false), rectLoop(0.4, 0.4, 0.6, 0.6, true) };
    hole.Constraints = { { { 0.6, 0.4 }, { 0.6 + 0.3 * std::sin(t), 0.4 + 0.3 * std::cos(t) } } };
    const char* names[] = { "bend", "wall", "hole" };
    const Shape* shapes[] = { &bend, &wall, &hole };
    for (int k = 0; k < 3; ++k)
    {
      for (const int passes : { 0, 2 })
      {
        arm::MesherOptions o = withSize(0.05);
        o.OptimizePasses = passes;
        const armtest::Report r = armtest::meshAndCheck(*shapes[k], o);
        ASSERT_EQ(r.Validity, "") << names[k] << ", " << degrees << " degrees";
        std::printf("  %s, %g degrees, %d passes: %zu triangles, min angle %.2f (shortfall %.2f), "
                    "mean quality %.4f\n",
          names[k], degrees, passes, r.Triangles, r.Quality.MinAngle, r.AngleShortfall,
          r.Quality.MeanQuality);
        if (passes > 0) // the front alone: see the README's limits
        {
          EXPECT_LE(r.AngleShortfall, -std::min(3.0, 0.45 * degrees))
            << names[k] << ", " << degrees << " degrees";
          EXPECT_GE(r.Quality.MeanQuality, 0.90) << names[k] << ", " << degrees << " degrees";
        }
      }
    }
  }
}

// A bend whose corner lies nearer to a wall than twice its guard: its guard
// is shortened to half that distance, so the corner is still guarded (an
// unguarded bend's sides keep the size asked until they nearly touch, and get
// triangles near 20 degrees; docs/design.md, Sharp corners and constraint
// corners).
TEST(Mesher, SharpBendsNextToAWallMeetTheAngleBar)
{
  const double t = 4.0 * M_PI / 180.0;
  for (const double x : { 0.08, 0.06, 0.03 })
  {
    Shape s;
    s.Loops = { rectLoop(0, 0, 1, 1, false) };
    s.Constraints = { { { x + 0.5, 0.5 }, { x, 0.5 }, { x + 0.5 * std::cos(t), 0.5 + 0.5 * std::sin(t) } } };
    const armtest::Report r = armtest::meshAndCheck(s, withSize(0.05));
    ASSERT_EQ(r.Validity, "") << "corner at x = " << x;
    EXPECT_LE(r.AngleShortfall, -1.0) << "corner at x = " << x << ", min angle " << r.Quality.MinAngle;
    EXPECT_GE(r.Quality.MeanQuality, 0.90) << "corner at x = " << x;
  }
}

// A V-shaped constraint whose short leg's free end lies about half a size
// from the long leg, with a bend of 13 or 15 degrees. Both-sided corners are
// guarded up to 20 degrees, so the two legs face each other in the gap pass
// and the wedge between them is sized to its width; unguarded, it would keep
// the size asked and the triangles at the free end (where the bar is 30
// degrees, the domain lying all around it) would miss the bar.
TEST(Mesher, BentConstraintsFreeEndNearItsOtherLegMeetsTheAngleBar)
{
  for (const double degrees : { 13.0, 15.0 })
  {
    const double t = degrees * M_PI / 180.0;
    Shape s;
    s.Loops = { rectLoop(0, 0, 1, 1, false) };
    s.Constraints = { { { 0.3, 0.47 }, { 0.3, 0.3 },
      { 0.3 + 0.12 * std::sin(t), 0.3 + 0.12 * std::cos(t) } } };
    const armtest::Report r = armtest::meshAndCheck(s, withSize(0.055));
    ASSERT_EQ(r.Validity, "") << degrees << " degrees";
    EXPECT_LE(r.AngleShortfall, -1.0) << degrees << " degrees, min angle " << r.Quality.MinAngle;
    EXPECT_GE(r.Quality.MeanQuality, 0.90) << degrees << " degrees";
  }
}

// A constraint that doubles back on itself at a 1.3 degree bend, meshed by
// the front alone. A triangle whose side runs along the constraint over one
// of its split nodes (outside only by the rounding of where the split put
// it) would leave three nodes of one straight constraint edge as a cavity
// that only a triangle flat to rounding can fill, covering the edge twice.
// Such flat triangles are refused, and after two failures of a face a point
// within that rounding of a new triangle counts as inside it
// (docs/design.md, Advancing front), so neither can happen.
TEST(Mesher, NodesOfOneStraightEdgeNeverMakeATriangle)
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 0.76231380235608104, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } };
  s.Constraints = { { { 0.76231380235608104, 0 }, { 0.89358286287397803, 0.080874914675127155 },
    { 0.77232443029782005, 0.080972730469082016 }, { 0.94595925325509622, 0.084817846542677294 },
    { 0.69178050520055834, 0.18067779077260598 } } };
  for (const int passes : { 0, 2 })
  {
    arm::MesherOptions o = withSize(0.0677063);
    o.OptimizePasses = passes;
    EXPECT_EQ(armtest::meshAndCheck(s, o).Validity, "") << passes << " passes";
  }
}

// Two random constraints, meshed by the front alone, whose bends leave a gap
// where the size falls to 0.001 next to faces 0.03-0.05 long: the last
// cavities there, a triangle and a quadrilateral, lie beyond the reach of the
// front's candidates. They are closed as a last resort (Front::closeCavity).
TEST(Mesher, CavitiesOfFacesFarLongerThanTheSizeClose)
{
  Shape first;
  first.Loops = { { { 0, 0 }, { 0.14620372510511687, 0 }, { 0.51118486155852227, 0 }, { 1, 0 },
    { 1, 1 }, { 0, 1 } } };
  first.Constraints = { { { 0.35845158198473459, 0.48247359047889815 },
    { 0.36454785401014983, 0.63443673809332612 }, { 0.35622042435756446, 0.30555126804561672 } } };
  Shape second;
  second.Loops = { { { 0, 0 }, { 0.6439736664478195, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } } };
  second.Constraints = { { { 0.2275707562133954, 0.28103524202797031 },
    { 0.084085121775830995, 0.56965887275329297 }, { 0.31634699091161239, 0.35617010318940945 },
    { 0.21978555062379623, 0.44736482628639379 } } };
  const std::pair<const Shape*, double> cases[] = { { &first, 0.0532886 }, { &second, 0.054973 } };
  for (const auto& [shape, h] : cases)
  {
    arm::MesherOptions o = withSize(h);
    o.OptimizePasses = 0;
    EXPECT_EQ(armtest::meshAndCheck(*shape, o).Validity, "") << "size " << h;
  }
}

// A strip whose walls are a gap apart along their whole length: split alike,
// their nodes would face each other in pairs and the strip would fill with
// right triangles, under the bar; one wall is split half a step shifted, so
// the triangles are nearly equilateral. Its end edges are one and a half
// steps long, which gives the front alone 45-degree triangles at the strip's
// ends (docs/design.md, Narrow gaps). Tilted, so that no axis helps.
TEST(Mesher, StripAGapWideGetsStaggeredWalls)
{
  const double c = std::cos(0.3);
  const double s = std::sin(0.3);
  const double w = 0.005;
  Shape strip;
  strip.Loops = { { { 0, 0 }, { c, s }, { c - w * s, s + w * c }, { -w * s, w * c } } };
  EXPECT_GE(expectGoodMesh(strip, withSize(0.05)).Quality.MeanQuality, 0.95);
}

// A channel 200 times narrower than the size is left to the front (resolving
// it would take 200 times as many boundary nodes as asked there): the mesh is
// valid, and the warning names the gap.
TEST(Mesher, GapTooNarrowToResolveGivesAValidMeshAndAWarning)
{
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(channel(0.0005), withSize(0.1), &m);
  EXPECT_EQ(r.Validity, "");
  EXPECT_NE(m.Warnings.text().find("two boundaries 0.0005 apart near"), std::string::npos)
    << "the warning was: " << m.Warnings.text();
}

// A notch 0.005 wide cut into a square from its top: its two sides face each
// other across the outside of the domain, which is no gap, so the walls keep
// the size asked (edges of about 0.1 along the notch's sides).
TEST(Mesher, NotchOutsideTheDomainIsNoGap)
{
  const double w = 0.005;
  Shape s;
  s.Loops = { { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0.5 + w / 2, 1 }, { 0.5 + w / 2, 0.4 },
    { 0.5 - w / 2, 0.4 }, { 0.5 - w / 2, 1 }, { 0, 1 } } };
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(s, withSize(0.1), &m);
  ASSERT_EQ(r.Validity, "");
  EXPECT_EQ(m.Warnings.text(), "");
  // Boundary edges along the notch's sides, above 0.8: far enough from the
  // notch's short bottom (0.005) for the sizes to have grown back to 0.1.
  double shortest = HUGE_VAL;
  for (const auto& t : m.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const arm::Vec2 a = m.Points[t[k]];
      const arm::Vec2 b = m.Points[t[(k + 1) % 3]];
      const bool alongSide = std::fabs(a.x - b.x) < 1e-12 && std::fabs(a.x - 0.5) < w &&
        std::min(a.y, b.y) > 0.8;
      if (alongSide)
      {
        shortest = std::min(shortest, arm::dist(a, b));
      }
    }
  }
  EXPECT_GT(shortest, 0.05);
}

// A constraint 1.1e-8 above a wall (and two 2e-8 apart): the last triangle
// under the first has the constraint as a side while its upper side is
// still open, so both directions of that edge are in the front. A new side
// whose direction is already there would make a duplicate face the front
// cannot close, so the triangle closes the reverse face instead.
TEST(Mesher, ConstraintAlmostOnAWallGivesAValidMesh)
{
  Shape s = square();
  s.Constraints = { { { 0.1, 1.1009330486032272e-08 }, { 0.9, 1.1009330486032272e-08 } },
    { { 0.2, 0.5 }, { 0.8, 0.5000000017807481 } },
    { { 0.5, 0.50000002201866101 }, { 0.5, 0.9 } } };
  arm::MesherOptions o = withSize(0.052126296969060765);
  o.Gradation = 1.150661146637703;
  const armtest::Report r = armtest::meshAndCheck(s, o);
  EXPECT_EQ(r.Validity, "");
}

// A constraint that folds back on itself at 1.8 degrees: next to the fold the
// post-pass slides a node on the constraint thousands of times by steps of
// 1e-5. Slides are measured from where the node started; adding each step to
// the last position would leave it 3.6e-12 off the line, and the checker
// would not count its edges as the constraint's.
TEST(Mesher, NodesSlidingOnAConstraintStayOnIt)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), rectLoop(0.55, 0.55, 0.8, 0.8, true) };
  s.Constraints = { { { 0.49944782253249054, 0.49249309021778381 },
    { 0.23585039513432643, 0.61085567142134378 }, { 0.45999712131256487, 0.51163765938397421 },
    { 0.38597587088878621, 0.54670203289707464 } } };
  for (const double h : { 0.05, 0.03 })
  {
    const armtest::Report r = armtest::meshAndCheck(s, withSize(h));
    EXPECT_EQ(r.Validity, "") << "size " << h;
  }
}

// Two shapes whose triangles the post-pass cannot bring to the bar without
// a new point: a bridge 1 wide in a grid walk meshed at 0.62, whose walls the
// front joins directly (28.07 degrees), and a 14-gon 0.07 across meshed at
// 0.038, which the post-pass closes with one point (a fan of 25.7 degrees).
// Splitting the triangles' long inner edges (BarMends.cxx) meets the bar.
TEST(Mesher, StripsAndSmallLoopsGetThePointsTheBarNeeds)
{
  Shape walk;
  walk.Loops = { { { -6, -2 }, { -4, -2 }, { -4, -1 }, { -3, -1 }, { -3, 0 }, { -1, 0 }, { -1, 1 },
    { 0, 1 }, { 0, 0 }, { 1, 0 }, { 1, 2 }, { -2, 2 }, { -2, 1 }, { -4, 1 }, { -4, 0 }, { -5, 0 },
    { -5, -1 }, { -6, -1 } } };
  arm::MesherOptions o;
  o.TargetSize = 0x1.3e136d81bb4f9p-1; // 0.621
  o.Gradation = 0x1.7e06d67979661p+0;  // 1.49
  const armtest::Report strip = armtest::meshAndCheck(walk, o);
  ASSERT_EQ(strip.Validity, "");
  EXPECT_LE(strip.AngleShortfall, 0.0);

  Shape island;
  island.Loops = { circleLoop(0, 0, 0.035, 14, false) };
  o.TargetSize = 0.0377;
  o.Gradation = 1.74;
  arm::MeshResult mesh;
  const armtest::Report loop = armtest::meshAndCheck(island, o, &mesh);
  ASSERT_EQ(loop.Validity, "");
  EXPECT_LE(loop.AngleShortfall, 0.0);
  // The new points are inner ones: only the 14 input vertices carry a loop.
  ASSERT_EQ(mesh.Markers.size(), mesh.Points.size());
  EXPECT_EQ(std::count_if(mesh.Markers.begin(), mesh.Markers.end(), [](std::int32_t m) { return m >= 0; }), 14);
}
