#include "vtkGmshWriter.h"

#include "Private/OutOfMemory.h"
#include "Private/WriterCells.h"

#include "Formats/GmshFormat.h"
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

#include <cmath>
#include <numeric>
#include <string>

vtkStandardNewMacro(vtkGmshWriter);

vtkGmshWriter::vtkGmshWriter() = default;

vtkGmshWriter::~vtkGmshWriter()
{
  this->SetFileName(nullptr);
}

int vtkGmshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

void vtkGmshWriter::WriteData()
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

namespace
{
// The first component of each listed tuple as a physical tag (a whole
// number, 0 or more, that an int holds); false (and the entry) at the first
// that is not.
bool physicalTags(vtkDataArray* a, const std::vector<vtkIdType>& ids,
  std::vector<std::int32_t>& out, vtkIdType& bad)
{
  if (!a)
  {
    out.assign(ids.size(), 0);
    return true;
  }
  return arm_vtk::wholeNumbersAt(a, ids, 0.0, out, bad);
}
} // namespace

bool vtkGmshWriter::WriteMesh(vtkPointSet* input)
{
  namespace msh = arm::msh;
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
  msh::Mesh mesh;
  const vtkIdType n = input->GetNumberOfPoints();
  arm_vtk::WriterCells cells;
  int badType = 0;
  const vtkIdType badCell = arm_vtk::readWriterCells(input, cells, badType);
  if (badCell >= 0)
  {
    vtkErrorMacro("Cell " << badCell << " is of VTK type " << badType
                          << ": the Gmsh writer writes triangles and lines only; nothing was "
                             "written to "
                          << name << ".");
    return false;
  }
  if (cells.SkippedVertices)
  {
    vtkWarningMacro("Vertex cells are not written to " << name << ".");
  }
  mesh.Points = std::move(cells.Points);
  mesh.Triangles = std::move(cells.Triangles);
  mesh.Lines = std::move(cells.Lines);
  const std::vector<vtkIdType>& triangleCells = cells.TriangleCells;
  const std::vector<vtkIdType>& lineCells = cells.LineCells;

  vtkPointData* pd = input->GetPointData();
  vtkCellData* cd = input->GetCellData();
  vtkDataArray* cellRefs = cd->GetArray("Reference");
  vtkIdType bad = -1;
  if (!physicalTags(cellRefs, triangleCells, mesh.TriangleTags, bad) ||
    !physicalTags(cellRefs, lineCells, mesh.LineTags, bad))
  {
    vtkErrorMacro("The cell array Reference holds " << cellRefs->GetComponent(bad, 0) << " at cell "
                                                    << bad
                                                    << ": Gmsh's physical tags are whole numbers "
                                                       "from 0; nothing was written to "
                                                    << name << ".");
    return false;
  }
  if (mesh.Lines.empty())
  {
    std::vector<std::int32_t> markers;
    if (vtkDataArray* a = pd->GetArray("BoundaryMarker"))
    {
      std::vector<vtkIdType> all(static_cast<std::size_t>(n));
      std::iota(all.begin(), all.end(), vtkIdType{ 0 });
      if (!arm_vtk::wholeNumbersAt(a, all, -2147483648.0, markers, bad))
      {
        vtkErrorMacro("The point array BoundaryMarker holds " << a->GetComponent(bad, 0)
                                                              << " at point " << bad
                                                              << ": markers are whole numbers; "
                                                                 "nothing was written to "
                                                              << name << ".");
        return false;
      }
    }
    arm::medit::boundaryEdges(mesh.Triangles, markers, mesh.Lines, mesh.LineTags);
  }

  // The other arrays as $NodeData and $ElementData.
  auto fields = [&](vtkDataSetAttributes* data, const std::vector<vtkIdType>* at, bool points,
                  std::vector<msh::Field>& out) {
    for (int k = 0; k < data->GetNumberOfArrays(); ++k)
    {
      vtkDataArray* a = data->GetArray(k);
      const std::string arrayName = a && a->GetName() ? a->GetName() : "";
      if (!a || arrayName == "vtkGhostType" || arrayName == "Reference" ||
        (points && arrayName == "BoundaryMarker"))
      {
        continue;
      }
      msh::Field f;
      f.Name = arrayName;
      f.Components = a->GetNumberOfComponents();
      const vtkIdType tuples = at ? static_cast<vtkIdType>(at->size()) : a->GetNumberOfTuples();
      f.Values.reserve(static_cast<std::size_t>(tuples) * f.Components);
      bool finite = true;
      for (vtkIdType i = 0; i < tuples && finite; ++i)
      {
        const vtkIdType tuple = at ? (*at)[i] : i;
        for (int c = 0; c < f.Components; ++c)
        {
          const double v = a->GetComponent(tuple, c);
          finite = finite && std::isfinite(v);
          f.Values.push_back(v);
        }
      }
      if (arrayName.empty() || arrayName.find_first_of("\"\n\r") != std::string::npos)
      {
        vtkWarningMacro("The " << (points ? "point" : "cell") << " array \"" << arrayName
                               << "\" is not written to " << name
                               << ": a .msh field name cannot be empty or hold a quote.");
      }
      else if (!finite)
      {
        vtkWarningMacro("The " << (points ? "point" : "cell") << " array " << arrayName
                               << " is not written to " << name
                               << ": it holds values that are not finite.");
      }
      else
      {
        out.push_back(std::move(f));
      }
    }
  };
  fields(pd, nullptr, true, mesh.NodeData);
  fields(cd, &triangleCells, false, mesh.ElementData);

  std::string error;
  const std::string text = msh::writeMsh(mesh, this->FileVersion, error);
  if (!error.empty() || !arm::medit::writeFile(name, text, error))
  {
    vtkErrorMacro("Cannot write " << name << ": " << error << ".");
    return false;
  }
  return true;
}

void vtkGmshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileVersion: " << this->FileVersion << "\n";
}
