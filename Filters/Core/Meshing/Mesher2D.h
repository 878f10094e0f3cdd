// From boundary polylines to a graded triangle mesh: checks the input, finds
// which loops are holes from their nesting, subdivides the boundary by the size
// field and runs the advancing front.
#pragma once

#include "Common/Result.h"
#include "Meshing/Front/AdvancingFront.h"
#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace arm
{

struct BoundaryInput
{
  std::vector<Vec2> Points;
  /// Target size at each point; empty means MesherOptions::TargetSize everywhere.
  std::vector<double> Sizes;
  /// Closed loops as point indices, the closing edge implied (last back to first).
  /// Orientation and order do not matter: holes are found from nesting.
  std::vector<std::vector<std::int32_t>> Loops;
  /// Optional, parallel to Loops: a non-zero flag keeps the edge from
  /// Loops[l][i] to the next vertex as one edge (not split by the sizes), as
  /// where a new patch meets a kept mesh.
  std::vector<std::vector<char>> KeptLoopEdges;
  /// Open polylines inside the domain that the mesh must conform to.
  std::vector<std::vector<std::int32_t>> Constraints;
  /// Interior size control points.
  std::vector<Vec2> ControlPoints;
  std::vector<double> ControlSizes;
  /// Optional background mesh: sizes at its points, interpolated linearly in
  /// its triangles; the field is the smaller of these and the cones of the
  /// boundary and control points (see BackgroundSizes.h).
  std::vector<Vec2> BackgroundPoints;
  std::vector<std::array<std::int32_t, 3>> BackgroundTriangles;
  std::vector<double> BackgroundPointSizes;
};

struct MesherOptions
{
  double TargetSize = 0.1;
  /// Largest ratio between the sizes of neighbouring elements (> 1).
  double Gradation = 1.25;
  /// Keep the input boundary vertices as the only boundary nodes. A kept edge
  /// longer than 1.5 times the sizes at its ends then sets the size next to
  /// it; without it, the boundary's own narrow gaps cap the sizes.
  bool KeepBoundaryVertices = false;
  /// Rounds of collapses, flips, guarded smoothing and compass search after the
  /// front closes (0: none). With 0 the front runs with the rules of the front
  /// alone (FrontOptions::frontAlone(), whatever Front asks for them). On by
  /// default: the front alone misses the bars at very sharp wedges and
  /// constraint corners and keeps fewer edges within sqrt 2 of their sizes
  /// (see docs/design.md, "The front alone").
  int OptimizePasses = 2;
  FrontOptions Front;
};

struct MeshResult
{
  bool Ok = false;
  /// Why it failed (Ok when it did not); Error is the user's message.
  Outcome Code = Outcome::Ok;
  std::string Error;
  /// Set when the mesh is valid but differs from what was asked: kept edges
  /// much longer than the sizes at their ends made it coarser next to them, a
  /// gap between boundaries too narrow to resolve holds thin triangles, or
  /// triangles miss the angle bar.
  WarningList Warnings;
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  /// Loop index (or loop count + constraint index) of each boundary node, -1 inside.
  std::vector<std::int32_t> Markers;
  /// Counter-clockwise triangles.
  std::vector<std::array<std::int32_t, 3>> Triangles;
  /// Index in Points of each input point used by a loop or constraint (-1 if unused).
  std::vector<std::int32_t> InputToMesh;
  /// Domain area: outer loops minus holes.
  double DomainArea = 0.0;
};

MeshResult generateMesh(const BoundaryInput& input, const MesherOptions& options);

/// A target size from the input's extent, where the user gives none: a
/// twentieth of the larger side of the bounding box of the loops' and
/// constraints' points (1 where they span nothing), so a domain in any unit
/// gets a mesh of a few thousand triangles, as Gmsh's default size follows
/// the model's extent.
double automaticTargetSize(const BoundaryInput& input);

/// The checks generateMesh starts with, on their own and without meshing:
/// the options, points, loops, constraints and sizes, the loops' nesting, and
/// the memory the mesh needs. Ok (no data), or the error generateMesh gives.
MeshResult validateBoundary(const BoundaryInput& input, const MesherOptions& options);

} // namespace arm
