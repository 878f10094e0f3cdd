/**
 * @class   vtkAdaptiveRemesher
 * @brief   One adaptive step: from a mesh with its solution to a new mesh with the solution carried over.
 *
 * Joins the adaptive loop in one filter: the sizes that reach the error asked
 * (by a vtkMeshSizeFromSolution it holds, whose properties it forwards), a
 * new mesh, and the solution interpolated onto it. The solution is chosen
 * with SetInputArrayToProcess(0, ...), as for vtkMeshSizeFromSolution.
 *
 * - Mode WholeDomain (default): the domain is meshed anew. Its boundary is
 *   the old mesh's boundary edges; vertices where it turns by more than
 *   FeatureAngle, or where the point array "BoundaryMarker" changes, stay;
 *   the stretches between them are split again by the new sizes along the
 *   old edges.
 * - Mode Patches: only the cells whose new size differs from their edge
 *   lengths by more than PatchFactor (either way), grown until the kept
 *   cells' spacing lets the gradation reach the sizes asked, are remeshed (as
 *   vtkPatchRemesher); every other cell stays as it is, points and
 *   connectivity.
 *
 * The optional second input (port 1, "Curves") is a vtkPolyData of lines: the
 * domain's original boundary curves, finer than the old mesh's boundary
 * edges. The whole-domain step puts its new boundary nodes on them, so a
 * curved boundary stays on its curve rather than on the old chords.
 *
 * With TargetNumberOfPoints (or TargetNumberOfCells) the count is met within
 * 5% on the mesh made where four meshes suffice (each corrects the error
 * level by the count's ratio).
 *
 * Output: a vtkUnstructuredGrid of triangles carrying every point array of
 * the input, interpolated at the new points (linearly along an old boundary
 * edge for boundary points, in the old cell found by a segment tree inside),
 * the new "MeshSize", "BoundaryMarker" (kept from the old boundary edge each
 * point lies on; -1 inside), the input's cell data (a kept cell its own, a
 * new cell that of the old cell its centroid lies in), and cell arrays
 * "Remeshed" (1 for new cells), "Quality" (2r/R) and "MinAngle" (degrees),
 * and the field data of vtkMeshSizeFromSolution (ErrorLevel and the
 * predicted counts of the sizes used). A count beyond what Maximum
 * Refinement or Coarsening allow gets the closest mesh and a warning naming
 * the value that reaches it. Bad input gets an error and an empty output.
 */
#ifndef vtkAdaptiveRemesher_h
#define vtkAdaptiveRemesher_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGridAlgorithm.h"

class vtkMeshSizeFromSolution;
class vtkPointSet;

namespace arm
{
struct AdaptiveRemeshResult;
}
namespace arm_vtk
{
struct PlanarTriangles;
}

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkAdaptiveRemesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkAdaptiveRemesher* New();
  vtkTypeMacro(vtkAdaptiveRemesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The sizes' properties, those of vtkMeshSizeFromSolution (which see):
  /// the error or the count asked and the limits on the sizes.
  void SetTargetError(double value);
  double GetTargetError();
  void SetRelativeError(bool value);
  bool GetRelativeError();
  void RelativeErrorOn() { this->SetRelativeError(true); }
  void RelativeErrorOff() { this->SetRelativeError(false); }
  void SetTargetNumberOfPoints(vtkIdType value);
  vtkIdType GetTargetNumberOfPoints();
  void SetTargetNumberOfCells(vtkIdType value);
  vtkIdType GetTargetNumberOfCells();
  void SetMinimumSize(double value);
  double GetMinimumSize();
  void SetMaximumSize(double value);
  double GetMaximumSize();
  void SetMaximumRefinement(double value);
  double GetMaximumRefinement();
  void SetMaximumCoarsening(double value);
  double GetMaximumCoarsening();
  void SetGradation(double value);
  double GetGradation();
  ///@}

  /// The optional boundary curves (input port 1), lines of a vtkPolyData.
  void SetCurvesConnection(vtkAlgorithmOutput* curves) { this->SetInputConnection(1, curves); }
  void SetCurvesData(vtkDataObject* curves) { this->SetInputData(1, curves); }

  enum RemeshMode
  {
    WHOLE_DOMAIN = 0,
    PATCHES = 1
  };

  ///@{
  /// WHOLE_DOMAIN (default) or PATCHES.
  vtkSetClampMacro(Mode, int, WHOLE_DOMAIN, PATCHES);
  vtkGetMacro(Mode, int);
  ///@}

  ///@{
  /// In Patches mode, a cell is remeshed when its new size and its edge
  /// lengths differ by more than this factor (default 1.5).
  vtkSetClampMacro(PatchFactor, double, 1.01, VTK_DOUBLE_MAX);
  vtkGetMacro(PatchFactor, double);
  ///@}

  ///@{
  /// Boundary vertices turning by more than this many degrees stay (default 30).
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// As vtkAdvancingFrontMesher's (default 2).
  vtkSetClampMacro(OptimizationPasses, int, 0, 100);
  vtkGetMacro(OptimizationPasses, int);
  /// Threads for the whole-domain mesh (default 1; 0: all cores above 20,000
  /// predicted triangles). With more, the domain is cut into parts as
  /// vtkAdvancingFrontMesher's is, and each cut adds a boundary node where it
  /// crosses the boundary, with the marker of the edge it splits; the sizes
  /// next to it may be floored by the edges beside it (with a warning). In
  /// Patches mode, separate patches are meshed at the same time.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Wall-clock seconds of the last run's stages: the sizes, the boundary (or
  /// the patches' selection), the meshing (every mesh made for a count) and
  /// the transfer of the point and cell data; and the meshes made.
  vtkGetMacro(SizeFieldSeconds, double);
  vtkGetMacro(BoundarySeconds, double);
  vtkGetMacro(MeshSeconds, double);
  vtkGetMacro(TransferSeconds, double);
  vtkGetMacro(MeshesMade, int);
  ///@}

protected:
  vtkAdaptiveRemesher();
  ~vtkAdaptiveRemesher() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  /// The input's point and cell data onto the new mesh `r`, then its
  /// geometry and own arrays (the one triangle writer); false when aborted.
  bool TransferData(const arm::AdaptiveRemeshResult& r, const arm_vtk::PlanarTriangles& old,
    vtkPointSet* input, vtkUnstructuredGrid* output);

  /// Holds the size properties and reads the solution as that filter does.
  vtkSmartPointer<vtkMeshSizeFromSolution> Sizes;
  int Mode = WHOLE_DOMAIN;
  double PatchFactor = 1.5;
  double FeatureAngle = 30.0;
  int OptimizationPasses = 2;
  int NumberOfThreads = 1;
  double SizeFieldSeconds = 0.0;
  double BoundarySeconds = 0.0;
  double MeshSeconds = 0.0;
  double TransferSeconds = 0.0;
  int MeshesMade = 0;

private:
  vtkAdaptiveRemesher(const vtkAdaptiveRemesher&) = delete;
  void operator=(const vtkAdaptiveRemesher&) = delete;
};

#endif
