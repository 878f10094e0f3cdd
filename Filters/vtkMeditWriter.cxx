#include "vtkMeditWriter.h"

#include "Private/OutOfMemory.h"
#include "Private/WriterCells.h"

#include "Formats/MeditFormat.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkMeditWriter);

vtkMeditWriter::vtkMeditWriter() = default;

vtkMeditWriter::~vtkMeditWriter()
{
  this->SetFileName(nullptr);
  this->SetSolutionFileName(nullptr);
}

int vtkMeditWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

namespace
{
namespace medit = arm::medit;

// The arrays the .mesh itself holds, and VTK's ghost marks.
bool heldByTheMesh(const char* name, bool pointData)
{
  const std::string n = name ? name : "";
  return n == "Reference" || n == "vtkGhostType" ||
    (pointData && (n == "BoundaryMarker" || n == "Corner" || n == "Required"));
}

// The array's tuples at the listed ids as a field; false when a value is not
// finite, or when every one is NaN (`allNaN`: the array has no values there).
bool fieldFrom(vtkDataArray* a, const std::vector<vtkIdType>& ids, int dimension,
  medit::Field& field, bool& allNaN)
{
  field.Name = a->GetName() ? a->GetName() : "";
  field.Components = a->GetNumberOfComponents();
  field.Values.resize(ids.size() * static_cast<std::size_t>(field.Components));
  allNaN = !ids.empty();
  bool finite = true;
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    for (int c = 0; c < field.Components; ++c)
    {
      const double v = a->GetComponent(ids[i], c);
      field.Values[i * field.Components + c] = v;
      allNaN = allNaN && std::isnan(v);
      finite = finite && std::isfinite(v);
    }
  }
  return medit::fieldTypeOf(field.Components, dimension, field.Type) && finite;
}
} // namespace

void vtkMeditWriter::WriteData()
{
  const bool fitted = arm_vtk::writeWithinMemory(this, this->FileName, [this] {
    if (!this->WriteMesh(vtkPointSet::SafeDownCast(this->GetInput())))
    {
      this->SetErrorCode(vtkErrorCode::UserError);
    }
  });
  if (!fitted)
  {
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
  }
}

bool vtkMeditWriter::WriteMesh(vtkPointSet* input)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name was set.");
    return false;
  }
  if (!input)
  {
    vtkErrorMacro("The input is not a vtkPointSet.");
    return false;
  }
  const std::string name = this->FileName;
  // A .meshb name gets a binary .meshb and .solb (solutionPathBeside's .solb).
  const std::string beside = medit::solutionPathBeside(name);
  const bool binary = beside.size() >= 5 && beside.compare(beside.size() - 5, 5, ".solb") == 0;
  medit::Mesh mesh;
  const vtkIdType n = input->GetNumberOfPoints();
  arm_vtk::WriterCells cells;
  int badType = 0;
  const vtkIdType badCell = arm_vtk::readWriterCells(input, cells, badType);
  if (badCell >= 0)
  {
    vtkErrorMacro("Cell " << badCell << " is of VTK type " << badType
                          << ": the Medit writer writes triangles and lines only; nothing was "
                             "written to "
                          << name << ".");
    return false;
  }
  if (cells.SkippedVertices)
  {
    vtkWarningMacro("Vertex cells are not written to " << name << ".");
  }
  bool flat = true;
  for (vtkIdType i = 0; i < n; ++i)
  {
    flat = flat && cells.Points[3 * i + 2] == 0.0;
  }
  mesh.Dimension = flat ? 2 : 3;
  mesh.Points = std::move(cells.Points);
  mesh.Triangles = std::move(cells.Triangles);
  mesh.Edges = std::move(cells.Lines);
  const std::vector<vtkIdType>& triangleCells = cells.TriangleCells;
  const std::vector<vtkIdType>& edgeCells = cells.LineCells;

  vtkPointData* pd = input->GetPointData();
  vtkCellData* cd = input->GetCellData();
  std::vector<vtkIdType> allPoints(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    allPoints[i] = i;
  }
  vtkIdType bad = -1;
  auto refsOf = [&](vtkDataArray* a, const std::vector<vtkIdType>& at, const char* what,
                  std::vector<std::int32_t>& out) {
    if (!a)
    {
      out.assign(at.size(), 0);
      return true;
    }
    if (arm_vtk::wholeNumbersAt(a, at, -2147483647.0, out, bad))
    {
      return true;
    }
    vtkErrorMacro("The " << what << " array " << a->GetName() << " holds "
                         << a->GetComponent(bad, 0) << " at " << bad
                         << ": Medit references are whole numbers of 32 bits.");
    return false;
  };
  vtkDataArray* markerArray = pd->GetArray("BoundaryMarker");
  std::vector<std::int32_t> markers;
  if (markerArray && !refsOf(markerArray, allPoints, "point", markers))
  {
    return false;
  }
  if (vtkDataArray* refs = pd->GetArray("Reference"))
  {
    if (!refsOf(refs, allPoints, "point", mesh.PointRefs))
    {
      return false;
    }
  }
  else
  {
    mesh.PointRefs.assign(static_cast<std::size_t>(n), 0);
    for (std::size_t i = 0; i < markers.size(); ++i)
    {
      mesh.PointRefs[i] = std::max(markers[i], 0);
    }
  }
  vtkDataArray* cellRefs = cd->GetArray("Reference");
  if (!refsOf(cellRefs, triangleCells, "cell", mesh.TriangleRefs) ||
    !refsOf(cellRefs, edgeCells, "cell", mesh.EdgeRefs))
  {
    return false;
  }
  if (mesh.Edges.empty())
  {
    medit::boundaryEdges(mesh.Triangles, markers, mesh.Edges, mesh.EdgeRefs);
  }
  auto listed = [&](const char* arrayName, std::vector<std::int32_t>& out) {
    vtkDataArray* a = pd->GetArray(arrayName);
    for (vtkIdType i = 0; a && i < n; ++i)
    {
      if (a->GetComponent(i, 0) != 0.0)
      {
        out.push_back(static_cast<std::int32_t>(i));
      }
    }
    return a != nullptr;
  };
  mesh.HasCorners = listed("Corner", mesh.Corners);
  mesh.HasRequiredVertices = listed("Required", mesh.RequiredVertices);

  std::string error;
  const std::string text =
    binary ? medit::writeBinaryMesh(mesh, error) : medit::writeMesh(mesh, error);
  if (!error.empty() || !medit::writeFile(name, text, error))
  {
    vtkErrorMacro("Cannot write " << name << ": " << error << ".");
    return false;
  }
  if (!this->WriteSolution)
  {
    return true;
  }

  medit::Solution sol;
  sol.Dimension = mesh.Dimension;
  sol.NumberOfVertices = static_cast<std::size_t>(n);
  sol.NumberOfTriangles = mesh.Triangles.size();
  sol.NumberOfEdges = edgeCells.size();
  auto take = [&](vtkDataArray* a, const std::vector<vtkIdType>& at, const char* where,
                std::vector<medit::Field>& fields) {
    medit::Field f;
    bool allNaN = false;
    if (fieldFrom(a, at, mesh.Dimension, f, allNaN))
    {
      fields.push_back(std::move(f));
    }
    else if (!allNaN)
    {
      vtkWarningMacro("The " << where << " array " << f.Name << " (" << f.Components
                             << " components) is not written: a Dimension " << mesh.Dimension
                             << " .sol holds 1, " << mesh.Dimension << ", "
                             << mesh.Dimension * (mesh.Dimension + 1) / 2 << " or "
                             << mesh.Dimension * mesh.Dimension
                             << " components, all finite.");
    }
  };
  for (int i = 0; i < pd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = pd->GetArray(i);
    if (a && !heldByTheMesh(a->GetName(), true))
    {
      take(a, allPoints, "point", sol.AtVertices);
    }
  }
  std::stable_partition(sol.AtVertices.begin(), sol.AtVertices.end(),
    [](const medit::Field& f) { return f.Name == "Metric"; });
  for (int i = 0; i < cd->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = cd->GetArray(i);
    if (a && !heldByTheMesh(a->GetName(), false))
    {
      if (!triangleCells.empty())
      {
        take(a, triangleCells, "cell", sol.AtTriangles);
      }
      if (!edgeCells.empty())
      {
        take(a, edgeCells, "cell", sol.AtEdges);
      }
    }
  }
  const std::string solPath = this->SolutionFileName && *this->SolutionFileName
    ? std::string(this->SolutionFileName)
    : beside;
  if (sol.AtVertices.empty() && sol.AtTriangles.empty() && sol.AtEdges.empty() &&
    !std::ifstream(solPath).good())
  {
    return true;
  }
  const std::string solText =
    binary ? medit::writeBinarySolution(sol, error) : medit::writeSolution(sol, error);
  if (!error.empty() || !medit::writeFile(solPath, solText, error))
  {
    vtkErrorMacro("Cannot write " << solPath << ": " << error << ".");
    return false;
  }
  return true;
}

void vtkMeditWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SolutionFileName: "
     << (this->SolutionFileName ? this->SolutionFileName : "(beside the mesh)") << "\n";
  os << indent << "WriteSolution: " << this->WriteSolution << "\n";
}
