// The one writer of the module's triangle outputs: points and triangles, the
// cell arrays Quality and MinAngle (from the Core's measures), and the point
// arrays MeshSize and BoundaryMarker when given. Private to the module's
// sources (not installed).
#pragma once

#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <vector>

class vtkUnstructuredGrid;

namespace arm_vtk
{
struct TriangleArrays
{
  const std::vector<arm::Vec2>& Points;
  const std::vector<std::array<std::int32_t, 3>>& Triangles;
  double Z = 0.0; // the plane's z
  const std::vector<double>* Sizes = nullptr;         // MeshSize, one per point
  const std::vector<std::int32_t>* Markers = nullptr; // BoundaryMarker, one per point
};

/// Sets the output's points and triangles, then appends the point arrays
/// given and the cell arrays Quality (2r/R) and MinAngle (degrees), each
/// replacing an array of its name. Above 100,000 triangles the arrays are
/// filled in ranges on `threads` threads (0: all cores).
void writeTriangles(const TriangleArrays& mesh, int threads, vtkUnstructuredGrid* output);
} // namespace arm_vtk
