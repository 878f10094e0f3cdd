/**
 * @class   vtkGmshReader
 * @brief   Reads a Gmsh .msh file (versions 2.2 and 4.1, ASCII or binary) through the Gmsh SDK.
 *
 * Output: a vtkUnstructuredGrid of the file's 3-node triangles (VTK_TRIANGLE,
 * in element-tag order; the points in node-tag order) with
 * - cell array "Reference": each triangle's physical group (the first one of
 *   its entity; 0 when it has none);
 * - point array "BoundaryMarker": the physical group of the line element
 *   that starts at the vertex, following the vertex order of the triangle
 *   the line bounds (0 for a line without a physical group; -1 where no line
 *   starts), as vtkMeditReader does for Medit's edges;
 * - each $NodeData view as a point array and each $ElementData view as a
 *   cell array (the triangles' values; NaN where the view has none), under
 *   the view's name, first time step. The first 1-component point array is
 *   the active scalars.
 *
 * Other elements (points, quadrangles, second-order and volume elements)
 * are skipped with a warning; so are lines that BoundaryMarker cannot carry.
 * A file the SDK cannot read gives an error with the SDK's message and an
 * empty output. The SDK's global state is held under one lock for the
 * process; it is initialized once with its terminal output off, and its
 * model is cleared after each file.
 */
#ifndef vtkGmshReader_h
#define vtkGmshReader_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkGmshReader : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkGmshReader* New();
  vtkTypeMacro(vtkGmshReader, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The .msh file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// Whether the file starts like a Gmsh file (for ParaView's reader factory).
  int CanReadFile(const char* fileName);

protected:
  vtkGmshReader();
  ~vtkGmshReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformationVector* outputVector);

  char* FileName = nullptr;

private:
  vtkGmshReader(const vtkGmshReader&) = delete;
  void operator=(const vtkGmshReader&) = delete;
};

#endif
