// Whether an algorithm was asked to stop, across the VTK versions the module
// builds against: vtkAlgorithm::CheckAbort (which also sees ParaView's abort
// request) came after VTK 9.2.0; older VTK has only the AbortExecute flag.
// Private to the module's sources (not installed).
#pragma once

#include "vtkAlgorithm.h"
#include "vtkVersionMacros.h"

#include <functional>

namespace arm_vtk
{
inline bool abortRequested(vtkAlgorithm* algorithm)
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20220613)
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}

/// The Core's progress callback for an algorithm: reports the fraction done
/// and says whether to go on.
inline std::function<bool(double)> progressReporter(vtkAlgorithm* algorithm)
{
  return [algorithm](double fraction) {
    algorithm->UpdateProgress(fraction);
    return !abortRequested(algorithm);
  };
}
} // namespace arm_vtk
