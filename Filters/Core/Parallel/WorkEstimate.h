// The input's geometry and the work the decomposition balances: the loops'
// and constraints' edges, which loops have the domain on their left, the
// corner angles, a size field of the input (its vertices, control points,
// samples along its edges at the sizes the boundary is split by, its
// background) and the integral of 1/h^2 per cell of a grid. Private to
// Filters/Core/Parallel.
#pragma once

#include "Meshing/Sizes/BackgroundSizes.h"
#include "Meshing/Mesher2D.h"
#include "Meshing/Sizes/SizeField.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace arm
{
namespace parallel
{

// Area of an equilateral triangle of side h over h^2.
constexpr double TriangleArea = 0.4330127018922193;
// Bound on the samples along the edges and the steps along a cut.
constexpr std::size_t MaxSamples = 20000000;

inline double coord(Vec2 p, int axis) { return axis == 0 ? p.x : p.y; }

inline Vec2 onAxes(int axis, double along, double across)
{
  return axis == 0 ? Vec2{ along, across } : Vec2{ across, along };
}

struct Segment
{
  std::int32_t U;
  std::int32_t V;
  std::int32_t Owner; // loop index, or loop count + constraint index
  bool Keep;
};

// The input's geometry and the size field the decomposition works with.
struct Domain
{
  const BoundaryInput* In = nullptr;
  std::vector<Segment> Segs; // loops' edges, then constraints' edges
  std::vector<std::int32_t> UsedIds;
  std::vector<char> Used;
  std::vector<char> DomainLeft; // per loop: the domain lies left of its edges
  std::vector<double> InputSize; // per point: the size asked, at most its shortest edge
  std::vector<double> PointSize; // per used point: the field there
  std::vector<double> Corner;    // per point: corner angle in degrees
  std::int32_t NLoops = 0;
  double HMax = 0.0;
  Vec2 Lo{ 0.0, 0.0 };
  Vec2 Hi{ 0.0, 0.0 };
  std::shared_ptr<const BackgroundSizes> Background;
  std::unique_ptr<SizeField> Field;
};

/// Fills `d` from input the serial mesher accepts; an error message otherwise.
std::string buildDomain(const BoundaryInput& in, const MesherOptions& options, Domain& d);

// The work, integral of 1/h^2, per cell of a grid over the domain's bounds:
// the domain's share of each row of cells from the loops' crossings with the
// row's middle line, the field at the covered parts' mid-points (at nine
// points where the size is below two cells).
struct WorkGrid
{
  Vec2 Lo{ 0.0, 0.0 };
  double Cell = 1.0;
  int Nx = 1;
  int Ny = 1;
  std::vector<double> Work;
  double Total = 0.0;

  void build(const Domain& d, int cells);
  // The work in a box (x min, x max, y min, y max), each cell's spread evenly over it.
  double in(const std::array<double, 4>& box) const;
};

} // namespace parallel
} // namespace arm
