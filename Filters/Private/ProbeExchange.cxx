#include "ProbeExchange.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdList.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace arm_vtk
{
namespace probe
{
namespace
{
// A buffer's address for a collective call, never null (MPI wants a valid
// address even for zero values).
template <typename T>
T* address(std::vector<T>& buffer)
{
  static T none{};
  return buffer.empty() ? &none : buffer.data();
}

bool inBox(const double* box, const double x[3], double tol)
{
  return box[0] <= box[1] && x[0] >= box[0] - tol && x[0] <= box[1] + tol &&
    x[1] >= box[2] - tol && x[1] <= box[3] + tol && x[2] >= box[4] - tol && x[2] <= box[5] + tol;
}
} // namespace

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
  if (!ranks.AllGather(&length, lengths.data(), 1))
  {
    return false;
  }
  for (int r = 1; r < size; ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<char> all(static_cast<size_t>(offsets[size - 1] + lengths[size - 1]));
  if (!ranks.AllGatherV(mine.data(), address(all), length, lengths.data(), offsets.data()))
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

std::string probeOnOtherRanks(const RankGroup& ranks, vtkDataSet* output, vtkCharArray* mask,
  const std::vector<Sampled>& sampled, const std::vector<double>& boxes, double tol, int nValues,
  const ProbeHere& probeHere)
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
  if (!ranks.AllGather(mine.data(), counts.data(), size))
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
    if (!ranks.GatherV(address(sentXyz[d]), address(askedXyz), 3 * mine[d], lengths.data(),
          offsets.data(), d))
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
    if (!ranks.ScatterV(address(answers), address(replies[d]), lengths.data(), offsets.data(),
          stride * mine[d], d))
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
        mask->SetValue(sentIds[d][j], 1);
        storeValues(sampled, sentIds[d][j], reply + 1);
      }
    }
  }
  return std::string();
}
} // namespace probe
} // namespace arm_vtk
