// Domain decomposition for meshing in parts: the domain of a BoundaryInput
// cut into subdomains of about equal work by straight axis-parallel cuts
// (recursive bisection), each subdomain a BoundaryInput of its own that
// generateMesh meshes independently, and the nodes on the cuts shared exactly.
//
// Work is the integral of 1/h^2 over the domain (a triangle of size h covers
// 0.433 h^2), estimated on a grid of 128 cells along the longer side from a
// size field of the input: its vertices and control points, samples along its
// edges at the sizes the boundary would be split by, its background mesh.
// Where 1/h^2 varies by more than a factor 2 within a cell, the cell is
// sampled on 12 x 12 points rather than 3 x 3 (docs/parallel.md).
//
// A cut is a line x = c or y = c through the cell of the cut tree it splits,
// along the cell's longer side first. It is placed where the work on both
// sides is in proportion to the parts each side gets, then moved by steps of
// 1/1000 of the cell (up to 12%) until it meets every input edge it crosses
// at 55 degrees or more, crosses no kept edge, passes no input vertex closer
// than 1.5 sizes (4 at corners sharper than 60 degrees) unless it crosses an
// edge of that vertex, runs along no edge closer than that, crosses edges no
// closer to their ends than 0.4 of the size (or the edge's length), and keeps
// 1.5 sizes from the crossings and ends of the cuts it ends on (or ends where
// another one does: two cuts cross). Where neither axis has such a place, both
// are tried again with angles down to 40 degrees and a window of 20%; where
// that fails too, the cell stays one part.
//
// Each cut, where it lies in the domain, is split once into nodes: the points
// where it crosses input edges and where other cuts end on it, and between
// them nodes one size apart by the field and the cones of the crossed edges'
// pieces (a part's mesher sizes the ends of a short piece by its length),
// with no edge longer than 1.3 times the sizes at its ends. Every subdomain
// on either side gets the same nodes (the same doubles) and keeps its cut
// edges whole (BoundaryInput::KeptLoopEdges). The subdomain's sizes: the input's at its
// own points, the largest size asked at new points (so the cap of the field is
// the serial mesher's) with a control point of the node's own size at each new
// point, the input's control points, and the input vertices outside the
// subdomain whose cones reach into it, as control points.
//
// The decomposition assumes input that the serial mesher accepts (check it
// there first: see ParallelMesher.h). It knows nothing of threads: an MPI rank
// can mesh its own parts and join them with the others by the shared points.
#pragma once

#include "Meshing/Mesher2D.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{

struct Subdomain
{
  /// The part as the serial mesher's input.
  BoundaryInput Input;
  /// For each point of Input.Points: its index in Decomposition::Points.
  std::vector<std::int32_t> GlobalPoint;
  /// Parallel to Input.Loops: for the edge from Loops[l][i] to the next
  /// vertex, the input loop it is a piece of, or -1 for an edge of a cut.
  std::vector<std::vector<std::int32_t>> LoopEdgeOwner;
  /// Parallel to Input.Constraints: the input constraint each is a piece of.
  std::vector<std::int32_t> ConstraintOwner;
  /// Estimated integral of 1/h^2 over the part.
  double Work = 0.0;
  /// Its cell of the cut tree: x min, x max, y min, y max.
  std::array<double, 4> Box{ { 0.0, 0.0, 0.0, 0.0 } };
};

struct CutLine
{
  int Axis = 0; // 0: the line x = Coordinate, 1: the line y = Coordinate
  double Coordinate = 0.0;
  double From = 0.0; // its range along the other axis
  double To = 0.0;
};

struct Decomposition
{
  /// False when the input is not one the decomposition can cut (kept
  /// boundary vertices, sizes too fine for its bounds); Error says why.
  bool Ok = false;
  std::string Error;
  int RequestedParts = 1;
  /// Why fewer parts than requested were made (empty when all were).
  std::string Shortfall;
  std::vector<Subdomain> Parts;
  std::vector<CutLine> Cuts;
  /// The shared points: the input's points at their own indices, then the
  /// new points (where cuts cross input edges, and the nodes of the cuts).
  std::vector<Vec2> Points;
  std::size_t InputPoints = 0;
  /// Per point: the marker a mesh node there gets (input loop index, loop
  /// count plus constraint index, -1 for a node of a cut inside the domain).
  std::vector<std::int32_t> Markers;
  /// Per point: the unit direction of the input edge a new point splits (it
  /// may slide along it), zero elsewhere.
  std::vector<Vec2> Slide;
  /// Per point: the size asked there (new points only; 0 for input points).
  std::vector<double> Sizes;
  /// Per point: whether it is a node of a cut inside the domain (a seam node).
  std::vector<char> Seam;
  /// Estimated integral of 1/h^2 over the domain, and the triangle count it
  /// predicts.
  double Work = 0.0;
  double PredictedTriangles = 0.0;
};

/// Cuts the domain of `in` (input the serial mesher accepts) into at most
/// `parts` subdomains (parts >= 1). With `splitKeptEdges` the cuts may cross
/// kept edges (and, with KeepBoundaryVertices, any boundary edge), each
/// crossing a boundary node more: for a caller that spaced the boundary
/// itself but can take a node more per cut (the adaptive step).
Decomposition decomposeDomain(
  const BoundaryInput& in, const MesherOptions& options, int parts, bool splitKeptEdges = false);

/// The triangle count a mesh of `in` is expected to have (the work estimate
/// over 0.433), from a coarser grid than the decomposition's.
double predictTriangleCount(const BoundaryInput& in, const MesherOptions& options);

/// Per input point: the smallest angle (degrees) between neighbouring input
/// edges around it that lies in the domain, as the serial mesher's angle bar
/// counts corners; 360 at points that are no vertex of a loop or constraint.
std::vector<double> inputCornerAngles(const BoundaryInput& in);

} // namespace arm
