// Joins boundary edges (as VTK line and polygon cells give them) into closed
// loops and open chains.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace arm
{

struct BoundaryChains
{
  std::vector<std::vector<std::int32_t>> Loops;  // closing edge implied
  std::vector<std::vector<std::int32_t>> Chains; // open polylines
};

/// Undirected edges over points [0, pointCount); repeated edges count once,
/// self-edges (a == b) are dropped. A vertex of degree other than 2 ends a chain.
BoundaryChains assembleChains(
  std::int64_t pointCount, const std::vector<std::array<std::int32_t, 2>>& edges);

} // namespace arm
