/**
 * @class   vtkPatchRemesher
 * @brief   Remeshes one patch of a planar triangle mesh to new target sizes.
 *
 * The adaptive step for part of a domain: the cells flagged by a cell array
 * (PatchArrayName, non-zero = remesh; or every cell with RemeshAll) are
 * replaced by an advancing-front mesh of the region they cover, graded by the
 * new target sizes in a point array (SizeArrayName, default "MeshSize") at the
 * mesh's points. Every other cell, and every point on the patch's boundary,
 * stays exactly as it was, so the new patch meets the kept mesh edge to edge.
 * The old solution is carried over with vtkSegmentTreeProbeFilter.
 *
 * Input: a vtkPointSet (vtkUnstructuredGrid or vtkPolyData) of triangles in a
 * plane of constant z. Output: a vtkUnstructuredGrid of triangles (kept cells
 * first, in order) with point arrays "MeshSize" and "InputPointId" (the
 * point's id in the input, -1 for a new point), the input's cell data (a new
 * triangle takes the values of the old cell its centroid lies in, so material
 * ids stay where they were) and a cell array "Remeshed" (1 for the patch's new
 * triangles). Point data is not carried: probe it from the input with
 * vtkSegmentTreeProbeFilter.
 *
 * The patch must be bounded by simple loops that do not touch each other
 * (holes are fine); a selection that meets itself at a single vertex, cells
 * other than triangles, points off the plane, or missing or non-positive sizes
 * get a clear error and an empty output.
 */
#ifndef vtkPatchRemesher_h
#define vtkPatchRemesher_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkPatchRemesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkPatchRemesher* New();
  vtkTypeMacro(vtkPatchRemesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Cell array whose non-zero cells form the patch. Default "RemeshPatch".
  vtkSetStringMacro(PatchArrayName);
  vtkGetStringMacro(PatchArrayName);
  ///@}

  ///@{
  /// Remesh every cell (the whole domain, its boundary points kept), ignoring
  /// PatchArrayName. Default off.
  vtkSetMacro(RemeshAll, bool);
  vtkGetMacro(RemeshAll, bool);
  vtkBooleanMacro(RemeshAll, bool);
  ///@}

  ///@{
  /// Point array of new target edge lengths. Default "MeshSize".
  vtkSetStringMacro(SizeArrayName);
  vtkGetStringMacro(SizeArrayName);
  ///@}

  ///@{
  /// As vtkAdvancingFrontMesher's.
  vtkSetClampMacro(Gradation, double, 1.001, 10.0);
  vtkGetMacro(Gradation, double);
  vtkSetClampMacro(OptimizationPasses, int, 0, 100);
  vtkGetMacro(OptimizationPasses, int);
  ///@}

  ///@{
  /// Threads for a selection of several separate patches (default 0: all
  /// cores): each is meshed on its own, at the same time; 1 meshes them
  /// together on one thread. One patch is meshed on one thread (no cut may
  /// split the kept cells' edges).
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkPatchRemesher();
  ~vtkPatchRemesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  char* PatchArrayName = nullptr;
  char* SizeArrayName = nullptr;
  bool RemeshAll = false;
  double Gradation = 1.25;
  int OptimizationPasses = 2;
  int NumberOfThreads = 0;

private:
  vtkPatchRemesher(const vtkPatchRemesher&) = delete;
  void operator=(const vtkPatchRemesher&) = delete;
};

#endif
