// Helpers of the tests of meshing in parts (TestParallelMesher.cxx,
// TestRankMesher.cxx): Data shapes as the VTK filter reads them, and the
// measures the parallel meshes are compared by.
#pragma once

#include "MeshChecker.h"
#include "Meshing/Mesher2D.h"

#include <string>

namespace armtest
{

/// A boundary read from Data (as vtkAdvancingFrontMesher reads it).
arm::BoundaryInput readInput(const std::string& name);

/// The checker's view of a mesh of `in`: its loops and constraints as edges.
CheckInput checkInputOf(const arm::BoundaryInput& in, const arm::MeshResult& mesh);

/// Total length of the mesh's edges that have one triangle.
double boundaryLength(const arm::MeshResult& mesh);

/// Smallest (angle - bar) over the triangles: the bar is 30 degrees, half the
/// corner at input corners sharper than 60 (negative: the bar is missed).
double angleMargin(const arm::BoundaryInput& in, const arm::MeshResult& mesh);

} // namespace armtest
