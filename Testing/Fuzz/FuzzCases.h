// Random mesher inputs for the robustness tests: valid domains (stars, grid
// walks, channels, spikes, holes and islands, constraints, multi-scale sizes,
// scaled and moved far from the origin), each checked exactly on its final
// coordinates, and bad inputs made from them, each of which must be refused.
// The domains are drawn in FuzzDomains.cxx, the bad inputs in FuzzBadInputs.cxx,
// and run and kept as files in FuzzCases.cxx.
#pragma once

#include "MesherCases.h"

#include <cstdint>
#include <string>
#include <vector>

namespace armfuzz
{

/// A valid domain: loops with the domain on their left (outer loops and
/// islands counter-clockwise, holes clockwise), as armtest::Shape asks.
struct ValidCase
{
  std::string Kind;
  armtest::Shape Shape;
  arm::MesherOptions Options;
};

/// A bad input and what is wrong with it.
struct BadCase
{
  std::string Kind;
  arm::BoundaryInput Input;
  arm::MesherOptions Options;
};

ValidCase randomValidCase(std::uint64_t seed);
BadCase randomBadCase(std::uint64_t seed);

/// Empty when the loops and constraints are simple, do not touch or cross
/// (exact predicates on the coordinates as given), and the constraints lie
/// inside the domain; otherwise what is wrong.
std::string checkShape(const armtest::Shape& shape);

/// A valid case's verdict.
struct ValidOutcome
{
  std::string Failure;          // empty when the mesh is valid
  std::string UnwarnedMiss;     // empty unless the angle bar is missed without a warning
  bool MissedBar = false;       // some triangle below the angle bar
  bool Warned = false;          // the mesher gave a warning
  double Shortfall = 0.0;       // worst (bar - angle) in degrees
  arm::Vec2 WorstAt{};          // centroid of the worst triangle
  double SizesFromSharpCorner = 0.0; // its distance to the nearest sharp input corner, in sizes
  std::size_t Triangles = 0;
};

/// Meshes the case and checks it: a valid mesh (the exact checker; a mesher
/// error is a failure), and the angle bar met or a warning given.
ValidOutcome runValidCase(const ValidCase& c);

/// Empty when the mesher refuses the input with an error and no triangles.
std::string runBadCase(const BadCase& c);

/// Text files that keep a case (hexadecimal floats, exact).
void writeValidCase(const ValidCase& c, const std::string& path);
void writeBadCase(const BadCase& c, const std::string& path);
/// Reads either kind; returns false with `error` set when the file is not one.
bool readCase(const std::string& path, ValidCase& valid, BadCase& bad, bool& isValid, std::string& error);

} // namespace armfuzz
