// The paper's advancing-front triangulation (section 4) of a domain bounded by
// an initial front of directed faces (the domain lies on the left of each face).
#pragma once

#include "FrontTree.h"
#include "Geometry.h"
#include "SizeField.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

namespace arm
{

struct FrontOptions
{
  /// The paper's inclusion tolerance: a front point q counts as inside a
  /// candidate triangle when the sine of the angle between every oriented edge
  /// and the vector from that edge's origin to q exceeds -SineTolerance.
  double SineTolerance = 0.1;
  /// Candidates farther than this (relative to the local size) from the ideal
  /// point are not tried on a first attempt: the acceptable deviation. 0.7
  /// rather than 0.6 lets the front take a neighbouring point where a new one
  /// would make a row of short edges: on the graded contraction at 39,000
  /// triangles mean quality 0.974 -> 0.979 (front alone 0.948 -> 0.958, min
  /// angle 8 -> 22 degrees); 0.75 and more leave too few points on the small
  /// graded shapes.
  double MaxDeviation = 0.7;
  /// The ideal point is not made when a front point lies closer to it than
  /// PointClearance times the triangle's side, or a front face closer than
  /// FaceClearance times it; an existing point is taken instead. The mesher
  /// raises them to 0.8 and 0.5 when the front alone makes the mesh (see
  /// MesherOptions::OptimizePasses): fewer new points crowd a front that is
  /// closing, which lifts the front's own smallest angles by 3-8 degrees on
  /// most test shapes, but the post-pass makes a better mean from the closer
  /// points (graded contraction at 36,000 triangles: 0.9844 against 0.9827).
  double PointClearance = 0.7;
  double FaceClearance = 0.35;
  /// An existing front point is taken as apex at once when the triangle's
  /// smallest angle is at least this (degrees); below it the ideal point is
  /// preferred.
  double AcceptAngle = 30.0;
  /// The ideal triangle's sides are at most this many times its base, so a
  /// front of short faces grows toward a larger size over a few layers.
  double MaxStretch = 2.0;
  /// Where the field grows, a face shorter than this fraction of its ideal
  /// triangle's side has its ideal point pushed along it, away from the
  /// nearest front point, so rows widen as the sizes grow (see
  /// spreadIdealPoint). On the graded contraction at 37,000 triangles: mean
  /// quality 0.979 -> 0.985, front alone 0.958 -> 0.973; 0.8 and 0.9 gain less.
  /// 0 turns it off.
  double SpreadRatio = 0.85;
  /// Half-width of the search range around the ideal point, relative to the local size.
  double RangeFactor = 1.5;
  /// The next face is taken from the last range (the paper's spiral) while it
  /// is at most this factor longer than the shortest front face; otherwise the
  /// shortest face is next. 1 is pure shortest-first, a huge value the paper's order.
  double SpiralSlack = 1.1;
  /// Hard bound on the number of triangles; 0 derives one from area and sizes.
  std::int64_t MaxTriangles = 0;
  /// Called now and then with the meshed fraction of the area; return false to abort.
  std::function<bool(double)> Progress;
};

struct FrontResult
{
  bool Ok = false;
  std::string Error;
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  std::vector<std::array<std::int32_t, 3>> Triangles;
};

/// Meshes the region left of `faces`. `points` and `sizes` are the front nodes;
/// new nodes are appended after them. `domainArea` is the exact area the faces
/// enclose, used for progress and for the final check that the triangles tile
/// the domain exactly once. `holes` are closed loops of faces (domain on their
/// left, as `faces`) inside that region that join the front only when a range
/// query first reaches their bounding box, so a domain with many holes keeps a
/// short front (the range queries cost as much as the front faces in a slab).
/// `corners` (apex, next, previous node) are sharp corners between the faces
/// previous -> apex -> next: each gets the triangle of those three nodes before
/// the front moves, where that triangle is valid.
FrontResult advanceFront(std::vector<Vec2> points, std::vector<double> sizes,
  const std::vector<std::array<std::int32_t, 2>>& faces, const SizeField& field,
  double domainArea, const FrontOptions& options,
  const std::vector<std::vector<std::array<std::int32_t, 2>>>& holes = {},
  const std::vector<std::array<std::int32_t, 3>>& corners = {});

} // namespace arm
