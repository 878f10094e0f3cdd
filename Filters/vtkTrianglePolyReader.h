/**
 * @class   vtkTrianglePolyReader
 * @brief   Reads a planar straight-line graph in Triangle's .poly format.
 *
 * Output: a vtkPolyData with the vertices as points (z = 0), each segment as a
 * two-point line cell, the first vertex attribute (if any) as the point array
 * "MeshSize", further attributes as "Attribute<i>", vertex and segment
 * boundary markers as "BoundaryMarker" point and cell arrays, and the hole
 * points as the field array "Holes" (the mesher finds holes from nesting, so
 * it does not need them). Vertices may be numbered from 0 or 1. A file that
 * keeps its vertices in a separate .node file (vertex count 0) is not read.
 * A malformed file gives an error naming the line and an empty output.
 */
#ifndef vtkTrianglePolyReader_h
#define vtkTrianglePolyReader_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkTrianglePolyReader : public vtkPolyDataAlgorithm
{
public:
  static vtkTrianglePolyReader* New();
  vtkTypeMacro(vtkTrianglePolyReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// Whether the file looks like a .poly file (for ParaView's reader factory).
  int CanReadFile(const char* fileName);

protected:
  vtkTrianglePolyReader();
  ~vtkTrianglePolyReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  char* FileName = nullptr;

private:
  vtkTrianglePolyReader(const vtkTrianglePolyReader&) = delete;
  void operator=(const vtkTrianglePolyReader&) = delete;
};

#endif
