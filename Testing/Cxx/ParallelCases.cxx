#include "ParallelCases.h"

#include "Meshing/Boundary/BoundaryGraph.h"
#include "Parallel/Decomposition.h"
#include "vtkTrianglePolyReader.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <map>

namespace armtest
{

arm::BoundaryInput readInput(const std::string& name)
{
  vtkSmartPointer<vtkPolyData> poly;
  const std::string path = std::string(ARM_DATA_DIR) + "/" + name;
  if (name.size() > 5 && name.substr(name.size() - 5) == ".poly")
  {
    vtkNew<vtkTrianglePolyReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    poly = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    poly = reader->GetOutput();
  }
  arm::BoundaryInput in;
  std::vector<std::array<std::int32_t, 2>> edges;
  for (vtkCellArray* cells : { poly->GetLines(), poly->GetPolys() })
  {
    const bool closed = cells == poly->GetPolys();
    vtkIdType n;
    const vtkIdType* ids;
    for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
    {
      for (vtkIdType i = 0; i + 1 < n + (closed && n > 2 ? 1 : 0); ++i)
      {
        edges.push_back({ static_cast<std::int32_t>(ids[i]), static_cast<std::int32_t>(ids[(i + 1) % n]) });
      }
    }
  }
  const arm::BoundaryChains chains = arm::assembleChains(poly->GetNumberOfPoints(), edges);
  in.Loops = chains.Loops;
  in.Constraints = chains.Chains;
  vtkDataArray* sizes = poly->GetPointData()->GetArray("MeshSize");
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    in.Points.push_back({ p[0], p[1] });
    if (sizes)
    {
      in.Sizes.push_back(sizes->GetComponent(i, 0));
    }
  }
  return in;
}

CheckInput checkInputOf(const arm::BoundaryInput& in, const arm::MeshResult& mesh)
{
  CheckInput check;
  check.Points = mesh.Points;
  for (const auto& t : mesh.Triangles)
  {
    check.Triangles.push_back({ t[0], t[1], t[2] });
  }
  for (const auto& loop : in.Loops)
  {
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      check.BoundaryEdges.push_back({ in.Points[loop[i]], in.Points[loop[(i + 1) % loop.size()]] });
      check.InputVertices.push_back(in.Points[loop[i]]);
    }
  }
  for (const auto& line : in.Constraints)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      check.ConstraintEdges.push_back({ in.Points[line[i]], in.Points[line[i + 1]] });
    }
    for (std::int32_t id : line)
    {
      check.InputVertices.push_back(in.Points[id]);
    }
  }
  check.DomainArea = mesh.DomainArea;
  return check;
}

double boundaryLength(const arm::MeshResult& mesh)
{
  std::map<std::pair<std::int32_t, std::int32_t>, int> count;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = t[k];
      const std::int32_t b = t[(k + 1) % 3];
      ++count[{ std::min(a, b), std::max(a, b) }];
    }
  }
  double length = 0.0;
  for (const auto& [e, n] : count)
  {
    if (n == 1)
    {
      length += arm::dist(mesh.Points[e.first], mesh.Points[e.second]);
    }
  }
  return length;
}

double angleMargin(const arm::BoundaryInput& in, const arm::MeshResult& mesh)
{
  const std::vector<double> inputCorner = arm::inputCornerAngles(in);
  std::vector<double> corner(mesh.Points.size(), 360.0);
  for (std::size_t i = 0; i < in.Points.size(); ++i)
  {
    if (mesh.InputToMesh[i] >= 0)
    {
      corner[mesh.InputToMesh[i]] = inputCorner[i];
    }
  }
  double margin = 180.0;
  for (const auto& t : mesh.Triangles)
  {
    double bar = 30.0;
    for (std::int32_t v : t)
    {
      bar = corner[v] < 60.0 ? std::min(bar, 0.5 * corner[v]) : bar;
    }
    margin = std::min(margin,
      arm::minAngleDeg(mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]) - bar + 1e-9);
  }
  return margin;
}

} // namespace armtest
