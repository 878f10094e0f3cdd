#include "vtkSegmentTreeProbeFilter.h"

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
#include "AbortRequested.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>
#include <limits>
#include <set>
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

int vtkSegmentTreeProbeFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The whole source is needed wherever the input's points are.
  vtkInformation* sourceInfo = inputVector[1]->GetInformationObject(0);
  if (sourceInfo)
  {
    sourceInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    sourceInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    sourceInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    if (sourceInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      sourceInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        sourceInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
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
// One array to fill: where its values come from (source points or cells).
struct Sampled
{
  vtkDataArray* From;
  vtkDataArray* To;
  bool FromCells;
  bool Floating;
  const double* FromDouble; // set when both are plain double arrays
  double* ToDouble;
};
} // namespace

int vtkSegmentTreeProbeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* source = vtkDataSet::GetData(inputVector[1], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  output->Initialize();
  if (!input)
  {
    vtkErrorMacro("No input: connect the geometry to sample at to input 0.");
    return 1;
  }
  if (!source)
  {
    vtkErrorMacro("No source: connect the data set that carries the data to input 1 (Source).");
    return 1;
  }
  const vtkIdType nCells = source->GetNumberOfCells();
  if (nCells == 0)
  {
    vtkErrorMacro("The source has no cells to sample from.");
    return 1;
  }
  for (vtkIdType p = 0; p < source->GetNumberOfPoints(); ++p)
  {
    double x[3];
    source->GetPoint(p, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro("Source point " << p << " has a non-finite coordinate.");
      return 1;
    }
  }
  int maxCellSize = 0;
  {
    vtkNew<vtkGenericCell> cell;
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      const int type = source->GetCellType(c);
      if (type == VTK_EMPTY_CELL || type == VTK_VERTEX || type == VTK_POLY_VERTEX ||
        type == VTK_LINE || type == VTK_POLY_LINE)
      {
        vtkErrorMacro("Source cell " << c << " is of type " << type
                                     << " (a vertex or line), in which points cannot be located; "
                                        "the source needs cells of dimension 2 or 3.");
        return 1;
      }
    }
    maxCellSize = source->GetMaxCellSize();
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    double x[3];
    input->GetPoint(p, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      vtkErrorMacro("Input point " << p << " has a non-finite coordinate.");
      return 1;
    }
  }

  output->CopyStructure(input);
  this->Locator->SetDataSet(source);
  this->Locator->BuildLocator();
  this->Locator->BuildWalkingHints();
  double bounds[6];
  source->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double tol = this->ComputeTolerance ? 1e-9 * diagonal : this->Tolerance;
  const double tol2 = tol * tol;

  // Output arrays: source point data, then source cell data, then the mask.
  vtkPointData* outPD = output->GetPointData();
  std::vector<Sampled> sampled;
  std::set<std::string> names;
  auto addArrays = [&](vtkFieldData* from, bool fromCells) {
    for (int a = 0; a < from->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = vtkDataArray::SafeDownCast(from->GetAbstractArray(a));
      if (!array || !array->GetName() || names.count(array->GetName()) != 0)
      {
        continue;
      }
      names.insert(array->GetName());
      vtkSmartPointer<vtkDataArray> to = vtkSmartPointer<vtkDataArray>::Take(array->NewInstance());
      to->SetName(array->GetName());
      to->SetNumberOfComponents(array->GetNumberOfComponents());
      to->SetNumberOfTuples(nPoints);
      outPD->AddArray(to);
      const int type = array->GetDataType();
      vtkDoubleArray* fromDouble = vtkDoubleArray::FastDownCast(array);
      vtkDoubleArray* toDouble = vtkDoubleArray::FastDownCast(to);
      sampled.push_back({ array, to, fromCells, type == VTK_FLOAT || type == VTK_DOUBLE,
        fromDouble && toDouble ? fromDouble->GetPointer(0) : nullptr,
        fromDouble && toDouble ? toDouble->GetPointer(0) : nullptr });
    }
  };
  addArrays(source->GetPointData(), false);
  if (this->SampleSourceCellData)
  {
    addArrays(source->GetCellData(), true);
  }
  const std::string maskName =
    this->ValidPointMaskArrayName ? this->ValidPointMaskArrayName : "vtkValidPointMask";
  vtkNew<vtkCharArray> mask;
  mask->SetName(maskName.c_str());
  mask->SetNumberOfTuples(nPoints);
  outPD->AddArray(mask);
  names.insert(maskName);

  // Sample in blocks, reporting progress and honouring abort between blocks.
  // vtkPolyData builds its cell table on first use: do it before the threads.
  {
    vtkNew<vtkIdList> warm;
    source->GetCellPoints(0, warm);
  }
  vtkSMPThreadLocalObject<vtkGenericCell> cells;
  vtkSMPThreadLocalObject<vtkIdList> pointIds;
  const double nullValue =
    this->NullValueIsNaN ? std::numeric_limits<double>::quiet_NaN() : this->NullValue;
  const vtkIdType block = 65536;
  for (vtkIdType start = 0; start < nPoints; start += block)
  {
    const vtkIdType stop = std::min(nPoints, start + block);
    vtkSMPTools::For(start, stop, [&](vtkIdType begin, vtkIdType end) {
      vtkGenericCell* cell = cells.Local();
      vtkIdList* ids = pointIds.Local();
      std::vector<double> weights(std::max(maxCellSize, 8));
      vtkIdType previous = -1; // consecutive points are usually neighbours
      for (vtkIdType i = begin; i < end; ++i)
      {
        double x[3];
        output->GetPoint(i, x);
        const vtkIdType c =
          this->Locator->FindCellPoints(x, tol2, cell, weights.data(), ids, previous);
        previous = c;
        mask->SetValue(i, c >= 0 ? 1 : 0);
        const vtkIdType nIds = c >= 0 ? ids->GetNumberOfIds() : 0;
        const vtkIdType* pointIds = ids->GetPointer(0);
        for (const Sampled& s : sampled)
        {
          const int nc = s.From->GetNumberOfComponents();
          if (s.FromDouble && !s.FromCells && c >= 0)
          {
            // The common case, without virtual calls per value.
            const double* from = s.FromDouble;
            double* to = s.ToDouble + static_cast<size_t>(i) * nc;
            for (int k = 0; k < nc; ++k)
            {
              double v = 0.0;
              for (vtkIdType j = 0; j < nIds; ++j)
              {
                v += weights[j] * from[static_cast<size_t>(pointIds[j]) * nc + k];
              }
              to[k] = v;
            }
            continue;
          }
          for (int k = 0; k < nc; ++k)
          {
            double v;
            if (c < 0)
            {
              v = s.Floating ? nullValue : 0.0;
            }
            else if (s.FromCells)
            {
              v = s.From->GetComponent(c, k);
            }
            else
            {
              v = 0.0;
              for (vtkIdType j = 0; j < nIds; ++j)
              {
                v += weights[j] * s.From->GetComponent(pointIds[j], k);
              }
              if (!s.Floating)
              {
                v = std::round(v);
              }
            }
            s.To->SetComponent(i, k, v);
          }
        }
      }
    });
    this->UpdateProgress(static_cast<double>(stop) / static_cast<double>(nPoints));
    if (arm_vtk::abortRequested(this))
    {
      output->Initialize();
      return 1;
    }
  }

  // The input's own arrays, where no sampled array took the name.
  if (this->PassPointArrays)
  {
    vtkPointData* inPD = input->GetPointData();
    for (int a = 0; a < inPD->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = inPD->GetAbstractArray(a);
      if (array && array->GetName() && names.count(array->GetName()) == 0)
      {
        outPD->AddArray(array);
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
