// Target edge length over the plane, from sized sources (boundary nodes and
// control points), limited by a gradation so neighbouring sizes differ by at most
// a fixed ratio:
//   h(x) = min( hMax, min_i ( h_i + (g - 1) |x - x_i| ) )
// A source of size h_i thus allows a neighbour one edge away (distance h_i) to be
// at most g h_i. hMax caps the field where no source is near.
#pragma once

#include "Geometry.h"

#include <cstdint>
#include <vector>

namespace arm
{

class SizeField
{
public:
  /// gradation > 1; hMax > 0. Sources must have finite positive sizes.
  SizeField(std::vector<Vec2> points, std::vector<double> sizes, double gradation, double hMax);

  double operator()(Vec2 x) const;

  double maxSize() const { return this->HMax; }
  double minSize() const { return this->HMin; }
  /// Whether the field is one size everywhere.
  bool uniform() const { return this->HMin >= this->HMax; }

private:
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  double Growth;
  double HMax;
  double HMin;
  // Uniform bucket grid over the sources for the nearest-cone search.
  Vec2 Origin;
  double Cell = 1.0;
  int NX = 0;
  int NY = 0;
  std::vector<std::int32_t> CellStart;
  std::vector<std::int32_t> CellItems;
};

} // namespace arm
