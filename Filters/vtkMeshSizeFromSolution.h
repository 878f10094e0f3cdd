/**
 * @class   vtkMeshSizeFromSolution
 * @brief   The mesh size that reaches a chosen error, from a solution on a triangle mesh.
 *
 * Estimates the interpolation error of linear elements from the solution's
 * Hessian, recovered at each point by a least-squares quadratic fit over the
 * point's patch (two rings of neighbours on the boundary), and gives each
 * point the edge length that brings the estimated error to the level asked:
 * h = sqrt(eps / (2/9 |lambda|max)). The level is TargetError (relative to
 * the solution's range when RelativeError is on), or is found so that a mesh
 * of these sizes has about TargetNumberOfPoints points (or
 * TargetNumberOfCells cells). Sizes are clamped to [MinimumSize,
 * MaximumSize] and to the current edge lengths divided by
 * MaximumRefinement and multiplied by MaximumCoarsening, then limited by the
 * mesher's Gradation.
 *
 * Input: a vtkPointSet (vtkUnstructuredGrid or vtkPolyData) of triangles in
 * a plane of constant z, with the solution as point data, chosen with
 * SetInputArrayToProcess(0, ...) (without a name, or named None: the active scalars, else
 * the first point array other than this module's own MeshSize, Metric,
 * BoundaryMarker and InputPointId); every component of a vector array
 * counts, the size being the smallest over them. Output: the input with point
 * arrays "MeshSize", "Metric" (the tensor (2/9) |H| / eps as xx, xy, yy),
 * "MetricEllipse" (M^(-1/2) as a 9-component tensor: the lengths the metric
 * asks along its eigenvectors, which ParaView's Tensor Glyph draws as
 * ellipses) and "Anisotropy" (the ratio of those lengths)
 * and the cell array "ErrorEstimate", and field data ErrorLevel,
 * PredictedNumberOfPoints and PredictedNumberOfCells (what a mesh of these
 * sizes will have: ParaView's Information panel shows them, so a Target
 * Error can be tuned before meshing). Cells other than triangles, points off
 * the plane and a missing or non-finite solution get an error and an empty
 * output. A target count the size limits cannot reach gets the sizes
 * closest to it and a warning naming the limit and the value that reaches it.
 */
#ifndef vtkMeshSizeFromSolution_h
#define vtkMeshSizeFromSolution_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkPointSetAlgorithm.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkPointData;

namespace arm
{
struct SizeFromSolutionOptions;
struct SizeFromSolutionResult;
}

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkMeshSizeFromSolution : public vtkPointSetAlgorithm
{
public:
  static vtkMeshSizeFromSolution* New();
  vtkTypeMacro(vtkMeshSizeFromSolution, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The error level asked (default 0.01), relative to each solution
  /// component's range (max - min) when RelativeError is on (default).
  vtkSetClampMacro(TargetError, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetError, double);
  vtkSetMacro(RelativeError, bool);
  vtkGetMacro(RelativeError, bool);
  vtkBooleanMacro(RelativeError, bool);
  ///@}

  ///@{
  /// When positive, the error level is the one whose mesh has about this many
  /// points (or cells); TargetError is then unused. Default 0 (unused).
  vtkSetClampMacro(TargetNumberOfPoints, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfPoints, vtkIdType);
  vtkSetClampMacro(TargetNumberOfCells, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(TargetNumberOfCells, vtkIdType);
  ///@}

  ///@{
  /// Bounds on the size; 0 (default) means none (the maximum is then the
  /// mesh's extent).
  vtkSetClampMacro(MinimumSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumSize, double);
  vtkSetClampMacro(MaximumSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /// The largest factor by which one step refines or coarsens the current
  /// edge lengths (default 4 each).
  vtkSetClampMacro(MaximumRefinement, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumRefinement, double);
  vtkSetClampMacro(MaximumCoarsening, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumCoarsening, double);
  ///@}

  ///@{
  /// Largest ratio between neighbouring sizes, as the mesher's (default 1.25).
  vtkSetClampMacro(Gradation, double, 1.001, 10.0);
  vtkGetMacro(Gradation, double);
  ///@}

protected:
  vtkMeshSizeFromSolution();
  ~vtkMeshSizeFromSolution() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  /// The size options from the properties.
  void FillSizeOptions(arm::SizeFromSolutionOptions& options) const;
  /// The solution's components as fields (empty and an error when missing).
  /// Without an array name: the active scalars, else the first point array
  /// that no filter of this module adds (DefaultSolution).
  /// `arrayInfo` is the filter's GetInputArrayInformation(0).
  static std::vector<std::vector<double>> ReadSolution(
    vtkInformation* arrayInfo, vtkPointSet* input, std::string& error);
  static vtkDataArray* DefaultSolution(vtkPointData* pointData);
  /// Field data for ParaView's Information panel: ErrorLevel (the absolute
  /// error the sizes reach, first component), PredictedNumberOfPoints and
  /// PredictedNumberOfCells (of a mesh of these sizes).
  static void AddEstimate(vtkFieldData* fieldData, const arm::SizeFromSolutionResult& result);

  double TargetError = 0.01;
  bool RelativeError = true;
  vtkIdType TargetNumberOfPoints = 0;
  vtkIdType TargetNumberOfCells = 0;
  double MinimumSize = 0.0;
  double MaximumSize = 0.0;
  double MaximumRefinement = 4.0;
  double MaximumCoarsening = 4.0;
  double Gradation = 1.25;

private:
  // Adaptive Remesh composes one for its size properties and their reading.
  friend class vtkAdaptiveRemesher;
  vtkMeshSizeFromSolution(const vtkMeshSizeFromSolution&) = delete;
  void operator=(const vtkMeshSizeFromSolution&) = delete;
};

#endif
