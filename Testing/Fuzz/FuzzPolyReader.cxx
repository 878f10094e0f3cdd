// libFuzzer target: Triangle's .poly format through vtkTrianglePolyReader
// (its parser lives in RequestData, so the bytes go through a file), then
// the boundary it read through vtkAdvancingFrontMesher at a size of 1/50 of
// its bounds. Nothing may crash, hang or trip a sanitizer.
#include "vtkAdvancingFrontMesher.h"
#include "vtkTrianglePolyReader.h"

#include <vtkNew.h>
#include <vtkDataArray.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  static const std::string path = "/tmp/arm_fuzz_poly_" + std::to_string(getpid()) + ".poly";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
    {
      return 0;
    }
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  vtkNew<vtkTrianglePolyReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* boundary = reader->GetOutput();
  if (boundary->GetNumberOfPoints() == 0 || boundary->GetNumberOfPoints() > 200)
  {
    return 0;
  }
  double b[6];
  boundary->GetBounds(b);
  const double extent = std::max(b[1] - b[0], b[3] - b[2]);
  if (!(extent > 0.0) || !(extent < 1e300))
  {
    return 0;
  }
  // Sizes from the file's first attribute are kept at 1/200 of the extent or
  // more, so that no case runs long.
  if (vtkDataArray* sizes = boundary->GetPointData()->GetArray("MeshSize"))
  {
    for (vtkIdType i = 0; i < sizes->GetNumberOfTuples(); ++i)
    {
      const double h = sizes->GetTuple1(i);
      if (h > 0.0 && h < extent / 200.0)
      {
        sizes->SetTuple1(i, extent / 200.0);
      }
    }
  }
  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputData(boundary);
  mesher->SetTargetSize(extent / 50.0);
  mesher->Update();
  return 0;
}
