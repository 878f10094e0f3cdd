/**
 * @class   vtkSegmentTreeCellLocator
 * @brief   Cell locator built on a static segment tree of segment trees.
 *
 * The locator of "Efficient Data Structures for Adaptive Remeshing with the
 * FEM" (sections 3.3 and 5): the cells' bounding boxes are stored in a segment
 * tree on x whose nodes hold segment trees on y, and for 3D data segment trees
 * on z below those. Each tree splits the ranks of the box end points into halves
 * of equal count, so its depth follows the number of cells and not their sizes:
 * strongly graded meshes cost no more than uniform ones, where uniform bins
 * degrade.
 *
 * A query walks each level once by bisection and gathers the boxes that contain
 * the point; the cell itself then decides: linear triangles of planar data with
 * an exact orientation test (a point on an edge or vertex is inside), every
 * other cell with vtkCell::EvaluatePosition. Data whose points all share one z
 * use the 2D structure automatically.
 *
 * FindCell is thread safe in its vtkGenericCell variants and deterministic: the
 * same point gives the same cell. A point within the tolerance (tol2, squared)
 * of a cell but outside every cell gets the nearest such cell. Cells with
 * non-finite bounds are never returned. FindCellsWithinBounds is implemented;
 * the other queries of vtkAbstractCellLocator (line intersection, closest point)
 * report that they are not supported, as the base class does.
 */
#ifndef vtkSegmentTreeCellLocator_h
#define vtkSegmentTreeCellLocator_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkAbstractCellLocator.h"
#include "vtkVersionMacros.h"

#include <cstdint>
#include <memory>

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkSegmentTreeCellLocator : public vtkAbstractCellLocator
{
public:
  static vtkSegmentTreeCellLocator* New();
  vtkTypeMacro(vtkSegmentTreeCellLocator, vtkAbstractCellLocator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using vtkAbstractCellLocator::FindCell;

  vtkIdType FindCell(double x[3], double tol2, vtkGenericCell* cell, int& subId,
    double pcoords[3], double* weights)
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 1, 90)
    override
#endif
    ;
  vtkIdType FindCell(
    double x[3], double tol2, vtkGenericCell* cell, double pcoords[3], double* weights) override;

  void FindCellsWithinBounds(double* bbox, vtkIdList* cells) override;

  /// For planar triangles, FindCell first walks (at most 12 cells, only when
  /// the point is near) from the cell that the previous FindCell on the same
  /// thread found, as probes in a mesh's own point order profit from. Only a
  /// triangle holding the point strictly inside ends a walk, and no other cell
  /// can hold such a point, so the answer is the tree's whatever came before.
  /// On by default; it costs 12 bytes per cell (neighbours across the edges),
  /// built with the locator.
  vtkSetMacro(UseLastCellHint, bool);
  vtkGetMacro(UseLastCellHint, bool);
  vtkBooleanMacro(UseLastCellHint, bool);

  /// For planar triangles: the neighbours across each edge, so that
  /// FindCellPoints walks from its hint toward the point before it asks the
  /// tree. Costs 12 bytes per cell; FreeSearchStructure drops them.
  void BuildWalkingHints();

  /// Finds the cell holding x as FindCell does and fills `pointIds` with its
  /// points, in the order of `weights`, without filling a vtkGenericCell for
  /// planar triangles (`cell` is scratch space for other cells). Thread safe.
  /// `hint` (a cell id or -1), for coherent queries such as a probe in a mesh's
  /// own point order: for planar triangles the hint, or with BuildWalkingHints
  /// a short walk from it, is tried before the tree; a triangle found that way
  /// holds x strictly inside, so the answer is the one the tree would give.
  vtkIdType FindCellPoints(const double x[3], double tol2, vtkGenericCell* cell, double* weights,
    vtkIdList* pointIds, vtkIdType hint = -1);

  void BuildLocator() override;
  void ForceBuildLocator()
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 1, 90)
    override
#endif
    ;
  void FreeSearchStructure() override;
  void GenerateRepresentation(int level, vtkPolyData* pd) override;

  /// Bytes held by the search structure (boxes, tree nodes, lists, cached triangles).
  size_t GetMemoryBytes() const;

  /// Whether the 2D (planar) or 3D structure was built; 0 before a build.
  int GetDimension() const;

protected:
  vtkSegmentTreeCellLocator();
  ~vtkSegmentTreeCellLocator() override;

  void BuildLocatorInternal()
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 1, 90)
    override
#endif
    ;

  vtkIdType Locate(const double x[3], double tol2, vtkGenericCell* cell, int& subId,
    double pcoords[3], double* weights, bool fillCell, vtkIdType hint);

  void FillSimplex(vtkGenericCell* cell, int type, const std::int32_t* ids, int count);

  struct Internals;
  std::unique_ptr<Internals> Impl;
  bool UseLastCellHint = true;
  vtkTimeStamp StructureTime;

private:
  vtkSegmentTreeCellLocator(const vtkSegmentTreeCellLocator&) = delete;
  void operator=(const vtkSegmentTreeCellLocator&) = delete;
};

#endif
