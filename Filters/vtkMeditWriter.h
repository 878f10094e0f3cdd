/**
 * @class   vtkMeditWriter
 * @brief   Writes a vtkPointSet of triangles (and lines) as a Medit .mesh file and its .sol.
 *
 * The .mesh (MeshVersionFormatted 2) holds:
 * - Vertices, with the point array "Reference" as references, else the
 *   point array "BoundaryMarker" (negative values as 0), else 0. Dimension 2
 *   when every z is 0, else 3 with the z coordinates;
 * - Triangles (VTK_TRIANGLE cells) with the cell array "Reference", else 0;
 * - Edges: the VTK_LINE cells (and the segments of VTK_POLY_LINE cells) with
 *   their cell "Reference" when the input has any; otherwise the boundary
 *   edges of the triangles, each in its triangle's vertex order with the
 *   BoundaryMarker of the vertex it starts from as its reference (an edge
 *   whose start has a negative marker is left out; without BoundaryMarker,
 *   every boundary edge with reference 0). This is vtkMeditReader's rule read
 *   backwards, so a file read and written gives its boundary edges back;
 * - Corners and RequiredVertices from the point arrays "Corner" and
 *   "Required" (nonzero values), when the input has them.
 *
 * With WriteSolution on (the default) the other numeric point arrays go to
 * the .sol's SolAtVertices and the cell arrays to SolAtTriangles (values of
 * triangles) and SolAtEdges (values of lines), each array with 1 component
 * as a scalar, 2 (3 in a Dimension 3 file) as a vector, 3 (6) as a symmetric
 * tensor (xx, xy, yy in 2D: "Metric" goes first, since MMG reads the first
 * field as its metric) and 4 (9) as a tensor; each field's name is kept in a
 * comment line that Medit readers skip. Arrays of other sizes, with values
 * that are not finite, or named vtkGhostType are left out with a warning.
 * The .sol is SolutionFileName, or when that is empty the file beside the
 * .mesh (x.mesh -> x.sol). With nothing to put in it, no .sol is written,
 * but one already there is emptied, so that no stale solution is read with
 * the new mesh.
 *
 * Reals are written in the shortest form that reads back to the same double,
 * so a round trip through vtkMeditReader is exact. A FileName ending in
 * .meshb gets a binary .meshb and .solb (doubles, exact too; a .solb holds
 * no field names, so they come back as their kinds' names). Cells other than
 * triangles, lines, poly-lines and vertices (which are skipped) are an
 * error; nothing is written then.
 */
#ifndef vtkMeditWriter_h
#define vtkMeditWriter_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkWriter.h"

class vtkPointSet;

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkMeditWriter : public vtkWriter
{
public:
  static vtkMeditWriter* New();
  vtkTypeMacro(vtkMeditWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The .mesh file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// The .sol file; empty (the default) for the one beside the .mesh.
  vtkSetStringMacro(SolutionFileName);
  vtkGetStringMacro(SolutionFileName);

  /// Whether the arrays are written to the .sol (default on).
  vtkSetMacro(WriteSolution, vtkTypeBool);
  vtkGetMacro(WriteSolution, vtkTypeBool);
  vtkBooleanMacro(WriteSolution, vtkTypeBool);

protected:
  vtkMeditWriter();
  ~vtkMeditWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  /// The work of WriteData; false (with the error reported) when nothing may be written.
  bool WriteMesh(vtkPointSet* input);

  char* FileName = nullptr;
  char* SolutionFileName = nullptr;
  vtkTypeBool WriteSolution = 1;

private:
  vtkMeditWriter(const vtkMeditWriter&) = delete;
  void operator=(const vtkMeditWriter&) = delete;
};

#endif
