#include "OutOfMemory.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkWriter.h"

namespace arm_vtk
{
void reportOutOfMemory(vtkAlgorithm* algorithm, vtkInformationVector* outputs)
{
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
}

void reportOutOfMemory(vtkWriter* writer, const char* fileName)
{
  vtkErrorWithObjectMacro(
    writer, "The memory ran out while writing " << (fileName ? fileName : "(no file name)") << ".");
}
} // namespace arm_vtk
