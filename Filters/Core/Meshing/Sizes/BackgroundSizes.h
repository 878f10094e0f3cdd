// Target sizes given at the points of a background triangle mesh (the old
// mesh of an adaptive step) and interpolated linearly inside its triangles.
// The size field takes the smaller of this and its cones, so the new mesh
// follows the sizes between the old points, where cones from those points
// alone rise by (g - 1) per unit of distance and give a mesh coarser than
// asked (two thirds of the points asked on a field graded 50 times).
#pragma once

#include "Location/SimplexLocator.h"
#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <vector>

namespace arm
{

class BackgroundSizes
{
public:
  /// Sizes (finite, > 0) at each point; triangles of either orientation.
  BackgroundSizes(std::vector<Vec2> points, const std::vector<std::array<std::int32_t, 3>>& triangles,
    std::vector<double> sizes);

  /// The size at x, or +infinity outside the triangles.
  double operator()(Vec2 x) const;

  double minSize() const { return this->Smallest; }

  /// The same sizes with every point p moved to (p - origin) / scale and
  /// every size divided by scale.
  BackgroundSizes transformed(Vec2 origin, double scale) const;

private:
  BackgroundSizes() = default;
  void build();
  std::vector<Vec2> Points;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<double> Sizes;
  double Smallest = 0.0;
  TriangleLocator Locator;
  // The last triangle found: the front asks about nearby points in turn, so a
  // walk from it answers most queries in a step or two.
  mutable std::int32_t Hint = -1;
};

} // namespace arm
