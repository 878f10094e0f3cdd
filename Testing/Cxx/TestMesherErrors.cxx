// Bad input: every case must end with Ok == false, an error that says what is
// wrong, and no triangles.
#include "MesherCases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
void expectError(const arm::BoundaryInput& in, const std::string& words, double size = 0.1)
{
  arm::MesherOptions o;
  o.TargetSize = size;
  const arm::MeshResult r = arm::generateMesh(in, o);
  EXPECT_FALSE(r.Ok);
  EXPECT_TRUE(r.Triangles.empty());
  EXPECT_NE(r.Error.find(words), std::string::npos) << "the error was: " << r.Error;
}

arm::BoundaryInput square()
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  in.Loops = { { 0, 1, 2, 3 } };
  return in;
}
} // namespace

TEST(MesherErrors, EmptyInput)
{
  expectError(arm::BoundaryInput{}, "no closed boundary loop");
}

TEST(MesherErrors, OpenOuterBoundaryIsNotALoop)
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  in.Constraints = { { 0, 1, 2, 3 } };
  expectError(in, "no closed boundary loop");
}

TEST(MesherErrors, SelfIntersectingLoop)
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } }; // a bow tie
  in.Loops = { { 0, 1, 2, 3 } };
  expectError(in, "cross or overlap");
}

TEST(MesherErrors, CrossingLoops)
{
  arm::BoundaryInput in = square();
  in.Points.insert(in.Points.end(), { { 0.5, 0.5 }, { 1.5, 0.5 }, { 1.5, 1.5 }, { 0.5, 1.5 } });
  in.Loops.push_back({ 4, 5, 6, 7 });
  expectError(in, "cross or overlap");
}

TEST(MesherErrors, LoopTouchingAnotherAtAnEdge)
{
  arm::BoundaryInput in = square();
  in.Points.insert(in.Points.end(), { { 0.5, 0.0 }, { 0.7, 0.2 }, { 0.3, 0.2 } });
  in.Loops.push_back({ 4, 5, 6 });
  expectError(in, "cross or overlap");
}

TEST(MesherErrors, CoincidentVertices)
{
  arm::BoundaryInput in = square();
  in.Points.push_back({ 1, 1 });
  in.Loops = { { 0, 1, 2, 4, 3 } };
  expectError(in, "coincide");
}

TEST(MesherErrors, RepeatedVertexInLoop)
{
  arm::BoundaryInput in = square();
  in.Loops = { { 0, 1, 2, 2, 3 } };
  expectError(in, "used twice");
}

TEST(MesherErrors, NonFiniteCoordinates)
{
  for (double bad : { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    arm::BoundaryInput in = square();
    in.Points[2].x = bad;
    expectError(in, "non-finite");
  }
}

TEST(MesherErrors, BadSizes)
{
  for (double bad : { 0.0, -0.1, std::numeric_limits<double>::quiet_NaN() })
  {
    arm::BoundaryInput in = square();
    in.Sizes = { 0.1, 0.1, bad, 0.1 };
    expectError(in, "sizes must be positive");
  }
}

TEST(MesherErrors, BadTargetSize)
{
  expectError(square(), "target size", 0.0);
  expectError(square(), "target size", -1.0);
  expectError(square(), "target size", std::numeric_limits<double>::quiet_NaN());
}

TEST(MesherErrors, TargetSizeLargerThanTheDomain)
{
  expectError(square(), "larger than the domain", 5.0);
}

TEST(MesherErrors, ConstraintOutsideTheDomain)
{
  arm::BoundaryInput in = square();
  in.Points.insert(in.Points.end(), { { 2, 2 }, { 3, 3 } });
  in.Constraints = { { 4, 5 } };
  expectError(in, "outside the domain");
}

TEST(MesherErrors, BadControlPoint)
{
  arm::BoundaryInput in = square();
  in.ControlPoints = { { 0.5, 0.5 } };
  in.ControlSizes = { -1.0 };
  expectError(in, "control point 0");
}

TEST(MesherErrors, DegenerateLoop)
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 0 }, { 2, 0 } };
  in.Loops = { { 0, 1, 2 } };
  expectError(in, "cross or overlap");
}


// A sliver 1e8 long at size 1 would need 2e8 boundary nodes (its area, 5e4,
// fits in memory): refused, and at once (the split's bound from the end
// sizes), not after marching its length.
TEST(MesherErrors, BoundaryNeedingOverTenMillionNodes)
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1e8, 0 }, { 1e8, 1e-3 }, { 0, 1e-3 } };
  in.Loops = { { 0, 1, 2, 3 } };
  expectError(in, "more than ten million nodes", 1.0);
}

// A unit square at size 1e-5 needs about 2e10 triangles (some 2 TB): refused
// before anything is allocated, with the factor the sizes must grow by; and
// a 40-gon in metres 1,000 km across at size 0.05 (no side above ten million
// nodes) is refused the same way.
TEST(MesherErrors, MeshLargerThanTheMemoryIsRefusedBeforeMeshing)
{
  expectError(square(), "would have at least 1.8e+10 triangles", 1e-5);
  expectError(square(), "times larger", 1e-5);
  arm::BoundaryInput wide;
  wide.Loops.emplace_back();
  for (int i = 0; i < 40; ++i)
  {
    const double a = 2.0 * M_PI * i / 40.0;
    wide.Points.push_back({ 5e5 * std::cos(a), 5e5 * std::sin(a) });
    wide.Loops[0].push_back(i);
  }
  expectError(wide, "of memory, where", 0.05);
}

// validateBoundary runs generateMesh's checks alone: the same error word for
// word and the same code, and Ok (without a mesh) for good input.
TEST(MesherErrors, ValidateBoundaryGivesTheMeshersErrorsWithTheirCodes)
{
  arm::MesherOptions o;
  o.TargetSize = 0.1;
  const arm::MeshResult good = arm::validateBoundary(square(), o);
  EXPECT_TRUE(good.Ok) << good.Error;
  EXPECT_EQ(good.Code, arm::Outcome::Ok);
  EXPECT_TRUE(good.Triangles.empty());

  arm::BoundaryInput bow;
  bow.Points = { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } };
  bow.Loops = { { 0, 1, 2, 3 } };
  const arm::MeshResult checked = arm::validateBoundary(bow, o);
  const arm::MeshResult meshed = arm::generateMesh(bow, o);
  EXPECT_FALSE(checked.Ok);
  EXPECT_EQ(checked.Code, arm::Outcome::BadInput);
  EXPECT_EQ(checked.Error, meshed.Error);
  EXPECT_EQ(meshed.Code, arm::Outcome::BadInput);

  o.TargetSize = 1e-5;
  EXPECT_EQ(arm::validateBoundary(square(), o).Code, arm::Outcome::TooLarge);
}

// The front's own stops carry their codes: the triangle bound and an abort.
TEST(MesherErrors, TheFrontsStopsHaveTheirCodes)
{
  arm::MesherOptions o;
  o.TargetSize = 0.1;
  o.Front.MaxTriangles = 1;
  const arm::MeshResult bounded = arm::generateMesh(square(), o);
  EXPECT_FALSE(bounded.Ok);
  EXPECT_EQ(bounded.Code, arm::Outcome::TriangleLimit) << bounded.Error;
  o.Front.MaxTriangles = 0;
  o.Front.Progress = [](double) { return false; };
  const arm::MeshResult aborted = arm::generateMesh(square(), o);
  EXPECT_FALSE(aborted.Ok);
  EXPECT_EQ(aborted.Code, arm::Outcome::Aborted) << aborted.Error;
  EXPECT_EQ(aborted.Error, "meshing was aborted");
}
