#include "vtkPatchRemesher.h"

#include "Private/OutOfMemory.h"

#include "Private/MeshPieces.h"
#include "Private/RankGroup.h"
#include "Parallel/ThreadPool.h"

#include "Private/ProgressAndAbort.h"
#include "Adaptation/PatchRemesher.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkPatchRemesher);

vtkPatchRemesher::vtkPatchRemesher()
{
  this->SetPatchArrayName("RemeshPatch");
  this->SetSizeArrayName("MeshSize");
}

vtkPatchRemesher::~vtkPatchRemesher()
{
  this->SetPatchArrayName(nullptr);
  this->SetSizeArrayName(nullptr);
}

int vtkPatchRemesher::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkPatchRemesher::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(
    this, outputVector, [&] { return this->Run(request, inputVector, outputVector); });
}

int vtkPatchRemesher::Run(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* const pieceOutput = vtkUnstructuredGrid::GetData(outputVector, 0);
  pieceOutput->Initialize();
  vtkUnstructuredGrid* output = pieceOutput;
  // Under MPI (one piece per rank) every rank gathers the whole mesh, remeshes
  // it the same way and keeps its piece (MeshPieces.h).
  const arm_vtk::PieceRequest request =
    arm_vtk::pieceRequest(outputVector->GetInformationObject(0));
  const arm_vtk::RankGroup ranks(request.Pieces);
  vtkNew<vtkUnstructuredGrid> wholeInput, wholeOutput;
  if (ranks.Distributed())
  {
    if (!arm_vtk::gatherCellsOnAll(ranks, input, wholeInput))
    {
      vtkErrorMacro("Gathering the mesh from the MPI ranks failed.");
      return 1;
    }
    input = wholeInput;
    output = wholeOutput;
  }
  if (!input || input->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no cells to remesh.");
    return 1;
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  const vtkIdType nCells = input->GetNumberOfCells();
  if (nPoints >= std::numeric_limits<std::int32_t>::max() ||
    nCells >= std::numeric_limits<std::int32_t>::max())
  {
    vtkErrorMacro("The input is too large: fewer than 2^31 points and cells are supported.");
    return 1;
  }
  vtkDataArray* sizes =
    input->GetPointData()->GetArray(this->SizeArrayName ? this->SizeArrayName : "");
  if (!sizes)
  {
    vtkErrorMacro("The input has no point array named \""
      << (this->SizeArrayName ? this->SizeArrayName : "") << "\" of new target sizes.");
    return 1;
  }
  vtkDataArray* patch = nullptr;
  if (!this->RemeshAll)
  {
    patch = input->GetCellData()->GetArray(this->PatchArrayName ? this->PatchArrayName : "");
    if (!patch)
    {
      vtkErrorMacro("The input has no cell array named \""
        << (this->PatchArrayName ? this->PatchArrayName : "")
        << "\" to say which cells to remesh (or turn RemeshAll on).");
      return 1;
    }
  }

  arm::PatchInput in;
  in.Points.resize(nPoints);
  in.Sizes.resize(nPoints);
  double bounds[6];
  input->GetBounds(bounds);
  const double extent = std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  double z0 = 0.0;
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro("Point " << i << " has a non-finite coordinate.");
      return 1;
    }
    if (i == 0)
    {
      z0 = p[2];
    }
    else if (std::fabs(p[2] - z0) > 1e-9 * extent)
    {
      vtkErrorMacro("Point " << i << " (" << p[0] << ", " << p[1] << ", " << p[2]
                             << ") is off the plane z = " << z0 << ".");
      return 1;
    }
    in.Points[i] = { p[0], p[1] };
    in.Sizes[i] = sizes->GetComponent(i, 0);
  }
  vtkNew<vtkIdList> ids;
  in.Triangles.resize(nCells);
  in.Selected.resize(nCells);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    if (input->GetCellType(c) != VTK_TRIANGLE)
    {
      vtkErrorMacro("Cell " << c << " is not a triangle: only triangle meshes can be remeshed.");
      return 1;
    }
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      in.Triangles[c][k] = static_cast<std::int32_t>(ids->GetId(k));
    }
    in.Selected[c] = this->RemeshAll || patch->GetComponent(c, 0) != 0.0;
  }
  arm::MesherOptions options;
  options.Gradation = this->Gradation;
  options.OptimizePasses = this->OptimizationPasses;
  options.Front.Progress = arm_vtk::progressReporter(this);
  in.Threads = this->NumberOfThreads;
  if (ranks.Distributed())
  {
    // One thread or several mesh the patches together or apart: the same
    // choice on every rank, rank 0's.
    in.Threads = arm_vtk::fromRankZero(ranks, in.Threads == 0 ? arm::resolveThreadCount(0) : in.Threads);
  }
  const arm::PatchResult r = arm::remeshPatch(in, options);
  if (!r.Ok)
  {
    vtkErrorMacro("Remeshing the patch failed: " << r.Error);
    return 1;
  }
  if (!r.Warnings.empty())
  {
    vtkWarningMacro("" << r.Warnings.text());
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(r.Points.size()));
  vtkNew<vtkDoubleArray> outSizes;
  outSizes->SetName("MeshSize");
  outSizes->SetNumberOfTuples(points->GetNumberOfPoints());
  vtkNew<vtkIdTypeArray> origin;
  origin->SetName("InputPointId");
  origin->SetNumberOfTuples(points->GetNumberOfPoints());
  for (std::size_t i = 0; i < r.Points.size(); ++i)
  {
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, r.Points[i].x, r.Points[i].y, z0);
    outSizes->SetValue(id, r.Sizes[i]);
    origin->SetValue(id, r.InputIndex[i]);
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(outSizes);
  output->GetPointData()->AddArray(origin);
  output->Allocate(static_cast<vtkIdType>(r.Triangles.size()));
  // Cell data: a kept cell keeps its own; a new cell takes that of the old
  // cell its centroid lies in (a material id stays where it was).
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, static_cast<vtkIdType>(r.Triangles.size()));
  for (std::size_t t = 0; t < r.Triangles.size(); ++t)
  {
    outCD->CopyData(inCD, r.SourceTriangle[t], static_cast<vtkIdType>(t));
  }
  vtkNew<vtkCharArray> remeshed;
  remeshed->SetName("Remeshed");
  remeshed->SetNumberOfTuples(static_cast<vtkIdType>(r.Triangles.size()));
  for (std::size_t t = 0; t < r.Triangles.size(); ++t)
  {
    const vtkIdType tri[3] = { r.Triangles[t][0], r.Triangles[t][1], r.Triangles[t][2] };
    output->InsertNextCell(VTK_TRIANGLE, 3, tri);
    remeshed->SetValue(static_cast<vtkIdType>(t), t >= r.KeptTriangles ? 1 : 0);
  }
  outCD->AddArray(remeshed);
  if (ranks.Distributed())
  {
    arm_vtk::keepPiece(wholeOutput, request.Piece, request.Pieces, request.GhostLevels, pieceOutput);
  }
  return 1;
}

void vtkPatchRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PatchArrayName: " << (this->PatchArrayName ? this->PatchArrayName : "(none)")
     << "\n";
  os << indent << "RemeshAll: " << this->RemeshAll << "\n";
  os << indent << "SizeArrayName: " << (this->SizeArrayName ? this->SizeArrayName : "(none)")
     << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "OptimizationPasses: " << this->OptimizationPasses << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
