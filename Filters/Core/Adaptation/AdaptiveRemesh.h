// One adaptive step on a triangle mesh: the sizes that reach an error level
// from a solution (sizeFromSolution), then a new mesh of the whole domain
// (its boundary recovered from the old mesh) or of the patches whose size
// changes, each new point traced to where it lies in the old mesh so the
// solution can be carried over.
#pragma once

#include "Adaptation/MeshBoundary.h"
#include "Adaptation/SizeFromSolution.h"
#include "Meshing/Mesher2D.h"

#include <functional>

namespace arm
{

struct AdaptiveRemeshOptions
{
  SizeFromSolutionOptions Size;
  /// Remesh only the cells whose new size differs from their edge lengths by
  /// more than PatchFactor (either way), grown by rings of neighbours so the
  /// gradation can be met, and by the kept cells that would make poor seams
  /// (strips, teeth, cells below the angle bar); every other cell stays as
  /// it is. The patches may coarsen the mesh's own boundary (FeatureAngle).
  bool Patches = false;
  double PatchFactor = 1.5;
  /// Boundary vertices turning by more than this (degrees) stay.
  double FeatureAngle = 30.0;
  int OptimizePasses = 2;
  /// Optional: the domain's original boundary curves, finer than the old
  /// mesh's boundary edges. The whole-domain step puts its new boundary nodes
  /// on them (the nearest point within a quarter of the old edge), so a
  /// curved boundary stays on its curve rather than on the old chords.
  std::vector<std::vector<Vec2>> Curves;
  /// When a point or cell count is asked, at most this many meshes are made
  /// to bring the count within CountTolerance of it (each corrects the error
  /// level by the ratio of the count asked to the count made).
  int MaxCountAttempts = 4;
  double CountTolerance = 0.05;
  /// Threads for the whole-domain mesh (generateMeshInParallel: 0 or less,
  /// all cores; 1, the serial mesher) and the predicted triangle count below
  /// which one thread meshes it. Each cut adds a boundary node where it
  /// crosses the new boundary. In Patches mode, separate patches are meshed
  /// at the same time (PatchInput::Threads).
  int Threads = 1;
  double MinTriangles = 0.0;
  std::function<bool(double)> Progress; // false aborts
};

struct AdaptiveRemeshResult
{
  bool Ok = false;
  Outcome Code = Outcome::Ok;
  std::string Error;
  WarningList Warnings;
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  std::vector<std::int32_t> Markers; // boundary marker of each new point, -1 inside
  std::vector<std::array<std::int32_t, 3>> Triangles;
  /// Where each new point lies in the old mesh: on old point From (T = 0,
  /// To = From), on the old edge From-To at parameter T, or (From = -1)
  /// inside, to be located.
  std::vector<std::int32_t> From, To;
  std::vector<double> T;
  /// For each new triangle, the old one it is (kept, in Patches mode), or -1.
  std::vector<std::int32_t> KeptFrom;
  std::size_t KeptTriangles = 0;
  int MeshesMade = 0;
  /// Wall-clock seconds spent on the sizes (all attempts), on the boundary
  /// (loops, corners and their split, or the patch selection) and on meshing.
  double SizeSeconds = 0.0, BoundarySeconds = 0.0, MeshSeconds = 0.0;
  SizeFromSolutionResult SizeField; // on the old mesh
};

/// markers: one per old point, or empty.
AdaptiveRemeshResult adaptiveRemesh(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<std::int32_t>& markers,
  const std::vector<std::vector<double>>& fields, const AdaptiveRemeshOptions& options);

} // namespace arm
