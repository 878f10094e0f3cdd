// Inputs and checks shared by the VTK filters' tests: the Data files, meshed
// polygons carrying a solution, and a filter's output checked with the
// independent checker (MeshChecker.h).
#pragma once

#include "Common/Geometry.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace armtest
{
// The filter's output as the checker's arrays: its points (x, y) and its
// cells, which must all be triangles; empty when one is not (`error` says).
struct MeshArrays
{
  std::vector<arm::Vec2> Points;
  std::vector<std::array<std::int64_t, 3>> Triangles;
  std::string Error;
};

MeshArrays meshArrays(vtkUnstructuredGrid* mesh);

// Checks a filter output against its boundary input with the independent checker.
std::string checkOutput(vtkPolyData* boundary, vtkUnstructuredGrid* mesh, double area);

// A file of Data/ (ARM_DATA_DIR) read with vtkXMLPolyDataReader.
vtkSmartPointer<vtkPolyData> readData(const std::string& name);

// A closed polygon as a vtkPolyData polyline.
vtkSmartPointer<vtkPolyData> polygon(const std::vector<std::array<double, 2>>& corners);

// A uniform mesh of the polygon with point array "u" = f(x, y) and cell
// array "Material" = 1 left of x = 0.5, 2 right of it.
vtkSmartPointer<vtkUnstructuredGrid> meshWith(const std::vector<std::array<double, 2>>& corners,
  double h, const std::function<double(double, double)>& f);

extern const std::vector<std::array<double, 2>> Square;
} // namespace armtest
