#include "Meshing/Optimizer/MeshOptimizer.h"
#include "MesherBars.h"
#include "MesherCases.h"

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
// The paper's 4:1 contraction at a fifth of the Data shape's sizes.
Shape fineContraction()
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 20, 0 }, { 20, 1 }, { 10, 1 }, { 10, 4 }, { 0, 4 } } };
  s.Sizes = { { 0.1, 0.06, 0.06, 0.01, 0.08, 0.12 } };
  return s;
}

// The number of triangles at each node.
std::vector<int> trianglesAtNodes(const arm::MeshResult& mesh)
{
  std::vector<int> count(mesh.Points.size(), 0);
  for (const auto& t : mesh.Triangles)
  {
    for (const auto v : t)
    {
      ++count[v];
    }
  }
  return count;
}
} // namespace

TEST(Mesher, UnitSquare)
{
  expectGoodMesh(square(), withSize(0.05));
}

TEST(Mesher, UnitSquareFine)
{
  expectGoodMesh(square(), withSize(0.01));
}

// The front fills a right-angled corner with one 45-45-90 triangle (radius
// ratio 0.83); the post-pass splits the edge across it where a side's other
// end has a spare triangle (splitCornerTriangles), so the corner gets two,
// as Gmsh's Frontal-Delaunay meshes have (mean quality at about 1,000
// triangles: 0.9923 -> 0.9933, Gmsh 0.9934).
TEST(Mesher, RightAngledCornersGetTwoTriangles)
{
  for (const double h : { 0.05, 0.0481, 0.02 })
  {
    arm::MeshResult m;
    const armtest::Report r = armtest::meshAndCheck(square(), withSize(h), &m);
    ASSERT_EQ(r.Validity, "") << "h = " << h;
    for (const arm::Vec2 corner : std::vector<arm::Vec2>{ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } })
    {
      int count = 0;
      double worst = 1.0;
      for (const auto& t : m.Triangles)
      {
        for (const auto v : t)
        {
          if (m.Points[v].x == corner.x && m.Points[v].y == corner.y)
          {
            ++count;
            worst = std::min(worst, arm::radiusRatio(m.Points[t[0]], m.Points[t[1]], m.Points[t[2]]));
          }
        }
      }
      EXPECT_EQ(count, 2) << "h = " << h << ", corner (" << corner.x << ", " << corner.y << ")";
      EXPECT_GT(worst, 0.88) << "h = " << h << ", corner (" << corner.x << ", " << corner.y << ")";
    }
  }
}

// The benchmark's target: mean quality at least Gmsh Frontal-Delaunay's
// on the unit square. Its meshes of the benchmark's sizes (about 1,000 and
// 10,000 triangles) have 0.99338 and 0.99773 (Gmsh 4.8, measured beside ours
// in Testing/Benchmarks). Most of what ours lose is on the seams where the
// lattices grown from two walls meet at 90 degrees; the last mean pass
// (meanPass) visits those stars too, which puts ours above Gmsh's there
// (docs/design.md, Optimisation, step 4).
TEST(Mesher, UniformSquaresReachGmshFrontalDelaunayMeanQuality)
{
  const std::pair<double, double> cases[] = { { 1e3, 0.99338 }, { 1e4, 0.99773 } };
  for (const auto& [triangles, gmsh] : cases)
  {
    const double h = std::sqrt(1.0 / (0.433 * triangles)); // equilateral area 0.433 h^2
    const armtest::Report r = armtest::meshAndCheck(square(), withSize(h));
    ASSERT_EQ(r.Validity, "") << "h = " << h;
    EXPECT_GE(r.Quality.MeanQuality, gmsh) << "h = " << h << ", " << r.Triangles << " triangles";
  }
}

TEST(Mesher, Circle)
{
  Shape s;
  s.Loops = { circleLoop(0, 0, 1, 96, false) };
  expectGoodMesh(s, withSize(0.05));
}

TEST(Mesher, SquareWithHoles)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), circleLoop(0.3, 0.3, 0.12, 40, true),
    circleLoop(0.7, 0.3, 0.1, 36, true), rectLoop(0.25, 0.6, 0.75, 0.8, true) };
  expectGoodMesh(s, withSize(0.03));
}

// Two holes 1.7e-9 apart, with sizes 3000 times the gap: the field near the
// second hole's edge comes from the first hole's nodes, so its faces are many
// times longer than the field there. Range queries find such long faces
// through their grid as well as by their mid-points (Front::LongRatio), so
// the front crosses none of them and stays in the square: the mesh is valid
// (the sliver between the holes is thin by force, so no quality is asked).
TEST(Mesher, HolesAlmostTouchingGiveAValidMesh)
{
  const double gap = 1.7e-9;
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), rectLoop(0.2, 0.2, 0.5, 0.8, true),
    rectLoop(0.5 + gap, 0.3, 0.8, 0.7, true) };
  s.Sizes = { { 0.0525, 0.0113, 0.017, 0.0139 }, { 0.0292, 0.0076, 0.0057, 0.0093 },
    { 0.036, 0.006, 0.0071, 0.0108 } };
  const armtest::Report r = armtest::meshAndCheck(s, withSize(0.056));
  EXPECT_EQ(r.Validity, "");
}

// Kept boundary edges 1 long whose ends ask for sizes near 1e-4. The
// triangles on a kept edge are as long as the edge, so the field next to it
// may not go below the edge's length, and at gradation 1.158 it cannot come
// down to 1e-4 within the square: two triangles, and a warning
// that says why the sizes asked were not met. With the field below the
// edges' length the first rows would be far longer than the field and the
// front could not close (docs/design.md, Input checks and the boundary).
TEST(Mesher, KeptEdgesFarLongerThanTheirSizesGiveAValidMeshAndAWarning)
{
  Shape s = square();
  s.Sizes = { { 1.34e-4, 0.0307, 3.76e-4, 4.95e-3 } };
  arm::MesherOptions o = withSize(0.0557);
  o.Gradation = 1.158;
  o.KeepBoundaryVertices = true;
  o.Front.MaxTriangles = 200000;
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(s, o, &m);
  ASSERT_EQ(r.Validity, "");
  EXPECT_EQ(r.Triangles, 2u);
  EXPECT_NE(m.Warnings.text().find("4 kept input edges are longer than"), std::string::npos)
    << "the warning was: " << m.Warnings.text();
}

// A circle of 100 kept vertices (edges 0.063) meshed at 0.02: the mesh grades
// from the edges' length at the circle down to the size asked inside, with good
// angles: the floor under the field makes the apexes on the kept edges follow
// the edges' length, where the field alone would give them thin triangles.
TEST(Mesher, KeptCircleGradesDownToTheSizeAsked)
{
  Shape s;
  s.Loops = { circleLoop(0, 0, 1, 100, false) };
  arm::MesherOptions o = withSize(0.02);
  o.KeepBoundaryVertices = true;
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(s, o, &m);
  ASSERT_EQ(r.Validity, "");
  EXPECT_NE(m.Warnings.text().find("100 kept input edges"), std::string::npos) << m.Warnings.text();
  EXPECT_GE(r.Quality.MinAngle, 30.0);
  EXPECT_GE(r.Quality.MeanQuality, 0.90);
  // Away from the circle (radius below 0.5) the edges have the size asked.
  double lengthSum = 0.0;
  int edges = 0;
  for (const auto& t : m.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const arm::Vec2 a = m.Points[t[k]];
      const arm::Vec2 b = m.Points[t[(k + 1) % 3]];
      if (arm::norm(0.5 * (a + b)) < 0.5)
      {
        lengthSum += arm::dist(a, b);
        ++edges;
      }
    }
  }
  ASSERT_GT(edges, 0);
  EXPECT_NEAR(lengthSum / edges, 0.02, 0.002);
}

// 400 holes join the front only as it reaches them; every one must be in the
// mesh as a boundary, and the mesh must tile the square minus the holes.
TEST(Mesher, ManyHolesJoinTheFrontAsItReachesThem)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false) };
  for (int i = 0; i < 20; ++i)
  {
    for (int j = 0; j < 20; ++j)
    {
      s.Loops.push_back(circleLoop((i + 0.5) / 20, (j + 0.5) / 20, 0.0125, 12, true));
    }
  }
  expectGoodMesh(s, withSize(0.01));
}

TEST(Mesher, HolesAreFoundFromNestingNotOrientation)
{
  // Every loop counter-clockwise and the hole listed first: the result must
  // still have the hole's area removed.
  Shape s;
  s.Loops = { rectLoop(0.4, 0.4, 0.6, 0.6, false), rectLoop(0, 0, 1, 1, false) };
  arm::MesherOptions o = withSize(0.05);
  const arm::MeshResult mesh = arm::generateMesh(armtest::toInput(s), o);
  ASSERT_TRUE(mesh.Ok) << mesh.Error;
  EXPECT_NEAR(mesh.DomainArea, 0.96, 1e-12);
  double area = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    area += 0.5 * arm::cross(mesh.Points[t[1]] - mesh.Points[t[0]], mesh.Points[t[2]] - mesh.Points[t[0]]);
  }
  EXPECT_NEAR(area, 0.96, 1e-12);
}

TEST(Mesher, IslandInsideHole)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), rectLoop(0.2, 0.2, 0.8, 0.8, true),
    rectLoop(0.4, 0.4, 0.6, 0.6, false) };
  expectGoodMesh(s, withSize(0.04));
}

TEST(Mesher, LShape)
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 1, 0 }, { 1, 0.4 }, { 0.4, 0.4 }, { 0.4, 1 }, { 0, 1 } } };
  expectGoodMesh(s, withSize(0.04));
}

TEST(Mesher, CombWithThinSlots)
{
  std::vector<arm::Vec2> comb{ { 0, 0 }, { 1, 0 }, { 1, 0.5 } };
  std::vector<double> sizes{ 0.05, 0.05, 0.05 };
  for (int k = 0; k < 4; ++k)
  {
    const double x = 0.8 - 0.2 * k;
    comb.insert(comb.end(), { { x + 0.02, 0.5 }, { x + 0.02, 0.1 }, { x - 0.02, 0.1 }, { x - 0.02, 0.5 } });
    sizes.insert(sizes.end(), { 0.02, 0.02, 0.02, 0.02 });
  }
  comb.push_back({ 0, 0.5 });
  sizes.push_back(0.05);
  Shape s;
  s.Loops = { comb };
  s.Sizes = { sizes };
  expectGoodMesh(s, withSize(0.05));
}

// The same comb with one target size for everything, larger than the slots
// are wide: the slots' 0.04 bottoms set the size next to them (a vertex's size
// is at most its shortest input edge), so the teeth mesh well: at the size
// asked, the slots' corners would get triangles below the angle bar.
TEST(Mesher, CombWithSlotsNarrowerThanTheTargetSize)
{
  std::vector<arm::Vec2> comb{ { 0, 0 }, { 1, 0 }, { 1, 0.5 } };
  for (int k = 0; k < 4; ++k)
  {
    const double x = 0.8 - 0.2 * k;
    comb.insert(comb.end(), { { x + 0.02, 0.5 }, { x + 0.02, 0.1 }, { x - 0.02, 0.1 }, { x - 0.02, 0.5 } });
  }
  comb.push_back({ 0, 0.5 });
  Shape s;
  s.Loops = { comb };
  for (const double h : { 0.1, 0.2 })
  {
    const armtest::Report r = armtest::meshAndCheck(s, withSize(h));
    ASSERT_EQ(r.Validity, "") << "h = " << h;
    std::printf("  measured at h = %g: %zu triangles, min angle %.2f, mean quality %.4f, edges in range %.3f\n",
      h, r.Triangles, r.Quality.MinAngle, r.Quality.MeanQuality, r.EdgeFractionInRange);
    EXPECT_LE(r.AngleShortfall, 0.0) << "h = " << h << ": min angle " << r.Quality.MinAngle;
    EXPECT_GE(r.Quality.MeanQuality, 0.90) << "h = " << h;
    // The sizes must grow from 0.04 to h along 0.4-long walls, faster than the
    // sqrt 2 band allows everywhere: 93-97% of the edges are in it.
    EXPECT_GE(r.EdgeFractionInRange, 0.90) << "h = " << h;
    arm::MesherOptions raw = withSize(h);
    raw.OptimizePasses = 0;
    const armtest::Report front = armtest::meshAndCheck(s, raw);
    EXPECT_EQ(front.Validity, "") << "h = " << h;
    std::printf("  front alone at h = %g: min angle %.2f, mean quality %.4f\n", h,
      front.Quality.MinAngle, front.Quality.MeanQuality);
  }
}

TEST(Mesher, ContractionGradedBySizesAndControlPoints)
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 20, 0 }, { 20, 1 }, { 10, 1 }, { 10, 4 }, { 0, 4 } } };
  s.Sizes = { { 0.5, 0.3, 0.3, 0.05, 0.4, 0.6 } };
  s.ControlPoints = { { 12, 0.5 }, { 5, 2 } };
  s.ControlSizes = { 0.08, 0.2 };
  expectGoodMesh(s, withSize(0.5));
}

// A strip whose bottom wall asks 0.02 and whose field grows 2.5 times within
// 0.12 of it. Without SpreadRatio every row keeps the wall's spacing and the
// growth only stretches the triangles (measured with the default post-pass:
// mean quality 0.979, mean |ln(length / size)| 0.066); with it the rows widen
// (0.986 and 0.046; the first row keeps the wall's spacing, as the test below
// asks). The front alone, with its wider clearances, gains less (0.961 ->
// 0.967). The better the post-pass, the less quality there is to gain.
TEST(Mesher, RowsWidenWhereTheSizesGrow)
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 4, 0 }, { 4, 1 }, { 0, 1 } } };
  s.Sizes = { { 0.02, 0.02, 0.05, 0.05 } };
  auto run = [&](double spread, double& deviation) {
    arm::MesherOptions o = withSize(0.1);
    o.Front.SpreadRatio = spread;
    const armtest::Report r = armtest::meshAndCheck(s, o);
    EXPECT_EQ(r.Validity, "") << "SpreadRatio " << spread;
    deviation = r.SizeDeviation;
    std::printf("  SpreadRatio %.2f: %zu triangles, mean quality %.4f, size deviation %.4f\n", spread,
      r.Triangles, r.Quality.MeanQuality, deviation);
    return r.Quality.MeanQuality;
  };
  double rowsKept = 0.0;
  double rowsWiden = 0.0;
  const double keptQuality = run(0.0, rowsKept);
  const double widenQuality = run(0.85, rowsWiden);
  EXPECT_GE(widenQuality, keptQuality + 0.003);
  EXPECT_LE(rowsWiden, 0.8 * rowsKept);
}

// Where the sizes grow away from a wall, the boundary's own faces are not
// spread (FrontOptions::SpreadBoundaryFaces): the first row keeps the wall's
// spacing and the second drops points, where the post-pass's flips mend it.
// Spread, the first row drops them itself: two wall faces share one apex, and
// the wall node between them keeps two right-angled triangles.
TEST(Mesher, FirstRowKeepsTheWallSpacingWhereTheSizesGrow)
{
  const Shape s = fineContraction();
  auto run = [&](bool spreadBoundary, std::size_t& wallNodes) {
    arm::MesherOptions o = withSize(0.5);
    o.Front.SpreadBoundaryFaces = spreadBoundary;
    arm::MeshResult mesh;
    const armtest::Report r = armtest::meshAndCheck(s, o, &mesh);
    EXPECT_EQ(r.Validity, "") << "SpreadBoundaryFaces " << spreadBoundary;
    const std::vector<int> valence = trianglesAtNodes(mesh);
    // Boundary nodes inside the walls (not the input's corners) with two triangles.
    std::size_t pairs = 0;
    wallNodes = 0;
    for (std::size_t v = 0; v < valence.size(); ++v)
    {
      const bool corner = std::any_of(s.Loops[0].begin(), s.Loops[0].end(),
        [&](const arm::Vec2& c) { return arm::dist(c, mesh.Points[v]) == 0.0; });
      if (mesh.Markers[v] >= 0 && !corner)
      {
        ++wallNodes;
        pairs += valence[v] == 2;
      }
    }
    std::printf("  SpreadBoundaryFaces %d: %zu of %zu wall nodes with two triangles, mean quality %.4f\n",
      spreadBoundary, pairs, wallNodes, r.Quality.MeanQuality);
    return std::make_pair(pairs, r.Quality.MeanQuality);
  };
  std::size_t wallNodes = 0;
  const auto spread = run(true, wallNodes);
  EXPECT_GE(spread.first, wallNodes / 20); // the defect this guards against
  const auto kept = run(false, wallNodes);
  EXPECT_LE(kept.first, wallNodes / 200);
  EXPECT_GT(kept.second, spread.second);
}

// The contraction's inlet: the left wall asks 0.05 and the rest the cap of
// 0.06, so rows grown from that wall keep about its spacing along them while
// their heights follow the cap, and at SpreadRatio 0.85 they never spread.
// Where the field is at its cap, CapSpreadRatio (0.95) spreads them.
TEST(Mesher, RowsUnderTheCapSpreadToIt)
{
  Shape s;
  s.Loops = { { { 0, 0 }, { 4, 0 }, { 4, 3 }, { 0, 3 } } };
  s.Sizes = { { 0.05, 0.06, 0.06, 0.05 } };
  auto run = [&](double capSpread) {
    arm::MesherOptions o = withSize(0.06);
    o.Front.CapSpreadRatio = capSpread;
    const armtest::Report r = armtest::meshAndCheck(s, o);
    EXPECT_EQ(r.Validity, "") << "CapSpreadRatio " << capSpread;
    std::printf("  CapSpreadRatio %.2f: %zu triangles, mean quality %.5f, min angle %.2f\n",
      capSpread, r.Triangles, r.Quality.MeanQuality, r.Quality.MinAngle);
    return r.Quality.MeanQuality;
  };
  const double kept = run(0.0);
  const double spread = run(0.95);
  EXPECT_GE(spread, kept + 0.001); // measured: 0.9932 -> 0.9954
}

// Interior nodes of valence 4 or 8 and more carry the worst triangles once
// every angle is above the bar. On the contraction at a fifth of its sizes the
// front leaves 58 of them among 4,673 interior nodes; the post-pass's relaxed
// valence flips leave none of 4,989, where flips judged before relaxing, or
// none, leave 22 (and spreading the first row, 1 of 4,793).
TEST(Mesher, PostPassRemovesValenceFourAndEightNodes)
{
  const Shape s = fineContraction();
  auto strongDefects = [&](int passes, std::size_t& interior) {
    arm::MesherOptions o = withSize(0.5);
    o.OptimizePasses = passes;
    arm::MeshResult mesh;
    const armtest::Report r = armtest::meshAndCheck(s, o, &mesh);
    EXPECT_EQ(r.Validity, "") << passes << " passes";
    const std::vector<int> valence = trianglesAtNodes(mesh);
    std::size_t count = 0;
    interior = 0;
    for (std::size_t v = 0; v < valence.size(); ++v)
    {
      if (mesh.Markers[v] < 0)
      {
        ++interior;
        count += valence[v] <= 4 || valence[v] >= 8;
      }
    }
    std::printf("  %d passes: %zu of %zu interior nodes of valence 4 or 8+, mean quality %.4f\n",
      passes, count, interior, r.Quality.MeanQuality);
    return count;
  };
  std::size_t interior = 0;
  const std::size_t raw = strongDefects(0, interior);
  EXPECT_GE(raw, interior / 200); // the front does leave them
  const std::size_t optimized = strongDefects(2, interior);
  EXPECT_LE(optimized, interior / 500);
}

TEST(Mesher, NacaAirfoilInFarField)
{
  std::vector<arm::Vec2> foil;
  const int n = 200;
  for (int i = 0; i < n; ++i)
  {
    const double beta = 2.0 * M_PI * i / n;
    const double x = 0.5 * (1.0 + std::cos(beta));
    const double t = 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x +
                             0.2843 * x * x * x - 0.1036 * x * x * x * x);
    foil.push_back({ x, i == n / 2 ? 0.0 : (i < n / 2 ? t : -t) });
  }
  Shape s;
  std::reverse(foil.begin(), foil.end()); // a hole: clockwise
  s.Loops = { rectLoop(-5, -5, 6, 5, false), foil };
  s.Sizes = { { 0.4, 0.4, 0.4, 0.4 }, std::vector<double>(n, 0.002) };
  expectGoodMesh(s, withSize(0.4));
}

TEST(Mesher, InternalConstraintIsMeshedOnBothSides)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false) };
  s.Constraints = { { { 0.3, 0.5 }, { 0.7, 0.5 } } };
  const armtest::Report r = armtest::meshAndCheck(s, withSize(0.05));
  EXPECT_EQ(r.Validity, "");
}

TEST(Mesher, KeepBoundaryVertices)
{
  arm::MesherOptions o = withSize(0.1);
  o.KeepBoundaryVertices = true;
  Shape s;
  s.Loops = { circleLoop(0, 0, 1, 64, false) };
  arm::MeshResult mesh;
  const armtest::Report r = armtest::meshAndCheck(s, o, &mesh);
  EXPECT_EQ(r.Validity, "");
  int boundaryNodes = 0;
  for (auto m : mesh.Markers)
  {
    boundaryNodes += m >= 0;
  }
  EXPECT_EQ(boundaryNodes, 64);
}

TEST(Mesher, BoundaryMarkersNameTheLoop)
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), rectLoop(0.4, 0.4, 0.6, 0.6, true) };
  arm::MeshResult mesh;
  const armtest::Report r = armtest::meshAndCheck(s, withSize(0.05), &mesh);
  ASSERT_EQ(r.Validity, "");
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    const arm::Vec2 p = mesh.Points[i];
    const bool onOuter = p.x == 0 || p.x == 1 || p.y == 0 || p.y == 1;
    const bool onHole = (p.x == 0.4 || p.x == 0.6) ? (p.y >= 0.4 && p.y <= 0.6)
                                                   : ((p.y == 0.4 || p.y == 0.6) && p.x >= 0.4 && p.x <= 0.6);
    EXPECT_EQ(mesh.Markers[i], onOuter ? 0 : (onHole ? 1 : -1)) << "at " << p.x << ", " << p.y;
  }
}

TEST(MeshOptimizer, CollapsesEdgesFarBelowTheirTarget)
{
  // A front mesh made at h = 0.05, then optimised as if the target were 0.08:
  // interior nodes must go (edges of 0.05 are 0.62 of 0.08), the mesh must stay
  // a valid triangulation of the square and every boundary node must stay.
  arm::MesherOptions o = withSize(0.05);
  o.OptimizePasses = 0;
  Shape s = square();
  arm::MeshResult mesh = arm::generateMesh(armtest::toInput(s), o);
  ASSERT_TRUE(mesh.Ok) << mesh.Error;
  std::size_t boundaryNodes = 0;
  while (boundaryNodes < mesh.Markers.size() && mesh.Markers[boundaryNodes] >= 0)
  {
    ++boundaryNodes;
  }
  const std::vector<arm::Vec2> boundary(mesh.Points.begin(), mesh.Points.begin() + boundaryNodes);
  std::vector<char> fixed(mesh.Points.size(), 0);
  std::fill(fixed.begin(), fixed.begin() + static_cast<std::ptrdiff_t>(boundaryNodes), 1);
  std::vector<std::array<std::int32_t, 2>> fixedEdges;
  for (std::size_t i = 0; i < boundaryNodes; ++i)
  {
    fixedEdges.push_back({ static_cast<std::int32_t>(i), static_cast<std::int32_t>((i + 1) % boundaryNodes) });
  }
  std::vector<double> sizes(mesh.Points.size(), 0.08);
  const std::size_t before = mesh.Triangles.size();
  const arm::OptimizeStats stats = arm::optimizeMesh(mesh.Points, mesh.Triangles, sizes,
    [](arm::Vec2) { return 0.08; }, fixed, fixedEdges, 3);
  EXPECT_GT(stats.Collapses, 0);
  EXPECT_LT(mesh.Triangles.size(), before);
  ASSERT_EQ(mesh.Points.size(), sizes.size());
  for (std::size_t i = 0; i < boundaryNodes; ++i)
  {
    EXPECT_EQ(mesh.Points[i].x, boundary[i].x);
    EXPECT_EQ(mesh.Points[i].y, boundary[i].y);
  }
  const armtest::CheckInput check = armtest::unitSquareCheck(mesh.Points, mesh.Triangles);
  EXPECT_EQ(armtest::checkMesh(check), "");
  EXPECT_GE(armtest::qualityOf(check.Points, check.Triangles).MinAngle, 30.0);
}

// Progress rises from the front's share to the post-pass's and ends at or
// below 1; a callback that says stop during the post-pass ends the run with an
// error, as one during the front does.
TEST(Mesher, ProgressRisesAndAbortStopsTheRun)
{
  const arm::BoundaryInput in = armtest::toInput(square());
  std::vector<double> seen;
  arm::MesherOptions options = withSize(0.006); // about 32,000 triangles
  options.Front.Progress = [&seen](double fraction) {
    seen.push_back(fraction);
    return true;
  };
  const arm::MeshResult mesh = arm::generateMesh(in, options);
  ASSERT_TRUE(mesh.Ok) << mesh.Error;
  ASSERT_GE(seen.size(), 4u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_LE(seen.back(), 1.0);
  EXPECT_LT(seen.front(), 0.85); // the front reports
  EXPECT_GT(seen.back(), 0.85);  // and so does the post-pass

  for (const double stopAt : { 0.1, 0.9 })
  {
    options.Front.Progress = [stopAt](double fraction) { return fraction < stopAt; };
    const arm::MeshResult stopped = arm::generateMesh(in, options);
    EXPECT_FALSE(stopped.Ok) << "stop at " << stopAt;
    EXPECT_NE(stopped.Error.find("aborted"), std::string::npos) << stopped.Error;
    EXPECT_TRUE(stopped.Triangles.empty());
  }
}
