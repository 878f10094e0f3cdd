#include "vtkTrianglePolyReader.h"

#include "Private/OutOfMemory.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkTrianglePolyReader);

vtkTrianglePolyReader::vtkTrianglePolyReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkTrianglePolyReader::~vtkTrianglePolyReader()
{
  this->SetFileName(nullptr);
}

namespace
{
// Reads the file's meaningful lines: '#' starts a comment, blank lines are skipped.
class PolyLines
{
public:
  explicit PolyLines(std::istream& in)
    : In(in)
  {
  }
  // The numbers on the next non-empty line, or false at end of file.
  bool next(std::vector<double>& values)
  {
    std::string line;
    while (std::getline(this->In, line))
    {
      ++this->Line;
      const auto hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      std::istringstream words(line);
      values.clear();
      std::string word;
      while (words >> word)
      {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0')
        {
          this->Bad = word;
          return false;
        }
        values.push_back(v);
      }
      if (!values.empty())
      {
        return true;
      }
    }
    return false;
  }
  int line() const { return this->Line; }
  const std::string& badWord() const { return this->Bad; }

private:
  std::istream& In;
  int Line = 0;
  std::string Bad;
};

bool isCount(double v)
{
  return v >= 0 && v == std::floor(v) && v < 1e9;
}

// A whole number an int holds (a marker): checked before the conversion,
// which is undefined for values out of range.
bool isMarker(double v)
{
  return v == std::floor(v) && std::fabs(v) <= 2147483647.0;
}

// 0 or 1 (a flag).
bool isFlag(double v)
{
  return v == 0.0 || v == 1.0;
}
} // namespace

int vtkTrianglePolyReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "");
  if (!in)
  {
    return 0;
  }
  PolyLines lines(in);
  std::vector<double> v;
  return lines.next(v) && v.size() >= 2 && isCount(v[0]) && v[1] == 2.0 ? 1 : 0;
}

int vtkTrianglePolyReader::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(
    this, outputVector, [&] { return this->Run(request, inputVector, outputVector); });
}

int vtkTrianglePolyReader::Run(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name was set.");
    return 1;
  }
  std::ifstream in(this->FileName);
  if (!in)
  {
    vtkErrorMacro("Cannot open " << this->FileName << ".");
    return 1;
  }
  PolyLines lines(in);
  std::vector<double> v;
  auto fail = [&](const std::string& what) {
    vtkErrorMacro(<< this->FileName << ":" << lines.line() << ": "
                  << (lines.badWord().empty() ? what : "'" + lines.badWord() + "' is not a number"));
    output->Initialize();
    return 1;
  };

  if (!lines.next(v) || v.size() < 2)
  {
    return fail("expected '<#vertices> <dimension> [<#attributes> <#markers>]'");
  }
  if (!isCount(v[0]) || v[1] != 2.0)
  {
    return fail("the vertex count must be a whole number and the dimension 2");
  }
  if ((v.size() > 2 && !(isCount(v[2]) && v[2] <= 64)) || (v.size() > 3 && !isFlag(v[3])))
  {
    return fail("bad attribute or marker count");
  }
  const auto nVertices = static_cast<vtkIdType>(v[0]);
  const int nAttributes = v.size() > 2 ? static_cast<int>(v[2]) : 0;
  const int hasMarkers = v.size() > 3 ? static_cast<int>(v[3]) : 0;
  if (nVertices == 0)
  {
    return fail("vertices kept in a separate .node file are not supported");
  }
  if (nAttributes < 0 || nAttributes > 64 || (hasMarkers != 0 && hasMarkers != 1))
  {
    return fail("bad attribute or marker count");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nVertices);
  std::vector<vtkNew<vtkDoubleArray>> attributes(nAttributes);
  for (int a = 0; a < nAttributes; ++a)
  {
    attributes[a]->SetName(a == 0 ? "MeshSize" : ("Attribute" + std::to_string(a)).c_str());
    attributes[a]->SetNumberOfValues(nVertices);
  }
  vtkNew<vtkIntArray> pointMarkers;
  pointMarkers->SetName("BoundaryMarker");
  pointMarkers->SetNumberOfValues(nVertices);
  pointMarkers->Fill(0);
  int firstIndex = -1;
  for (vtkIdType i = 0; i < nVertices; ++i)
  {
    if (!lines.next(v))
    {
      return fail("the file ends before all vertices were read");
    }
    const std::size_t expected = 3 + nAttributes + hasMarkers;
    if (v.size() != expected)
    {
      return fail("a vertex line needs " + std::to_string(expected) + " numbers");
    }
    if (firstIndex < 0)
    {
      if (!isFlag(v[0]))
      {
        return fail("vertices must be numbered from 0 or 1");
      }
      firstIndex = static_cast<int>(v[0]);
    }
    if (v[0] != static_cast<double>(i + firstIndex))
    {
      return fail("vertex numbers must be consecutive");
    }
    if (!std::isfinite(v[1]) || !std::isfinite(v[2]))
    {
      return fail("a vertex coordinate is not finite");
    }
    points->SetPoint(i, v[1], v[2], 0.0);
    for (int a = 0; a < nAttributes; ++a)
    {
      attributes[a]->SetValue(i, v[3 + a]);
    }
    if (hasMarkers)
    {
      if (!isMarker(v[3 + nAttributes]))
      {
        return fail("a vertex marker must be a whole number of at most 2^31 - 1");
      }
      pointMarkers->SetValue(i, static_cast<int>(v[3 + nAttributes]));
    }
  }

  if (!lines.next(v) || v.size() < 1 || !isCount(v[0]))
  {
    return fail("expected '<#segments> [<#markers>]'");
  }
  if (v.size() > 1 && !isFlag(v[1]))
  {
    return fail("the segment marker count must be 0 or 1");
  }
  const auto nSegments = static_cast<vtkIdType>(v[0]);
  const int segmentMarkers = v.size() > 1 ? static_cast<int>(v[1]) : 0;
  vtkNew<vtkCellArray> segments;
  vtkNew<vtkIntArray> cellMarkers;
  cellMarkers->SetName("BoundaryMarker");
  for (vtkIdType s = 0; s < nSegments; ++s)
  {
    if (!lines.next(v))
    {
      return fail("the file ends before all segments were read");
    }
    if (v.size() != static_cast<std::size_t>(3 + (segmentMarkers ? 1 : 0)))
    {
      return fail("a segment line needs '<#> <endpoint> <endpoint>" +
        std::string(segmentMarkers ? " <marker>'" : "'"));
    }
    vtkIdType ids[2];
    for (int k = 0; k < 2; ++k)
    {
      const double id = v[1 + k] - firstIndex;
      if (!isCount(id) || id >= nVertices)
      {
        return fail("a segment refers to a vertex that does not exist");
      }
      ids[k] = static_cast<vtkIdType>(id);
    }
    if (segmentMarkers && !isMarker(v[3]))
    {
      return fail("a segment marker must be a whole number of at most 2^31 - 1");
    }
    segments->InsertNextCell(2, ids);
    cellMarkers->InsertNextValue(segmentMarkers ? static_cast<int>(v[3]) : 0);
  }

  vtkNew<vtkDoubleArray> holes;
  holes->SetName("Holes");
  holes->SetNumberOfComponents(2);
  if (lines.next(v))
  {
    if (v.size() != 1 || !isCount(v[0]))
    {
      return fail("expected '<#holes>'");
    }
    const auto nHoles = static_cast<vtkIdType>(v[0]);
    for (vtkIdType h = 0; h < nHoles; ++h)
    {
      if (!lines.next(v) || v.size() != 3)
      {
        return fail("a hole line needs '<#> <x> <y>'");
      }
      holes->InsertNextTuple2(v[1], v[2]);
    }
  }
  else if (!lines.badWord().empty())
  {
    return fail("");
  }

  output->SetPoints(points);
  output->SetLines(segments);
  for (auto& a : attributes)
  {
    output->GetPointData()->AddArray(a);
  }
  output->GetPointData()->AddArray(pointMarkers);
  output->GetCellData()->AddArray(cellMarkers);
  output->GetFieldData()->AddArray(holes);
  return 1;
}

void vtkTrianglePolyReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
