// The recovered Hessian and the size field from a solution's error.
#include "Adaptation/SizeFromSolution.h"
#include "MesherCases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

using armtest::circleLoop;
using armtest::rectLoop;
using armtest::Shape;

namespace
{
// A graded mesh of a square with a round hole (boundary nodes on straight
// and curved edges, sizes from 0.02 to 0.08).
arm::MeshResult gradedMesh()
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), circleLoop(0.6, 0.55, 0.15, 48, true) };
  s.Sizes = { { 0.02, 0.05, 0.08, 0.05 }, std::vector<double>(48, 0.03) };
  arm::MeshResult m = arm::generateMesh(armtest::toInput(s), arm::MesherOptions{});
  EXPECT_TRUE(m.Ok) << m.Error;
  return m;
}

// A structured grid of the unit square with every interior node moved at
// random by up to 0.3 of the spacing, each cell cut by a random diagonal.
arm::MeshResult jiggledGrid(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> shift(-0.3 / n, 0.3 / n);
  arm::MeshResult m;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      arm::Vec2 p{ double(i) / n, double(j) / n };
      if (i > 0 && i < n && j > 0 && j < n)
      {
        p = { p.x + shift(rng), p.y + shift(rng) };
      }
      m.Points.push_back(p);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if (rng() % 2)
      {
        m.Triangles.push_back({ a, b, c });
        m.Triangles.push_back({ a, c, d });
      }
      else
      {
        m.Triangles.push_back({ a, b, d });
        m.Triangles.push_back({ b, c, d });
      }
    }
  }
  return m;
}

std::vector<double> sample(const arm::MeshResult& m, double (*f)(arm::Vec2))
{
  std::vector<double> u;
  for (const auto& p : m.Points)
  {
    u.push_back(f(p));
  }
  return u;
}

double quadratic(arm::Vec2 p)
{
  return 3.0 * p.x * p.x - 2.0 * p.x * p.y + 0.5 * p.y * p.y + p.x - p.y + 2.0;
}
} // namespace

// u = 3x^2 - 2xy + y^2/2 + x - y + 2 has the Hessian [[6, -2], [-2, 1]]
// everywhere: the fit gives it to 1e-10 at every node, boundary nodes too.
TEST(HessianRecovery, QuadraticIsExactAtEveryNode)
{
  for (const arm::MeshResult& m : { gradedMesh(), jiggledGrid(12, 1), jiggledGrid(5, 2) })
  {
    const arm::MeshNeighbours nb = arm::meshNeighbours(m.Points.size(), m.Triangles);
    std::vector<std::int32_t> unfitted;
    const auto H = arm::recoverHessians(m.Points, nb, sample(m, quadratic), &unfitted);
    EXPECT_TRUE(unfitted.empty());
    std::size_t boundary = 0;
    for (std::size_t i = 0; i < m.Points.size(); ++i)
    {
      boundary += nb.OnBoundary[i];
      ASSERT_NEAR(H[i][0], 6.0, 1e-10) << "node " << i << (nb.OnBoundary[i] ? " (boundary)" : "");
      ASSERT_NEAR(H[i][1], -2.0, 1e-10) << "node " << i;
      ASSERT_NEAR(H[i][2], 1.0, 1e-10) << "node " << i;
    }
    EXPECT_GT(boundary, 10u);
  }
}

// A linear solution has no interpolation error: the size is the largest
// allowed everywhere.
TEST(SizeFromSolution, LinearSolutionGivesTheMaximumSize)
{
  const arm::MeshResult m = gradedMesh();
  arm::SizeFromSolutionOptions o;
  o.MaximumSize = 0.1;
  o.MaximumCoarsening = 100.0;
  const auto r = arm::sizeFromSolution(m.Points, m.Triangles,
    { sample(m, [](arm::Vec2 p) { return 2.0 * p.x - 3.0 * p.y + 1.0; }) }, o);
  ASSERT_TRUE(r.Ok) << r.Error;
  for (double h : r.Sizes)
  {
    ASSERT_NEAR(h, 0.1, 1e-9);
  }
  for (double e : r.CellError)
  {
    ASSERT_LT(e, 1e-9);
  }
}

// u = x^2: |H| = 2, so error eps needs h = sqrt(eps / (2/9 * 2)) = 1.5 sqrt(eps).
TEST(SizeFromSolution, SizeReachesTheErrorAsked)
{
  const arm::MeshResult m = jiggledGrid(20, 3);
  arm::SizeFromSolutionOptions o;
  o.TargetError = 1e-4;
  o.RelativeError = false;
  o.MaximumRefinement = 100.0;
  const auto r = arm::sizeFromSolution(
    m.Points, m.Triangles, { sample(m, [](arm::Vec2 p) { return p.x * p.x; }) }, o);
  ASSERT_TRUE(r.Ok) << r.Error;
  for (double h : r.Sizes)
  {
    ASSERT_NEAR(h, 0.015, 1e-9);
  }
  EXPECT_NEAR(r.ErrorLevel, 1e-4, 1e-16);
  // The metric: (2/9) |H| / eps = 1/h^2 along x, and the floor 1/hmax^2 along y.
  EXPECT_NEAR(r.Metric[0][0], 1.0 / (0.015 * 0.015), 1e-3);
  EXPECT_NEAR(r.Metric[0][1], 0.0, 1e-6);
  EXPECT_NEAR(r.Metric[0][2], 1.0, 1e-9); // hMax = extent = 1
  // Relative to the range (1 for x^2 on the unit square) it is the same.
  o.RelativeError = true;
  const auto rel = arm::sizeFromSolution(
    m.Points, m.Triangles, { sample(m, [](arm::Vec2 p) { return p.x * p.x; }) }, o);
  EXPECT_NEAR(rel.Sizes[7], 0.015, 1e-9);
  // Several fields: the smallest size wins (4 x^2 needs half the size).
  const auto both = arm::sizeFromSolution(m.Points, m.Triangles,
    { sample(m, [](arm::Vec2 p) { return p.x * p.x; }),
      sample(m, [](arm::Vec2 p) { return 4.0 * p.y * p.y; }) },
    [&] {
      auto a = o;
      a.RelativeError = false;
      return a;
    }());
  ASSERT_TRUE(both.Ok);
  EXPECT_NEAR(both.Sizes[7], 0.0075, 1e-9);
}

// Clamps: sizes stay within [MinimumSize, MaximumSize] and within the
// refinement and coarsening limits of the current edge lengths.
TEST(SizeFromSolution, ClampsHold)
{
  const arm::MeshResult m = jiggledGrid(10, 4);
  arm::SizeFromSolutionOptions o;
  o.TargetError = 1e-8;
  o.RelativeError = false;
  o.MaximumRefinement = 2.0;
  const auto r = arm::sizeFromSolution(
    m.Points, m.Triangles, { sample(m, [](arm::Vec2 p) { return p.x * p.x; }) }, o);
  ASSERT_TRUE(r.Ok);
  for (double h : r.Sizes)
  {
    ASSERT_GE(h, 0.1 / 2.0 * 0.65); // edges are 0.1 to 0.14, jiggled by 30%
  }
  o.MinimumSize = 0.09;
  const auto floor = arm::sizeFromSolution(
    m.Points, m.Triangles, { sample(m, [](arm::Vec2 p) { return p.x * p.x; }) }, o);
  for (double h : floor.Sizes)
  {
    ASSERT_GE(h, 0.09);
  }
}

TEST(SizeFromSolution, TargetPointsIsPredicted)
{
  const arm::MeshResult m = gradedMesh();
  arm::SizeFromSolutionOptions o;
  o.TargetPoints = 5000;
  o.MaximumRefinement = 20.0;
  const auto r = arm::sizeFromSolution(m.Points, m.Triangles,
    { sample(m, [](arm::Vec2 p) { return std::exp(-20.0 * ((p.x - 0.2) * (p.x - 0.2) + p.y * p.y)); }) }, o);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_NEAR(r.PredictedPoints, 5000.0, 5.0);
}

TEST(SizeFromSolution, BadInputIsRefused)
{
  const arm::MeshResult m = jiggledGrid(4, 5);
  const auto u = sample(m, quadratic);
  auto error = [&](std::vector<std::vector<double>> fields, arm::SizeFromSolutionOptions o) {
    return arm::sizeFromSolution(m.Points, m.Triangles, fields, o).Error;
  };
  arm::SizeFromSolutionOptions o;
  EXPECT_NE(error({}, o).find("no solution"), std::string::npos);
  std::vector<double> nan = u;
  nan[3] = std::nan("");
  EXPECT_NE(error({ nan }, o).find("at point 3"), std::string::npos);
  EXPECT_NE(error({ std::vector<double>(3, 0.0) }, o).find("3 values"), std::string::npos);
  auto bad = o;
  bad.TargetError = -1.0;
  EXPECT_NE(error({ u }, bad).find("target error"), std::string::npos);
  bad = o;
  bad.MinimumSize = 2.0;
  bad.MaximumSize = 1.0;
  EXPECT_NE(error({ u }, bad).find("minimum size"), std::string::npos);
}

// The number after `words` in `text` (0 when `words` is not there).
double numberAfter(const std::string& text, const std::string& words)
{
  const std::size_t at = text.find(words);
  return at == std::string::npos ? 0.0 : std::atof(text.c_str() + at + words.size());
}

// A count the limits cannot reach gets the closest sizes, not an error, and a
// warning naming the limit and a value of it that does reach the count.
TEST(SizeFromSolution, UnreachableCountsGetTheClosestSizesAndTheLimitToChange)
{
  const arm::MeshResult m = jiggledGrid(4, 5);
  const auto u = sample(m, quadratic);
  arm::SizeFromSolutionOptions o;
  o.TargetPoints = 2000; // 25 points: 4 times finer edges give about 16 times more
  auto r = arm::sizeFromSolution(m.Points, m.Triangles, { u }, o);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_TRUE(r.Warnings.has(arm::Notice::CountAboveLimits)) << r.Warnings.text();
  EXPECT_LT(r.PredictedPoints, 1000.0);
  EXPECT_EQ(r.Sizes.size(), m.Points.size());
  const double refinement = numberAfter(r.Warnings.text(), "Maximum Refinement (now 4) of ");
  ASSERT_GT(refinement, 4.0) << r.Warnings.text();
  EXPECT_NE(r.Warnings.text().find("about " + std::to_string(std::llround(r.PredictedPoints)) + " points"),
    std::string::npos)
    << r.Warnings.text();
  auto advised = o;
  advised.MaximumRefinement = refinement;
  r = arm::sizeFromSolution(m.Points, m.Triangles, { u }, advised);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_TRUE(r.Warnings.empty()) << r.Warnings.text();
  EXPECT_NEAR(r.PredictedPoints, 2000.0, 2.0);

  // Fewer points than a mesh of the maximum size has: the coarsest sizes,
  // and the Maximum Size that reaches the count.
  auto few = o;
  few.TargetPoints = 2;
  few.MaximumSize = 0.5;
  r = arm::sizeFromSolution(m.Points, m.Triangles, { u }, few);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_TRUE(r.Warnings.has(arm::Notice::CountBelowLimits)) << r.Warnings.text();
  EXPECT_GT(numberAfter(r.Warnings.text(), "Maximum Size (now 0.5) must be at least "), 0.5) << r.Warnings.text();
  for (double h : r.Sizes)
  {
    EXPECT_LE(h, 0.5);
  }
}
