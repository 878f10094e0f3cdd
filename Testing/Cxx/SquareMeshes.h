// Unit-square meshes made with vtkAdvancingFrontMesher for the locator and
// probe tests: optionally with a square hole (0.4..0.6) and refined toward one
// control point.
#pragma once

#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

namespace armtest
{
/// controlSize <= 0: no control point. The last two are the mesher's
/// Gradation and OptimizationPasses.
vtkSmartPointer<vtkUnstructuredGrid> meshUnitSquare(double size, bool hole,
  double controlSize = 0.0, double controlX = 0.5, double controlY = 0.5,
  double gradation = 1.25, int optimizationPasses = 2);
}
