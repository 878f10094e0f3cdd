// The size fields of generateMesh: the boundary's field from the input's
// vertices and control points (capped by narrow gaps later, see GapPass.cxx),
// and the interior field from the split boundary's nodes, with floors next to
// kept edges much longer than the sizes asked.
#include "Common/Frame.h"
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <sstream>

namespace arm
{
namespace mesher
{

std::string boundarySources(const BoundaryInput& in, const MesherOptions& options,
  const CheckedBoundary& boundary, BoundarySources& sources)
{
  const std::vector<Vec2>& pts = in.Points;
  const bool hasSizes = !in.Sizes.empty();
  const std::vector<std::int32_t>& usedIds = boundary.UsedIds;
  Vec2 lo = pts[usedIds[0]];
  Vec2 hi = lo;
  for (std::int32_t id : usedIds)
  {
    lo = { std::min(lo.x, pts[id].x), std::min(lo.y, pts[id].y) };
    hi = { std::max(hi.x, pts[id].x), std::max(hi.y, pts[id].y) };
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  sources.Extent = extent;

  // An input vertex stays, so the mesh next to it can be no coarser than its
  // shortest input edge: its size is at most that edge's length (a short edge
  // at the bottom of a thin slot, a small step in a wall), and the field grades
  // away from there.
  std::vector<double> shortestEdge(pts.size(), HUGE_VAL);
  for (const Segment& sg : boundary.Segments)
  {
    const double len = dist(pts[sg.U], pts[sg.V]);
    shortestEdge[sg.U] = std::min(shortestEdge[sg.U], len);
    shortestEdge[sg.V] = std::min(shortestEdge[sg.V], len);
  }
  sources.InputSize.resize(pts.size());
  for (std::size_t id = 0; id < pts.size(); ++id)
  {
    const double h = hasSizes ? in.Sizes[id] : options.TargetSize;
    sources.InputSize[id] = std::min(h, shortestEdge[id]);
  }
  sources.HMax = hasSizes ? 0.0 : options.TargetSize;
  for (std::int32_t id : usedIds)
  {
    sources.Points.push_back(pts[id]);
    sources.Sizes.push_back(sources.InputSize[id]);
    sources.HMax = std::max(sources.HMax, hasSizes ? in.Sizes[id] : options.TargetSize);
  }
  for (std::size_t i = 0; i < in.ControlPoints.size(); ++i)
  {
    sources.Points.push_back(in.ControlPoints[i]);
    sources.Sizes.push_back(in.ControlSizes[i]);
  }
  if (!hasSizes && options.TargetSize > extent)
  {
    std::ostringstream msg;
    msg << "the target size " << userLength(options.TargetSize)
        << " is larger than the domain, which spans " << userLength(extent);
    return msg.str();
  }
  if (!in.BackgroundTriangles.empty())
  {
    const std::string bad = checkBackground(in);
    if (!bad.empty())
    {
      return bad;
    }
    sources.Background = std::make_shared<const BackgroundSizes>(
      in.BackgroundPoints, in.BackgroundTriangles, in.BackgroundPointSizes);
  }
  return {};
}

SizeField boundaryField(const BoundarySources& sources, double gradation)
{
  SizeField field(sources.Points, sources.Sizes, gradation, sources.HMax);
  field.setBackground(sources.Background);
  return field;
}

SizeField interiorField(const BoundaryInput& in, const MeshResult& result, double gradation,
  const BoundarySources& sources)
{
  std::vector<Vec2> nodePoints = result.Points;
  std::vector<double> nodeSizes = result.Sizes;
  nodePoints.insert(nodePoints.end(), in.ControlPoints.begin(), in.ControlPoints.end());
  nodeSizes.insert(nodeSizes.end(), in.ControlSizes.begin(), in.ControlSizes.end());
  SizeField field(std::move(nodePoints), std::move(nodeSizes), gradation, sources.HMax);
  field.setBackground(sources.Background);
  return field;
}

// An input edge that stays whole (kept boundary vertices, or a loop kept as
// it is) although it is much longer than the sizes at its ends carries
// triangles as long as itself, so next to it the field may not go below its
// length: a floor source of that size at its mid-point (see SizeField.h).
// The field then grades down to the sizes asked away from the edge. Without
// it the front builds slivers on such an edge, or cannot close next to it.
void addKeptEdgeFloors(const CheckedBoundary& boundary, const MesherOptions& options,
  const std::vector<std::vector<std::int32_t>>& chains, SizeField& field, MeshResult& result)
{
  const std::vector<Segment>& segs = boundary.Segments;
  std::vector<Vec2> floorPoints;
  std::vector<double> floorSizes;
  std::size_t longest = 0;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    if (chains[k].size() != 2 || !(options.KeepBoundaryVertices || segs[k].Keep))
    {
      continue;
    }
    const Vec2 a = result.Points[chains[k][0]];
    const Vec2 b = result.Points[chains[k][1]];
    const double len = dist(a, b);
    if (len > KeptEdgeFloorRatio * std::min(result.Sizes[chains[k][0]], result.Sizes[chains[k][1]]))
    {
      if (floorSizes.empty() || len > floorSizes[longest])
      {
        longest = floorSizes.size();
      }
      floorPoints.push_back(0.5 * (a + b));
      floorSizes.push_back(len);
    }
  }
  if (!floorPoints.empty())
  {
    std::ostringstream msg;
    msg << floorPoints.size() << " kept input edge" << (floorPoints.size() == 1 ? " is" : "s are")
        << " longer than " << KeptEdgeFloorRatio
        << " times the sizes asked at their ends (the longest, " << userLength(floorSizes[longest])
        << " long, has its mid-point at " << where(floorPoints[longest])
        << "): the mesh next to them is as coarse as those edges and grades down to the sizes "
           "asked away from them";
    result.Warnings.add(Notice::KeptEdgeFloor, msg.str());
    field.setFloor(std::move(floorPoints), std::move(floorSizes));
    for (std::size_t v = 0; v < result.Points.size(); ++v)
    {
      result.Sizes[v] = std::max(result.Sizes[v], field.floorAt(result.Points[v]));
    }
  }
}

} // namespace mesher
} // namespace arm
