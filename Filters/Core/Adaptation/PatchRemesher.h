// Remeshing one patch of a triangle mesh: the selected triangles are replaced
// by a new advancing-front mesh of the region they cover, graded by new sizes
// at the mesh's nodes. Every other triangle stays exactly as it was, and so
// does every edge where the patch meets them, so the new patch and the kept
// mesh meet edge to edge; where the patch reaches the mesh's own boundary,
// that boundary is split by the new sizes (and, with a feature angle,
// coarsened). Next to the interface the new sizes are raised where they are
// finer than the gradation allows from the interface's spacing.
#pragma once

#include "Common/Geometry.h"
#include "Meshing/Mesher2D.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{

struct PatchInput
{
  std::vector<Vec2> Points;
  /// The new target size at each point (> 0 and finite at the patch's points).
  std::vector<double> Sizes;
  /// Triangles of either orientation (all of one mesh), as point indices.
  std::vector<std::array<std::int32_t, 3>> Triangles;
  /// Non-zero for the triangles to remesh.
  std::vector<char> Selected;
  /// At least 0: where the patch lies on the mesh's own boundary, vertices
  /// closer than the new sizes are dropped, except where the boundary turns
  /// by more than this (degrees), where Markers (when given, one per point)
  /// changes, or that a kept triangle uses. Negative (default): every vertex
  /// stays. Either way the mesher splits the boundary edges left by the sizes.
  double FeatureAngle = -1.0;
  std::vector<std::int32_t> Markers;
  /// Threads for a selection of several patches (separate regions): each is
  /// meshed on its own, at the same time; 1 (default) meshes them together
  /// on one thread, 0 or less uses all cores. A single patch is never cut.
  int Threads = 1;
};

struct PatchResult
{
  bool Ok = false;
  Outcome Code = Outcome::Ok;
  std::string Error;
  WarningList Warnings; // the patch mesher's (see MeshResult::Warnings)
  std::vector<Vec2> Points;
  /// Sizes of the kept points as given; of the new points, the field's.
  std::vector<double> Sizes;
  /// The kept triangles first, in their order and orientation, then the
  /// patch's, counter-clockwise.
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::size_t KeptTriangles = 0;
  /// The meshes made: 1, or the number of patches meshed apart (Threads).
  int Meshes = 1;
  /// For each output triangle, the input triangle it comes from: a kept one
  /// itself, a new one the selected triangle that holds its centroid (for
  /// carrying cell data such as material ids).
  std::vector<std::int32_t> SourceTriangle;
  /// For each output point, its index in the input, or -1 for a new point.
  std::vector<std::int32_t> InputIndex;
  /// For each output point on an input edge: the edge From-To (in the
  /// boundary's order) and the parameter T there; a kept point has From =
  /// To = its input index; -1 for points inside or that the mesher added.
  std::vector<std::int32_t> EdgeFrom, EdgeTo;
  std::vector<double> EdgeT;
};

/// The patch must be a region bounded by simple loops that do not touch each
/// other (holes in it are fine): a selection that meets itself at a single
/// vertex, or a degenerate triangle in it, is an error that names where.
/// `options.KeepBoundaryVertices` is ignored; the other options apply.
PatchResult remeshPatch(const PatchInput& input, MesherOptions options);

} // namespace arm
