// Shared helpers of the mesher tests: build inputs, run the mesher, check the
// result with the independent checker and measure quality.
#pragma once

#include "MeshChecker.h"
#include "Meshing/Mesher2D.h"

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace armtest
{

/// A boundary given as loops with the domain on their left (outer loops
/// counter-clockwise, holes clockwise), so the tests know the interior angles.
struct Shape
{
  std::vector<std::vector<arm::Vec2>> Loops;
  std::vector<std::vector<double>> Sizes; // per loop vertex; empty = uniform
  std::vector<std::vector<arm::Vec2>> Constraints;
  std::vector<std::vector<double>> ConstraintSizes; // per constraint point; empty = 0.05 where sized
  std::vector<arm::Vec2> ControlPoints;
  std::vector<double> ControlSizes;
};

std::vector<arm::Vec2> circleLoop(double cx, double cy, double r, int n, bool clockwise);
std::vector<arm::Vec2> rectLoop(double x0, double y0, double x1, double y1, bool clockwise);

arm::BoundaryInput toInput(const Shape& shape);

/// Up to three circular holes (clockwise loops of 6-25 points) inside the
/// disc of radius 0.45, kept 0.03 apart, each with one size in
/// [0.2, 1] hBase; the tries drawn from `rng` in a fixed order.
struct RandomHole
{
  std::vector<arm::Vec2> Loop;
  double Size = 0.0;
};
std::vector<RandomHole> randomHoles(std::mt19937& rng, double hBase);

/// The sorted angles (radians) of a random star-shaped polygon of n
/// vertices: jittered around an even spacing, or (spiky) fully random, which
/// gives thin spikes. A gap wider than 0.9 pi gets a vertex in its middle, so
/// the polygon sorted by angle stays simple. `uniform` (values in [0, 1)) is
/// called n times, in order.
std::vector<double> starAngles(int n, bool spiky, const std::function<double()>& uniform);

/// The checker's input for a mesh of the unit square (corners as the input).
CheckInput unitSquareCheck(
  const std::vector<arm::Vec2>& points, const std::vector<std::array<std::int32_t, 3>>& triangles);

/// The domain's area from the shape alone: signed shoelace sum of the loops.
double shapeArea(const Shape& shape);

struct Report
{
  std::string Validity; // empty when valid
  QualityStats Quality;
  double AngleShortfall = 0.0; // worst (required - actual) min angle, <= 0 when all pass
  double EdgeFractionInRange = 0.0;
  double SizeDeviation = 0.0; // mean |ln(length / target)| over the edges
  std::size_t Triangles = 0;
};

/// Checks validity and the quality bars: min angle >= 30 degrees except at an
/// input corner sharper than 60 degrees (then half the corner), and the share of
/// edges within [1/sqrt 2, sqrt 2] of the target size at their mid-point.
Report meshAndCheck(const Shape& shape, const arm::MesherOptions& options, arm::MeshResult* out = nullptr);

} // namespace armtest
