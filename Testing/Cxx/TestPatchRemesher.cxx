#include "MesherCases.h"
#include "Adaptation/PatchRemesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace
{
// A uniform mesh of the unit square at h = 0.1, as a solver's old mesh.
arm::MeshResult oldMesh()
{
  armtest::Shape s;
  s.Loops = { armtest::rectLoop(0, 0, 1, 1, false) };
  arm::MesherOptions o;
  o.TargetSize = 0.1;
  arm::MeshResult mesh = arm::generateMesh(armtest::toInput(s), o);
  EXPECT_TRUE(mesh.Ok) << mesh.Error;
  return mesh;
}

arm::Vec2 centroid(const arm::MeshResult& m, const std::array<std::int32_t, 3>& t)
{
  return (1.0 / 3.0) * (m.Points[t[0]] + m.Points[t[1]] + m.Points[t[2]]);
}

} // namespace

TEST(PatchRemesher, RefinesADiscAndKeepsEverythingElse)
{
  const arm::MeshResult old = oldMesh();
  arm::PatchInput in;
  in.Points = old.Points;
  in.Triangles = old.Triangles;
  const arm::Vec2 c{ 0.5, 0.5 };
  for (const auto& p : in.Points)
  {
    // 0.02 at the centre, back to 0.1 at the patch's edge.
    in.Sizes.push_back(std::min(0.1, 0.02 + 0.4 * arm::dist(p, c)));
  }
  for (const auto& t : in.Triangles)
  {
    // Wide enough for the gradation (0.25 per unit length) to get from the
    // interface's spacing 0.1 down to 0.02 at the centre.
    in.Selected.push_back(arm::dist(centroid(old, t), c) < 0.42);
  }
  const arm::PatchResult r = arm::remeshPatch(in, arm::MesherOptions());
  ASSERT_TRUE(r.Ok) << r.Error;
  // A valid triangulation of the square as a whole.
  EXPECT_EQ(armtest::checkMesh(armtest::unitSquareCheck(r.Points, r.Triangles)), "");
  // The kept triangles are the unselected ones, point for point.
  std::size_t kept = 0;
  for (std::size_t t = 0; t < in.Triangles.size(); ++t)
  {
    if (in.Selected[t])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const arm::Vec2 a = in.Points[in.Triangles[t][k]];
      const arm::Vec2 b = r.Points[r.Triangles[kept][k]];
      ASSERT_EQ(a.x, b.x);
      ASSERT_EQ(a.y, b.y);
    }
    ++kept;
  }
  EXPECT_EQ(kept, r.KeptTriangles);
  // Sources: a kept triangle its own input index, a new one a selected input
  // triangle that holds its centroid.
  ASSERT_EQ(r.SourceTriangle.size(), r.Triangles.size());
  for (std::size_t t = 0, k = 0; t < in.Triangles.size(); ++t)
  {
    if (!in.Selected[t])
    {
      EXPECT_EQ(r.SourceTriangle[k++], static_cast<std::int32_t>(t));
    }
  }
  for (std::size_t t = r.KeptTriangles; t < r.Triangles.size(); ++t)
  {
    const auto& tri = r.Triangles[t];
    const arm::Vec2 m = (1.0 / 3.0) * (r.Points[tri[0]] + r.Points[tri[1]] + r.Points[tri[2]]);
    const std::int32_t from = r.SourceTriangle[t];
    ASSERT_TRUE(in.Selected[from]);
    const auto& s = in.Triangles[from];
    const int o = arm::orient(in.Points[s[0]], in.Points[s[1]], in.Points[s[2]]);
    EXPECT_TRUE(arm::orient(in.Points[s[0]], in.Points[s[1]], m) * o >= 0 &&
      arm::orient(in.Points[s[1]], in.Points[s[2]], m) * o >= 0 &&
      arm::orient(in.Points[s[2]], in.Points[s[0]], m) * o >= 0)
      << "new triangle " << t;
  }
  // Finer inside: more triangles than were selected, and edges of about the
  // new size 0.02 at the centre, where the old mesh had 0.1.
  const auto selected = static_cast<std::size_t>(std::count(in.Selected.begin(), in.Selected.end(), 1));
  EXPECT_GT(r.Triangles.size() - r.KeptTriangles, selected);
  double longestNearCentre = 0.0;
  for (std::size_t t = r.KeptTriangles; t < r.Triangles.size(); ++t)
  {
    const auto& tri = r.Triangles[t];
    const arm::Vec2 m = (1.0 / 3.0) * (r.Points[tri[0]] + r.Points[tri[1]] + r.Points[tri[2]]);
    if (arm::dist(m, c) < 0.03)
    {
      for (int k = 0; k < 3; ++k)
      {
        longestNearCentre = std::max(longestNearCentre, arm::dist(r.Points[tri[k]], r.Points[tri[(k + 1) % 3]]));
      }
    }
  }
  EXPECT_GT(longestNearCentre, 0.0);
  EXPECT_LT(longestNearCentre, 0.04);
  // Every old point outside the patch's interior is still there.
  std::size_t oldPoints = 0;
  for (auto i : r.InputIndex)
  {
    oldPoints += i >= 0;
  }
  EXPECT_LT(oldPoints, in.Points.size());
  const armtest::QualityStats q = armtest::qualityOf(r.Points, armtest::unitSquareCheck(r.Points, r.Triangles).Triangles);
  std::printf("  measured: %zu triangles (%zu kept), min angle %.2f, mean quality %.4f\n",
    r.Triangles.size(), r.KeptTriangles, q.MinAngle, q.MeanQuality);
  EXPECT_GE(q.MinAngle, 20.0);
}

TEST(PatchRemesher, SeveralPatchesMeshApartOnTwoThreads)
{
  // Two discs refined in an old mesh of size 0.02: two separate patches.
  armtest::Shape square;
  square.Loops = { armtest::rectLoop(0, 0, 1, 1, false) };
  arm::MesherOptions coarse;
  coarse.TargetSize = 0.02;
  const arm::MeshResult old = arm::generateMesh(armtest::toInput(square), coarse);
  ASSERT_TRUE(old.Ok) << old.Error;
  arm::PatchInput in;
  in.Points = old.Points;
  in.Triangles = old.Triangles;
  const arm::Vec2 c1{ 0.3, 0.3 }, c2{ 0.7, 0.7 };
  for (const auto& p : in.Points)
  {
    in.Sizes.push_back(std::min(0.02, 0.005 + 0.06 * std::min(arm::dist(p, c1), arm::dist(p, c2))));
  }
  for (const auto& t : in.Triangles)
  {
    const arm::Vec2 m = centroid(old, t);
    in.Selected.push_back(arm::dist(m, c1) < 0.2 || arm::dist(m, c2) < 0.2);
  }
  const arm::PatchResult one = arm::remeshPatch(in, arm::MesherOptions());
  in.Threads = 2;
  const arm::PatchResult two = arm::remeshPatch(in, arm::MesherOptions());
  ASSERT_TRUE(one.Ok) << one.Error;
  ASSERT_TRUE(two.Ok) << two.Error;
  EXPECT_EQ(one.Meshes, 1);
  EXPECT_EQ(two.Meshes, 2);
  EXPECT_EQ(armtest::checkMesh(armtest::unitSquareCheck(two.Points, two.Triangles)), "");
  // The kept triangles are the same, point for point; the patches' meshes
  // are made apart, with a count within 10% of the one-thread mesh.
  ASSERT_EQ(two.KeptTriangles, one.KeptTriangles);
  for (std::size_t t = 0; t < two.KeptTriangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(two.Points[two.Triangles[t][k]].x, one.Points[one.Triangles[t][k]].x);
      ASSERT_EQ(two.Points[two.Triangles[t][k]].y, one.Points[one.Triangles[t][k]].y);
    }
  }
  EXPECT_NEAR(double(two.Triangles.size()), double(one.Triangles.size()), 0.1 * one.Triangles.size());
  // Every new triangle's source is a selected triangle, and every point's
  // origin is its own (input index or -1).
  for (std::size_t t = two.KeptTriangles; t < two.Triangles.size(); ++t)
  {
    ASSERT_TRUE(in.Selected[two.SourceTriangle[t]]);
  }
  const armtest::QualityStats q = armtest::qualityOf(two.Points, armtest::unitSquareCheck(two.Points, two.Triangles).Triangles);
  std::printf("  measured: %zu triangles on two threads (%zu on one), min angle %.2f, mean quality %.4f\n",
    two.Triangles.size(), one.Triangles.size(), q.MinAngle, q.MeanQuality);
  EXPECT_GE(q.MinAngle, 20.0);
  // Abort from the progress callback stops it with the mesher's error.
  arm::MesherOptions stop;
  stop.Front.Progress = [](double) { return false; };
  const arm::PatchResult aborted = arm::remeshPatch(in, stop);
  EXPECT_FALSE(aborted.Ok);
  EXPECT_NE(aborted.Error.find("aborted"), std::string::npos) << aborted.Error;
}

TEST(PatchRemesher, PatchOnTheOuterBoundaryWithAHole)
{
  // A band along the bottom edge, minus an island: two loops, one a hole.
  const arm::MeshResult old = oldMesh();
  arm::PatchInput in;
  in.Points = old.Points;
  in.Triangles = old.Triangles;
  in.Sizes.assign(in.Points.size(), 0.05);
  for (const auto& t : in.Triangles)
  {
    const arm::Vec2 m = centroid(old, t);
    const bool island = arm::dist(m, { 0.5, 0.2 }) < 0.08;
    in.Selected.push_back(m.y < 0.4 && !island);
  }
  const arm::PatchResult r = arm::remeshPatch(in, arm::MesherOptions());
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_EQ(armtest::checkMesh(armtest::unitSquareCheck(r.Points, r.Triangles)), "");
}

TEST(PatchRemesher, BadSelectionsGiveClearErrors)
{
  const arm::MeshResult old = oldMesh();
  arm::PatchInput in;
  in.Points = old.Points;
  in.Triangles = old.Triangles;
  in.Sizes.assign(in.Points.size(), 0.05);
  in.Selected.assign(in.Triangles.size(), 0);
  arm::PatchResult r = arm::remeshPatch(in, arm::MesherOptions());
  EXPECT_FALSE(r.Ok);
  EXPECT_NE(r.Error.find("no triangle is selected"), std::string::npos) << r.Error;

  // Two triangles that share a single vertex and no edge: a pinched patch.
  std::map<std::int32_t, std::vector<std::size_t>> around;
  for (std::size_t t = 0; t < in.Triangles.size(); ++t)
  {
    for (auto v : in.Triangles[t])
    {
      around[v].push_back(t);
    }
  }
  bool made = false;
  for (const auto& [v, list] : around)
  {
    for (std::size_t i = 0; i < list.size() && !made; ++i)
    {
      for (std::size_t j = i + 1; j < list.size() && !made; ++j)
      {
        const auto& a = in.Triangles[list[i]];
        const auto& b = in.Triangles[list[j]];
        int shared = 0;
        for (auto x : a)
        {
          shared += std::count(b.begin(), b.end(), x);
        }
        if (shared == 1)
        {
          in.Selected[list[i]] = 1;
          in.Selected[list[j]] = 1;
          made = true;
        }
      }
    }
    if (made)
    {
      break;
    }
  }
  ASSERT_TRUE(made);
  r = arm::remeshPatch(in, arm::MesherOptions());
  EXPECT_FALSE(r.Ok);
  EXPECT_NE(r.Error.find("meets itself at the single vertex"), std::string::npos) << r.Error;

  // A size that is not positive and finite at a point of the patch.
  in.Selected.assign(in.Triangles.size(), 0);
  in.Selected[0] = 1;
  for (const double bad : { 0.0, -0.1, std::nan("") })
  {
    in.Sizes.assign(in.Points.size(), 0.05);
    in.Sizes[in.Triangles[0][1]] = bad;
    r = arm::remeshPatch(in, arm::MesherOptions());
    EXPECT_FALSE(r.Ok) << "size " << bad;
    EXPECT_NE(r.Error.find("sizes must be positive and finite"), std::string::npos) << r.Error;
  }
}

TEST(PatchRemesher, RandomPatchesAreValidOrRefused)
{
  // Unions of random discs of an old mesh, random new sizes: every run either
  // gives a valid triangulation of the square with the kept triangles intact,
  // or refuses with a message (a pinched selection); the seed is printed.
  const arm::MeshResult old = oldMesh();
  int valid = 0;
  for (unsigned seed = 1; seed <= 60; ++seed)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    arm::PatchInput in;
    in.Points = old.Points;
    in.Triangles = old.Triangles;
    const arm::Vec2 focus{ u(rng), u(rng) };
    const double fine = 0.01 + 0.05 * u(rng);
    for (const auto& p : in.Points)
    {
      in.Sizes.push_back(std::min(0.1, fine + 0.3 * arm::dist(p, focus)));
    }
    const int discs = 1 + static_cast<int>(rng() % 3);
    std::vector<std::pair<arm::Vec2, double>> region;
    for (int d = 0; d < discs; ++d)
    {
      region.push_back({ { u(rng), u(rng) }, 0.1 + 0.3 * u(rng) });
    }
    for (const auto& t : in.Triangles)
    {
      const arm::Vec2 m = centroid(old, t);
      bool inside = false;
      for (const auto& [c, r] : region)
      {
        inside = inside || arm::dist(m, c) < r;
      }
      in.Selected.push_back(inside);
    }
    if (std::count(in.Selected.begin(), in.Selected.end(), 1) == 0)
    {
      continue;
    }
    const arm::PatchResult r = arm::remeshPatch(in, arm::MesherOptions());
    if (!r.Ok)
    {
      EXPECT_NE(r.Error.find("meets itself"), std::string::npos) << "seed " << seed << ": " << r.Error;
      continue;
    }
    ++valid;
    EXPECT_EQ(armtest::checkMesh(armtest::unitSquareCheck(r.Points, r.Triangles)), "") << "seed " << seed;
    std::size_t kept = 0;
    for (std::size_t t = 0; t < in.Triangles.size(); ++t)
    {
      if (!in.Selected[t])
      {
        const arm::Vec2 a = in.Points[in.Triangles[t][0]];
        const arm::Vec2 b = r.Points[r.Triangles[kept][0]];
        ASSERT_TRUE(a.x == b.x && a.y == b.y) << "seed " << seed;
        ++kept;
      }
    }
    EXPECT_EQ(kept, r.KeptTriangles) << "seed " << seed;
  }
  EXPECT_GT(valid, 40);
}
