// generateMesh as a pipeline of stages, each in a file of its own (see
// MesherStages.h): check the input, nest the loops, build the size field,
// guard the sharp corners, the narrow gap pass, split the boundary, advance
// the front, optimize, and judge the angle bar. The mesher works in a local
// frame (see Frame.h) and delivers the mesh in the user's coordinates.
#include "Meshing/Mesher2D.h"

#include "Common/Frame.h"
#include "Common/MemoryBudget.h"
#include "Meshing/Optimizer/MeshOptimizer.h"
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace arm
{
namespace mesher
{
namespace
{

// The caller's progress callback for a part of the work spanning [from, to].
std::function<bool(double)> progressPart(const MesherOptions& options, double from, double to)
{
  if (!options.Front.Progress)
  {
    return {};
  }
  return [&options, from, to](double fraction) {
    return options.Front.Progress(from + (to - from) * fraction);
  };
}

// With the post-pass the front reports the first 85% of the progress and the
// post-pass the rest, about the post-pass's share of the time.
double frontShare(const MesherOptions& options)
{
  return options.OptimizePasses > 0 ? 0.85 : 1.0;
}

// The front's options: the caller's, and with OptimizePasses = 0 the rules of
// the front alone (no flips will mend its defects).
FrontOptions frontOptionsFor(const MesherOptions& options)
{
  FrontOptions frontOptions =
    options.OptimizePasses == 0 ? options.Front.frontAlone() : options.Front;
  frontOptions.Progress = progressPart(options, 0.0, frontShare(options));
  return frontOptions;
}

// Runs the front from the split boundary in `result` and puts its mesh there;
// `fanEdges` gets the edges of the corners' fans. Returns an error, or an
// empty string, and the front's outcome in `code`.
std::string advanceTheFront(Outcome& code, const MesherOptions& options, const InitialFront& initial,
  const std::vector<std::array<std::int32_t, 3>>& corners, const SizeField& field,
  const UnresolvedGap& gap, MeshResult& result, std::vector<std::array<std::int32_t, 2>>& fanEdges)
{
  FrontResult front = advanceFront(std::move(result.Points), std::move(result.Sizes),
    initial.FrontFaces, field, result.DomainArea, frontOptionsFor(options), initial.HoleFaces,
    corners);
  code = front.Code;
  if (!front.Ok)
  {
    // The front's failure next to a gap left to it names the gap and the
    // size that would have the gap resolved instead.
    return front.Error + unresolvedGapAdvice(gap);
  }
  result.Points = std::move(front.Points);
  result.Sizes = std::move(front.Sizes);
  result.Triangles = std::move(front.Triangles);
  result.Markers.resize(result.Points.size(), -1);
  fanEdges = std::move(front.FanEdges);
  return {};
}

// The post-pass: corner splits, optimizeMesh, then the mends of the angle bar. Boundary nodes stay (or
// slide along their input edge); boundary faces and the fans' edges are
// never flipped. Returns an error, or an empty string.
std::string optimize(const BoundaryInput& in, const MesherOptions& options,
  const CheckedBoundary& boundary, const std::vector<std::vector<std::int32_t>>& chains,
  const InitialFront& initial, const std::vector<std::array<std::int32_t, 2>>& fanEdges,
  std::size_t boundaryNodes, const SizeField& field, const std::vector<double>& corner,
  MeshResult& result)
{
  const std::vector<Segment>& segs = boundary.Segments;
  // Right-angled corners get two triangles (see splitCornerTriangles), but
  // not where a side is an edge kept whole.
  std::vector<std::array<std::int32_t, 2>> keptEdges;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    if (chains[k].size() == 2 && (options.KeepBoundaryVertices || segs[k].Keep))
    {
      keptEdges.push_back({ chains[k][0], chains[k][1] });
    }
  }
  // The fans at sharp corners stay as the front made them (see
  // CornerFans.cxx): the post-pass, which judges each triangle by
  // its smallest angle, would move their points toward the corner (see
  // docs/design.md, "Sharp corners"). Their points stay and their edges to
  // the corner are fixed, so a fan's triangles keep their thin angle there,
  // as a corner's own.
  std::vector<std::array<std::int32_t, 2>> fixedEdges = initial.Faces;
  fixedEdges.insert(fixedEdges.end(), fanEdges.begin(), fanEdges.end());
  splitCornerTriangles(result.Points, result.Triangles, result.Sizes,
    [&field](Vec2 x) { return field(x); }, boundaryNodes, fixedEdges, keptEdges);
  result.Markers.resize(result.Points.size(), -1);
  std::vector<char> fixedNodes(result.Points.size(), 0);
  std::fill(fixedNodes.begin(), fixedNodes.begin() + static_cast<std::ptrdiff_t>(boundaryNodes), 1);
  for (const auto& e : fanEdges)
  {
    fixedNodes[e[1]] = 1;
  }
  // Nodes that split an input edge may slide along it; input vertices stay.
  std::vector<Vec2> slide(boundaryNodes, Vec2{ 0.0, 0.0 });
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Vec2 d = in.Points[segs[k].V] - in.Points[segs[k].U];
    const double len = norm(d);
    for (std::size_t i = 1; i + 1 < chains[k].size(); ++i)
    {
      slide[chains[k][i]] = (1.0 / len) * d;
    }
  }
  std::vector<std::pair<std::int32_t, Vec2>> fans;
  for (const auto& e : fanEdges)
  {
    fans.push_back({ e[0], result.Points[e[1]] });
  }
  const OptimizeStats stats = optimizeMesh(result.Points, result.Triangles, result.Sizes,
    [&field](Vec2 x) { return field(x); }, fixedNodes, fixedEdges, options.OptimizePasses, slide,
    progressPart(options, frontShare(options), 1.0));
  if (stats.Aborted)
  {
    return abortedMessage();
  }
  if (!mendBarMisses(corner, field, boundaryNodes, initial.Faces, fans, slide,
        progressPart(options, 1.0, 1.0), result))
  {
    return abortedMessage();
  }
  // Only interior nodes (marker -1) were removed, or added by the mends.
  result.Markers.resize(result.Points.size(), -1);
  // Moved nodes: the size reported is the field's where the node ended up.
  for (std::size_t i = boundaryNodes; i < result.Points.size(); ++i)
  {
    result.Sizes[i] = field(result.Points[i]);
  }
  return {};
}

} // namespace

// generateMesh in the frame it chose: the input's coordinates and lengths
// are local ones here. `cornerAngle` gets the input corners' angles at the mesh
// points (see cornerAngles).
// The checks every mesh starts with (validateBoundary runs them alone): the
// input, the loops' nesting, the sources of the sizes, and the memory. Fills
// the stages' data and returns Ok, or the failure.
MeshResult checkStages(const BoundaryInput& in, const MesherOptions& options,
  CheckedBoundary& boundary, LoopNesting& nesting, BoundarySources& sources)
{
  std::string error = checkInput(in, options, boundary);
  error = error.empty() ? nestLoops(in, boundary, nesting) : error;
  error = error.empty() ? boundarySources(in, options, boundary, sources) : error;
  if (!error.empty())
  {
    return fail(error);
  }
  // No size exceeds the largest source's, so the domain needs about this
  // many triangles or more (equilateral ones of that side; 0.8 for edges
  // somewhat longer than their sizes): refused here, before the boundary or
  // the front allocate (the gap pass only lowers sizes).
  const double largest = boundaryField(sources, options.Gradation).maxSize();
  const double fewestTriangles =
    0.8 * nesting.DomainArea / (std::sqrt(3.0) / 4.0 * largest * largest);
  error = meshMemoryRefusal(
    fewestTriangles, availableMemoryBytes(), "the sizes (Target Size, the size array)");
  if (!error.empty())
  {
    return fail(error, Outcome::TooLarge);
  }
  MeshResult ok;
  ok.Ok = true;
  return ok;
}

MeshResult generateMeshInFrame(
  const BoundaryInput& in, const MesherOptions& options, std::vector<double>& cornerAngle)
{
  CheckedBoundary boundary;
  LoopNesting nesting;
  BoundarySources sources;
  MeshResult checked = checkStages(in, options, boundary, nesting, sources);
  if (!checked.Ok)
  {
    return checked;
  }
  SizeField field = boundaryField(sources, options.Gradation);
  std::string error;

  // Sharp corners get guards, then narrow gaps cap the sizes; not with kept
  // vertices, where no edge can follow a gap.
  std::vector<SharpCornerAt> sharpCorners;
  UnresolvedGap gap;
  if (!options.KeepBoundaryVertices)
  {
    sharpCorners = guardSharpCorners(in.Points, boundary.Segments, boundary.LoopCount, nesting.Area,
      nesting.Depth, sources.InputSize,
      options.OptimizePasses == 0 ? SharpCorner : SharpCornerBothSides);
    error = narrowGapPass(in, options, boundary, nesting, sources, field, gap);
    if (!error.empty())
    {
      return fail(error);
    }
  }
  if (!(field.minSize() > 1e-9 * sources.Extent))
  {
    return fail("the smallest size is below 1e-9 of the domain's extent");
  }

  MeshResult result;
  result.DomainArea = nesting.DomainArea;
  result.Warnings.add(Notice::UnresolvedGap, unresolvedGapWarning(gap));
  std::vector<std::vector<std::int32_t>> chains; // per segment, its nodes from U to V
  error = splitBoundary(in, options, boundary, sources, field, result, chains);
  if (!error.empty())
  {
    return fail(error);
  }
  limitSizesToSpacing(chains, result);
  const InitialFront initial = initialFront(boundary, nesting, chains);
  SizeField interior = interiorField(in, result, options.Gradation, sources);
  addKeptEdgeFloors(boundary, options, chains, interior, result);

  const std::size_t boundaryNodes = result.Points.size();
  std::vector<std::array<std::int32_t, 2>> fanEdges;
  Outcome frontCode = Outcome::Ok;
  error = advanceTheFront(frontCode, options, initial,
    frontCorners(sharpCorners, chains, result.InputToMesh), interior, gap, result, fanEdges);
  if (!error.empty())
  {
    return fail(error, frontCode);
  }
  if (options.OptimizePasses > 0)
  {
    const std::vector<double> corner =
      cornerAngles(in, nesting.Area, nesting.Depth, result.InputToMesh, boundaryNodes);
    error = optimize(
      in, options, boundary, chains, initial, fanEdges, boundaryNodes, interior, corner, result);
    if (!error.empty())
    {
      return fail(error, Outcome::Aborted); // the post-pass fails only when aborted
    }
  }
  cornerAngle =
    cornerAngles(in, nesting.Area, nesting.Depth, result.InputToMesh, result.Points.size());
  result.Ok = true;
  return result;
}

} // namespace mesher

namespace
{
// The frame for the input's used points, or the identity where the input is
// bad (the checks then name its own values) or empty.
Frame inputFrame(const BoundaryInput& in, const MesherOptions& options)
{
  const std::int32_t n = static_cast<std::int32_t>(in.Points.size());
  bool any = false;
  Vec2 lo{ HUGE_VAL, HUGE_VAL };
  Vec2 hi{ -HUGE_VAL, -HUGE_VAL };
  auto take = [&](const std::vector<std::int32_t>& ids) {
    for (std::int32_t id : ids)
    {
      if (id < 0 || id >= n || !std::isfinite(in.Points[id].x) || !std::isfinite(in.Points[id].y))
      {
        return false;
      }
      lo = { std::min(lo.x, in.Points[id].x), std::min(lo.y, in.Points[id].y) };
      hi = { std::max(hi.x, in.Points[id].x), std::max(hi.y, in.Points[id].y) };
      any = true;
    }
    return true;
  };
  for (const auto& loop : in.Loops)
  {
    if (!take(loop))
    {
      return {};
    }
  }
  for (const auto& line : in.Constraints)
  {
    if (!take(line))
    {
      return {};
    }
  }
  auto finitePositive = [](double h) { return h > 0.0 && std::isfinite(h); };
  bool sizesOk = finitePositive(options.TargetSize) &&
    (in.Sizes.empty() || in.Sizes.size() == in.Points.size()) &&
    in.ControlSizes.size() == in.ControlPoints.size();
  for (double h : in.Sizes)
  {
    sizesOk = sizesOk && finitePositive(h);
  }
  for (std::size_t i = 0; i < in.ControlPoints.size() && sizesOk; ++i)
  {
    sizesOk = finitePositive(in.ControlSizes[i]) && std::isfinite(in.ControlPoints[i].x) &&
      std::isfinite(in.ControlPoints[i].y);
  }
  if (!any || !sizesOk)
  {
    return {};
  }
  return frameFor(lo, hi);
}

// The input and options in the frame the mesher works in.
void toFrame(const BoundaryInput& in, const MesherOptions& options, Frame& frame,
  BoundaryInput& local, MesherOptions& localOptions)
{
  frame = inputFrame(in, options);
  local = in;
  for (Vec2& p : local.Points)
  {
    p = frame.toLocal(p);
  }
  for (Vec2& p : local.ControlPoints)
  {
    p = frame.toLocal(p);
  }
  for (double& h : local.Sizes)
  {
    h /= frame.Scale;
  }
  for (double& h : local.ControlSizes)
  {
    h /= frame.Scale;
  }
  for (Vec2& p : local.BackgroundPoints)
  {
    p = frame.toLocal(p);
  }
  for (double& h : local.BackgroundPointSizes)
  {
    h /= frame.Scale;
  }
  localOptions = options;
  localOptions.TargetSize /= frame.Scale;
}
} // namespace

MeshResult generateMesh(const BoundaryInput& in, const MesherOptions& options)
{
  Frame frame;
  BoundaryInput local;
  MesherOptions localOptions;
  toFrame(in, options, frame, local, localOptions);
  const FrameScope scope(frame);
  std::vector<double> cornerAngle;
  MeshResult result = mesher::generateMeshInFrame(local, localOptions, cornerAngle);
  if (!result.Ok)
  {
    return result;
  }
  for (Vec2& p : result.Points)
  {
    p = frame.toUser(p);
  }
  // The input's own vertices keep their coordinates to the last bit.
  for (std::size_t i = 0; i < result.InputToMesh.size(); ++i)
  {
    if (result.InputToMesh[i] >= 0)
    {
      result.Points[result.InputToMesh[i]] = in.Points[i];
    }
  }
  for (double& h : result.Sizes)
  {
    h *= frame.Scale;
  }
  result.DomainArea *= frame.Scale * frame.Scale;
  // The angle bar is judged in the user's coordinates, where the mesh is
  // delivered (far from the origin their rounding moves angles by 1e-9 degrees).
  result.Warnings.add(Notice::AngleBar, mesher::angleBarWarning(cornerAngle, result));
  return result;
}

double automaticTargetSize(const BoundaryInput& in)
{
  Vec2 lo{ HUGE_VAL, HUGE_VAL }, hi{ -HUGE_VAL, -HUGE_VAL };
  for (const auto* lines : { &in.Loops, &in.Constraints })
  {
    for (const auto& line : *lines)
    {
      for (std::int32_t id : line)
      {
        if (id < 0 || static_cast<std::size_t>(id) >= in.Points.size())
        {
          continue; // generateMesh names the bad index
        }
        const Vec2& p = in.Points[id];
        lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
        hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
      }
    }
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  return extent > 0.0 && std::isfinite(extent) ? extent / 20.0 : 1.0;
}

MeshResult validateBoundary(const BoundaryInput& in, const MesherOptions& options)
{
  Frame frame;
  BoundaryInput local;
  MesherOptions localOptions;
  toFrame(in, options, frame, local, localOptions);
  const FrameScope scope(frame);
  mesher::CheckedBoundary boundary;
  mesher::LoopNesting nesting;
  mesher::BoundarySources sources;
  return mesher::checkStages(local, localOptions, boundary, nesting, sources);
}

} // namespace arm
