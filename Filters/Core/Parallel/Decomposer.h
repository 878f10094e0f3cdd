// The cut tree of the decomposition (see Decomposition.h): its cells, where
// each is cut, and the builder that places the cuts (Decomposition.cxx) and
// makes the cuts' nodes and the subdomains' inputs (DecomposerAssembly.cxx).
// Private to Filters/Core/Parallel.
#pragma once

#include "Parallel/Decomposition.h"
#include "Parallel/WorkEstimate.h"

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace arm
{
namespace parallel
{

// Where a cut may go (see Decomposition.h).
const double MinCrossSine = std::sin(55.0 * M_PI / 180.0);
// An edge beside the cut, near it, must turn away from it at least this much.
const double AlongSine = std::sin(45.0 * M_PI / 180.0);
constexpr double VertexClearance = 1.5;
constexpr double SharpVertexClearance = 4.0;
constexpr double SharpCorner = 60.0; // degrees, as the angle bar counts them
constexpr double EndClearance = 0.4;
// Where cuts may cross kept edges (a boundary its caller spaced at about the
// size), the middle half of an edge is allowed, and vertices not sharp need
// only keep 0.9 sizes from the cut: the next vertex along a crossed wall is
// at least 1.25 sizes from the crossing.
constexpr double KeptEndClearance = 0.25;
constexpr double KeptVertexClearance = 0.9;
constexpr double JunctionClearance = 1.5;
// A cut's edge is at most this many times the smaller size at its ends (the
// serial mesher floors its field next to kept edges over 1.5 times them).
constexpr double MaxCutEdgeRatio = 1.3;
constexpr int CandidateSteps = 120; // on each side of the balanced place
const double RelaxedCrossSine = std::sin(40.0 * M_PI / 180.0);
constexpr int RelaxedCandidateSteps = 200;
constexpr double StepFraction = 1e-3; // of the cell's extent
constexpr double SideMargin = 0.05;   // of the cell's extent, from its sides
constexpr int GridCells = 128;
constexpr int PredictionGridCells = 64;
constexpr int MaxParts = 1024;

struct TreeNode
{
  std::array<double, 4> Box;
  int Parts = 1;
  int Parent = -1;
  int Axis = -1; // -1: a leaf
  double Coord = 0.0;
  int Low = -1;
  int High = -1;
  int Leaf = -1;
  int Cut = -1;
  std::vector<std::pair<double, double>> CrossAt; // crossings along the cut: place, size
};

// A point on a cut line: where it crosses an input edge, or where another cut ends on it.
struct CutPoint
{
  double Along;
  std::int32_t Id;
  bool Boundary; // crosses a loop's edge: the domain's inside changes there
};

struct DirectedEdge
{
  std::int32_t From;
  std::int32_t To;
  std::int32_t Owner; // input loop, or -1 for a cut edge
  bool Keep;
};

class Decomposer
{
public:
  Decomposer(const BoundaryInput& in, const MesherOptions& options, Decomposition& out,
    bool splitKeptEdges)
    : In(in)
    , Options(options)
    , Out(out)
    , SplitKept(splitKeptEdges)
  {
  }

  void run(int parts);

private:
  std::string trouble(int axis, double c, int node, std::vector<std::pair<double, double>>& crossings);
  void split(int node, std::string& shortfall);
  int ancestorCut(int node, int axis, double coordinate) const;
  // The coordinates of the cuts along `axis` (but node's) that end on the line of cut node `line`.
  std::vector<double> endsOn(int line, int axis, int node) const
  {
    std::vector<double> ends;
    const double at = this->Nodes[line].Coord;
    const int b = 1 - axis;
    for (std::size_t k = 0; k < this->Nodes.size(); ++k)
    {
      const TreeNode& n = this->Nodes[k];
      if (static_cast<int>(k) != node && n.Axis == axis && (n.Box[2 * b] == at || n.Box[2 * b + 1] == at))
      {
        ends.push_back(n.Coord);
      }
    }
    return ends;
  }
  int locate(Vec2 p, int node) const;
  std::int32_t addPoint(Vec2 p, std::int32_t marker, Vec2 slide, double size, bool seam);
  std::string buildCutNodes();
  std::string buildParts();
  // The size at a + t (b - a) on a cut: the field, limited by the cones of
  // the end sizes (a crossing next to an input vertex is finer than the field).
  double splitSize(Vec2 a, Vec2 b, double ha, double hb, double t) const
  {
    const double len = dist(a, b);
    const double growth = this->Options.Gradation - 1.0;
    return std::min({ this->cutSize(a + t * (b - a)), ha + growth * t * len,
      hb + growth * (1.0 - t) * len });
  }
  // The size on a cut: the field and the cones of the crossed edges' pieces.
  double cutSize(Vec2 x) const
  {
    return std::min((*this->D.Field)(x), this->EndField ? (*this->EndField)(x) : HUGE_VAL);
  }
  std::unique_ptr<SizeField> EndField;

  const BoundaryInput& In;
  const MesherOptions& Options;
  Decomposition& Out;
  bool SplitKept; // cuts may cross kept edges (see decomposeDomain)
  Domain D;
  WorkGrid Grid;
  std::vector<TreeNode> Nodes;
  std::vector<int> CutNode; // per cut: its tree node
  std::vector<char> Crossed;
  double CrossSine = MinCrossSine;
  // Per segment: (parameter, point) where cuts cross it.
  std::vector<std::vector<std::pair<double, std::int32_t>>> SegCross;
  std::vector<std::vector<CutPoint>> CutPoints;
  std::vector<std::vector<std::pair<double, double>>> Inside; // per cut: intervals in the domain
  std::vector<std::vector<std::array<std::int32_t, 2>>> CutEdges; // per cut, increasing along it
  std::map<std::pair<double, double>, std::int32_t> Junctions;
};

} // namespace parallel
} // namespace arm
