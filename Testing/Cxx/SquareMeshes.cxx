#include "SquareMeshes.h"

#include "vtkAdvancingFrontMesher.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <vector>

namespace armtest
{
vtkSmartPointer<vtkUnstructuredGrid> meshUnitSquare(double size, bool hole, double controlSize,
  double controlX, double controlY, double gradation, int optimizationPasses)
{
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  auto loop = [&](std::vector<std::array<double, 2>> corners) {
    const vtkIdType start = pts->GetNumberOfPoints();
    std::vector<vtkIdType> ids;
    for (auto& c : corners)
    {
      ids.push_back(pts->InsertNextPoint(c[0], c[1], 0.0));
    }
    ids.push_back(start);
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  };
  loop({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } });
  if (hole)
  {
    loop({ { 0.4, 0.4 }, { 0.4, 0.6 }, { 0.6, 0.6 }, { 0.6, 0.4 } });
  }
  vtkNew<vtkPolyData> boundary;
  boundary->SetPoints(pts);
  boundary->SetLines(lines);
  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputData(boundary);
  mesher->SetTargetSize(size);
  mesher->SetGradation(gradation);
  mesher->SetOptimizationPasses(optimizationPasses);
  if (controlSize > 0.0)
  {
    vtkNew<vtkPoints> cp;
    cp->InsertNextPoint(controlX, controlY, 0);
    vtkNew<vtkDoubleArray> cs;
    cs->SetName("MeshSize");
    cs->InsertNextValue(controlSize);
    vtkNew<vtkPolyData> controls;
    controls->SetPoints(cp);
    controls->GetPointData()->AddArray(cs);
    mesher->SetInputData(1, controls);
  }
  mesher->Update();
  return mesher->GetOutput();
}
} // namespace armtest
