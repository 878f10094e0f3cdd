// A vtkPointSet of triangles in a plane of constant z, as the Core's arrays.
// Private to the module's sources (not installed).
#pragma once

#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkPointSet;

namespace arm_vtk
{
struct PlanarTriangles
{
  std::vector<arm::Vec2> Points;
  std::vector<std::array<std::int32_t, 3>> Triangles;
  double Z = 0.0; // the plane's z
};

/// Fills `out`; returns what is wrong with the input (empty when fine): no
/// cells, 2^31 points or cells or more, a non-finite coordinate, a point off
/// the first point's plane (by more than 1e-9 of the extent), a cell that is
/// not a triangle.
std::string readPlanarTriangles(vtkPointSet* input, PlanarTriangles& out);
} // namespace arm_vtk
