// The ranks one run of a filter spans, and the collective calls the glue
// makes between them. Private to the module's sources (not installed).
#pragma once

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <vector>

// The module reaches other ranks through VTK::ParallelCore's controller (MPI
// under pvbatch and pvserver), an optional dependency: without it every
// RankGroup is one rank. This is the one switch of the glue's parallel code;
// only RankGroup.cxx reads it.
#if defined(VTK_MODULE_ENABLE_VTK_ParallelCore) && VTK_MODULE_ENABLE_VTK_ParallelCore
#define ARM_HAVE_MPI 1
#else
#define ARM_HAVE_MPI 0
#endif

class vtkDataObject;
class vtkInformation;
class vtkMultiProcessController;

namespace arm_vtk
{
/// The ranks of one run: the global controller's processes when there are
/// several and the pipeline asks for one piece per process (pvbatch
/// --symmetric, pvserver), otherwise one rank (serial). Every rank makes the
/// collective calls in the same order; with one rank they are plain copies.
/// The calls return false when the communication failed.
class RankGroup
{
public:
  /// The ranks for an output whose request asks for `pieces` pieces.
  explicit RankGroup(int pieces);
  /// The ranks for the output `outInfo` (its UPDATE_NUMBER_OF_PIECES; one
  /// piece when it has none or is null).
  explicit RankGroup(vtkInformation* outInfo);

  bool Distributed() const { return this->Size() > 1; }
  int Size() const;
  int Rank() const;

  enum class Reduction
  {
    Min,
    Max,
    Sum
  };
  /// receive[i] = the reduction of send[i] over the ranks, on every rank.
  bool AllReduce(const int* send, int* receive, vtkIdType n, Reduction op) const;
  bool AllReduce(const long long* send, long long* receive, vtkIdType n, Reduction op) const;
  bool AllReduce(const double* send, double* receive, vtkIdType n, Reduction op) const;
  /// values[i] = the maximum of values[i] over the ranks.
  bool MaxInPlace(int* values, int n) const;

  /// values = root's values, on every rank.
  bool Broadcast(int* values, vtkIdType n, int root) const;
  /// data = root's data, on every rank.
  bool Broadcast(vtkDataObject* data, int root) const;

  /// Each rank's n values, in rank order, on every rank.
  bool AllGather(const long long* send, long long* receive, vtkIdType n) const;
  bool AllGather(const double* send, double* receive, vtkIdType n) const;
  /// Each rank's n values (counts[r] from rank r) at offsets[r] of receive,
  /// on every rank.
  bool AllGatherV(const char* send, char* receive, vtkIdType n, const vtkIdType* counts,
    const vtkIdType* offsets) const;
  bool AllGatherV(const long long* send, long long* receive, vtkIdType n,
    const vtkIdType* counts, const vtkIdType* offsets) const;
  bool AllGatherV(const double* send, double* receive, vtkIdType n, const vtkIdType* counts,
    const vtkIdType* offsets) const;
  /// Each rank's n values (counts[r] from rank r) at offsets[r] of receive,
  /// on rank root.
  bool GatherV(const double* send, double* receive, vtkIdType n, const vtkIdType* counts,
    const vtkIdType* offsets, int root) const;
  /// Every rank's data, in rank order, on rank root (none elsewhere).
  bool Gather(vtkDataObject* data, std::vector<vtkSmartPointer<vtkDataObject>>& gathered,
    int root) const;
  /// Root's counts[r] values at offsets[r] of send, to rank r (n of them).
  bool ScatterV(const double* send, double* receive, const vtkIdType* counts,
    const vtkIdType* offsets, vtkIdType n, int root) const;

private:
  vtkMultiProcessController* Controller = nullptr; // null: one rank
};
} // namespace arm_vtk
