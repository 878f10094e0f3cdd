#include "vtkSegmentTreeProbeFilter.h"

#include "Private/OutOfMemory.h"

#include "Private/ProbeExchange.h"
#include "Private/RankGroup.h"
#include "vtkSegmentTreeCellLocator.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "Private/ProgressAndAbort.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"


#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSegmentTreeProbeFilter);

vtkSegmentTreeProbeFilter::vtkSegmentTreeProbeFilter()
  : Locator(vtkSegmentTreeCellLocator::New())
{
  this->SetNumberOfInputPorts(2);
  this->SetValidPointMaskArrayName("vtkValidPointMask");
}

vtkSegmentTreeProbeFilter::~vtkSegmentTreeProbeFilter()
{
  this->Locator->Delete();
  this->SetValidPointMaskArrayName(nullptr);
}

vtkSegmentTreeCellLocator* vtkSegmentTreeProbeFilter::GetLocator()
{
  return this->Locator;
}

void vtkSegmentTreeProbeFilter::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSegmentTreeProbeFilter::SetSourceData(vtkDataObject* source)
{
  this->SetInputData(1, source);
}

int vtkSegmentTreeProbeFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  if (port == 1)
  {
    // Optional for the pipeline, so that a missing source reaches RequestData
    // and gets a clear error instead of a silent pipeline failure.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSegmentTreeProbeFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (inInfo && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(),
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

using namespace arm_vtk::probe;

int vtkSegmentTreeProbeFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* sourceInfo = inputVector[1]->GetInformationObject(0);
  if (sourceInfo)
  {
    // Serially the whole source is needed wherever the input's points are.
    // Distributed, each rank takes its own piece of the source and sends the
    // points it cannot find to the ranks whose pieces may hold them.
    const bool distributed = arm_vtk::RankGroup(outInfo).Distributed();
    const auto pieceKey = vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER();
    const auto piecesKey = vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES();
    sourceInfo->Set(pieceKey, distributed ? outInfo->Get(pieceKey) : 0);
    sourceInfo->Set(piecesKey, distributed ? outInfo->Get(piecesKey) : 1);
    sourceInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    if (sourceInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      sourceInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        sourceInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  for (auto key : { vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(),
         vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(),
         vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS() })
  {
    if (outInfo->Has(key))
    {
      inInfo->Set(key, outInfo->Get(key));
    }
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()), 6);
  }
  return 1;
}

namespace
{
// The output's arrays for the sampled source arrays (`layout`, of
// `nPoints` tuples each, appended to `outPD`), with what the sampling needs
// of each in `sampled` and their names in `names`; returns the values per
// point over all of them.
int AddSampledArrays(const std::vector<ArrayLayout>& layout, vtkDataSet* source,
  vtkIdType nPoints, vtkPointData* outPD, std::vector<Sampled>& sampled,
  std::set<std::string>& names)
{
  int nValues = 0; // per point, over all sampled arrays
  for (const ArrayLayout& a : layout)
  {
    vtkFieldData* fromData = a.FromCells ? static_cast<vtkFieldData*>(source->GetCellData())
                                         : static_cast<vtkFieldData*>(source->GetPointData());
    vtkDataArray* from = vtkDataArray::SafeDownCast(fromData->GetAbstractArray(a.Name.c_str()));
    if (from && (from->GetDataType() != a.Type || from->GetNumberOfComponents() != a.Components))
    {
      from = nullptr;
    }
    vtkSmartPointer<vtkDataArray> to = vtkSmartPointer<vtkDataArray>::Take(
      from ? from->NewInstance() : vtkDataArray::CreateDataArray(a.Type));
    to->SetName(a.Name.c_str());
    to->SetNumberOfComponents(a.Components);
    to->SetNumberOfTuples(nPoints);
    outPD->AddArray(to);
    names.insert(a.Name);
    vtkDoubleArray* fromDouble = vtkDoubleArray::FastDownCast(from);
    vtkDoubleArray* toDouble = vtkDoubleArray::FastDownCast(to);
    sampled.push_back({ from, to, a.FromCells, a.Type == VTK_FLOAT || a.Type == VTK_DOUBLE,
      a.Components, nValues, fromDouble && toDouble ? fromDouble->GetPointer(0) : nullptr,
      toDouble ? toDouble->GetPointer(0) : nullptr });
    nValues += a.Components;
  }
  return nValues;
}
} // namespace

void vtkSegmentTreeProbeFilter::PassInputArrays(
  vtkDataSet* input, const std::set<std::string>& sampledNames, vtkDataSet* output)
{
  if (this->PassPointArrays)
  {
    vtkPointData* inPD = input->GetPointData();
    for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = inPD->GetAbstractArray(a);
      if (array && array->GetName() && sampledNames.count(array->GetName()) == 0)
      {
        output->GetPointData()->AddArray(array);
      }
    }
  }
  if (this->PassCellArrays)
  {
    output->GetCellData()->PassData(input->GetCellData());
  }
  if (this->PassFieldArrays)
  {
    output->GetFieldData()->PassData(input->GetFieldData());
  }
}

int vtkSegmentTreeProbeFilter::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(
    this, outputVector, [&] { return this->Run(request, inputVector, outputVector); });
}

int vtkSegmentTreeProbeFilter::Run(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* source = vtkDataSet::GetData(inputVector[1], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  output->Initialize();
  const arm_vtk::RankGroup ranks(outputVector->GetInformationObject(0));
  const std::string where =
    ranks.Distributed() ? "Rank " + std::to_string(ranks.Rank()) + ": " : std::string();

  // Under MPI every rank learns whether any rank's piece is bad, and whether
  // any has source cells, so that all stop together instead of waiting for
  // each other in the exchange.
  const std::string problem = localProblem(input, source);
  if (!problem.empty())
  {
    vtkErrorMacro(<< where << problem);
  }
  int status[2] = { problem.empty() ? 0 : 1, source && source->GetNumberOfCells() > 0 ? 1 : 0 };
  if (!ranks.MaxInPlace(status, 2))
  {
    vtkErrorMacro(<< where << "The ranks could not agree on the inputs (MPI reduction failed).");
    return 1;
  }
  if (status[0] != 0)
  {
    if (problem.empty())
    {
      vtkErrorMacro(<< where << "Another rank's piece of the input or source is bad (see its "
                                "error), so no rank gives output.");
    }
    return 1;
  }
  if (status[1] == 0)
  {
    vtkErrorMacro(<< "The source has no cells to sample from.");
    return 1;
  }

  const vtkIdType nCells = source->GetNumberOfCells(); // of this rank's piece
  const vtkIdType nPoints = input->GetNumberOfPoints();
  output->CopyStructure(input);
  if (nCells > 0)
  {
    this->Locator->SetDataSet(source);
    this->Locator->BuildLocator();
    this->Locator->BuildWalkingHints();
  }
  const int maxCellSize = nCells > 0 ? source->GetMaxCellSize() : 0;

  // Every rank's source bounds (an empty piece as an inverted box): where the
  // points not found here may be, and the whole source's diagonal.
  const int nRanks = ranks.Size();
  std::vector<double> boxes(6 * static_cast<size_t>(nRanks));
  {
    double bounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 };
    if (nCells > 0)
    {
      source->GetBounds(bounds);
    }
    if (!ranks.AllGather(bounds, boxes.data(), 6))
    {
      vtkErrorMacro(<< where << "The ranks could not share their source bounds.");
      return 1;
    }
  }
  double whole[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (int r = 0; r < nRanks; ++r)
  {
    const double* box = &boxes[6 * static_cast<size_t>(r)];
    for (int d = 0; d < 3 && box[0] <= box[1]; ++d)
    {
      whole[2 * d] = std::min(whole[2 * d], box[2 * d]);
      whole[2 * d + 1] = std::max(whole[2 * d + 1], box[2 * d + 1]);
    }
  }
  const double diagonal = std::sqrt((whole[1] - whole[0]) * (whole[1] - whole[0]) +
    (whole[3] - whole[2]) * (whole[3] - whole[2]) + (whole[5] - whole[4]) * (whole[5] - whole[4]));
  const double tol = this->ComputeTolerance ? 1e-9 * diagonal : this->Tolerance;
  const double tol2 = tol * tol;

  // Output arrays: source point data, then source cell data, then the mask.
  // Distributed, all ranks make the same arrays, whatever their piece holds.
  std::vector<ArrayLayout> layout = localLayout(source, this->SampleSourceCellData);
  if (ranks.Distributed())
  {
    std::vector<std::string> dropped;
    if (!agreedLayout(ranks, nCells > 0, layout, dropped))
    {
      vtkErrorMacro(<< where << "The ranks could not share their source arrays.");
      return 1;
    }
    for (size_t k = 0; k < dropped.size() && ranks.Rank() == 0; ++k)
    {
      vtkWarningMacro("Source array '" << dropped[k]
                                       << "' is not on every rank's piece with the same type "
                                          "and components; it is not sampled.");
    }
  }
  vtkPointData* outPD = output->GetPointData();
  std::vector<Sampled> sampled;
  std::set<std::string> names;
  const int nValues = AddSampledArrays(layout, source, nPoints, outPD, sampled, names);
  const std::string maskName =
    this->ValidPointMaskArrayName ? this->ValidPointMaskArrayName : "vtkValidPointMask";
  vtkNew<vtkCharArray> mask;
  mask->SetName(maskName.c_str());
  mask->SetNumberOfTuples(nPoints);
  outPD->AddArray(mask);
  names.insert(maskName);

  // vtkPolyData builds its cell table on first use: do it before the threads.
  if (nCells > 0)
  {
    vtkNew<vtkIdList> warm;
    source->GetCellPoints(0, warm);
  }
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPThreadLocalObject<vtkIdList> pointIds;
  const double nullValue =
    this->NullValueIsNaN ? std::numeric_limits<double>::quiet_NaN() : this->NullValue;
  // Locates points [begin, end) of `points` (x, y, z each) in this rank's
  // piece; `found(i, c, values)` takes each answer.
  auto locate = [&](vtkIdType begin, vtkIdType end, const auto& pointAt, const auto& found) {
    vtkGenericCell* cell = cells.Local();
    vtkIdList* ids = pointIds.Local();
    std::vector<double> weights(std::max(maxCellSize, 8));
    std::vector<double> values(std::max(nValues, 1));
    vtkIdType previous = -1; // consecutive points are usually neighbours
    for (vtkIdType i = begin; i < end; ++i)
    {
      double x[3];
      pointAt(i, x);
      const vtkIdType c = nCells > 0
        ? this->Locator->FindCellPoints(x, tol2, cell, weights.data(), ids, previous)
        : -1;
      previous = c;
      sampleValues(sampled, c, weights.data(), ids, nullValue, values.data());
      found(i, c, values.data());
    }
  };

  // Sample in blocks, reporting progress and honouring abort between blocks.
  const double localShare = ranks.Distributed() ? 0.5 : 1.0;
  const vtkIdType block = 65536;
  int aborted = 0;
  for (vtkIdType start = 0; start < nPoints && !aborted; start += block)
  {
    const vtkIdType stop = std::min(nPoints, start + block);
    vtkSMPTools::For(start, stop, [&](vtkIdType begin, vtkIdType end) {
      locate(
        begin, end, [&](vtkIdType i, double x[3]) { output->GetPoint(i, x); },
        [&](vtkIdType i, vtkIdType c, const double* values) {
          mask->SetValue(i, c >= 0 ? 1 : 0);
          storeValues(sampled, i, values);
        });
    });
    this->UpdateProgress(localShare * static_cast<double>(stop) / static_cast<double>(nPoints));
    aborted = arm_vtk::abortRequested(this) ? 1 : 0;
  }
  if (!ranks.MaxInPlace(&aborted, 1) || aborted)
  {
    output->Initialize();
    return 1;
  }
  if (ranks.Distributed())
  {
    // The points missed here are located on the ranks whose pieces may hold
    // them; each answer is a found flag and the values.
    auto probeHere = [&](const double* xyz, vtkIdType n, double* answers) {
      const size_t stride = 1 + static_cast<size_t>(nValues);
      vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
        locate(
          begin, end,
          [&](vtkIdType j, double x[3]) { std::copy(xyz + 3 * j, xyz + 3 * j + 3, x); },
          [&](vtkIdType j, vtkIdType c, const double* values) {
            double* answer = answers + static_cast<size_t>(j) * stride;
            answer[0] = c >= 0 ? 1.0 : 0.0;
            std::copy(values, values + nValues, answer + 1);
          });
      });
    };
    const std::string failure =
      probeOnOtherRanks(ranks, output, mask, sampled, boxes, tol, nValues, probeHere);
    this->UpdateProgress(1.0);
    if (!failure.empty())
    {
      vtkErrorMacro(<< where << failure);
      output->Initialize();
      return 1;
    }
  }

  // The input's own arrays, where no sampled array took the name.
  this->PassInputArrays(input, names, output);
  return 1;
}

void vtkSegmentTreeProbeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PassPointArrays: " << this->PassPointArrays << "\n";
  os << indent << "PassCellArrays: " << this->PassCellArrays << "\n";
  os << indent << "PassFieldArrays: " << this->PassFieldArrays << "\n";
  os << indent << "SampleSourceCellData: " << this->SampleSourceCellData << "\n";
  os << indent << "ComputeTolerance: " << this->ComputeTolerance << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "NullValueIsNaN: " << this->NullValueIsNaN << "\n";
  os << indent << "NullValue: " << this->NullValue << "\n";
  os << indent << "ValidPointMaskArrayName: "
     << (this->ValidPointMaskArrayName ? this->ValidPointMaskArrayName : "(none)") << "\n";
}
