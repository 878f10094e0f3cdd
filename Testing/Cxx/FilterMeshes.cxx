#include "FilterMeshes.h"

#include "MeshChecker.h"
#include "vtkAdvancingFrontMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkXMLPolyDataReader.h"

namespace armtest
{
MeshArrays meshArrays(vtkUnstructuredGrid* mesh)
{
  MeshArrays out;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out.Points.push_back({ p[0], p[1] });
  }
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    if (mesh->GetCellType(c) != VTK_TRIANGLE)
    {
      out.Error = "cell " + std::to_string(c) + " is not a triangle";
      return out;
    }
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCells()->GetCellAtId(c, npts, ids);
    out.Triangles.push_back({ ids[0], ids[1], ids[2] });
  }
  return out;
}

std::string checkOutput(vtkPolyData* boundary, vtkUnstructuredGrid* mesh, double area)
{
  MeshArrays arrays = meshArrays(mesh);
  if (!arrays.Error.empty())
  {
    return arrays.Error;
  }
  armtest::CheckInput check;
  check.Points = std::move(arrays.Points);
  check.Triangles = std::move(arrays.Triangles);
  vtkCellArray* lines = boundary->GetLines();
  vtkIdType npts;
  const vtkIdType* ids;
  for (lines->InitTraversal(); lines->GetNextCell(npts, ids);)
  {
    for (vtkIdType i = 0; i + 1 < npts; ++i)
    {
      double a[3], b[3];
      boundary->GetPoint(ids[i], a);
      boundary->GetPoint(ids[i + 1], b);
      check.BoundaryEdges.push_back({ arm::Vec2{ a[0], a[1] }, arm::Vec2{ b[0], b[1] } });
      check.InputVertices.push_back({ a[0], a[1] });
    }
  }
  check.DomainArea = area;
  return armtest::checkMesh(check);
}

vtkSmartPointer<vtkPolyData> readData(const std::string& name)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(ARM_DATA_DIR) + "/" + name).c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> polygon(const std::vector<std::array<double, 2>>& corners)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(corners.size() + 1));
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    lines->InsertCellPoint(pts->InsertNextPoint(corners[i][0], corners[i][1], 0.0));
  }
  lines->InsertCellPoint(0);
  pd->SetPoints(pts);
  pd->SetLines(lines);
  return pd;
}

vtkSmartPointer<vtkUnstructuredGrid> meshWith(const std::vector<std::array<double, 2>>& corners,
  double h, const std::function<double(double, double)>& f)
{
  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputData(polygon(corners));
  mesher->SetTargetSize(h);
  mesher->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->DeepCopy(mesher->GetOutput());
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    u->InsertNextValue(f(p[0], p[1]));
  }
  mesh->GetPointData()->AddArray(u);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double b[6];
    mesh->GetCellBounds(c, b);
    material->InsertNextValue(0.5 * (b[0] + b[1]) < 0.5 ? 1 : 2);
  }
  mesh->GetCellData()->AddArray(material);
  return mesh;
}

const std::vector<std::array<double, 2>> Square = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
} // namespace armtest
