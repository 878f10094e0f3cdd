#include "vtkGmshReader.h"

#include "Formats/MeditFormat.h"
#include "Private/OutOfMemory.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <string>
#include <unordered_map>

vtkStandardNewMacro(vtkGmshReader);

vtkGmshReader::vtkGmshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkGmshReader::~vtkGmshReader()
{
  this->SetFileName(nullptr);
}

namespace
{
namespace medit = arm::medit;

// The Gmsh SDK keeps one model and its options in globals: every use holds
// this lock. It is initialized once (without the user's gmshrc) and prints
// nothing. Errors are read from its log: with General.AbortOnError 2 (what
// initialize sets) it throws from inside its file reader, which then never
// releases its busy flag, and every later open silently reads nothing.
std::mutex& sdkLock()
{
  static std::mutex lock;
  return lock;
}

void initializeSdk()
{
  static bool initialized = false;
  if (!initialized)
  {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.AbortOnError", 0);
    initialized = true;
  }
}

// The SDK's errors: its exception (a std::string or std::exception) and the
// "Error" lines it logged.
std::string sdkErrors(const std::vector<std::string>& log)
{
  std::string errors;
  for (const std::string& line : log)
  {
    if (line.rfind("Error", 0) == 0)
    {
      errors += (errors.empty() ? "" : "; ") + line;
    }
  }
  return errors;
}

struct Element
{
  std::size_t Tag;
  std::array<std::int32_t, 3> Points;
  std::int32_t Physical;
};

// What the SDK's model holds, read out under the lock.
struct Model
{
  std::vector<double> Points;
  std::vector<std::size_t> NodeTags; // sorted
  std::vector<Element> Triangles;    // sorted by tag
  std::vector<Element> Lines;
  std::map<std::string, std::size_t> Skipped; // element names and counts
  struct View
  {
    std::string Name;
    bool AtNodes;
    int Components;
    std::vector<std::size_t> Tags;
    std::vector<double> Values;
  };
  std::vector<View> Views;
  std::vector<std::string> SkippedViews;
};

std::string readModel(const std::string& path, Model& model)
{
  std::lock_guard<std::mutex> guard(sdkLock());
  initializeSdk();
  std::string error;
  gmsh::logger::start();
  try
  {
    gmsh::clear();
    gmsh::open(path);
  }
  catch (const std::string& e)
  {
    error = e;
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  catch (...)
  {
    error = "the Gmsh SDK failed";
  }
  std::vector<std::string> log;
  gmsh::logger::get(log);
  gmsh::logger::stop();
  const std::string logged = sdkErrors(log);
  if (!logged.empty())
  {
    error = logged;
  }
  if (!error.empty())
  {
    gmsh::clear();
    return error;
  }
  try
  {
    std::vector<std::size_t> tags;
    std::vector<double> coords, parametric;
    gmsh::model::mesh::getNodes(tags, coords, parametric, -1, -1, false, false);
    std::vector<std::size_t> order(tags.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return tags[a] < tags[b]; });
    model.NodeTags.resize(tags.size());
    model.Points.resize(3 * tags.size());
    std::unordered_map<std::size_t, std::int32_t> index;
    index.reserve(tags.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
      model.NodeTags[i] = tags[order[i]];
      std::copy_n(&coords[3 * order[i]], 3, &model.Points[3 * i]);
      index[tags[order[i]]] = static_cast<std::int32_t>(i);
    }
    gmsh::vectorpair entities;
    gmsh::model::getEntities(entities, -1);
    for (const auto& [dim, tag] : entities)
    {
      std::vector<int> physicals;
      gmsh::model::getPhysicalGroupsForEntity(dim, tag, physicals);
      const std::int32_t physical = physicals.empty() ? 0 : physicals[0];
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> elementTags, elementNodes;
      gmsh::model::mesh::getElements(types, elementTags, elementNodes, dim, tag);
      for (std::size_t t = 0; t < types.size(); ++t)
      {
        const int nodes = types[t] == 2 ? 3 : types[t] == 1 ? 2 : 0;
        if (nodes == 0)
        {
          std::string name;
          int d, order2, numNodes, primary;
          std::vector<double> local;
          gmsh::model::mesh::getElementProperties(types[t], name, d, order2, numNodes, local, primary);
          model.Skipped[name] += elementTags[t].size();
          continue;
        }
        for (std::size_t e = 0; e < elementTags[t].size(); ++e)
        {
          Element el{ elementTags[t][e], { 0, 0, 0 }, physical };
          for (int k = 0; k < nodes; ++k)
          {
            el.Points[k] = index.at(elementNodes[t][nodes * e + k]);
          }
          (nodes == 3 ? model.Triangles : model.Lines).push_back(el);
        }
      }
    }
    auto byTag = [](const Element& a, const Element& b) { return a.Tag < b.Tag; };
    std::sort(model.Triangles.begin(), model.Triangles.end(), byTag);
    std::sort(model.Lines.begin(), model.Lines.end(), byTag);

    std::vector<int> views;
    gmsh::view::getTags(views);
    for (const int v : views)
    {
      Model::View view;
      gmsh::option::getString("View[" + std::to_string(gmsh::view::getIndex(v)) + "].Name", view.Name);
      std::string type;
      double time = 0;
      gmsh::view::getHomogeneousModelData(v, 0, type, view.Tags, view.Values, time, view.Components);
      if ((type != "NodeData" && type != "ElementData") || view.Components < 1)
      {
        model.SkippedViews.push_back(view.Name + " (" + type + ")");
        continue;
      }
      view.AtNodes = type == "NodeData";
      model.Views.push_back(std::move(view));
    }
  }
  catch (const std::string& e)
  {
    error = e;
  }
  catch (const std::out_of_range&)
  {
    error = "an element refers to a node that is not in the file";
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  gmsh::clear();
  return error;
}

// The values of a view as an array over `count` tuples, found by tag
// through `index`; NaN where the view has none.
vtkNew<vtkDoubleArray> viewArray(const Model::View& view, vtkIdType count,
  const std::unordered_map<std::size_t, vtkIdType>& index)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(view.Name.c_str());
  a->SetNumberOfComponents(view.Components);
  a->SetNumberOfTuples(count);
  a->Fill(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < view.Tags.size(); ++i)
  {
    const auto found = index.find(view.Tags[i]);
    if (found != index.end())
    {
      for (int c = 0; c < view.Components; ++c)
      {
        a->SetComponent(found->second, c, view.Values[i * view.Components + c]);
      }
    }
  }
  return a;
}
} // namespace

int vtkGmshReader::CanReadFile(const char* fileName)
{
  std::ifstream in(fileName ? fileName : "", std::ios::binary);
  std::string head(64, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t start = head.find_first_not_of(" \t\r\n");
  return start != std::string::npos && head.compare(start, 11, "$MeshFormat") == 0 ? 1 : 0;
}

int vtkGmshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(this, outputVector, [&] { return this->Run(outputVector); });
}

int vtkGmshReader::Run(vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name was set.");
    return 1;
  }
  // The SDK reports a missing file as a warning only; this says so first.
  if (!std::ifstream(this->FileName, std::ios::binary))
  {
    vtkErrorMacro("Cannot read " << this->FileName << ": it cannot be opened.");
    return 1;
  }
  if (!this->CanReadFile(this->FileName))
  {
    vtkErrorMacro(<< this->FileName << ": line 1 is not $MeshFormat; this is not a Gmsh .msh file.");
    return 1;
  }
  Model model;
  const std::string error = readModel(this->FileName, model);
  if (!error.empty())
  {
    vtkErrorMacro(<< this->FileName << ": " << error << ".");
    return 1;
  }
  for (const auto& [name, count] : model.Skipped)
  {
    vtkWarningMacro(<< this->FileName << ": " << count << " element(s) of type " << name
                    << " skipped: the reader keeps 3-node triangles and 2-node lines.");
  }
  for (const std::string& view : model.SkippedViews)
  {
    vtkWarningMacro(<< this->FileName << ": the view " << view
                    << " skipped: the reader keeps $NodeData and $ElementData.");
  }

  const vtkIdType np = static_cast<vtkIdType>(model.NodeTags.size());
  const vtkIdType nt = static_cast<vtkIdType>(model.Triangles.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  std::copy(model.Points.begin(), model.Points.end(),
    static_cast<vtkDoubleArray*>(points->GetData())->GetPointer(0));

  medit::Mesh mesh;
  mesh.Points = model.Points;
  vtkNew<vtkIntArray> references;
  references->SetName("Reference");
  references->SetNumberOfValues(nt);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(nt, 3 * nt);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    const Element& e = model.Triangles[t];
    const vtkIdType ids[3] = { e.Points[0], e.Points[1], e.Points[2] };
    cells->InsertNextCell(3, ids);
    references->SetValue(t, e.Physical);
    mesh.Triangles.push_back(e.Points);
  }
  for (const Element& e : model.Lines)
  {
    mesh.Edges.push_back({ e.Points[0], e.Points[1] });
    mesh.EdgeRefs.push_back(e.Physical);
  }
  std::size_t unkept = 0;
  const std::vector<std::int32_t> markers = medit::boundaryMarkers(mesh, unkept);
  if (unkept > 0)
  {
    vtkWarningMacro(<< this->FileName << ": " << unkept
                    << " line(s) not kept in BoundaryMarker (inside the domain, outside every "
                       "triangle, repeated, or a second one at a vertex).");
  }
  vtkNew<vtkIntArray> boundaryMarker;
  boundaryMarker->SetName("BoundaryMarker");
  boundaryMarker->SetNumberOfValues(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    boundaryMarker->SetValue(i, markers.empty() ? -1 : markers[i]);
  }

  output->SetPoints(points);
  output->SetCells(VTK_TRIANGLE, cells);
  output->GetCellData()->AddArray(references);
  output->GetPointData()->AddArray(boundaryMarker);

  std::unordered_map<std::size_t, vtkIdType> nodeIndex, triangleIndex;
  for (vtkIdType i = 0; i < np; ++i)
  {
    nodeIndex[model.NodeTags[i]] = i;
  }
  for (vtkIdType t = 0; t < nt; ++t)
  {
    triangleIndex[model.Triangles[t].Tag] = t;
  }
  bool activeSet = false;
  for (const Model::View& view : model.Views)
  {
    if (view.AtNodes)
    {
      vtkNew<vtkDoubleArray> a = viewArray(view, np, nodeIndex);
      output->GetPointData()->AddArray(a);
      if (!activeSet && view.Components == 1)
      {
        output->GetPointData()->SetActiveScalars(view.Name.c_str());
        activeSet = true;
      }
    }
    else
    {
      output->GetCellData()->AddArray(viewArray(view, nt, triangleIndex));
    }
  }
  return 1;
}

void vtkGmshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
