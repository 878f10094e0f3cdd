#include "vtkPatchRemesher.h"

#include "Private/OutOfMemory.h"
#include "Private/PlanarTriangles.h"
#include "Private/TriangleOutput.h"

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

  arm_vtk::PlanarTriangles mesh;
  const std::string bad = arm_vtk::readPlanarTriangles(input, mesh);
  if (!bad.empty())
  {
    vtkErrorMacro("" << bad);
    return 1;
  }
  const double z0 = mesh.Z;
  arm::PatchInput in;
  in.Points = std::move(mesh.Points);
  in.Triangles = std::move(mesh.Triangles);
  in.Sizes.resize(in.Points.size());
  for (std::size_t i = 0; i < in.Sizes.size(); ++i)
  {
    in.Sizes[i] = sizes->GetComponent(static_cast<vtkIdType>(i), 0);
  }
  in.Selected.resize(in.Triangles.size());
  for (std::size_t c = 0; c < in.Selected.size(); ++c)
  {
    in.Selected[c] = this->RemeshAll || patch->GetComponent(static_cast<vtkIdType>(c), 0) != 0.0;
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

  const auto newPoints = static_cast<vtkIdType>(r.Points.size());
  const auto newCells = static_cast<vtkIdType>(r.Triangles.size());
  vtkNew<vtkIdTypeArray> origin;
  origin->SetName("InputPointId");
  origin->SetNumberOfTuples(newPoints);
  for (vtkIdType i = 0; i < newPoints; ++i)
  {
    origin->SetValue(i, r.InputIndex[i]);
  }
  output->GetPointData()->AddArray(origin);
  // Cell data: a kept cell keeps its own; a new cell takes that of the old
  // cell its centroid lies in (a material id stays where it was).
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, newCells);
  vtkNew<vtkCharArray> remeshed;
  remeshed->SetName("Remeshed");
  remeshed->SetNumberOfTuples(newCells);
  for (vtkIdType t = 0; t < newCells; ++t)
  {
    outCD->CopyData(inCD, r.SourceTriangle[t], t);
    remeshed->SetValue(t, static_cast<std::size_t>(t) >= r.KeptTriangles ? 1 : 0);
  }
  outCD->AddArray(remeshed);
  // The geometry, MeshSize and the new cells' own Quality and MinAngle (not
  // the old cells' copied with the cell data).
  arm_vtk::writeTriangles({ r.Points, r.Triangles, z0, &r.Sizes }, this->NumberOfThreads, output);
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
