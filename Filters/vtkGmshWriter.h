/**
 * @class   vtkGmshWriter
 * @brief   Writes a vtkPointSet of triangles (and lines) as a Gmsh .msh file, version 2.2 or 4.1.
 *
 * The ASCII file holds:
 * - the points as nodes (tags 1, 2, ... in point order, z as it is);
 * - the VTK_TRIANGLE cells as triangles (element tags 1, 2, ... in cell
 *   order) with the cell array "Reference" as their physical tag (0, or no
 *   array: no physical group);
 * - the VTK_LINE cells (and the segments of VTK_POLY_LINE cells) as lines
 *   with their cell "Reference" when the input has any; otherwise the
 *   boundary edges of the triangles, each in its triangle's vertex order
 *   with the point array "BoundaryMarker" of the vertex it starts from as its
 *   physical tag (edges whose start has a negative marker are left out;
 *   without BoundaryMarker, every boundary edge with tag 0). This is
 *   vtkGmshReader's rule read backwards, as for the Medit writer;
 * - each physical tag in an entity of its own (elementary tag), as Gmsh
 *   reads physical groups;
 * - the other numeric point arrays as $NodeData and the other cell arrays
 *   as $ElementData (the triangles' values), each under its array's name.
 *   Arrays with values that are not finite, named vtkGhostType, or with a
 *   quote in their name are left out with a warning.
 *
 * Reals are written in the shortest form that reads back to the same double,
 * so a round trip through vtkGmshReader is exact (the Gmsh SDK's own writer
 * keeps 16 digits, which loses the last bit of about half the doubles; this
 * writer does not use it). Physical tags must be whole non-negative numbers.
 * Cells other than triangles, lines, poly-lines and vertices (which are
 * skipped) are an error; nothing is written then.
 */
#ifndef vtkGmshWriter_h
#define vtkGmshWriter_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkWriter.h"

class vtkPointSet;

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkGmshWriter : public vtkWriter
{
public:
  static vtkGmshWriter* New();
  vtkTypeMacro(vtkGmshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The .msh file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// The format version: 41 for 4.1 (the default), 22 for 2.2.
  vtkSetMacro(FileVersion, int);
  vtkGetMacro(FileVersion, int);

protected:
  vtkGmshWriter();
  ~vtkGmshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  /// The work of WriteData; false (with the error reported) when nothing may be written.
  bool WriteMesh(vtkPointSet* input);

  char* FileName = nullptr;
  int FileVersion = 41;

private:
  vtkGmshWriter(const vtkGmshWriter&) = delete;
  void operator=(const vtkGmshWriter&) = delete;
};

#endif
