#include "Meshing/Mesher2D.h"
#include "Location/SimplexLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
// A graded triangulation of the unit square with a hole, from the mesher.
arm::MeshResult squareWithHole()
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0.4, 0.4 }, { 0.4, 0.6 }, { 0.6, 0.6 }, { 0.6, 0.4 } };
  in.Loops = { { 0, 1, 2, 3 }, { 4, 5, 6, 7 } };
  in.ControlPoints = { { 0.1, 0.1 } };
  in.ControlSizes = { 0.002 };
  arm::MesherOptions o;
  o.TargetSize = 0.05;
  return arm::generateMesh(in, o);
}
} // namespace

TEST(TriangleLocator, MatchesAScanAndIgnoresTheHint)
{
  const arm::MeshResult mesh = squareWithHole();
  ASSERT_TRUE(mesh.Ok) << mesh.Error;
  std::vector<double> xy;
  for (const auto& p : mesh.Points)
  {
    xy.insert(xy.end(), { p.x, p.y });
  }
  std::vector<std::int32_t> corners;
  for (const auto& t : mesh.Triangles)
  {
    corners.insert(corners.end(), { t[0], t[1], t[2] });
  }
  arm::TriangleLocator locator;
  locator.build(xy, corners, 1e-12);
  locator.buildNeighbors();
  const auto n = static_cast<std::int32_t>(mesh.Triangles.size());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.05, 1.05);
  for (int q = 0; q < 3000; ++q)
  {
    // Random points, and mesh vertices (on edges of several triangles).
    arm::Vec2 p = q % 4 == 0 ? mesh.Points[rng() % mesh.Points.size()] : arm::Vec2{ u(rng), u(rng) };
    const double x[2] = { p.x, p.y };
    double w[3];
    const std::int32_t got = locator.locate(x, 0.0, -1, w);
    // The reference: every triangle with the exact test, closed.
    std::vector<std::int32_t> holders;
    for (std::int32_t c = 0; c < n; ++c)
    {
      const auto& t = mesh.Triangles[c];
      const arm::Vec2 a = mesh.Points[t[0]], b = mesh.Points[t[1]], d = mesh.Points[t[2]];
      if (arm::orient(a, b, p) >= 0 && arm::orient(b, d, p) >= 0 && arm::orient(d, a, p) >= 0)
      {
        holders.push_back(c);
      }
    }
    if (holders.empty())
    {
      EXPECT_EQ(got, -1);
      continue;
    }
    ASSERT_NE(std::find(holders.begin(), holders.end(), got), holders.end());
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
    // Any hint gives the same answer.
    for (int h = 0; h < 3; ++h)
    {
      double w2[3];
      EXPECT_EQ(locator.locate(x, 0.0, static_cast<std::int32_t>(rng() % n), w2), got);
    }
  }
}

TEST(TetrahedronLocator, CubeOfSixTetrahedra)
{
  // The unit cube split into six tetrahedra around the diagonal 0-6.
  std::vector<double> xyz;
  for (int c = 0; c < 8; ++c)
  {
    const double corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
      { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
    xyz.insert(xyz.end(), { corner[c][0], corner[c][1], corner[c][2] });
  }
  const std::vector<std::int32_t> corners = { 0, 1, 2, 6, 0, 2, 3, 6, 0, 3, 7, 6, 0, 7, 4, 6, 0,
    4, 5, 6, 0, 5, 1, 6 };
  arm::TetrahedronLocator locator;
  locator.build(xyz, corners, 1e-12);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int q = 0; q < 2000; ++q)
  {
    const double x[3] = { u(rng), u(rng), u(rng) };
    double w[4];
    const std::int32_t c = locator.locate(x, w);
    ASSERT_GE(c, 0);
    // The weights reproduce the point.
    double back[3] = { 0, 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_GE(w[k], -1e-12);
      for (int a = 0; a < 3; ++a)
      {
        back[a] += w[k] * xyz[3 * corners[4 * c + k] + a];
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(back[a], x[a], 1e-12);
    }
  }
  const double outside[3] = { 1.5, 0.5, 0.5 };
  double w[4];
  EXPECT_EQ(locator.locate(outside, w), -1);
}
