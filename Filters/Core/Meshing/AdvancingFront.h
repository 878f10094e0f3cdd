// The paper's advancing-front triangulation (section 4) of a domain bounded by
// an initial front of directed faces (the domain lies on the left of each face).
#pragma once

#include "Meshing/FrontTree.h"
#include "Meshing/Geometry.h"
#include "Meshing/SizeField.h"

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
  /// Whether the boundary's own faces are spread too. With the post-pass they
  /// are not: the first row then keeps the wall's spacing, as an equilateral
  /// row, and the second row drops the points the growing sizes ask for, where
  /// the post-pass's valence flips mend them. Spread, the first row dropped
  /// them itself, as two wall faces with one apex (right-angled triangles of
  /// quality 0.75-0.83 every third face, which no flip undid). On the graded
  /// contraction at 37,000 triangles: mean quality 0.9874 -> 0.9884; comb
  /// 0.957 -> 0.964, NACA 0.970 -> 0.972, but the coarse Data contraction
  /// 0.963 -> 0.962 (0.965 -> 0.963 with its control points). The front alone
  /// has no flips: it spreads them (the mesher turns this on with its rules;
  /// without, its smallest angle on the comb fell from 30.2 to 21.9 degrees).
  bool SpreadBoundaryFaces = false;
  /// SpreadRatio where the field is at its cap (at the face and at its ideal
  /// point): rows grown from a wall whose sizes are a little below the cap
  /// keep the wall's spacing along them while their heights follow the
  /// field, so their triangles are taller than equilateral, and at 0.85 they
  /// never spread. On the graded contraction (the inlet: a wall at 0.05-0.055
  /// under a cap of 0.06, triangles of quality 0.989) mean quality 0.9884 ->
  /// 0.9890; with SpreadRatio 0.95 everywhere instead, 0.9888, but the comb
  /// fell from 0.964 to 0.960. The front alone has no flips to mend the rows'
  /// new defects (the square with 400 holes fell to 22.8 degrees): the mesher
  /// turns this off for it.
  double CapSpreadRatio = 0.95;
  /// Three rules for the front alone, which the mesher turns on when it runs
  /// no post-pass (MesherOptions::OptimizePasses = 0). With them the front's
  /// own smallest angle on the test shapes went from 21-30 to 30-45 degrees
  /// and its share of edges within sqrt 2 of their size from 0.90-0.99 to
  /// 0.94-1.0; fuzzed constraints that miss the angle bar went from 939 to
  /// 591 of 2000. The post-pass gains nothing from them (122 of 1000 miss it
  /// either way) and its meshes change, so they are off otherwise.
  ///
  /// Where the ideal point is refused and only a triangle below AcceptAngle
  /// is left, the front point nearest to the ideal point may move there, with
  /// its triangles, and become the apex (the two points merge). Most of the
  /// front's triangles below 30 degrees had come from such fallbacks.
  bool MoveCrowdingPoints = false;
  /// An existing point is taken at once only when the triangle's new sides are
  /// at most this times the mean size at their ends; a longer one is kept as a
  /// fallback (ahead of worse-shaped ones), so the ideal point is tried. 0
  /// turns it off. Edges longer than sqrt 2 had been 4-10% on graded shapes.
  /// A last small cavity whose best triangulation has a diagonal longer than
  /// this gets a point at its centroid or on that diagonal (see closeSmallLoop).
  double AcceptLength = 0.0;
  /// A face whose only triangle has an angle below AcceptAngle fails its
  /// first attempt instead, and is tried again once the front around it moved.
  bool DeferPoorFallbacks = false;
  /// At a sharp corner whose sides have the domain beyond them too (a
  /// constraint's bend, a constraint meeting a wall or a hole's vertex), the
  /// far side's faces along the guards (see generateMesh) are as long as the
  /// corner's size while the nodes after them are as far apart as the wedge
  /// is wide: a jump of 1 / angle. Triangles on those faces left that jump
  /// to the nodes at the guards' ends, where no triangle of 30 degrees can
  /// bridge it below a few degrees (24.8 degrees next to a 3 degree bend,
  /// 28.8 at 5, with the post-pass). With TipFans, each such face gets a
  /// triangle whose third point is its far end turned about the corner by
  /// the size there, and so on around the corner while the faces stay longer
  /// than about three sizes: the jump is taken by thin triangles at the
  /// corner itself, where the bar is half the corner's angle, and the
  /// nodes of the fan grow with the field. The fan's points and its edges to
  /// the corner are kept as they are by the post-pass (FrontResult::FanEdges).
  bool TipFans = true;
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
  /// Edges from a sharp corner's apex to the points of its fan (see
  /// FrontOptions::TipFans).
  std::vector<std::array<std::int32_t, 2>> FanEdges;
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
