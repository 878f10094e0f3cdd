/**
 * @class   vtkAdvancingFrontMesher
 * @brief   Graded triangle mesh of a planar domain bounded by closed polylines.
 *
 * The filter implements the advancing-front mesher of "Efficient Data
 * Structures for Adaptive Remeshing with the FEM": the front is kept in two
 * balanced binary trees keyed on the x and y of face mid-points, and each new
 * triangle is found from an orthogonal range query around its ideal point.
 *
 * Input 0 is a vtkPolyData whose lines, polylines or polygons form closed loops
 * in a plane of constant z. Any number of loops is accepted; which are holes is
 * found from their nesting, not from order or orientation. Open polylines inside
 * the domain are internal constraints: the mesh conforms to them on both sides.
 * The target edge length at boundary vertices comes from the point array chosen
 * with SetInputArrayToProcess(0, ...). The default name, "MeshSize", and an
 * empty name both mean: the input's MeshSize point array if it has one, else
 * TargetSize everywhere (so pvpython, whose fresh readers list no arrays, and
 * the GUI agree). "None" (or ParaView's "None (use Target Size)") asks for
 * TargetSize everywhere; any other name must be a one-component point array of
 * the input, else the filter reports an error. Boundary edges are split into
 * segments graded between their end sizes unless KeepBoundaryVertices is on.
 * Where two boundaries face each other closer than the sizes there (a thin
 * channel), the gap's width becomes the size; a gap below 1/100 of the size
 * asked is meshed with thin triangles and reported with a warning.
 *
 * Input 1 (optional) holds size control points: any vtkPointSet with a point
 * array (ControlSizeArrayName, default "MeshSize") that refines the
 * interior. The interior size field follows boundary and control sizes, limited
 * by Gradation, the largest ratio between neighbouring sizes.
 *
 * The output is a vtkUnstructuredGrid of counter-clockwise VTK_TRIANGLE cells
 * with point arrays "MeshSize" and "BoundaryMarker" (index of the loop, or loop
 * count plus constraint index, a boundary node lies on; -1 inside) and cell
 * arrays "Quality" (2 r / R, 1 for equilateral) and "MinAngle" (degrees).
 *
 * Bad input (no loops, open outer boundaries, crossing edges, coincident points,
 * points off the plane, non-finite coordinates, bad sizes) gives an error
 * message and an empty output.
 *
 * Under MPI (one piece per rank, as in pvbatch --symmetric and pvserver) the
 * boundary is gathered from the ranks that hold it and every rank cuts the
 * domain the same way into K x NumberOfThreads parts (rank 0's thread count
 * is used everywhere). Each rank meshes its own run of about 1/K of the
 * work on its threads and outputs that piece: the pieces share the nodes on
 * the cuts exactly, with point and cell "GlobalIds" that agree across ranks
 * and, when ghost levels are asked, rings of the neighbours' triangles
 * marked in "vtkGhostType". Where the domain cannot be divided (kept
 * boundary vertices, a domain too small to cut), every rank meshes the whole
 * domain and keeps a compact piece of about 1/K of its triangles.
 *
 * The class derives from vtkUnstructuredGridAlgorithm rather than
 * vtkPolyDataAlgorithm so that GetOutput() returns the vtkUnstructuredGrid it
 * produces; its input is still vtkPolyData.
 */
#ifndef vtkAdvancingFrontMesher_h
#define vtkAdvancingFrontMesher_h

#include "AdaptiveRemeshingFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class vtkDataArray;
class vtkPointSet;
class vtkPolyData;

namespace arm
{
struct BoundaryInput;
}

class ADAPTIVEREMESHINGFILTERS_EXPORT vtkAdvancingFrontMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkAdvancingFrontMesher* New();
  vtkTypeMacro(vtkAdvancingFrontMesher, vtkUnstructuredGridAlgorithm);

  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Target edge length where no size array gives one. Default 0: a
  /// twentieth of the larger side of the boundary's bounding box.
  vtkSetClampMacro(TargetSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetSize, double);
  ///@}

  ///@{
  /// Largest ratio between the sizes of neighbouring elements. Default 1.25.
  vtkSetClampMacro(Gradation, double, 1.001, 10.0);
  vtkGetMacro(Gradation, double);
  ///@}

  ///@{
  /// Keep the input boundary vertices as the only boundary nodes. Default off.
  /// A kept edge longer than 1.5 times the smaller size at its ends sets the
  /// size next to it (its triangles are as long as the edge; the field grades
  /// down to the sizes asked away from it), and the filter warns.
  vtkSetMacro(KeepBoundaryVertices, bool);
  vtkGetMacro(KeepBoundaryVertices, bool);
  vtkBooleanMacro(KeepBoundaryVertices, bool);
  ///@}

  ///@{
  /// The paper's inclusion tolerance on the sine between a triangle edge and a
  /// front point; larger rejects more nearly-touching triangles. Default 0.1.
  vtkSetClampMacro(SineTolerance, double, 0.0, 0.5);
  vtkGetMacro(SineTolerance, double);
  ///@}

  ///@{
  /// Rounds of local optimisation after the front closes (first, a right-angled
  /// corner filled with one triangle gets two): collapses of interior
  /// edges far below their target, edge flips that raise the smallest angle,
  /// node moves kept only when they raise it, and a compass search around the
  /// worst triangles; then flips that even out node valences and moves that
  /// raise the mean quality. Input vertices and boundary edges never change. 0
  /// gives the advancing front's mesh as it is, made with new points kept a
  /// little farther from a closing front and crowding points of its own moved
  /// where a new one would go (30 degrees on the test shapes; sharp wedges and
  /// constraint corners still need the passes). Default 2.
  vtkSetClampMacro(OptimizationPasses, int, 0, 100);
  vtkGetMacro(OptimizationPasses, int);
  ///@}

  ///@{
  /// Name of the point array of the size control points (input 1) that gives
  /// the target size at each of them. Default "MeshSize". (A named property
  /// rather than a second input array to process: ParaView 5.11 crashes when a
  /// filter's second input port carries one and a filter feeds that port.)
  vtkSetStringMacro(ControlSizeArrayName);
  vtkGetStringMacro(ControlSizeArrayName);
  ///@}

  ///@{
  /// Threads to mesh with. Default 0: all cores. With more than one thread
  /// the domain is cut by straight lines into one part per thread, the parts
  /// are meshed at the same time and joined at shared nodes, and the
  /// optimizer reworks a band along the seams (Core/Parallel/ParallelMesher.h);
  /// the mesh then depends on the thread count (and is the same for a given
  /// count). With 0, only meshes predicted above 20,000 triangles are cut, so
  /// small meshes are the one-thread meshes; 1 meshes on one thread, exactly
  /// as before. Where the domain cannot be cut (or with KeepBoundaryVertices)
  /// one thread meshes it, with a warning when a cut was tried and failed.
  /// The threads are the Core's own std::threads: vtkSMPTools runs on its
  /// Sequential backend in ParaView 5.11 on Debian unless the environment
  /// variable VTK_SMP_BACKEND_IN_USE names another.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /// Connect the optional size control points (input port 1).
  void SetSourceConnection(vtkAlgorithmOutput* output);

protected:
  vtkAdvancingFrontMesher();
  ~vtkAdvancingFrontMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The work of RequestData, which turns running out of memory into an error.
  int Run(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  /// The boundary's points, loops and constraints, and the plane's z; false
  /// (with the error reported) for bad input.
  bool ReadBoundary(vtkPolyData* input, arm::BoundaryInput& boundary, double& z0);
  /// The sizes at the boundary's points and at the control points.
  bool ReadSizes(vtkPolyData* input, vtkPointSet* controls, arm::BoundaryInput& boundary);

  /// The size array named by input array 0 (see the class comment), or null for
  /// TargetSize everywhere. False, after an error message, for a bad choice.
  bool FindSizeArray(vtkPolyData* input, vtkDataArray*& sizes);

  double TargetSize = 0.0;
  double Gradation = 1.25;
  bool KeepBoundaryVertices = false;
  double SineTolerance = 0.1;
  int OptimizationPasses = 2;
  int NumberOfThreads = 0;
  char* ControlSizeArrayName = nullptr;

private:
  vtkAdvancingFrontMesher(const vtkAdvancingFrontMesher&) = delete;
  void operator=(const vtkAdvancingFrontMesher&) = delete;
};

#endif
