/**
 * @class   vtkMeditReader
 * @brief   Reads a Medit .mesh file (FreeFEM's savemesh, MMG) and its .sol solution.
 *
 * Output: a vtkUnstructuredGrid of the file's triangles (VTK_TRIANGLE, in file
 * order) with
 * - point arrays "Reference" (each vertex's reference), "BoundaryMarker" (the
 *   reference of the edge that starts at the vertex, following the vertex
 *   order of the triangle the edge bounds; -1 where no edge starts: the
 *   marker this module's adaptive filters keep on the boundary), and, when
 *   the file has those sections, "Corner" and "Required" (1 for the vertices
 *   listed in Corners and RequiredVertices, else 0);
 * - cell array "Reference" (each triangle's reference);
 * - the solution's fields: SolAtVertices as point arrays, SolAtTriangles as
 *   cell arrays. A field keeps the name vtkMeditWriter gave it; an unnamed
 *   field is "Solution" (scalar), "Vector", "Metric" (symmetric tensor: xx,
 *   xy, yy in 2D, MMG's order, as this module's Metric array) or "Tensor",
 *   with 2, 3, ... after a repeated name. The first scalar field is the
 *   active scalars (what the adaptive filters take as the solution).
 *
 * With EdgesAsLines on, the file's edges follow the triangles as VTK_LINE
 * cells with their "Reference" (and SolAtEdges fields; NaN on the cells a
 * field does not cover), so every edge is kept as the file has it, interior
 * ones too. This module's filters take triangles only, hence off by default;
 * a file without triangles always gives its edges as lines. With it off, an
 * edge that BoundaryMarker cannot carry (inside the domain, a second one at a
 * vertex where the boundary meets itself) gets a warning.
 *
 * The solution is read from SolutionFileName, or when that is empty from the
 * .sol beside the .mesh (same name, extension .sol; .solb beside a .meshb)
 * if there is one. A bad
 * .sol that was asked for is an error; a bad one found beside is a warning
 * and the mesh is read without it.
 *
 * Dimension 3 files are read when their z is constant (the points keep it).
 * Quadrilaterals, volume elements, ridges, normals and the like are skipped
 * with a warning. A malformed file gives an error naming the line and what
 * was expected (a byte offset in a binary .meshb/.solb), and an empty
 * output. Binary files are read in libMeshb's versions 1 to 4, either byte
 * order.
 */
#ifndef vtkMeditReader_h
#define vtkMeditReader_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkMeditReader : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMeditReader* New();
  vtkTypeMacro(vtkMeditReader, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The .mesh file.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// The .sol file; empty (the default) for the one beside the .mesh, if any.
  vtkSetStringMacro(SolutionFileName);
  vtkGetStringMacro(SolutionFileName);

  /// Whether the file's edges become VTK_LINE cells after the triangles
  /// (default off: triangles only, edge references in BoundaryMarker).
  vtkSetMacro(EdgesAsLines, vtkTypeBool);
  vtkGetMacro(EdgesAsLines, vtkTypeBool);
  vtkBooleanMacro(EdgesAsLines, vtkTypeBool);

  /// Whether the file starts like a Medit file (for ParaView's reader factory).
  int CanReadFile(const char* fileName);

protected:
  vtkMeditReader();
  ~vtkMeditReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformationVector* outputVector);

  char* FileName = nullptr;
  char* SolutionFileName = nullptr;
  vtkTypeBool EdgesAsLines = 0;

private:
  vtkMeditReader(const vtkMeditReader&) = delete;
  void operator=(const vtkMeditReader&) = delete;
};

#endif
