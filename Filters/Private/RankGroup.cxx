#include "RankGroup.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#if ARM_HAVE_MPI
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#endif

#include <algorithm>

namespace arm_vtk
{
namespace
{
int piecesAsked(vtkInformation* outInfo)
{
  const auto piecesKey = vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES();
  return outInfo && outInfo->Has(piecesKey) ? outInfo->Get(piecesKey) : 1;
}

// One rank's share of a collective: its own values.
template <typename T>
bool copyValues(const T* send, T* receive, vtkIdType n)
{
  std::copy(send, send + n, receive);
  return true;
}

#if ARM_HAVE_MPI
int operation(RankGroup::Reduction op)
{
  switch (op)
  {
    case RankGroup::Reduction::Min:
      return vtkCommunicator::MIN_OP;
    case RankGroup::Reduction::Max:
      return vtkCommunicator::MAX_OP;
    case RankGroup::Reduction::Sum:
      break;
  }
  return vtkCommunicator::SUM_OP;
}

// VTK's controller takes the counts and offsets as non-const pointers but
// only reads them.
vtkIdType* unconst(const vtkIdType* values)
{
  return const_cast<vtkIdType*>(values);
}
#endif
} // namespace

RankGroup::RankGroup(int pieces)
{
#if ARM_HAVE_MPI
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1 &&
    pieces == controller->GetNumberOfProcesses())
  {
    this->Controller = controller;
  }
#else
  (void)pieces;
#endif
}

RankGroup::RankGroup(vtkInformation* outInfo)
  : RankGroup(piecesAsked(outInfo))
{
}

int RankGroup::Size() const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->GetNumberOfProcesses();
  }
#endif
  return 1;
}

int RankGroup::Rank() const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->GetLocalProcessId();
  }
#endif
  return 0;
}

bool RankGroup::AllReduce(const int* send, int* receive, vtkIdType n, Reduction op) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllReduce(send, receive, n, operation(op)) != 0;
  }
#endif
  return copyValues(send, receive, n);
}

bool RankGroup::AllReduce(const long long* send, long long* receive, vtkIdType n, Reduction op) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllReduce(send, receive, n, operation(op)) != 0;
  }
#endif
  return copyValues(send, receive, n);
}

bool RankGroup::AllReduce(const double* send, double* receive, vtkIdType n, Reduction op) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllReduce(send, receive, n, operation(op)) != 0;
  }
#endif
  return copyValues(send, receive, n);
}

bool RankGroup::MaxInPlace(int* values, int n) const
{
  const std::vector<int> sent(values, values + n);
  return this->AllReduce(sent.data(), values, n, Reduction::Max);
}

bool RankGroup::Broadcast(int* values, vtkIdType n, int root) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->Broadcast(values, n, root) != 0;
  }
#endif
  return true;
}

bool RankGroup::Broadcast(vtkDataObject* data, int root) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->Broadcast(data, root) != 0;
  }
#endif
  return true;
}

bool RankGroup::AllGather(const long long* send, long long* receive, vtkIdType n) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllGather(send, receive, n) != 0;
  }
#endif
  return copyValues(send, receive, n);
}

bool RankGroup::AllGather(const double* send, double* receive, vtkIdType n) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllGather(send, receive, n) != 0;
  }
#endif
  return copyValues(send, receive, n);
}

bool RankGroup::AllGatherV(const char* send, char* receive, vtkIdType n, const vtkIdType* counts,
  const vtkIdType* offsets) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllGatherV(send, receive, n, unconst(counts), unconst(offsets)) != 0;
  }
#endif
  return copyValues(send, receive + offsets[0], n);
}

bool RankGroup::AllGatherV(const long long* send, long long* receive, vtkIdType n,
  const vtkIdType* counts, const vtkIdType* offsets) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllGatherV(send, receive, n, unconst(counts), unconst(offsets)) != 0;
  }
#endif
  return copyValues(send, receive + offsets[0], n);
}

bool RankGroup::AllGatherV(const double* send, double* receive, vtkIdType n,
  const vtkIdType* counts, const vtkIdType* offsets) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->AllGatherV(send, receive, n, unconst(counts), unconst(offsets)) != 0;
  }
#endif
  return copyValues(send, receive + offsets[0], n);
}

bool RankGroup::GatherV(const double* send, double* receive, vtkIdType n, const vtkIdType* counts,
  const vtkIdType* offsets, int root) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->GatherV(send, receive, n, unconst(counts), unconst(offsets), root) != 0;
  }
#endif
  return copyValues(send, receive + offsets[0], n);
}

bool RankGroup::Gather(
  vtkDataObject* data, std::vector<vtkSmartPointer<vtkDataObject>>& gathered, int root) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->Gather(data, gathered, root) != 0;
  }
#endif
  gathered.assign(1, data);
  return true;
}

bool RankGroup::ScatterV(const double* send, double* receive, const vtkIdType* counts,
  const vtkIdType* offsets, vtkIdType n, int root) const
{
#if ARM_HAVE_MPI
  if (this->Controller)
  {
    return this->Controller->ScatterV(send, receive, unconst(counts), unconst(offsets), n, root) != 0;
  }
#endif
  return copyValues(send + offsets[0], receive, n);
}

} // namespace arm_vtk
