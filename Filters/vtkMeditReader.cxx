#include "vtkMeditReader.h"

#include "Formats/MeditFormat.h"
#include "Private/OutOfMemory.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>

vtkStandardNewMacro(vtkMeditReader);

vtkMeditReader::vtkMeditReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMeditReader::~vtkMeditReader()
{
  this->SetFileName(nullptr);
  this->SetSolutionFileName(nullptr);
}

namespace
{
namespace medit = arm::medit;

vtkNew<vtkIntArray> intArray(const char* name, const std::vector<std::int32_t>& values)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    a->SetValue(static_cast<vtkIdType>(i), values[i]);
  }
  return a;
}

// 1 at the listed vertices, 0 elsewhere.
vtkNew<vtkIntArray> flags(const char* name, std::size_t n, const std::vector<std::int32_t>& ids)
{
  std::vector<std::int32_t> on(n, 0);
  for (const std::int32_t id : ids)
  {
    on[id] = 1;
  }
  return intArray(name, on);
}

vtkNew<vtkDoubleArray> fieldArray(const medit::Field& field, vtkIdType tuples)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(field.Name.c_str());
  a->SetNumberOfComponents(field.Components);
  a->SetNumberOfTuples(tuples);
  std::copy(field.Values.begin(), field.Values.begin() + tuples * field.Components,
    a->GetPointer(0));
  return a;
}

// Cell arrays from the fields at triangles (cells 0..nt-1) and at edges
// (the line cells after them, when there are any), joined by name; NaN where
// a field has no value.
void addCellFields(vtkCellData* cd, const medit::Solution& sol, vtkIdType triangles,
  vtkIdType lines)
{
  struct Parts
  {
    const medit::Field* AtTriangles = nullptr;
    const medit::Field* AtEdges = nullptr;
  };
  std::map<std::string, Parts> byName;
  std::vector<std::string> order;
  auto add = [&](const std::vector<medit::Field>& fields, bool edges) {
    for (const medit::Field& f : fields)
    {
      if (!byName.count(f.Name))
      {
        order.push_back(f.Name);
      }
      (edges ? byName[f.Name].AtEdges : byName[f.Name].AtTriangles) = &f;
    }
  };
  add(sol.AtTriangles, false);
  if (lines > 0)
  {
    add(sol.AtEdges, true);
  }
  for (const std::string& name : order)
  {
    const Parts& p = byName[name];
    const int nc = std::max(p.AtTriangles ? p.AtTriangles->Components : 0,
      p.AtEdges ? p.AtEdges->Components : 0);
    vtkNew<vtkDoubleArray> a;
    a->SetName(name.c_str());
    a->SetNumberOfComponents(nc);
    a->SetNumberOfTuples(triangles + lines);
    a->Fill(std::numeric_limits<double>::quiet_NaN());
    auto copy = [&](const medit::Field* f, vtkIdType first, vtkIdType n) {
      for (vtkIdType i = 0; f && f->Components == nc && i < n; ++i)
      {
        for (int c = 0; c < nc; ++c)
        {
          a->SetComponent(first + i, c, f->Values[i * nc + c]);
        }
      }
    };
    copy(p.AtTriangles, 0, triangles);
    copy(p.AtEdges, triangles, lines);
    cd->AddArray(a);
  }
}
} // namespace

int vtkMeditReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  if (!in)
  {
    return 0;
  }
  std::string head(512, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return medit::looksLikeMedit(head) ? 1 : 0;
}

int vtkMeditReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(this, outputVector, [&] { return this->Run(outputVector); });
}

int vtkMeditReader::Run(vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name was set.");
    return 1;
  }
  std::string bytes, error;
  if (!medit::readFile(this->FileName, bytes, error))
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": " << error << ".");
    return 1;
  }
  medit::Mesh mesh;
  const medit::ReadStatus status = medit::readMesh(bytes, mesh);
  if (!status.ok())
  {
    vtkErrorMacro(<< this->FileName << ": " << status.Message << ".");
    return 1;
  }
  for (const arm::Warning& w : status.Warnings.items())
  {
    vtkWarningMacro(<< this->FileName << ": " << w.Text << ".");
  }
  bytes = std::string();
  this->UpdateProgress(0.5);

  const bool asked = this->SolutionFileName && *this->SolutionFileName;
  const std::string solPath =
    asked ? this->SolutionFileName : medit::solutionPathBeside(this->FileName);
  medit::Solution sol;
  if (asked || std::ifstream(solPath).good())
  {
    std::string problem;
    medit::ReadStatus s;
    if (!medit::readFile(solPath, bytes, error))
    {
      problem = error;
    }
    else if (!(s = medit::readSolution(bytes, sol)).ok())
    {
      problem = s.Message;
    }
    else if ((!sol.AtVertices.empty() && sol.NumberOfVertices != mesh.numberOfPoints()) ||
      (!sol.AtTriangles.empty() && sol.NumberOfTriangles != mesh.Triangles.size()) ||
      (!sol.AtEdges.empty() && sol.NumberOfEdges != mesh.Edges.size()))
    {
      problem = "its counts (" + std::to_string(sol.NumberOfVertices) + " vertices, " +
        std::to_string(sol.NumberOfTriangles) + " triangles, " +
        std::to_string(sol.NumberOfEdges) + " edges) do not match the mesh's (" +
        std::to_string(mesh.numberOfPoints()) + ", " + std::to_string(mesh.Triangles.size()) +
        ", " + std::to_string(mesh.Edges.size()) + ")";
    }
    for (const arm::Warning& w : s.Warnings.items())
    {
      vtkWarningMacro(<< solPath << ": " << w.Text << ".");
    }
    if (!problem.empty() && asked)
    {
      vtkErrorMacro(<< solPath << ": " << problem << ".");
      return 1;
    }
    if (!problem.empty())
    {
      vtkWarningMacro(<< solPath << " (found beside the mesh) is not read: " << problem
                      << ". Set SolutionFileName to read another file.");
      sol = medit::Solution();
    }
    medit::nameFields(sol.AtVertices);
    medit::nameFields(sol.AtEdges);
    medit::nameFields(sol.AtTriangles);
  }

  const auto nPoints = static_cast<vtkIdType>(mesh.numberOfPoints());
  const auto nTriangles = static_cast<vtkIdType>(mesh.Triangles.size());
  const bool withLines = this->EdgesAsLines || mesh.Triangles.empty();
  const auto nLines = withLines ? static_cast<vtkIdType>(mesh.Edges.size()) : 0;
  std::size_t unkept = 0;
  const std::vector<std::int32_t> markers = medit::boundaryMarkers(mesh, unkept);
  if (!withLines && unkept > 0)
  {
    vtkWarningMacro(<< this->FileName << ": " << unkept << " of the file's " << mesh.Edges.size()
                    << " edges are not on the boundary of the triangles once each (inside the "
                       "domain, repeated, or a second edge where the boundary meets itself), "
                       "so BoundaryMarker does not carry their references: turn on Edges As "
                       "Lines to keep them.");
  }
  if (!withLines && !sol.AtEdges.empty())
  {
    vtkWarningMacro(<< solPath << ": the fields at edges are read only with Edges As Lines on.");
  }

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(nPoints);
  std::copy(mesh.Points.begin(), mesh.Points.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);

  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(nTriangles + nLines + 1);
  connectivity->SetNumberOfValues(3 * nTriangles + 2 * nLines);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(nTriangles + nLines);
  vtkIdType at = 0;
  for (vtkIdType c = 0; c < nTriangles; ++c)
  {
    offsets->SetValue(c, at);
    types->SetValue(c, VTK_TRIANGLE);
    for (int k = 0; k < 3; ++k)
    {
      connectivity->SetValue(at++, mesh.Triangles[c][k]);
    }
  }
  for (vtkIdType e = 0; e < nLines; ++e)
  {
    offsets->SetValue(nTriangles + e, at);
    types->SetValue(nTriangles + e, VTK_LINE);
    connectivity->SetValue(at++, mesh.Edges[e][0]);
    connectivity->SetValue(at++, mesh.Edges[e][1]);
  }
  offsets->SetValue(nTriangles + nLines, at);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);

  output->SetPoints(points);
  output->SetCells(types, cells);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(intArray("Reference", mesh.PointRefs));
  pd->AddArray(intArray("BoundaryMarker", markers));
  if (mesh.HasCorners)
  {
    pd->AddArray(flags("Corner", mesh.numberOfPoints(), mesh.Corners));
  }
  if (mesh.HasRequiredVertices)
  {
    pd->AddArray(flags("Required", mesh.numberOfPoints(), mesh.RequiredVertices));
  }
  for (const medit::Field& f : sol.AtVertices)
  {
    pd->AddArray(fieldArray(f, nPoints));
  }
  // The first scalar field is the solution a user colours by and adapts to
  // (the adaptive filters' default Solution Array is the active scalars).
  for (const medit::Field& f : sol.AtVertices)
  {
    if (f.Type == medit::FieldType::Scalar)
    {
      pd->SetActiveScalars(f.Name.c_str());
      break;
    }
  }
  std::vector<std::int32_t> cellRefs = mesh.TriangleRefs;
  cellRefs.insert(cellRefs.end(), mesh.EdgeRefs.begin(), mesh.EdgeRefs.begin() + nLines);
  output->GetCellData()->AddArray(intArray("Reference", cellRefs));
  addCellFields(output->GetCellData(), sol, nTriangles, nLines);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMeditReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SolutionFileName: "
     << (this->SolutionFileName ? this->SolutionFileName : "(beside the mesh)") << "\n";
  os << indent << "EdgesAsLines: " << this->EdgesAsLines << "\n";
}
