// A filter's RequestData that runs out of memory ends with an error and empty
// outputs, not an uncaught std::bad_alloc that takes ParaView down with the
// user's unsaved work. Private to the module's sources (not installed).
#pragma once

#include <new>
#include <stdexcept>

class vtkAlgorithm;
class vtkInformationVector;
class vtkWriter;

namespace arm_vtk
{
/// Empties every output of `algorithm` and reports an error that names it and
/// says how to ask for less.
void reportOutOfMemory(vtkAlgorithm* algorithm, vtkInformationVector* outputs);

/// Runs body() (a RequestData) and returns what it returns; when it throws
/// std::bad_alloc or std::length_error, reports that (reportOutOfMemory) and
/// returns 1.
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
  reportOutOfMemory(algorithm, outputs);
  return 1;
}
/// Reports that `writer` ran out of memory while writing `fileName`.
void reportOutOfMemory(vtkWriter* writer, const char* fileName);

/// Runs body() (a writer's WriteData); when it throws std::bad_alloc or
/// std::length_error, reports that (reportOutOfMemory) and returns false.
template <typename Body>
bool writeWithinMemory(vtkWriter* writer, const char* fileName, Body&& body)
{
  try
  {
    body();
    return true;
  }
  catch (const std::bad_alloc&)
  {
  }
  catch (const std::length_error&)
  {
  }
  reportOutOfMemory(writer, fileName);
  return false;
}
} // namespace arm_vtk
