// The paper's advancing-front triangulation (section 4) of a domain bounded by
// an initial front of directed faces (the domain lies on the left of each face).
#pragma once

#include "Common/Result.h"

#include "Meshing/Front/FrontTree.h"
#include "Common/Geometry.h"
#include "Meshing/Sizes/SizeField.h"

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
  /// The ideal point is not made when a front point lies closer to it than
  /// PointClearance times the triangle's side, or a front face closer than
  /// FaceClearance times it; an existing point is taken instead. frontAlone()
  /// raises them: fewer new points then crowd a front that is closing, while
  /// the post-pass makes a better mean from the closer points.
  double PointClearance = 0.7;
  double FaceClearance = 0.35;
  /// Where the field grows, a face shorter than this fraction of its ideal
  /// triangle's side has its ideal point pushed along it, away from the
  /// nearest front point, so rows widen as the sizes grow. 0 turns it off.
  double SpreadRatio = 0.85;
  /// Whether the boundary's own faces are spread too. Not with the post-pass:
  /// the first row then keeps the wall's spacing and the second drops the
  /// points the growing sizes ask for, where the post-pass's valence flips
  /// mend them. The front alone has no flips and spreads them (frontAlone()).
  bool SpreadBoundaryFaces = false;
  /// SpreadRatio where the field is at its cap (at the face and at its ideal
  /// point), so rows grown from a wall a little finer than the cap widen to
  /// it. frontAlone() turns it off (0): it has no flips to mend the rows' new
  /// defects.
  double CapSpreadRatio = 0.95;
  /// The first of the rules for the front alone (frontAlone() turns them on;
  /// the post-pass gains nothing from them and its meshes change). Where the
  /// ideal point is refused and only a triangle below the accept angle (30
  /// degrees) is left, the front point nearest to the ideal point may move
  /// there, with its triangles, and become the apex (the two points merge).
  bool MoveCrowdingPoints = false;
  /// An existing point is taken at once only when the triangle's new sides are
  /// at most this times the mean size at their ends; a longer one is kept as a
  /// fallback, so the ideal point is tried. A last small cavity whose best
  /// triangulation has a longer diagonal gets a point at its centroid or on
  /// that diagonal (see closeSmallLoop). 0 turns it off.
  double AcceptLength = 0.0;
  /// A face whose only triangle has an angle below the accept angle fails its
  /// first attempt instead, and is tried again once the front around it moved.
  bool DeferPoorFallbacks = false;
  /// Hard bound on the number of triangles; 0 derives one from area and sizes.
  std::int64_t MaxTriangles = 0;
  /// Called now and then with the meshed fraction of the area; return false to abort.
  std::function<bool(double)> Progress;

  /// These options with the rules of the front alone, for a mesh that no
  /// post-pass will mend (MesherOptions::OptimizePasses = 0): clearances of at
  /// least 0.8 and 0.5, MoveCrowdingPoints, AcceptLength sqrt 2,
  /// DeferPoorFallbacks, SpreadBoundaryFaces and no CapSpreadRatio.
  FrontOptions frontAlone() const;
};

struct FrontResult
{
  bool Ok = false;
  Outcome Code = Outcome::Ok;
  std::string Error;
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  /// Edges from a sharp corner's apex to the points of its fan (see
  /// CornerFans.cxx): the post-pass keeps them.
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
/// the front moves, where that triangle is valid; where the domain lies beyond
/// a corner's sides too, the far side gets a fan of thin triangles at the
/// corner (see CornerFans.cxx), whose edges FrontResult::FanEdges lists.
FrontResult advanceFront(std::vector<Vec2> points, std::vector<double> sizes,
  const std::vector<std::array<std::int32_t, 2>>& faces, const SizeField& field,
  double domainArea, const FrontOptions& options,
  const std::vector<std::vector<std::array<std::int32_t, 2>>>& holes = {},
  const std::vector<std::array<std::int32_t, 3>>& corners = {});

} // namespace arm
