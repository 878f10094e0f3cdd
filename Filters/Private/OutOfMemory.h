// A filter's RequestData that runs out of memory ends with an error and empty
// outputs, not an uncaught std::bad_alloc that takes ParaView down with the
// user's unsaved work. Private to the module's sources (not installed).
#pragma once

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"

#include <new>
#include <stdexcept>

namespace arm_vtk
{
/// Runs body() (a RequestData) and returns what it returns; when it throws
/// std::bad_alloc or std::length_error, empties every output and reports an
/// error naming the filter.
template <typename Body>
int withinMemory(vtkAlgorithm* algorithm, vtkInformationVector* outputs, Body&& body)
{
  try
  {
    return body();
  }
  catch (const std::bad_alloc&)
  {
  }
  catch (const std::length_error&)
  {
  }
  for (int i = 0; i < outputs->GetNumberOfInformationObjects(); ++i)
  {
    if (vtkDataObject* output = outputs->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize();
    }
  }
  vtkErrorWithObjectMacro(algorithm,
    "The memory ran out while running " << algorithm->GetClassName()
      << "; the output is empty. Ask for a coarser result (larger sizes, a larger Target Error or "
         "a smaller target count).");
  return 1;
}
} // namespace arm_vtk
