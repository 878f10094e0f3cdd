// Point location in meshes of linear simplices given as plain arrays: planar
// triangles (exact orientation tests, optional walk from a hint) and
// tetrahedra (barycentric coordinates), each over a SegmentTree of the cells'
// bounding boxes. The VTK locator uses these for such meshes.
#pragma once

#include "Common/Geometry.h"
#include "Location/SegmentTree.h"

#include <cstdint>
#include <vector>

namespace arm
{

class TriangleLocator
{
public:
  /// `xy`: 2 coordinates per point; `corners`: 3 point ids per triangle.
  /// Boxes grow by `pad` on each side.
  void build(std::vector<double> xy, std::vector<std::int32_t> corners, double pad);
  /// Neighbours across each edge, for walks from a hint (12 bytes per cell).
  void buildNeighbors();
  void clear();

  /// The triangle that holds p (closed: a point on an edge or vertex is in
  /// it; a degenerate triangle holds nothing), found by the tree in its fixed
  /// order; else the nearest within `tol`; else -1. `hint` (or -1), when p is
  /// within four of its longest edges, starts a walk of at most 12 steps
  /// toward p that only accepts a triangle holding p
  /// strictly inside, the only one that can, so the answer does not depend on
  /// the hint. `weights` gets the barycentric coordinates (extrapolated for a
  /// point just outside).
  std::int32_t locate(const double p[2], double tol, std::int32_t hint, double weights[3]) const;

  const std::int32_t* corners(std::int32_t c) const { return &this->Corners[3 * static_cast<std::size_t>(c)]; }
  const SegmentTree<2>& tree() const { return this->Tree; }
  std::int32_t size() const { return static_cast<std::int32_t>(this->Orientation.size()); }
  std::size_t memoryBytes() const;

private:
  Vec2 corner(std::int32_t c, int k) const
  {
    const std::int32_t id = this->Corners[3 * static_cast<std::size_t>(c) + k];
    return { this->XY[2 * static_cast<std::size_t>(id)], this->XY[2 * static_cast<std::size_t>(id) + 1] };
  }
  bool holds(std::int32_t c, Vec2 p, bool strict) const;
  bool near(std::int32_t c, Vec2 p) const;

  LargeArray<double> XY;
  LargeArray<std::int32_t> Corners;
  LargeArray<signed char> Orientation; // +1, -1, 0 (degenerate)
  LargeArray<std::int32_t> Neighbors;  // across edge k (corner k to k + 1), -1 outside
  SegmentTree<2> Tree;
};

class TetrahedronLocator
{
public:
  /// `xyz`: 3 coordinates per point; `corners`: 4 point ids per tetrahedron.
  void build(std::vector<double> xyz, std::vector<std::int32_t> corners, double pad);
  void clear();

  /// The first tetrahedron, in the tree's fixed order, whose barycentric
  /// coordinates at p are all at least -1e-12 (a point on a face is inside),
  /// with them in `weights`; -1 if none. Flat tetrahedra hold nothing.
  std::int32_t locate(const double p[3], double weights[4]) const;

  const std::int32_t* corners(std::int32_t c) const { return &this->Corners[4 * static_cast<std::size_t>(c)]; }
  const SegmentTree<3>& tree() const { return this->Tree; }
  std::size_t memoryBytes() const;

private:
  LargeArray<double> XYZ;
  LargeArray<std::int32_t> Corners;
  SegmentTree<3> Tree;
};

} // namespace arm
