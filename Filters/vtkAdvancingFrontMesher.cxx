#include "vtkAdvancingFrontMesher.h"

#include "Private/OutOfMemory.h"
#include "Private/TriangleOutput.h"

#include "Meshing/Boundary/BoundaryGraph.h"
#include "Meshing/Mesher2D.h"
#include "Common/MemoryBudget.h"
#include "Parallel/Decomposition.h"
#include "Parallel/ParallelMesher.h"
#include "Parallel/ThreadPool.h"
#include "Common/LargeArray.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "Private/ProgressAndAbort.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"
#include "Private/MeshPieces.h"
#include "Private/RankGroup.h"
#include "Private/RankPieces.h"
#include "vtkDataSetAttributes.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkAdvancingFrontMesher);

vtkAdvancingFrontMesher::vtkAdvancingFrontMesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MeshSize");
  this->SetControlSizeArrayName("MeshSize");
}

vtkAdvancingFrontMesher::~vtkAdvancingFrontMesher()
{
  this->SetControlSizeArrayName(nullptr);
}

void vtkAdvancingFrontMesher::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

int vtkAdvancingFrontMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

namespace
{
// A cell that repeats a point in a row (a zero-length edge with one point id):
// the first one found, and how many there are.
struct RepeatedPoints
{
  vtkIdType Count = 0;
  vtkIdType Cell = -1;
  vtkIdType Point = -1;
};

void appendCellEdges(vtkCellArray* cells, bool closed, vtkIdType firstCell,
  std::vector<std::array<std::int32_t, 2>>& edges, RepeatedPoints& repeated)
{
  if (!cells)
  {
    return;
  }
  vtkIdType npts;
  const vtkIdType* ids;
  vtkIdType cell = firstCell;
  for (cells->InitTraversal(); cells->GetNextCell(npts, ids); ++cell)
  {
    for (vtkIdType i = 0; i + 1 < npts + (closed && npts > 2 ? 1 : 0); ++i)
    {
      const vtkIdType a = ids[i];
      const vtkIdType b = ids[(i + 1) % npts];
      if (a == b)
      {
        if (repeated.Count++ == 0)
        {
          repeated.Cell = cell;
          repeated.Point = a;
        }
        continue;
      }
      edges.push_back({ static_cast<std::int32_t>(a), static_cast<std::int32_t>(b) });
    }
  }
}

} // namespace

bool vtkAdvancingFrontMesher::FindSizeArray(vtkPolyData* input, vtkDataArray*& sizes)
{
  sizes = nullptr;
  vtkInformation* info = this->GetInputArrayInformation(0);
  if (info && !info->Has(vtkDataObject::FIELD_NAME()) &&
    info->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()))
  {
    // Chosen by attribute type (active scalars, say): used when present. Read
    // from `input` itself, which under MPI is the boundary gathered from all
    // ranks, so every rank chooses the same array.
    const int type = info->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE());
    sizes = input->GetPointData()->GetAttribute(type);
    vtkDataArray* onCells = sizes ? nullptr : input->GetCellData()->GetAttribute(type);
    if (onCells)
    {
      vtkErrorMacro("The size array \"" << (onCells->GetName() ? onCells->GetName() : "")
                                        << "\" is not a point array: sizes belong to points.");
      return false;
    }
  }
  else
  {
    const std::string name =
      info && info->Get(vtkDataObject::FIELD_NAME()) ? info->Get(vtkDataObject::FIELD_NAME()) : "";
    const int association = info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
      ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
      : vtkDataObject::FIELD_ASSOCIATION_POINTS;
    if (name == "None" || name.rfind("None (", 0) == 0)
    {
      return true; // "None", or ParaView's "None (use Target Size)": Target Size everywhere.
    }
    if (!name.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS &&
      association != vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS)
    {
      const char* kind = association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? "a cell array"
        : association == vtkDataObject::FIELD_ASSOCIATION_NONE               ? "a field array"
                                                                             : "no point array";
      vtkErrorMacro("The size array \"" << name << "\" is asked for as " << kind
                                        << "; sizes belong to the boundary's points.");
      return false;
    }
    // The default, MeshSize, and an empty (reset) name are optional: without
    // that array Target Size applies. Any other name must exist.
    const bool optional = name.empty() || name == "MeshSize";
    sizes = input->GetPointData()->GetArray(optional ? "MeshSize" : name.c_str());
    if (!sizes && !optional)
    {
      vtkErrorMacro("The input has no point array named \""
        << name << "\" for the sizes; choose one of its point arrays, or None to use TargetSize.");
      return false;
    }
  }
  if (sizes && sizes->GetNumberOfTuples() < input->GetNumberOfPoints())
  {
    vtkErrorMacro("The size array \"" << (sizes->GetName() ? sizes->GetName() : "") << "\" has "
                                      << sizes->GetNumberOfTuples() << " values for "
                                      << input->GetNumberOfPoints() << " points.");
    return false;
  }
  if (sizes && sizes->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The size array \"" << (sizes->GetName() ? sizes->GetName() : "") << "\" has "
                                      << sizes->GetNumberOfComponents()
                                      << " components; a size array has one.");
    return false;
  }
  return true;
}


int vtkAdvancingFrontMesher::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(
    this, outputVector, [&] { return this->Run(request, inputVector, outputVector); });
}

bool vtkAdvancingFrontMesher::ReadBoundary(
  vtkPolyData* input, arm::BoundaryInput& boundary, double& z0)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input has no points: connect closed boundary polylines to input 0.");
    return false;
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  if (nPoints >= std::numeric_limits<std::int32_t>::max() / 4)
  {
    vtkErrorMacro("The input has " << nPoints << " points, more than this mesher indexes.");
    return false;
  }

  std::vector<std::array<std::int32_t, 2>> edges;
  RepeatedPoints repeated;
  const vtkIdType vertexCells = input->GetVerts() ? input->GetVerts()->GetNumberOfCells() : 0;
  const vtkIdType lineCells = input->GetLines() ? input->GetLines()->GetNumberOfCells() : 0;
  appendCellEdges(input->GetLines(), false, vertexCells, edges, repeated);
  appendCellEdges(input->GetPolys(), true, vertexCells + lineCells, edges, repeated);
  // A point id repeated in a row is the same point, not two: its zero-length
  // edge is left out, and the user is told (distinct points at one place are
  // an error, since which loop passes which way there is not known).
  if (repeated.Count > 0)
  {
    vtkWarningMacro("Cell " << repeated.Cell << " repeats point " << repeated.Point
                            << " in a row (" << repeated.Count
                            << " zero-length edges in all); those edges are left out.");
  }
  const arm::BoundaryChains chains = arm::assembleChains(nPoints, edges);

  boundary.Points.resize(nPoints);
  boundary.Loops = chains.Loops;
  boundary.Constraints = chains.Chains;
  bool haveZ = false;
  double bounds[6];
  input->GetBounds(bounds);
  const double extent = std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  std::vector<char> used(nPoints, 0);
  for (const auto& e : edges)
  {
    used[e[0]] = used[e[1]] = 1;
  }
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    boundary.Points[i] = { p[0], p[1] };
    if (!used[i])
    {
      continue;
    }
    if (!std::isfinite(p[2]))
    {
      vtkErrorMacro("Point " << i << " has a non-finite z coordinate.");
      return false;
    }
    if (!haveZ)
    {
      z0 = p[2];
      haveZ = true;
    }
    else if (std::fabs(p[2] - z0) > 1e-9 * extent)
    {
      vtkErrorMacro("Point " << i << " (" << p[0] << ", " << p[1] << ", " << p[2]
                             << ") is off the plane z = " << z0
                             << ": the boundary must lie in a plane of constant z.");
      return false;
    }
  }
  if (chains.Loops.empty())
  {
    vtkErrorMacro("The input has no closed loop: every outer boundary must be a closed polyline "
                  "(last point equal to the first, or a polygon).");
    return false;
  }
  return true;
}

bool vtkAdvancingFrontMesher::ReadSizes(
  vtkPolyData* input, vtkPointSet* controls, arm::BoundaryInput& boundary)
{
  vtkDataArray* sizes = nullptr;
  if (!this->FindSizeArray(input, sizes))
  {
    return false;
  }
  if (sizes)
  {
    const vtkIdType nPoints = input->GetNumberOfPoints();
    boundary.Sizes.resize(nPoints);
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      boundary.Sizes[i] = sizes->GetComponent(i, 0);
    }
  }
  if (controls && controls->GetNumberOfPoints() > 0)
  {
    const char* name = this->ControlSizeArrayName ? this->ControlSizeArrayName : "";
    vtkDataArray* controlSizes = controls->GetPointData()->GetArray(name);
    if (!controlSizes)
    {
      vtkErrorMacro("The size control points (input 1) have no point array named \""
        << name << "\"; name their size array with SetControlSizeArrayName.");
      return false;
    }
    for (vtkIdType i = 0; i < controls->GetNumberOfPoints(); ++i)
    {
      double p[3];
      controls->GetPoint(i, p);
      boundary.ControlPoints.push_back({ p[0], p[1] });
      boundary.ControlSizes.push_back(controlSizes->GetComponent(i, 0));
    }
  }
  return true;
}

int vtkAdvancingFrontMesher::Run(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPointSet* controls = vtkPointSet::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  output->Initialize();
  // Under MPI (one piece per rank) every rank meshes its part of the
  // boundary gathered from all ranks (see RankPieces.h, MeshPieces.h).
  const arm_vtk::PieceRequest request =
    arm_vtk::pieceRequest(outputVector->GetInformationObject(0));
  const int pieces = request.Pieces;
  const int piece = request.Piece;
  const int ghostLevels = request.GhostLevels;
  const arm_vtk::RankGroup ranks(pieces);
  vtkNew<vtkPolyData> wholeInput, wholeControls;
  int threads = this->NumberOfThreads;
  if (ranks.Distributed())
  {
    vtkNew<vtkPolyData> localControls;
    if (controls)
    {
      localControls->SetPoints(controls->GetPoints());
      localControls->GetPointData()->ShallowCopy(controls->GetPointData());
    }
    if (!arm_vtk::gatherOnAll(ranks, input, wholeInput) ||
      !arm_vtk::gatherOnAll(ranks, localControls, wholeControls))
    {
      vtkErrorMacro("Gathering the boundary from the MPI ranks failed.");
      return 1;
    }
    input = wholeInput;
    controls = wholeControls->GetNumberOfPoints() > 0 ? wholeControls.GetPointer() : nullptr;
    // The same parts, hence the same mesh, on every rank.
    threads = arm_vtk::fromRankZero(ranks, threads == 0 ? arm::resolveThreadCount(0) : threads);
  }
  arm::BoundaryInput boundary;
  double z0 = 0.0;
  if (!this->ReadBoundary(input, boundary, z0) || !this->ReadSizes(input, controls, boundary))
  {
    return 1;
  }

  arm::MesherOptions options;
  options.TargetSize = this->TargetSize > 0.0 ? this->TargetSize : arm::automaticTargetSize(boundary);
  options.Gradation = this->Gradation;
  options.KeepBoundaryVertices = this->KeepBoundaryVertices;
  options.Front.SineTolerance = this->SineTolerance;
  options.OptimizePasses = this->OptimizationPasses;
  options.Front.Progress = arm_vtk::progressReporter(this);

  // A large mesh takes minutes and gigabytes: said before it is made.
  const std::string large = arm::largeMeshWarning(
    arm::predictTriangleCount(boundary, options), arm::availableMemoryBytes());
  if (!large.empty())
  {
    vtkWarningMacro("" << large << "; meshing it now.");
  }

  arm::ParallelOptions parallel;
  parallel.Threads = threads;
  // With all cores (0) a mesh is cut into parts only above 20,000 predicted
  // triangles: below, one thread is quick, and the second pass of the input
  // checks, the decomposition, the threads' start and the seams' optimisation
  // would take back much of what the threads save; and small
  // meshes (the test shapes, users' first tries) stay the one-thread meshes.
  parallel.MinTriangles = this->NumberOfThreads == 0 ? 20000.0 : 0.0;
  if (ranks.Distributed())
  {
    // Each rank meshes its own parts where the domain can be divided among
    // the ranks (RankPieces.h); if any rank cannot, every rank meshes the
    // whole domain and keeps a piece (MeshPieces.h).
    arm::RankOptions ro;
    ro.Rank = piece;
    ro.Ranks = pieces;
    ro.Threads = threads;
    // Always divided: the other way every rank meshes the whole domain.
    ro.MinTriangles = 0.0;
    ro.SeamRings = parallel.SeamRings;
    const arm::RankMesh divided = arm::meshRankParts(boundary, options, ro);
    const int status = arm_vtk::minOverRanks(
      ranks, divided.Divided ? 2 : (divided.Mesh.Error.empty() ? 1 : 0));
    if (status == 0)
    {
      vtkErrorMacro("Meshing failed: " << (divided.Mesh.Error.empty()
                                              ? std::string("the mesher failed on another rank")
                                              : divided.Mesh.Error));
      return 1;
    }
    if (status == 2)
    {
      if (!divided.Mesh.Warnings.empty())
      {
        vtkWarningMacro("" << divided.Mesh.Warnings.text());
      }
      if (!arm_vtk::outputRankPiece(ranks, divided, z0, piece, ghostLevels, output))
      {
        output->Initialize();
        vtkErrorMacro("Exchanging the mesh's pieces between the MPI ranks failed.");
      }
      return 1;
    }
  }
  const arm::MeshResult mesh = arm::generateMeshInParallel(boundary, options, parallel);
  if (!mesh.Ok)
  {
    vtkErrorMacro("Meshing failed: " << mesh.Error);
    return 1;
  }
  if (!mesh.Warnings.empty())
  {
    vtkWarningMacro("" << mesh.Warnings.text());
  }

  // Under MPI, the whole mesh first and then this rank's piece of it.
  vtkNew<vtkUnstructuredGrid> whole;
  vtkUnstructuredGrid* target = ranks.Distributed() ? whole.GetPointer() : output;
  arm_vtk::writeTriangles(
    { mesh.Points, mesh.Triangles, z0, &mesh.Sizes, &mesh.Markers }, threads, target);
  if (ranks.Distributed())
  {
    arm_vtk::keepPiece(whole, piece, pieces, ghostLevels, output);
  }
  return 1;
}

void vtkAdvancingFrontMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetSize: " << this->TargetSize << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "KeepBoundaryVertices: " << this->KeepBoundaryVertices << "\n";
  os << indent << "SineTolerance: " << this->SineTolerance << "\n";
  os << indent << "OptimizationPasses: " << this->OptimizationPasses << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "ControlSizeArrayName: "
     << (this->ControlSizeArrayName ? this->ControlSizeArrayName : "(none)") << "\n";
}
