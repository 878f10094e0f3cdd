// The original boundary curves of a domain (polylines finer than the mesh's
// boundary edges), onto which an adaptive step puts the new boundary nodes,
// so a curved boundary stays on its curve rather than on the old chords.
#pragma once

#include "Adaptation/MeshBoundary.h"
#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace arm
{

class BoundaryCurves
{
public:
  /// Open or closed polylines (a closed one repeats its first point last).
  explicit BoundaryCurves(const std::vector<std::vector<Vec2>>& polylines);

  /// The point of the curves nearest to p within `reach`; false when none is.
  bool nearest(Vec2 p, double reach, Vec2& onCurve) const;

  bool empty() const { return this->Segments.empty(); }

private:
  std::vector<std::array<Vec2, 2>> Segments;
  // Segments by the grid cells their boxes cover (cells Cell wide).
  double Cell = 1.0;
  Vec2 Origin{ 0.0, 0.0 };
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> Grid;
  std::vector<std::int32_t> Long; // segments covering too many cells for the grid
  std::uint64_t key(std::int64_t i, std::int64_t j) const;
};

/// Moves every split point inside a stretch (not the corners, which are old
/// points) to the nearest point of the curves within a quarter of the old
/// edge it lies on. Returns the number of points moved.
std::size_t projectOntoCurves(
  SplitBoundary& split, const std::vector<Vec2>& oldPoints, const BoundaryCurves& curves);

/// What is wrong with the polylines (empty when fine): a non-finite
/// coordinate or a polyline of fewer than two points.
std::string checkCurves(const std::vector<std::vector<Vec2>>& polylines);

} // namespace arm
