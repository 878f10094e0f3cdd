// Progress and abort between the Core and a VTK algorithm: the Core reports
// the fraction done through a callback and stops when it answers false.
// Private to the module's sources (not installed).
#pragma once

#include <functional>

class vtkAlgorithm;

namespace arm_vtk
{
/// Whether `algorithm` was asked to stop (vtkAlgorithm::CheckAbort where the
/// VTK built against has it, which also sees ParaView's abort request; the
/// AbortExecute flag otherwise).
bool abortRequested(vtkAlgorithm* algorithm);

/// The Core's progress callback for an algorithm: reports the fraction done
/// and says whether to go on.
std::function<bool(double)> progressReporter(vtkAlgorithm* algorithm);
} // namespace arm_vtk
