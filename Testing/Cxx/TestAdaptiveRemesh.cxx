// One adaptive step through Core: the count asked is met on the mesh made,
// the boundary's corners, markers and area survive repeated steps, and the
// Patches mode keeps the cells whose size does not change and meets the
// mesher's bars while a front moves across the domain.
#include "Adaptation/AdaptiveRemesh.h"
#include "MeshChecker.h"
#include "MesherCases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using armtest::circleLoop;
using armtest::rectLoop;
using armtest::Shape;

namespace
{
// The L-shape (-1,1)^2 minus [0,1)x(-1,0], re-entrant corner at the origin.
Shape lShape()
{
  Shape s;
  s.Loops = { { { -1, -1 }, { 0, -1 }, { 0, 0 }, { 1, 0 }, { 1, 1 }, { -1, 1 } } };
  return s;
}

arm::MeshResult meshOf(const Shape& s, double h)
{
  arm::MesherOptions o;
  o.TargetSize = h;
  arm::MeshResult m = arm::generateMesh(armtest::toInput(s), o);
  EXPECT_TRUE(m.Ok) << m.Error;
  return m;
}

// The corner singularity r^(2/3) sin(2 theta / 3), theta from the positive x
// axis through the domain (0 to 3 pi / 2).
double singular(arm::Vec2 p)
{
  double theta = std::atan2(p.y, p.x);
  if (theta < 0.0)
  {
    theta += 2.0 * M_PI;
  }
  return std::pow(std::hypot(p.x, p.y), 2.0 / 3.0) * std::sin(2.0 * theta / 3.0);
}

std::vector<double> sample(const std::vector<arm::Vec2>& pts, double (*f)(arm::Vec2))
{
  std::vector<double> u;
  for (const auto& p : pts)
  {
    u.push_back(f(p));
  }
  return u;
}

double area(const std::vector<arm::Vec2>& pts, const std::vector<std::array<std::int32_t, 3>>& tris)
{
  double a = 0.0;
  for (const auto& t : tris)
  {
    a += 0.5 * arm::cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]);
  }
  return a;
}

// Markers of the L-shape's sides: 1 to 6 in the loop's order, by the side a
// boundary point lies on (a corner takes the side that starts there); -1 inside.
std::int32_t sideOf(arm::Vec2 p)
{
  const arm::Vec2 c[6] = { { -1, -1 }, { 0, -1 }, { 0, 0 }, { 1, 0 }, { 1, 1 }, { -1, 1 } };
  for (int k = 0; k < 6; ++k)
  {
    const arm::Vec2 a = c[k], b = c[(k + 1) % 6];
    if (arm::orient(a, b, p) == 0 && arm::onSegment(a, b, p) && !(p.x == b.x && p.y == b.y))
    {
      return k + 1;
    }
  }
  return -1;
}
} // namespace

TEST(AdaptiveRemesh, PointCountIsMetOnTheMeshMade)
{
  const arm::MeshResult old = meshOf(lShape(), 0.1);
  for (double target : { 400.0, 1600.0, 6400.0 })
  {
    arm::AdaptiveRemeshOptions o;
    o.Size.TargetPoints = target;
    o.Size.MaximumRefinement = 1000.0; // one step from the uniform mesh
    const auto r = arm::adaptiveRemesh(old.Points, old.Triangles, {}, { sample(old.Points, singular) }, o);
    ASSERT_TRUE(r.Ok) << r.Error;
    std::printf("  target %.0f: %zu points in %d meshes\n", target, r.Points.size(), r.MeshesMade);
    EXPECT_NEAR(double(r.Points.size()), target, 0.1 * target);
    EXPECT_NEAR(area(r.Points, r.Triangles), 3.0, 1e-12);
  }
  // A graded shape with a hole and a bump, counted in cells.
  Shape s;
  s.Loops = { rectLoop(0, 0, 2, 1, false), circleLoop(1.4, 0.5, 0.2, 40, true) };
  const arm::MeshResult graded = meshOf(s, 0.08);
  arm::AdaptiveRemeshOptions o;
  o.Size.TargetCells = 5000;
  o.Size.MaximumRefinement = 100.0;
  const auto r = arm::adaptiveRemesh(graded.Points, graded.Triangles, {},
    { sample(graded.Points,
      [](arm::Vec2 p) { return std::exp(-30.0 * ((p.x - 0.5) * (p.x - 0.5) + (p.y - 0.4) * (p.y - 0.4))); }) },
    o);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_NEAR(double(r.Triangles.size()), 5000.0, 500.0);
}

// Both modes: Patches mode drops boundary vertices where a patch coarsens
// the boundary, and its new boundary nodes must still find their side.
class CornersMarkersAndArea : public ::testing::TestWithParam<bool>
{
};

TEST_P(CornersMarkersAndArea, SurviveTenSteps)
{
  arm::MeshResult m = meshOf(lShape(), 0.1);
  std::vector<arm::Vec2> points = m.Points;
  std::vector<std::array<std::int32_t, 3>> tris = m.Triangles;
  std::vector<std::int32_t> markers;
  for (const auto& p : points)
  {
    markers.push_back(sideOf(p));
  }
  for (int step = 0; step < 10; ++step)
  {
    arm::AdaptiveRemeshOptions o;
    o.Size.TargetPoints = step % 2 ? 800 : 1500; // refine and coarsen in turn
    o.Patches = GetParam();
    const auto r = arm::adaptiveRemesh(points, tris, markers, { sample(points, singular) }, o);
    ASSERT_TRUE(r.Ok) << "step " << step << ": " << r.Error;
    EXPECT_NEAR(area(r.Points, r.Triangles), 3.0, 1e-12) << "step " << step;
    std::map<std::pair<double, double>, std::int32_t> at;
    for (std::size_t i = 0; i < r.Points.size(); ++i)
    {
      at[{ r.Points[i].x, r.Points[i].y }] = r.Markers[i];
      // Each point keeps the marker of the side it lies on.
      ASSERT_EQ(r.Markers[i], sideOf(r.Points[i])) << "step " << step << ", point " << i << " at ("
                                                   << r.Points[i].x << ", " << r.Points[i].y << ")";
    }
    const Shape shape = lShape();
    for (const auto& c : shape.Loops[0])
    {
      EXPECT_TRUE(at.count({ c.x, c.y })) << "corner (" << c.x << ", " << c.y << ") lost at step " << step;
    }
    points = r.Points;
    tris = r.Triangles;
    markers = r.Markers;
  }
}

INSTANTIATE_TEST_SUITE_P(AdaptiveRemesh, CornersMarkersAndArea, ::testing::Values(false, true),
  [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "Patches" : "WholeDomain"; });

TEST(AdaptiveRemesh, TwoThreadsMeshTheWholeDomainInPartsWithTheMarkers)
{
  const arm::MeshResult m = meshOf(lShape(), 0.05);
  std::vector<std::int32_t> markers;
  for (const auto& p : m.Points)
  {
    markers.push_back(sideOf(p));
  }
  arm::AdaptiveRemeshOptions o;
  o.Size.TargetPoints = 8000;
  const auto one = arm::adaptiveRemesh(m.Points, m.Triangles, markers, { sample(m.Points, singular) }, o);
  o.Threads = 2;
  const auto two = arm::adaptiveRemesh(m.Points, m.Triangles, markers, { sample(m.Points, singular) }, o);
  ASSERT_TRUE(one.Ok) << one.Error;
  ASSERT_TRUE(two.Ok) << two.Error;
  EXPECT_EQ(two.Warnings.text().find("meshed on one thread"), std::string::npos) << two.Warnings.text();
  EXPECT_NE(two.Triangles, one.Triangles); // meshed in parts
  EXPECT_NEAR(double(two.Points.size()), double(one.Points.size()), 0.1 * one.Points.size());
  EXPECT_NEAR(area(two.Points, two.Triangles), 3.0, 1e-12);
  // Every point, the boundary nodes the cuts added among them, keeps the
  // marker of the side it lies on, and the corners stay.
  std::map<std::pair<double, double>, std::int32_t> at;
  for (std::size_t i = 0; i < two.Points.size(); ++i)
  {
    at[{ two.Points[i].x, two.Points[i].y }] = two.Markers[i];
    ASSERT_EQ(two.Markers[i], sideOf(two.Points[i]))
      << "point " << i << " at (" << two.Points[i].x << ", " << two.Points[i].y << ")";
  }
  const Shape shape = lShape();
  for (const auto& c : shape.Loops[0])
  {
    EXPECT_TRUE(at.count({ c.x, c.y })) << "corner (" << c.x << ", " << c.y << ") lost";
  }
  double minAngle = 180.0;
  for (const auto& t : two.Triangles)
  {
    minAngle = std::min(minAngle, arm::minAngleDeg(two.Points[t[0]], two.Points[t[1]], two.Points[t[2]]));
  }
  std::printf("  %zu points on two threads (%zu on one), min angle %.2f\n", two.Points.size(),
    one.Points.size(), minAngle);
  EXPECT_GE(minAngle, 30.0); // the bar: the L has no corner sharper than 60 degrees
}

TEST(AdaptiveRemesh, PatchesKeepTheCellsWhoseSizeDoesNotChange)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false) };
  const arm::MeshResult old = meshOf(s, 0.05);
  arm::AdaptiveRemeshOptions o;
  o.Patches = true;
  o.Size.TargetError = 1e-3;
  o.Size.RelativeError = false;
  o.Size.MaximumSize = 0.05; // flat regions keep the old spacing
  const auto front = [](arm::Vec2 p) { return std::tanh((p.x - 0.5) / 0.05); };
  const auto r = arm::adaptiveRemesh(old.Points, old.Triangles, {}, { sample(old.Points, front) }, o);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_GT(r.KeptTriangles, 0u);
  EXPECT_LT(r.KeptTriangles, old.Triangles.size());
  EXPECT_NEAR(area(r.Points, r.Triangles), 1.0, 1e-12);
  // Every old cell away from the front is in the new mesh, the same points.
  std::map<std::array<double, 6>, int> kept;
  for (std::size_t t = 0; t < r.KeptTriangles; ++t)
  {
    const auto& tri = r.Triangles[t];
    ASSERT_GE(r.KeptFrom[t], 0);
    const auto& was = old.Triangles[r.KeptFrom[t]];
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(r.Points[tri[k]].x, old.Points[was[k]].x);
      ASSERT_EQ(r.Points[tri[k]].y, old.Points[was[k]].y);
    }
  }
  std::size_t far = 0, farKept = 0;
  std::vector<char> isKept(old.Triangles.size(), 0);
  for (std::size_t t = 0; t < r.KeptTriangles; ++t)
  {
    isKept[r.KeptFrom[t]] = 1;
  }
  for (std::size_t t = 0; t < old.Triangles.size(); ++t)
  {
    const auto& tri = old.Triangles[t];
    const double cx = (old.Points[tri[0]].x + old.Points[tri[1]].x + old.Points[tri[2]].x) / 3.0;
    if (std::fabs(cx - 0.5) > 0.35)
    {
      ++far;
      farKept += isKept[t];
    }
  }
  EXPECT_GT(far, 100u);
  EXPECT_EQ(farKept, far);
}

// A front moving across the square, remeshed in Patches mode at every step:
// every step meets the angle bar (30 degrees; the square's corners are right
// angles) and mean quality 0.90, and the boundary behind the front coarsens
// again. Kept strips one cell wide between patches, bad kept cells and old
// boundary vertices left behind the front each break the bar otherwise.
TEST(AdaptiveRemesh, PatchesMeetTheBarsWhileAFrontMoves)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false) };
  arm::MeshResult m = meshOf(s, 0.04);
  std::vector<arm::Vec2> points = m.Points;
  std::vector<std::array<std::int32_t, 3>> tris = m.Triangles;
  auto bottomNodes = [&]() {
    std::size_t n = 0;
    for (const auto& p : points)
    {
      n += p.y == 0.0 && p.x < 0.25;
    }
    return n;
  };
  std::size_t bottomAtStart = 0;
  for (int step = 0; step < 10; ++step)
  {
    const double x0 = step < 3 ? 0.2 : 0.2 + 0.05 * (step - 2); // settle, then move
    std::vector<double> u;
    for (const auto& p : points)
    {
      u.push_back(std::tanh((p.x - x0) / 0.02));
    }
    arm::AdaptiveRemeshOptions o;
    o.Size.TargetPoints = 1500;
    o.Patches = step >= 3;
    const auto r = arm::adaptiveRemesh(points, tris, {}, { u }, o);
    ASSERT_TRUE(r.Ok) << "step " << step << ": " << r.Error;
    points = r.Points;
    tris = r.Triangles;
    if (step == 2)
    {
      bottomAtStart = bottomNodes();
    }
    if (!o.Patches)
    {
      continue;
    }
    std::vector<std::array<std::int64_t, 3>> wide;
    for (const auto& t : tris)
    {
      wide.push_back({ t[0], t[1], t[2] });
    }
    const armtest::QualityStats q = armtest::qualityOf(points, wide);
    EXPECT_GE(q.MinAngle, 30.0) << "step " << step << ": " << r.Warnings.text();
    EXPECT_GE(q.MeanQuality, 0.90) << "step " << step;
    EXPECT_NEAR(area(points, tris), 1.0, 1e-12) << "step " << step;
    EXPECT_GT(r.KeptTriangles, 0u) << "step " << step;
  }
  // The front left x < 0.25 after the fourth step: the bottom side there
  // lost the nodes it had while the front sat on it.
  EXPECT_LT(bottomNodes(), bottomAtStart / 2);
}

// A disc meshed from a 24-gon: refined 4 times, its new boundary nodes lie on
// the 24-gon's chords (up to the sagitta, 0.0085 of the radius, away from the
// circle) unless the circle itself (a 2,000-gon) is given as the curves.
TEST(AdaptiveRemesh, NewBoundaryNodesLieOnTheCurvesGiven)
{
  Shape coarse;
  coarse.Loops = { circleLoop(0.0, 0.0, 1.0, 24, false) };
  const arm::MeshResult old = meshOf(coarse, 0.25);
  const std::vector<double> u = sample(old.Points, [](arm::Vec2 p) { return p.x * p.x + p.y * p.y; });
  arm::AdaptiveRemeshOptions o;
  o.Size.TargetPoints = 16.0 * old.Points.size();
  o.Size.MaximumRefinement = 8.0;
  auto worstOffCircle = [](const arm::AdaptiveRemeshResult& r) {
    double worst = 0.0;
    for (std::size_t i = 0; i < r.Points.size(); ++i)
    {
      if (r.From[i] >= 0)
      {
        worst = std::max(worst, std::fabs(std::hypot(r.Points[i].x, r.Points[i].y) - 1.0));
      }
    }
    return worst;
  };
  const auto chords = arm::adaptiveRemesh(old.Points, old.Triangles, {}, { u }, o);
  ASSERT_TRUE(chords.Ok) << chords.Error;
  EXPECT_GT(worstOffCircle(chords), 0.004);
  std::vector<arm::Vec2> circle = circleLoop(0.0, 0.0, 1.0, 2000, false);
  circle.push_back(circle.front());
  o.Curves = { circle };
  const auto curved = arm::adaptiveRemesh(old.Points, old.Triangles, {}, { u }, o);
  ASSERT_TRUE(curved.Ok) << curved.Error;
  EXPECT_LT(worstOffCircle(curved), 2e-6); // the 2,000-gon's sagitta is 1.2e-6
  EXPECT_NEAR(area(curved.Points, curved.Triangles), M_PI, 2e-3);
  EXPECT_NEAR(double(curved.Points.size()), o.Size.TargetPoints, 0.1 * o.Size.TargetPoints);
  // A bad curve is refused with its index.
  o.Curves = { { { 0.0, 0.0 } } };
  EXPECT_NE(arm::adaptiveRemesh(old.Points, old.Triangles, {}, { u }, o).Error.find("curve 0"),
    std::string::npos);
}

TEST(AdaptiveRemesh, BadInputIsRefused)
{
  const arm::MeshResult old = meshOf(lShape(), 0.3);
  arm::AdaptiveRemeshOptions o;
  const auto u = sample(old.Points, singular);
  EXPECT_NE(arm::adaptiveRemesh(old.Points, old.Triangles, { 1, 2 }, { u }, o).Error.find("markers"),
    std::string::npos);
  o.PatchFactor = 1.0;
  EXPECT_NE(arm::adaptiveRemesh(old.Points, old.Triangles, {}, { u }, o).Error.find("patch factor"),
    std::string::npos);
  // Two triangles that touch at one vertex: the boundary meets itself there.
  const std::vector<arm::Vec2> bow = { { 0, 0 }, { 1, 0 }, { 0.5, 0.5 }, { 1, 1 }, { 0, 1 } };
  const std::vector<std::array<std::int32_t, 3>> two = { { 0, 1, 2 }, { 2, 3, 4 } };
  arm::AdaptiveRemeshOptions plain;
  plain.Size.MaximumRefinement = 1.0;
  const auto r = arm::adaptiveRemesh(bow, two, {}, { { 0, 1, 2, 3, 4 } }, plain);
  EXPECT_NE(r.Error.find("meets itself"), std::string::npos) << r.Error;
  // Sizes whose mesh cannot fit in memory: refused before meshing.
  arm::AdaptiveRemeshOptions tiny;
  tiny.Size.TargetError = 1e-14;
  tiny.Size.MaximumRefinement = 1e9;
  const auto huge = arm::adaptiveRemesh(old.Points, old.Triangles, {}, { u }, tiny);
  EXPECT_FALSE(huge.Ok);
  EXPECT_TRUE(huge.Triangles.empty());
  EXPECT_NE(huge.Error.find("of memory, where"), std::string::npos) << huge.Error;
}
