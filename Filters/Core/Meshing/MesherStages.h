// The stages of generateMesh (Mesher2D.cxx), shared by the files that hold
// them: input checks (MesherInput.cxx), loop nesting (LoopNesting.cxx), the
// size fields (MesherSizes.cxx), corner guards (CornerGuards.cxx), the narrow
// gap pass (GapPass.cxx), boundary splitting (BoundarySplit.cxx) and the angle
// bar (AngleBar.cxx). Internal to the mesher: all lengths are in its local frame.
#pragma once

#include "Meshing/Mesher2D.h"
#include "Meshing/Sizes/SizeField.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace arm
{
namespace mesher
{

// Narrow gaps (see addGapSources): a node's size becomes the width of the gap
// it faces when that is below GapShrink times its size, and not below
// MinGapFraction of it (narrower gaps are left to the front); a point nearer
// along the boundary than SameFeatureArc times its distance is not across a
// gap; GapRounds bounds the rounds of splitting and capping.
constexpr double GapShrink = 0.8;
constexpr double MinGapFraction = 1e-2;
constexpr double SameFeatureArc = 3.0;
constexpr int GapRounds = 6;

// A corner sharper than this inside the domain is guarded (see
// guardSharpCorners): below it, points on the corner's two sides are farther
// apart along the boundary than SameFeatureArc times their distance, so the
// gap pass sees the sides as facing each other.
const double SharpCorner = 2.0 * std::atan(1.0 / SameFeatureArc); // 36.87 degrees
// A corner with the domain beyond its sides too (a constraint's bend, or a
// constraint meeting a wall) is guarded only below this when the post-pass
// runs: the guard leaves a jump in the sizes on the far side, which guarding
// up to 20 degrees balances best against the free ends of bent constraints
// (see docs/design.md, "Sharp corners"). The front alone guards them up to
// SharpCorner.
const double SharpCornerBothSides = 20.0 * M_PI / 180.0;

// A kept input edge longer than this many times the smaller size at its ends
// puts a floor under the field next to it (see addKeptEdgeFloors).
constexpr double KeptEdgeFloorRatio = 1.5;

extern const char* const TooManyBoundaryNodes;

struct Segment
{
  std::int32_t U;
  std::int32_t V;
  std::int32_t Owner; // loop index, or loop count + constraint index
  bool Keep = false;  // never split
  // Stretches next to U and V left whole, each ending at one node: the guards
  // of a sharp corner (see guardSharpCorners).
  double GuardU = 0.0;
  double GuardV = 0.0;
  // Split at the half-way crossings, staggered against the wall it faces
  // across a gap (set at the end of addGapSources).
  bool HalfShift = false;
};

/// The input once checked: its segments (loops' edges, then constraints'
/// edges, in input order) and which points they use.
struct CheckedBoundary
{
  std::vector<Segment> Segments;
  std::vector<std::int32_t> LoopOf;  // the loop of each input point, -1 for none
  std::vector<std::int32_t> UsedIds; // points used by a loop or constraint, ascending
  std::int32_t LoopCount = 0;
};

/// Which loops are holes: a loop inside an even number of others bounds the
/// domain from outside, one inside an odd number is a hole.
struct LoopNesting
{
  std::vector<int> Depth;
  std::vector<double> Area; // signed, in input order
  double DomainArea = 0.0;
};

/// The sized sources of the boundary field: the used input points (at most
/// their shortest edge, see boundarySources), the control points and, after
/// the gap pass, the gaps' widths.
struct BoundarySources
{
  std::vector<double> InputSize; // per input point
  double HMax = 0.0;
  double Extent = 0.0; // of the used points' bounding box
  std::vector<Vec2> Points;
  std::vector<double> Sizes;
  std::shared_ptr<const BackgroundSizes> Background;
};

/// The narrowest gap left to the front (HUGE_VAL when none).
struct UnresolvedGap
{
  double Width = HUGE_VAL;
  Vec2 At{ 0.0, 0.0 };
};

struct SharpCornerAt
{
  std::int32_t Apex;    // the input vertex at the corner
  std::size_t Next;     // the segment the front leaves the corner along, domain on its left
  std::size_t Previous; // the segment it comes in along
};

/// The initial front: outer loops counter-clockwise and holes clockwise, so
/// the domain lies on the left of every face; constraints in both directions.
struct InitialFront
{
  std::vector<std::array<std::int32_t, 2>> Faces;      // every boundary face
  std::vector<std::array<std::int32_t, 2>> FrontFaces; // those of outer loops and constraints
  std::vector<std::vector<std::array<std::int32_t, 2>>> HoleFaces; // per loop; joins when reached
};

MeshResult fail(const std::string& message, Outcome code = Outcome::BadInput);
std::string where(Vec2 p);

// Writes the bounding box of segment a-b (x min, x max, y min, y max) to box,
// as SegmentTree<2> reads its boxes.
void segmentBox(Vec2 a, Vec2 b, double* box);

/// Checks the options, loops, constraints and points; fills `boundary`.
/// Returns an error, or an empty string.
std::string checkInput(
  const BoundaryInput& in, const MesherOptions& options, CheckedBoundary& boundary);
/// What is wrong with the background mesh (empty when fine).
std::string checkBackground(const BoundaryInput& in);

/// Finds the holes and the domain's area and checks that every constraint
/// lies inside the domain. Returns an error, or an empty string.
std::string nestLoops(
  const BoundaryInput& in, const CheckedBoundary& boundary, LoopNesting& nesting);
/// Whether the domain lies left of loop l's edges in their input order: an
/// outer loop (even nesting depth) drawn counter-clockwise, or a hole drawn
/// clockwise.
bool domainLeftOf(const std::vector<double>& area, const std::vector<int>& depth, std::int32_t l);
/// Per loop of input the mesher accepts: whether the domain lies left of its
/// edges, from its orientation and nesting (the test nestLoops makes).
std::vector<char> domainLeftOfLoops(const BoundaryInput& in);

/// The boundary field's sources from the input. Returns an error, or an empty string.
std::string boundarySources(const BoundaryInput& in, const MesherOptions& options,
  const CheckedBoundary& boundary, BoundarySources& sources);
/// The field of the sources, with the background's sizes.
SizeField boundaryField(const BoundarySources& sources, double gradation);

/// Guards the sharp corners (sets Segment::GuardU and GuardV): below
/// bothSidesLimit for corners with the domain beyond a side. Returns them.
std::vector<SharpCornerAt> guardSharpCorners(const std::vector<Vec2>& pts,
  std::vector<Segment>& segs, std::int32_t nLoops, const std::vector<double>& area,
  const std::vector<int>& depth, const std::vector<double>& inputSize, double bothSidesLimit);
/// The guarded corners as the front takes them: (apex, next, previous) mesh
/// nodes, the guards' end nodes beside the apex.
std::vector<std::array<std::int32_t, 3>> frontCorners(const std::vector<SharpCornerAt>& corners,
  const std::vector<std::vector<std::int32_t>>& chains,
  const std::vector<std::int32_t>& inputToMesh);

/// The narrow gap pass (GapPass.cxx): sources of the gaps' widths join
/// `sources` and `field` is rebuilt with them. Returns an error, or an empty string.
std::string narrowGapPass(const BoundaryInput& in, const MesherOptions& options,
  CheckedBoundary& boundary, const LoopNesting& nesting, BoundarySources& sources, SizeField& field,
  UnresolvedGap& unresolved);
/// The warning for a gap left to the front (empty when there is none), and
/// the advice appended to the front's error next to one.
std::string unresolvedGapWarning(const UnresolvedGap& gap);
std::string unresolvedGapAdvice(const UnresolvedGap& gap);

// Splits segments so that their edge lengths follow the size: interpolated
// between the end sizes and limited by the field, n = round(integral of 1/h)
// edges of equal share of that integral.
class SegmentSplitter
{
public:
  /// Fills Params (in (0, 1)) and Sizes of the split points of a-b. False when
  /// that would take more than 10 million nodes.
  bool split(Vec2 a, Vec2 b, double ha, double hb, const SizeField& field, bool halfShift = false);
  /// As split, for segment sg from a to b: a guard at either end is left
  /// whole, with one node where it ends, and the rest is split.
  bool split(const Segment& sg, Vec2 a, Vec2 b, double ha, double hb, const SizeField& field);

  std::vector<double> Params;
  std::vector<double> Sizes;

private:
  // The size at a + t (b - a): the end sizes interpolated, limited by the field.
  static double sizeAlong(Vec2 a, Vec2 b, double ha, double hb, const SizeField& field, double t);

  std::vector<double> Cumulative; // integral of 1/h up to each step
  std::vector<double> Steps;      // the steps' parameters
};

/// Puts the used input points into `result` (InputToMesh, Points, Sizes,
/// Markers), then splits every segment by `field`; chains[k] gets segment k's
/// nodes from U to V. Returns an error, or an empty string.
std::string splitBoundary(const BoundaryInput& in, const MesherOptions& options,
  const CheckedBoundary& boundary, const BoundarySources& sources, const SizeField& field,
  MeshResult& result, std::vector<std::vector<std::int32_t>>& chains);
/// Each boundary node's size becomes at most the mean length of its boundary edges.
void limitSizesToSpacing(const std::vector<std::vector<std::int32_t>>& chains, MeshResult& result);
InitialFront initialFront(const CheckedBoundary& boundary, const LoopNesting& nesting,
  const std::vector<std::vector<std::int32_t>>& chains);

/// The interior size field: every boundary node and the control points.
SizeField interiorField(const BoundaryInput& in, const MeshResult& result, double gradation,
  const BoundarySources& sources);
/// Floors under `field` next to kept edges much longer than their end sizes,
/// with a warning in `result`.
void addKeptEdgeFloors(const CheckedBoundary& boundary, const MesherOptions& options,
  const std::vector<std::vector<std::int32_t>>& chains, SizeField& field, MeshResult& result);

/// Per input point: the smallest sector between neighbouring input edges
/// there inside the domain, in degrees (360 away from the input's vertices);
/// domainLeft tells, per loop, whether the domain lies left of its edges.
std::vector<double> inputCornerDegrees(const BoundaryInput& in, const std::vector<char>& domainLeft);
/// The input corners' angles at the mesh points, in degrees (360 away from
/// the input's vertices), for angleBarWarning.
std::vector<double> cornerAngles(const BoundaryInput& in, const std::vector<double>& area,
  const std::vector<int>& depth, const std::vector<std::int32_t>& inputToMesh, std::size_t nPoints);
/// The angle bar of a triangle: 30 degrees, or half the corner's angle at a
/// vertex that is an input corner sharper than 60 (`corner` as cornerAngles
/// gives it; points beyond its end are not corners).
double triangleBar(const std::vector<double>& corner, const std::array<std::int32_t, 3>& t);
/// Splits the longest inner edge of the triangles below the bar and settles
/// the new points with one more post-pass round, while that helps (see
/// BarMends.cxx). The first boundaryNodes nodes and boundaryFaces stay, and
/// so do the sharp corners' fans: each a corner node and the position of the
/// fan point joined to it. False when `progress` asked to stop (the mesh is
/// valid then, but not mended).
bool mendBarMisses(const std::vector<double>& corner, const SizeField& field,
  std::size_t boundaryNodes, const std::vector<std::array<std::int32_t, 2>>& boundaryFaces,
  const std::vector<std::pair<std::int32_t, Vec2>>& fans, const std::vector<Vec2>& slide,
  const std::function<bool(double)>& progress, MeshResult& result);
/// A warning naming the worst triangle below the angle bar, or an empty string.
std::string angleBarWarning(const std::vector<double>& corner, const MeshResult& mesh);

} // namespace mesher
} // namespace arm
