// Local optimisation of a triangle mesh after the front has closed: collapses
// of interior edges far below their target size, edge flips that raise the
// smallest angle of the two triangles sharing an edge, node moves toward the
// centroid of their neighbours kept only when the smallest angle around the
// node gets larger, a compass search that moves the nodes of the worst
// triangles, then flips that even out the nodes' valences (each judged after
// relaxing the nodes around it) and moves that raise the mean radius ratio.
// Boundary and constraint edges are never flipped, and nodes on them
// never go and only slide along straight input edges, so the mesh still
// conforms. Every "smallest angle" here leaves out an angle between two input
// edges (a sharp corner's own triangle): nothing can change it, and counting
// it would stop every move around the corner (see docs/design.md).
#pragma once

#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace arm
{

struct OptimizeStats
{
  std::int64_t Collapses = 0;
  std::int64_t Flips = 0;
  std::int64_t Moves = 0;
  /// `progress` returned false: the mesh is valid but not fully optimised.
  bool Aborted = false;
};

/// `sizes` holds the target size at each node and `sizeAt` evaluates the size
/// field (empty: no collapses). `fixedNodes` marks nodes that must not move off
/// the boundary (boundary nodes); `fixedEdges` lists edges that must not be
/// flipped (boundary and constraint edges). A fixed node with a non-zero `slide`
/// direction (a node that splits a straight input edge) may move along that
/// direction. Fixed nodes are never removed; nodes removed by collapses are
/// dropped from `points` and `sizes` at the end, keeping the order of the others.
/// Triangles stay counter-clockwise; every accepted change is checked with the
/// exact orientation test. At most `passes` rounds of collapses, flips and moves.
/// `progress`, when given, is called between passes with the fraction done
/// (0 to 1); when it returns false the optimisation stops there.
OptimizeStats optimizeMesh(std::vector<Vec2>& points,
  std::vector<std::array<std::int32_t, 3>>& triangles, std::vector<double>& sizes,
  const std::function<double(Vec2)>& sizeAt, const std::vector<char>& fixedNodes,
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges, int passes,
  const std::vector<Vec2>& slide = {}, const std::function<bool(double)>& progress = {});

/// Gives two triangles to each corner of the boundary that has one, with an
/// angle of at least CornerSplitAngle: the edge across from the corner is split
/// at its mid-point, with the triangle beyond it, before the post-pass smooths
/// the new node. One triangle at a right-angled corner has angles 45-45-90
/// (radius ratio 0.83); two have 45 degrees at the corner and, once smoothed,
/// radius ratios of about 0.92. Only where the corner's sides have about the
/// size asked (at most 1.5 times it) and the edge across is at least
/// CornerSplitLength times it, and only where one of the two nodes at the
/// sides' other ends has more than the three triangles of a straight wall
/// (elsewhere the split loses, see docs/design.md). Not at a corner
/// with a side in `keptEdges` (edges kept whole), nor across an edge in
/// `fixedEdges` (a constraint) or on the boundary. `boundaryNodes` are the
/// first nodes; new nodes are appended to `points` and `sizes` (at
/// `sizeAt`), new triangles to `triangles`, all counter-clockwise by the
/// exact test. Returns the number of corners split.
constexpr double CornerSplitAngle = 85.0;
constexpr double CornerSplitLength = 1.3;
std::int64_t splitCornerTriangles(std::vector<Vec2>& points,
  std::vector<std::array<std::int32_t, 3>>& triangles, std::vector<double>& sizes,
  const std::function<double(Vec2)>& sizeAt, std::size_t boundaryNodes,
  const std::vector<std::array<std::int32_t, 2>>& fixedEdges,
  const std::vector<std::array<std::int32_t, 2>>& keptEdges);

} // namespace arm
