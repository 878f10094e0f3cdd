#include "vtkAdaptiveRemesher.h"

#include "Private/OutOfMemory.h"
#include "Private/TriangleOutput.h"

#include "Private/MeshPieces.h"
#include "Private/RankGroup.h"

#include "Private/ProgressAndAbort.h"
#include "Adaptation/AdaptiveRemesh.h"
#include "Private/PlanarTriangles.h"
#include "Parallel/ThreadPool.h"
#include "Location/SimplexLocator.h"

#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkMeshSizeFromSolution.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>

vtkStandardNewMacro(vtkAdaptiveRemesher);

vtkAdaptiveRemesher::vtkAdaptiveRemesher()
  : Sizes(vtkSmartPointer<vtkMeshSizeFromSolution>::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

// The size properties live in this->Sizes; a change is this filter's too.
#define ARM_SIZE_PROPERTY(name, type)                                                             \
  void vtkAdaptiveRemesher::Set##name(type value)                                                 \
  {                                                                                               \
    if (this->Sizes->Get##name() != value)                                                        \
    {                                                                                             \
      this->Sizes->Set##name(value);                                                              \
      this->Modified();                                                                           \
    }                                                                                             \
  }                                                                                               \
  type vtkAdaptiveRemesher::Get##name() { return this->Sizes->Get##name(); }
ARM_SIZE_PROPERTY(TargetError, double)
ARM_SIZE_PROPERTY(RelativeError, bool)
ARM_SIZE_PROPERTY(TargetNumberOfPoints, vtkIdType)
ARM_SIZE_PROPERTY(TargetNumberOfCells, vtkIdType)
ARM_SIZE_PROPERTY(MinimumSize, double)
ARM_SIZE_PROPERTY(MaximumSize, double)
ARM_SIZE_PROPERTY(MaximumRefinement, double)
ARM_SIZE_PROPERTY(MaximumCoarsening, double)
ARM_SIZE_PROPERTY(Gradation, double)
#undef ARM_SIZE_PROPERTY

int vtkAdaptiveRemesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkAdaptiveRemesher::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(
    this, outputVector, [&] { return this->Run(request, inputVector, outputVector); });
}

namespace
{
// The Curves input's lines as polylines (none without the input).
std::vector<std::vector<arm::Vec2>> ReadCurves(vtkPolyData* curves)
{
  std::vector<std::vector<arm::Vec2>> out;
  if (!curves)
  {
    return out;
  }
  vtkCellArray* lines = curves->GetLines();
  vtkNew<vtkIdList> ids;
  for (lines->InitTraversal(); lines->GetNextCell(ids);)
  {
    std::vector<arm::Vec2> line;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      curves->GetPoint(ids->GetId(k), p);
      line.push_back({ p[0], p[1] });
    }
    out.push_back(std::move(line));
  }
  return out;
}

// The input's BoundaryMarker point array, one per point (empty without it).
std::vector<std::int32_t> ReadMarkers(vtkPointSet* input)
{
  std::vector<std::int32_t> markers;
  if (vtkDataArray* m = input->GetPointData()->GetArray("BoundaryMarker"))
  {
    markers.resize(static_cast<std::size_t>(input->GetNumberOfPoints()));
    for (std::size_t i = 0; i < markers.size(); ++i)
    {
      markers[i] = static_cast<std::int32_t>(m->GetComponent(static_cast<vtkIdType>(i), 0));
    }
  }
  return markers;
}
} // namespace

int vtkAdaptiveRemesher::Run(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* const pieceOutput = vtkUnstructuredGrid::GetData(outputVector, 0);
  pieceOutput->Initialize();
  vtkUnstructuredGrid* output = pieceOutput;
  vtkPolyData* curves = vtkPolyData::GetData(inputVector[1], 0);
  // Under MPI (one piece per rank) every rank gathers the whole old mesh
  // (and curves), makes the same new mesh and keeps its piece (MeshPieces.h).
  const arm_vtk::PieceRequest request =
    arm_vtk::pieceRequest(outputVector->GetInformationObject(0));
  const arm_vtk::RankGroup ranks(request.Pieces);
  vtkNew<vtkUnstructuredGrid> wholeInput, wholeOutput;
  vtkNew<vtkPolyData> wholeCurves;
  if (ranks.Distributed())
  {
    if (!arm_vtk::gatherCellsOnAll(ranks, input, wholeInput) ||
      (this->GetNumberOfInputConnections(1) > 0 && !arm_vtk::gatherOnAll(ranks, curves, wholeCurves)))
    {
      vtkErrorMacro("Gathering the old mesh from the MPI ranks failed.");
      return 1;
    }
    input = wholeInput;
    curves = this->GetNumberOfInputConnections(1) > 0 ? wholeCurves.GetPointer() : nullptr;
    output = wholeOutput;
  }
  arm_vtk::PlanarTriangles old;
  const std::string bad = arm_vtk::readPlanarTriangles(input, old);
  if (!bad.empty())
  {
    vtkErrorMacro("" << bad);
    return 1;
  }
  std::string error;
  const auto fields =
    vtkMeshSizeFromSolution::ReadSolution(this->GetInputArrayInformation(0), input, error);
  if (fields.empty())
  {
    vtkErrorMacro("" << error);
    return 1;
  }
  const std::vector<std::int32_t> markers = ReadMarkers(input);
  arm::AdaptiveRemeshOptions options;
  options.Curves = ReadCurves(curves);
  if (curves && options.Curves.empty())
  {
    vtkErrorMacro("The Curves input has no lines: give the boundary curves as polylines.");
    return 1;
  }
  this->Sizes->FillSizeOptions(options.Size);
  options.Patches = this->Mode == PATCHES;
  options.PatchFactor = this->PatchFactor;
  options.FeatureAngle = this->FeatureAngle;
  options.OptimizePasses = this->OptimizationPasses;
  options.Threads = this->NumberOfThreads;
  options.MinTriangles = this->NumberOfThreads == 0 ? 20000.0 : 0.0;
  if (ranks.Distributed())
  {
    // The same parts, hence the same mesh, on every rank.
    options.Threads = arm_vtk::fromRankZero(
      ranks, options.Threads == 0 ? arm::resolveThreadCount(0) : options.Threads);
  }
  // Sizes and meshes take up to 90% of the progress; the transfer the rest.
  const auto report = arm_vtk::progressReporter(this);
  options.Progress = [&report](double f) { return report(0.9 * f); };
  const arm::AdaptiveRemeshResult r =
    arm::adaptiveRemesh(old.Points, old.Triangles, markers, fields, options);
  if (!r.Ok)
  {
    vtkErrorMacro("Adaptive remeshing failed: " << r.Error);
    return 1;
  }
  if (!r.Warnings.empty())
  {
    vtkWarningMacro("" << r.Warnings.text());
  }
  this->SizeFieldSeconds = r.SizeSeconds;
  this->BoundarySeconds = r.BoundarySeconds;
  this->MeshSeconds = r.MeshSeconds;
  this->MeshesMade = r.MeshesMade;
  const auto transferStart = std::chrono::steady_clock::now();

  if (!this->TransferData(r, old, input, output))
  {
    output->Initialize();
    vtkErrorMacro("Adaptive remeshing was aborted.");
    return 1;
  }
  vtkMeshSizeFromSolution::AddEstimate(output->GetFieldData(), r.SizeField);
  if (ranks.Distributed())
  {
    arm_vtk::keepPiece(wholeOutput, request.Piece, request.Pieces, request.GhostLevels, pieceOutput);
  }
  this->TransferSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - transferStart).count();
  return 1;
}

bool vtkAdaptiveRemesher::TransferData(const arm::AdaptiveRemeshResult& r,
  const arm_vtk::PlanarTriangles& old, vtkPointSet* input, vtkUnstructuredGrid* output)
{
  vtkPointData* inPD = input->GetPointData();
  const auto n = static_cast<vtkIdType>(r.Points.size());
  // Point data: on an old point, copied; on an old boundary edge, along it;
  // inside, in the old triangle found (a walk from the last one found, since
  // the mesher makes its points in front order, else the segment tree); the
  // nearest old point's values where a point falls outside the old cells.
  arm::TriangleLocator locator;
  {
    std::vector<double> xy(2 * old.Points.size());
    for (std::size_t i = 0; i < old.Points.size(); ++i)
    {
      xy[2 * i] = old.Points[i].x;
      xy[2 * i + 1] = old.Points[i].y;
    }
    std::vector<std::int32_t> corners(3 * old.Triangles.size());
    for (std::size_t t = 0; t < old.Triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        corners[3 * t + k] = old.Triangles[t][k];
      }
    }
    locator.build(std::move(xy), std::move(corners), 0.0);
    locator.buildNeighbors();
  }
  vtkNew<vtkStaticPointLocator> nearest;
  bool nearestBuilt = false;
  const auto nearestPoint = [&](const double x[3]) {
    if (!nearestBuilt)
    {
      nearest->SetDataSet(input);
      nearest->BuildLocator();
      nearestBuilt = true;
    }
    return nearest->FindClosestPoint(x);
  };
  vtkPointData* outPD = output->GetPointData();
  outPD->InterpolateAllocate(inPD, n);
  vtkNew<vtkIdList> ids;
  ids->SetNumberOfIds(3);
  double weights[3];
  std::int32_t hint = -1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (i % 4096 == 0)
    {
      this->UpdateProgress(0.9 + 0.1 * static_cast<double>(i) / static_cast<double>(n));
      if (arm_vtk::abortRequested(this))
      {
        return false;
      }
    }
    if (r.From[i] >= 0 && r.From[i] == r.To[i])
    {
      outPD->CopyData(inPD, r.From[i], i);
      continue;
    }
    if (r.From[i] >= 0)
    {
      outPD->InterpolateEdge(inPD, i, r.From[i], r.To[i], r.T[i]);
      continue;
    }
    const double xy[2] = { r.Points[i].x, r.Points[i].y };
    const std::int32_t c = locator.locate(xy, 0.0, hint, weights);
    if (c >= 0)
    {
      hint = c;
      for (int k = 0; k < 3; ++k)
      {
        ids->SetId(k, locator.corners(c)[k]);
      }
      outPD->InterpolatePoint(inPD, i, ids, weights);
      continue;
    }
    const double x[3] = { xy[0], xy[1], old.Z };
    outPD->CopyData(inPD, nearestPoint(x), i);
  }

  // Cell data: a kept cell its own; a new cell that of the old cell under
  // its centroid (or of the nearest old point's first cell).
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  const auto cells = static_cast<vtkIdType>(r.Triangles.size());
  outCD->CopyAllocate(inCD, cells);
  // Only when there is cell data to carry: the old cells under new centroids.
  const bool carryCells = inCD->GetNumberOfArrays() > 0;
  std::vector<vtkIdType> cellOfPoint(carryCells ? old.Points.size() : 0, 0);
  for (std::size_t t = 0; carryCells && t < old.Triangles.size(); ++t)
  {
    for (std::int32_t v : old.Triangles[t])
    {
      cellOfPoint[v] = static_cast<vtkIdType>(t);
    }
  }
  vtkNew<vtkCharArray> remeshed;
  remeshed->SetName("Remeshed");
  remeshed->SetNumberOfTuples(cells);
  hint = -1;
  for (vtkIdType t = 0; t < cells; ++t)
  {
    const auto& tri = r.Triangles[t];
    const arm::Vec2 a = r.Points[tri[0]], b = r.Points[tri[1]], c = r.Points[tri[2]];
    remeshed->SetValue(t, r.KeptFrom[t] >= 0 ? 0 : 1);
    if (!carryCells)
    {
      continue;
    }
    vtkIdType from = r.KeptFrom[t];
    if (from < 0)
    {
      const double xy[2] = { (a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0 };
      const std::int32_t found = locator.locate(xy, 0.0, hint, weights);
      if (found >= 0)
      {
        hint = found;
        from = found;
      }
      else
      {
        const double x[3] = { xy[0], xy[1], old.Z };
        from = cellOfPoint[nearestPoint(x)];
      }
    }
    outCD->CopyData(inCD, from, t);
  }
  outCD->RemoveArray("Remeshed");
  outCD->AddArray(remeshed);
  // The geometry last: the arrays above do not need it, and the writer
  // appends MeshSize, BoundaryMarker, Quality and MinAngle after them.
  arm_vtk::writeTriangles(
    { r.Points, r.Triangles, old.Z, &r.Sizes, &r.Markers }, this->NumberOfThreads, output);
  return true;
}

void vtkAdaptiveRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == PATCHES ? "Patches" : "WholeDomain") << "\n";
  os << indent << "PatchFactor: " << this->PatchFactor << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "OptimizationPasses: " << this->OptimizationPasses << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Sizes:\n";
  this->Sizes->PrintSelf(os, indent.GetNextIndent());
}
