// The boundary of a triangle mesh as the mesher's input: loops of boundary
// edges, their corners kept, the stretches between corners split again by
// new sizes along the old edges.
#pragma once

#include "Meshing/Mesher2D.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{

/// Closed loops of boundary edges (edges of one triangle), as point ids in
/// the order that keeps the domain on the left, and their corners: vertices
/// where the boundary turns by more than the feature angle, or where the point
/// marker (when given) differs from a neighbour's along the loop. A loop with
/// no corner gets one at its first vertex.
struct MeshBoundary
{
  std::vector<std::vector<std::int32_t>> Loops;
  std::vector<std::vector<char>> Corners;
};

/// Error (empty when fine) when an edge has more than two triangles or the
/// boundary meets itself at a vertex.
MeshBoundary meshBoundary(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<std::int32_t>& markers,
  double featureAngleDeg, std::string& error);

/// The boundary split by sizes (one per old point): each stretch between two
/// corners gets round(integral of ds / h) edges (at least one; a loop at least
/// three), placed along the old edges so each covers an equal share of that
/// integral, h varying linearly along each old edge.
struct SplitBoundary
{
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  std::vector<std::vector<std::int32_t>> Loops; // indices into Points
  /// Where each point lies: on the old edge From-To at parameter T (a corner
  /// has T = 0 on its own id: From = To).
  std::vector<std::int32_t> From, To;
  std::vector<double> T;
  /// The stretch's marker for points inside a stretch, the corner's own
  /// marker for corners (-1 without markers).
  std::vector<std::int32_t> Markers;
};

SplitBoundary splitOldBoundary(const std::vector<Vec2>& points, const MeshBoundary& boundary,
  const std::vector<double>& sizes, const std::vector<std::int32_t>& markers);

} // namespace arm
