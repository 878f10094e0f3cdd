// Segment Tree Probe's exchange between MPI ranks (a RankGroup): the point
// and cell arrays every rank samples, and the points a rank cannot find sent
// to the ranks whose Source box holds them (see docs/parallel.md).
// Private to vtkSegmentTreeProbeFilter.cxx (not installed).
#pragma once

#include "RankGroup.h"

#include "vtkType.h"

#include <functional>
#include <string>
#include <vector>

class vtkCharArray;
class vtkDataArray;
class vtkDataSet;
class vtkIdList;

namespace arm_vtk
{
namespace probe
{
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
std::vector<ArrayLayout> localLayout(vtkDataSet* source, bool cellData);

// The arrays every rank samples: those of the lowest rank whose source piece
// has cells that the other pieces with cells have too (same kind, type and
// components), in its order. A rank with an empty piece may lack them all.
// The arrays of some pieces only are named in `dropped`.
bool agreedLayout(const RankGroup& ranks, bool hasCells, std::vector<ArrayLayout>& layout,
  std::vector<std::string>& dropped);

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
  vtkIdList* ids, double nullValue, double* values);

// Writes a point's values (as sampleValues gives them) into the output arrays.
void storeValues(const std::vector<Sampled>& sampled, vtkIdType i, const double* values);

// The problem with the inputs of this rank, or an empty string.
std::string localProblem(vtkDataSet* input, vtkDataSet* source);

// Locates n points (x, y, z each) in this rank's piece: per point, a found
// flag (1 or 0) and the values of every sampled array.
using ProbeHere = std::function<void(const double* xyz, vtkIdType n, double* answers)>;

// The exchange of the points each rank did not find in its own piece (mask
// 0). A missed point goes to every other rank whose source box (widened by
// the tolerance) holds it; each rank locates what it was sent in its piece
// (probeHere) and answers with a found flag and the nValues values per point.
// Of several answers the one of the lowest rank wins, so the result depends
// on the ranks' pieces only, never on timing: a point found gets mask 1 and
// its values stored (storeValues). The transfers are collective (gather at
// one rank after another, then scatter back), so no rank can wait on a
// message that never comes. Returns an error, or an empty string.
std::string probeOnOtherRanks(const RankGroup& ranks, vtkDataSet* output, vtkCharArray* mask,
  const std::vector<Sampled>& sampled, const std::vector<double>& boxes, double tol, int nValues,
  const ProbeHere& probeHere);
} // namespace probe
} // namespace arm_vtk
