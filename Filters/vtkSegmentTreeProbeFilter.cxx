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

// With VTK::ParallelCore (an optional dependency of the module) the probe runs
// distributed under MPI; without it, serially.
#if defined(VTK_MODULE_ENABLE_VTK_ParallelCore) && VTK_MODULE_ENABLE_VTK_ParallelCore
#define ARM_PROBE_PARALLEL 1
#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"
#else
#define ARM_PROBE_PARALLEL 0
#endif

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

namespace
{
// The ranks one run of the probe spans: one (serial) unless the global
// controller has several processes and the pipeline asks for one piece per
// process, as pvbatch --symmetric and pvserver do. Every collective call is
// made by every rank in the same order; with one rank they are plain copies.
class RankGroup
{
public:
  explicit RankGroup(vtkInformation* outInfo)
  {
#if ARM_PROBE_PARALLEL
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    const auto piecesKey = vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES();
    if (controller && controller->GetNumberOfProcesses() > 1 && outInfo &&
      outInfo->Has(piecesKey) && outInfo->Get(piecesKey) == controller->GetNumberOfProcesses())
    {
      this->Controller = controller;
    }
#else
    (void)outInfo;
#endif
  }

  bool Distributed() const { return this->Size() > 1; }
#if ARM_PROBE_PARALLEL
  int Size() const { return this->Controller ? this->Controller->GetNumberOfProcesses() : 1; }
  int Rank() const { return this->Controller ? this->Controller->GetLocalProcessId() : 0; }
#else
  int Size() const { return 1; }
  int Rank() const { return 0; }
#endif

  /// values[i] = the maximum of values[i] over the ranks.
  bool MaxInPlace(int* values, int n) const
  {
#if ARM_PROBE_PARALLEL
    if (this->Controller)
    {
      std::vector<int> sent(values, values + n);
      return this->Controller->AllReduce(sent.data(), values, n, vtkCommunicator::MAX_OP) != 0;
    }
#endif
    return values != nullptr || n == 0;
  }

  /// Each rank's n values, in rank order.
  bool AllGather(const double* send, double* receive, vtkIdType n) const
  {
#if ARM_PROBE_PARALLEL
    if (this->Controller)
    {
      return this->Controller->AllGather(send, receive, n) != 0;
    }
#endif
    std::copy(send, send + n, receive);
    return true;
  }

#if ARM_PROBE_PARALLEL
  vtkMultiProcessController* Controller = nullptr; // null: serial
#endif
};

// One sampled array as every rank names it: its kind (point or cell data of
// the source), data type, components and name.
struct ArrayLayout
{
  bool FromCells;
  int Type;
  int Components;
  std::string Name;
};

// The arrays of a source piece that are sampled: point data, then cell data,
// a name taken once.
std::vector<ArrayLayout> localLayout(vtkDataSet* source, bool cellData)
{
  std::vector<ArrayLayout> layout;
  std::set<std::string> names;
  auto add = [&](vtkFieldData* from, bool fromCells) {
    for (int a = 0; a < from->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = vtkDataArray::SafeDownCast(from->GetAbstractArray(a));
      if (array && array->GetName() && names.insert(array->GetName()).second)
      {
        layout.push_back(
          { fromCells, array->GetDataType(), array->GetNumberOfComponents(), array->GetName() });
      }
    }
  };
  add(source->GetPointData(), false);
  if (cellData)
  {
    add(source->GetCellData(), true);
  }
  return layout;
}

#if ARM_PROBE_PARALLEL
// A buffer's address for a collective call, never null (MPI wants a valid
// address even for zero values).
template <typename T>
T* address(std::vector<T>& buffer)
{
  static T none{};
  return buffer.empty() ? &none : buffer.data();
}

// The arrays every rank samples: those of the lowest rank whose source piece
// has cells that the other pieces with cells have too (same kind, type and
// components), in its order. A rank with an empty piece may lack them all.
// The arrays of some pieces only are named in `dropped`.
bool agreedLayout(const RankGroup& ranks, bool hasCells, std::vector<ArrayLayout>& layout,
  std::vector<std::string>& dropped)
{
  // Each rank's list as text: "1" or "0" (has cells), then one entry per array.
  std::string mine = hasCells ? "1" : "0";
  for (const ArrayLayout& a : layout)
  {
    mine += (a.FromCells ? "C " : "P ") + std::to_string(a.Type) + " " +
      std::to_string(a.Components) + " " + a.Name + '\0';
  }
  const int size = ranks.Size();
  vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(size), offsets(size, 0);
  if (!ranks.Controller->AllGather(&length, lengths.data(), 1))
  {
    return false;
  }
  for (int r = 1; r < size; ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<char> all(static_cast<size_t>(offsets[size - 1] + lengths[size - 1]));
  if (!ranks.Controller->AllGatherV(
        mine.data(), address(all), length, lengths.data(), offsets.data()))
  {
    return false;
  }
  // How many ranks with cells have each entry, and the entries in the order
  // they first appear (rank order, so the lowest such rank's order).
  std::map<std::string, int> count;
  std::vector<std::string> order;
  int withCells = 0;
  for (int r = 0; r < size; ++r)
  {
    const std::string text(all.data() + offsets[r], static_cast<size_t>(lengths[r]));
    if (text.empty() || text[0] != '1')
    {
      continue;
    }
    ++withCells;
    for (size_t at = 1; at < text.size();)
    {
      const size_t end = text.find('\0', at);
      const std::string entry = text.substr(at, end - at);
      if (count[entry]++ == 0)
      {
        order.push_back(entry);
      }
      at = end + 1;
    }
  }
  layout.clear();
  for (const std::string& entry : order)
  {
    // "K type components name": the name may hold spaces.
    const size_t a = entry.find(' '), b = entry.find(' ', a + 1), c = entry.find(' ', b + 1);
    if (count[entry] == withCells)
    {
      layout.push_back({ entry[0] == 'C', std::stoi(entry.substr(a + 1, b - a - 1)),
        std::stoi(entry.substr(b + 1, c - b - 1)), entry.substr(c + 1) });
    }
    else
    {
      dropped.push_back(entry.substr(c + 1));
    }
  }
  return true;
}

#endif

// One array to fill: where its values come from (source points or cells).
// From is null on a rank whose source piece is empty (it finds nothing).
struct Sampled
{
  vtkDataArray* From;
  vtkDataArray* To;
  bool FromCells;
  bool Floating;
  int Components;
  int Offset;               // of its first value in a point's values
  const double* FromDouble; // set when both are plain double arrays
  double* ToDouble;
};

// The values of every sampled array at a point found in cell c (c < 0: not
// found) with the given interpolation weights over the cell's points.
void sampleValues(const std::vector<Sampled>& sampled, vtkIdType c, const double* weights,
  vtkIdList* ids, double nullValue, double* values)
{
  const vtkIdType nIds = c >= 0 ? ids->GetNumberOfIds() : 0;
  const vtkIdType* pointIds = c >= 0 ? ids->GetPointer(0) : nullptr;
  for (const Sampled& s : sampled)
  {
    const int nc = s.Components;
    double* v = values + s.Offset;
    for (int k = 0; k < nc; ++k)
    {
      if (c < 0)
      {
        v[k] = s.Floating ? nullValue : 0.0;
      }
      else if (s.FromCells)
      {
        v[k] = s.From->GetComponent(c, k);
      }
      else if (s.FromDouble)
      {
        // The common case, without virtual calls per value.
        double sum = 0.0;
        for (vtkIdType j = 0; j < nIds; ++j)
        {
          sum += weights[j] * s.FromDouble[static_cast<size_t>(pointIds[j]) * nc + k];
        }
        v[k] = sum;
      }
      else
      {
        double sum = 0.0;
        for (vtkIdType j = 0; j < nIds; ++j)
        {
          sum += weights[j] * s.From->GetComponent(pointIds[j], k);
        }
        v[k] = s.Floating ? sum : std::round(sum);
      }
    }
  }
}

// Writes a point's values (as sampleValues gives them) into the output arrays.
void storeValues(const std::vector<Sampled>& sampled, vtkIdType i, const double* values)
{
  for (const Sampled& s : sampled)
  {
    const double* v = values + s.Offset;
    if (s.ToDouble)
    {
      std::copy(v, v + s.Components, s.ToDouble + static_cast<size_t>(i) * s.Components);
      continue;
    }
    for (int k = 0; k < s.Components; ++k)
    {
      s.To->SetComponent(i, k, v[k]);
    }
  }
}

// The problem with the inputs of this rank, or an empty string.
std::string localProblem(vtkDataSet* input, vtkDataSet* source)
{
  if (!input)
  {
    return "No input: connect the geometry to sample at to input 0.";
  }
  if (!source)
  {
    return "No source: connect the data set that carries the data to input 1 (Source).";
  }
  std::ostringstream problem;
  auto nonFinite = [&problem](vtkDataSet* ds, const char* what) {
    for (vtkIdType p = 0; p < ds->GetNumberOfPoints(); ++p)
    {
      double x[3];
      ds->GetPoint(p, x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        problem << what << " point " << p << " has a non-finite coordinate.";
        return true;
      }
    }
    return false;
  };
  if (nonFinite(source, "Source"))
  {
    return problem.str();
  }
  for (vtkIdType c = 0; c < source->GetNumberOfCells(); ++c)
  {
    const int type = source->GetCellType(c);
    if (type == VTK_EMPTY_CELL || type == VTK_VERTEX || type == VTK_POLY_VERTEX ||
      type == VTK_LINE || type == VTK_POLY_LINE)
    {
      problem << "Source cell " << c << " is of type " << type
              << " (a vertex or line), in which points cannot be located; "
                 "the source needs cells of dimension 2 or 3.";
      return problem.str();
    }
  }
  nonFinite(input, "Input");
  return problem.str();
}

#if ARM_PROBE_PARALLEL
bool inBox(const double* box, const double x[3], double tol)
{
  return box[0] <= box[1] && x[0] >= box[0] - tol && x[0] <= box[1] + tol &&
    x[1] >= box[2] - tol && x[1] <= box[3] + tol && x[2] >= box[4] - tol && x[2] <= box[5] + tol;
}

// The exchange of the points each rank did not find in its own piece. A
// missed point goes to every other rank whose source box (widened by the
// tolerance) holds it; each rank locates what it was sent in its piece and
// answers with a found flag and the values per point. Of several answers the
// one of the lowest rank wins, so the result depends on the ranks' pieces
// only, never on timing. The transfers are collective (gather at one rank
// after another, then scatter back), so no rank can wait on a message that
// never comes. `probeHere(xyz, n, answers)` locates n points here;
// `take(i, values)` stores the values found for point i. Returns an error,
// or an empty string.
template <typename ProbeHere, typename Take>
std::string probeOnOtherRanks(const RankGroup& ranks, vtkDataSet* output, vtkCharArray* mask,
  const std::vector<double>& boxes, double tol, int nValues, const ProbeHere& probeHere,
  const Take& take)
{
  const int size = ranks.Size();
  const int me = ranks.Rank();
  std::vector<std::vector<vtkIdType>> sentIds(size);
  std::vector<std::vector<double>> sentXyz(size);
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    if (mask->GetValue(i) != 0)
    {
      continue;
    }
    double x[3];
    output->GetPoint(i, x);
    for (int r = 0; r < size; ++r)
    {
      if (r != me && inBox(&boxes[6 * static_cast<size_t>(r)], x, tol))
      {
        sentIds[r].push_back(i);
        sentXyz[r].insert(sentXyz[r].end(), x, x + 3);
      }
    }
  }
  // counts[s * size + d]: how many points rank s sends to rank d.
  std::vector<vtkIdType> mine(size), counts(static_cast<size_t>(size) * size);
  for (int r = 0; r < size; ++r)
  {
    mine[r] = static_cast<vtkIdType>(sentIds[r].size());
  }
  if (!ranks.Controller->AllGather(mine.data(), counts.data(), size))
  {
    return "The ranks could not share how many points each sends.";
  }
  const vtkIdType stride = 1 + nValues;
  std::vector<vtkIdType> column(size, 0); // points sent to each rank
  for (int d = 0; d < size; ++d)
  {
    for (int s = 0; s < size; ++s)
    {
      column[d] += counts[static_cast<size_t>(s) * size + d];
    }
    // MPI counts are int: a message of more values cannot be sent.
    if (column[d] * std::max<vtkIdType>(3, stride) > std::numeric_limits<int>::max())
    {
      return "Rank " + std::to_string(d) + " would receive " + std::to_string(column[d]) +
        " points with " + std::to_string(nValues) +
        " values each, more than one MPI message holds; use more ranks or fewer arrays.";
    }
  }
  std::vector<vtkIdType> lengths(size), offsets(size);
  auto layOut = [&](int root, vtkIdType perPoint) {
    vtkIdType at = 0;
    for (int s = 0; s < size; ++s)
    {
      lengths[s] = root == me ? perPoint * counts[static_cast<size_t>(s) * size + me] : 0;
      offsets[s] = at;
      at += lengths[s];
    }
  };

  // Gather at each rank in turn the points sent to it, then answer them all.
  std::vector<double> askedXyz(3 * static_cast<size_t>(column[me]));
  for (int d = 0; d < size; ++d)
  {
    if (column[d] == 0)
    {
      continue;
    }
    layOut(d, 3);
    if (!ranks.Controller->GatherV(address(sentXyz[d]), address(askedXyz), 3 * mine[d],
          lengths.data(), offsets.data(), d))
    {
      return "The points to locate could not be sent to rank " + std::to_string(d) + ".";
    }
  }
  std::vector<double> answers(static_cast<size_t>(stride) * column[me]);
  if (column[me] > 0)
  {
    probeHere(askedXyz.data(), column[me], answers.data());
  }
  std::vector<std::vector<double>> replies(size);
  for (int d = 0; d < size; ++d)
  {
    if (column[d] == 0)
    {
      continue;
    }
    layOut(d, stride);
    replies[d].resize(static_cast<size_t>(stride) * mine[d]);
    if (!ranks.Controller->ScatterV(address(answers), address(replies[d]), lengths.data(),
          offsets.data(), stride * mine[d], d))
    {
      return "The answers of rank " + std::to_string(d) + " could not be sent back.";
    }
  }
  // The first rank in rank order that found a point gives its values.
  for (int d = 0; d < size; ++d)
  {
    for (size_t j = 0; j < sentIds[d].size(); ++j)
    {
      const double* reply = replies[d].data() + j * static_cast<size_t>(stride);
      if (reply[0] != 0.0 && mask->GetValue(sentIds[d][j]) == 0)
      {
        take(sentIds[d][j], reply + 1);
      }
    }
  }
  return std::string();
}
#endif
} // namespace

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
    const bool distributed = RankGroup(outInfo).Distributed();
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

int vtkSegmentTreeProbeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* source = vtkDataSet::GetData(inputVector[1], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  output->Initialize();
  const RankGroup ranks(outputVector->GetInformationObject(0));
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
#if ARM_PROBE_PARALLEL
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
#endif
  vtkPointData* outPD = output->GetPointData();
  std::vector<Sampled> sampled;
  std::set<std::string> names;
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
#if ARM_PROBE_PARALLEL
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
    auto foundElsewhere = [&](vtkIdType i, const double* values) {
      mask->SetValue(i, 1);
      storeValues(sampled, i, values);
    };
    const std::string failure =
      probeOnOtherRanks(ranks, output, mask, boxes, tol, nValues, probeHere, foundElsewhere);
    this->UpdateProgress(1.0);
    if (!failure.empty())
    {
      vtkErrorMacro(<< where << failure);
      output->Initialize();
      return 1;
    }
  }
#endif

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
