// Target edge length over the plane, from sized sources (boundary nodes and
// control points), limited by a gradation so neighbouring sizes differ by at most
// a fixed ratio:
//   h(x) = min( hMax, min_i ( h_i + (g - 1) |x - x_i| ) )
// A source of size h_i thus allows a neighbour one edge away (distance h_i) to be
// at most g h_i. hMax caps the field where no source is near.
//
// A field may also get a floor: sources of size F_j below which the field does
// not go near them,
//   h'(x) = max( h(x), max_j ( F_j - (g - 1) |x - y_j| ) ),
// for input edges that stay whole although they are longer than the sizes asked
// there: the mesh next to such an edge can be no finer than the edge. Both
// terms change by at most g - 1 per unit of distance, so h' keeps the gradation.
#pragma once

#include "Meshing/Sizes/BackgroundSizes.h"
#include "Common/Geometry.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace arm
{

class SizeField
{
public:
  /// gradation > 1; hMax > 0. Sources must have finite positive sizes (the
  /// floor's own field, built by setFloor, is the one with negative sizes).
  SizeField(std::vector<Vec2> points, std::vector<double> sizes, double gradation, double hMax);

  /// Adds the floor sources (finite positive sizes), replacing any before.
  void setFloor(std::vector<Vec2> points, std::vector<double> sizes);

  /// The floor alone at x (0 without floor sources).
  double floorAt(Vec2 x) const;

  double operator()(Vec2 x) const;

  /// Sizes from a background mesh: the field is then the smaller of its cones
  /// and the background's sizes where x lies in the background.
  void setBackground(std::shared_ptr<const BackgroundSizes> background);

  double maxSize() const { return std::max(this->HMax, this->FloorMax); }
  /// g - 1: the field changes by at most this much per unit of distance.
  double growth() const { return this->Growth; }
  double minSize() const { return this->HMin; }
  /// Whether the field is one size everywhere.
  bool uniform() const { return this->HMin >= this->HMax && !this->Floor && !this->Background; }

private:
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  double Growth;
  double HMax;
  double HMin;
  // A static k-d tree over the sources, each node with its box and the
  // smallest size below it, so a query prunes every subtree whose lower bound
  // min size + (g - 1) * distance to the box cannot beat the best cone found.
  // A bucket grid visits hundreds of empty cells a query where the sources lie
  // on the boundary only and the gradation is near 1 (see docs/design.md).
  struct Node
  {
    double Lo[2];
    double Hi[2];
    double MinSize;
    std::int32_t Begin; // sources [Begin, End) of Points and Sizes, in tree order
    std::int32_t End;
    std::int32_t Right; // right child; the left one follows its parent; 0 for a leaf
  };
  static constexpr std::int32_t LeafSize = 8;
  static constexpr int MaxDepth = 40; // 2^40 leaves: beyond any source count
  void buildTree();
  // Node over the sources order[begin, end); `order` is permuted into tree order.
  std::int32_t build(std::vector<std::int32_t>& order, std::int32_t begin, std::int32_t end, int depth);
  // The smallest cone at x over the sources but `skip` (an index in tree
  // order), capped at HMax; `argmin`, when given, gets the source that gave it
  // (left as it was when none is below the cap).
  double coneMin(Vec2 x, std::int32_t skip, std::int32_t* argmin) const;
  std::vector<Node> Nodes;
  // The floor as a field of its own over the negated sizes, capped at 0:
  // max_j (F_j - (g - 1) d_j) = -min_j (-F_j + (g - 1) d_j), so the same
  // pruned cone search answers it.
  std::unique_ptr<SizeField> Floor;
  std::shared_ptr<const BackgroundSizes> Background;
  double FloorMax = 0.0;
};

} // namespace arm
