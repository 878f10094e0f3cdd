// What the file writers take of a vtkPointSet: its points and its triangles
// and lines (a polyline as its segments), each with the cell it came from.
// Private to the module's sources (not installed).
#pragma once

#include "vtkType.h"

#include <array>
#include <cstdint>
#include <vector>

class vtkDataArray;
class vtkPointSet;

namespace arm_vtk
{
struct WriterCells
{
  std::vector<double> Points; // x, y, z of each point
  std::vector<std::array<std::int32_t, 3>> Triangles;
  std::vector<vtkIdType> TriangleCells;
  std::vector<std::array<std::int32_t, 2>> Lines;
  std::vector<vtkIdType> LineCells;
  /// Vertex and empty cells, which the writers leave out.
  bool SkippedVertices = false;
};

/// Fills `out`; returns -1, or the first cell of another type (its VTK type
/// in `badType`), which no writer here can write.
vtkIdType readWriterCells(vtkPointSet* input, WriterCells& out, int& badType);

/// The first component of a's tuples at `ids` as ints: false, with the tuple
/// in `bad`, at the first that is not a whole number in [lowest, 2^31 - 1].
bool wholeNumbersAt(vtkDataArray* a, const std::vector<vtkIdType>& ids, double lowest,
  std::vector<std::int32_t>& out, vtkIdType& bad);
} // namespace arm_vtk
