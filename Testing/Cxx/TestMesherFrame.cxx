// Input far from the origin and at any scale: the mesher computes in a frame
// centred on the input with an extent near 1 (Common/Frame.h), so a domain
// translated to map coordinates or scaled by 1e-9..1e9 meshes as at home.
#include "MesherCases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using armtest::circleLoop;
using armtest::rectLoop;
using armtest::Shape;

namespace
{
// A square with two holes and an internal constraint, graded by sizes.
Shape holedSquare()
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false), circleLoop(0.3, 0.3, 0.12, 40, true),
    rectLoop(0.55, 0.55, 0.8, 0.75, true) };
  s.Sizes = { { 0.05, 0.03, 0.06, 0.04 }, std::vector<double>(40, 0.02),
    std::vector<double>(4, 0.03) };
  s.Constraints = { { { 0.2, 0.7 }, { 0.4, 0.85 }, { 0.45, 0.65 } } };
  s.ConstraintSizes = { { 0.03, 0.04, 0.03 } };
  return s;
}

// The shape with every point mapped to offset + scale * p and sizes scaled.
Shape moved(const Shape& shape, double scale, arm::Vec2 offset)
{
  auto map = [&](arm::Vec2 p) { return arm::Vec2{ offset.x + scale * p.x, offset.y + scale * p.y }; };
  Shape s = shape;
  for (auto& loop : s.Loops)
  {
    for (auto& p : loop)
    {
      p = map(p);
    }
  }
  for (auto& line : s.Constraints)
  {
    for (auto& p : line)
    {
      p = map(p);
    }
  }
  for (auto& p : s.ControlPoints)
  {
    p = map(p);
  }
  for (auto& sizes : s.Sizes)
  {
    for (double& h : sizes)
    {
      h *= scale;
    }
  }
  for (auto& sizes : s.ConstraintSizes)
  {
    for (double& h : sizes)
    {
      h *= scale;
    }
  }
  for (double& h : s.ControlSizes)
  {
    h *= scale;
  }
  return s;
}

arm::MesherOptions options(double scale)
{
  arm::MesherOptions o;
  o.TargetSize = 0.05 * scale;
  return o;
}
} // namespace

// A site in UTM metres: 500 m across, 4.5e6 m from the origin, and the same
// domain up to 1e9 extents away: valid (checked exactly on the final
// coordinates, the area to 1e-12), with the bars, and within 2% of the
// triangles the domain gets at the origin.
TEST(MesherFrame, FarFromTheOriginMeshesAsAtTheOrigin)
{
  const armtest::Report home = armtest::meshAndCheck(holedSquare(), options(1.0));
  ASSERT_EQ(home.Validity, "");
  const struct
  {
    double Scale;
    arm::Vec2 Offset;
  } cases[] = { { 500.0, { 4.5e6, 5.4e5 } }, { 1.0, { 3e3, -3e3 } }, { 1.0, { 1e5, 0.0 } },
    { 1.0, { -7.3e6, 1.234567e6 } }, { 1.0, { 1e9, 1e9 } }, { 3.0, { -2.5e9, 1.1e9 } } };
  for (const auto& c : cases)
  {
    const armtest::Report r =
      armtest::meshAndCheck(moved(holedSquare(), c.Scale, c.Offset), options(c.Scale));
    ASSERT_EQ(r.Validity, "") << "offset " << c.Offset.x << ", " << c.Offset.y;
    EXPECT_LE(r.AngleShortfall, 0.0) << "offset " << c.Offset.x << ": min angle " << r.Quality.MinAngle;
    EXPECT_GE(r.Quality.MeanQuality, 0.90);
    EXPECT_NEAR(double(r.Triangles), double(home.Triangles), 0.02 * double(home.Triangles))
      << "offset " << c.Offset.x << ", " << c.Offset.y;
  }
}

// Scales by powers of two are exact in the frame, so the mesh is the same
// mesh scaled; scales by powers of ten round, and stay within 2% and the bars.
TEST(MesherFrame, AnyScaleFrom1e9Down)
{
  arm::MeshResult home;
  ASSERT_EQ(armtest::meshAndCheck(holedSquare(), options(1.0), &home).Validity, "");
  for (int e : { -30, -7, 9, 30 })
  {
    const double scale = std::ldexp(1.0, e);
    arm::MeshResult m;
    ASSERT_EQ(armtest::meshAndCheck(moved(holedSquare(), scale, { 0, 0 }), options(scale), &m).Validity, "");
    ASSERT_EQ(m.Triangles, home.Triangles) << "scale 2^" << e;
    ASSERT_EQ(m.Points.size(), home.Points.size());
    for (std::size_t i = 0; i < m.Points.size(); ++i)
    {
      ASSERT_EQ(m.Points[i].x, scale * home.Points[i].x) << "scale 2^" << e << ", point " << i;
      ASSERT_EQ(m.Points[i].y, scale * home.Points[i].y);
    }
  }
  for (double scale : { 1e-9, 1e-6, 1e-3, 1e3, 1e6, 1e9 })
  {
    const armtest::Report r = armtest::meshAndCheck(moved(holedSquare(), scale, { 0, 0 }), options(scale));
    ASSERT_EQ(r.Validity, "") << "scale " << scale;
    EXPECT_LE(r.AngleShortfall, 0.0) << "scale " << scale;
    EXPECT_GE(r.Quality.MeanQuality, 0.90);
    EXPECT_NEAR(double(r.Triangles), double(home.Triangles.size()), 0.02 * double(home.Triangles.size()))
      << "scale " << scale;
  }
}

// Errors and warnings name the user's coordinates and lengths, not the frame's.
TEST(MesherFrame, MessagesNameTheUsersCoordinates)
{
  Shape crossing;
  crossing.Loops = { { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } } };
  const arm::MeshResult bad =
    arm::generateMesh(armtest::toInput(moved(crossing, 500.0, { 4.5e6, 5.4e5 })), options(500.0));
  ASSERT_FALSE(bad.Ok);
  EXPECT_NE(bad.Error.find("4500000"), std::string::npos) << bad.Error;
  EXPECT_NE(bad.Error.find("540500"), std::string::npos) << bad.Error;

  // The target size, refused as larger than the domain: both lengths in metres.
  Shape plain;
  plain.Loops = { rectLoop(0, 0, 1, 1, false) };
  arm::MesherOptions tooBig;
  tooBig.TargetSize = 2000.0;
  const arm::MeshResult refused =
    arm::generateMesh(armtest::toInput(moved(plain, 500.0, { 4.5e6, 5.4e5 })), tooBig);
  ASSERT_FALSE(refused.Ok);
  EXPECT_NE(refused.Error.find("2000"), std::string::npos) << refused.Error;
  EXPECT_NE(refused.Error.find("spans 500"), std::string::npos) << refused.Error;
}
