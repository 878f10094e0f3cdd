#include "ProgressAndAbort.h"

#include "vtkAlgorithm.h"
#include "vtkVersionMacros.h"

namespace arm_vtk
{
bool abortRequested(vtkAlgorithm* algorithm)
{
  // vtkAlgorithm::CheckAbort came after VTK 9.2.0; older VTK has only the
  // AbortExecute flag.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20220613)
  return algorithm->CheckAbort();
#else
  return algorithm->GetAbortExecute() != 0;
#endif
}

std::function<bool(double)> progressReporter(vtkAlgorithm* algorithm)
{
  return [algorithm](double fraction) {
    algorithm->UpdateProgress(fraction);
    return !abortRequested(algorithm);
  };
}
} // namespace arm_vtk
