// Boundary splitting for generateMesh: each input segment is split so that
// its edge lengths follow the size field, guards at sharp corners are left
// whole, and the split boundary becomes the front's initial faces.
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <cmath>

namespace arm
{
namespace mesher
{

const char* const TooManyBoundaryNodes =
  "the boundary would need more than ten million nodes; check the sizes";

bool SegmentSplitter::split(
  Vec2 a, Vec2 b, double ha, double hb, const SizeField& field, bool halfShift)
{
  this->Params.clear();
  this->Sizes.clear();
  const double len = dist(a, b);
  // The size along the segment is at most the larger end size, so it needs
  // at least len / max(ha, hb) edges; the march below (five steps an edge at
  // least) would stop at its bound after seconds of field queries.
  if (len > 1e7 * std::max(ha, hb))
  {
    return false;
  }
  auto sizeAt = [&](double t) { return sizeAlong(a, b, ha, hb, field, t); };
  this->Cumulative.assign(1, 0.0);
  this->Steps.assign(1, 0.0);
  double t = 0.0;
  while (t < 1.0)
  {
    const double step = std::min(1.0 - t, 0.2 * sizeAt(t) / len);
    const double tm = t + 0.5 * step;
    t = (1.0 - t - step <= 1e-12) ? 1.0 : t + step;
    this->Cumulative.push_back(this->Cumulative.back() + step * len / sizeAt(tm));
    this->Steps.push_back(t);
    if (this->Cumulative.size() > 50000000)
    {
      return false;
    }
  }
  const double total = this->Cumulative.back();
  const auto n = static_cast<std::size_t>(std::max(1.0, std::round(total)));
  // Shifted by half an edge, the nodes sit at 1.5, 2.5, ... n - 1.5 edges:
  // end edges of half a step would make 27-degree triangles with the
  // facing wall's end node, edges of one and a half make 45-degree ones.
  const bool shifted = halfShift && n >= 3;
  std::size_t j = 0;
  for (std::size_t i = shifted ? 2 : 1; i < n; ++i)
  {
    const double target = total * (static_cast<double>(i) - (shifted ? 0.5 : 0.0)) / static_cast<double>(n);
    while (this->Cumulative[j + 1] < target)
    {
      ++j;
    }
    const double w = (target - this->Cumulative[j]) / (this->Cumulative[j + 1] - this->Cumulative[j]);
    const double tt = this->Steps[j] + w * (this->Steps[j + 1] - this->Steps[j]);
    this->Params.push_back(tt);
    this->Sizes.push_back(sizeAt(tt));
  }
  return true;
}

bool SegmentSplitter::split(
  const Segment& sg, Vec2 a, Vec2 b, double ha, double hb, const SizeField& field)
{
  if (sg.GuardU <= 0.0 && sg.GuardV <= 0.0)
  {
    return this->split(a, b, ha, hb, field, sg.HalfShift);
  }
  const double len = dist(a, b);
  const double t0 = sg.GuardU / len;
  const double t1 = 1.0 - sg.GuardV / len;
  const double h0 = sizeAlong(a, b, ha, hb, field, t0);
  const double h1 = sizeAlong(a, b, ha, hb, field, t1);
  std::vector<double> params;
  std::vector<double> sizes;
  if (t0 > 0.0)
  {
    params.push_back(t0);
    sizes.push_back(h0);
  }
  if (t1 - t0 > 1e-9)
  {
    const Vec2 a0 = a + t0 * (b - a);
    if (!this->split(a0, a + t1 * (b - a), h0, h1, field, sg.HalfShift))
    {
      return false;
    }
    for (std::size_t i = 0; i < this->Params.size(); ++i)
    {
      params.push_back(t0 + this->Params[i] * (t1 - t0));
      sizes.push_back(this->Sizes[i]);
    }
    if (t1 < 1.0)
    {
      params.push_back(t1);
      sizes.push_back(h1);
    }
  }
  this->Params = std::move(params);
  this->Sizes = std::move(sizes);
  return true;
}

double SegmentSplitter::sizeAlong(
  Vec2 a, Vec2 b, double ha, double hb, const SizeField& field, double t)
{
  return std::min(ha + (hb - ha) * t, field(a + t * (b - a)));
}

std::string splitBoundary(const BoundaryInput& in, const MesherOptions& options,
  const CheckedBoundary& boundary, const BoundarySources& sources, const SizeField& field,
  MeshResult& result, std::vector<std::vector<std::int32_t>>& chains)
{
  const std::vector<Vec2>& pts = in.Points;
  const std::vector<Segment>& segs = boundary.Segments;
  result.InputToMesh.assign(pts.size(), -1);
  for (std::int32_t id : boundary.UsedIds)
  {
    result.InputToMesh[id] = static_cast<std::int32_t>(result.Points.size());
    result.Points.push_back(pts[id]);
    result.Sizes.push_back(std::min(sources.InputSize[id], field(pts[id])));
    result.Markers.push_back(boundary.LoopOf[id] >= 0 ? boundary.LoopOf[id] : -2);
  }

  // Split each segment so that edge lengths follow the size, interpolated
  // between the end sizes and limited by the field: n = round(integral of 1/h).
  chains.assign(segs.size(), {});
  SegmentSplitter splitter;
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const Segment& s = segs[k];
    const std::int32_t mu = result.InputToMesh[s.U];
    const std::int32_t mv = result.InputToMesh[s.V];
    if (result.Markers[mu] == -2)
    {
      result.Markers[mu] = s.Owner;
    }
    if (result.Markers[mv] == -2)
    {
      result.Markers[mv] = s.Owner;
    }
    chains[k] = { mu };
    if (!options.KeepBoundaryVertices && !s.Keep)
    {
      const Vec2 a = pts[s.U];
      const Vec2 b = pts[s.V];
      if (!splitter.split(s, a, b, result.Sizes[mu], result.Sizes[mv], field))
      {
        return TooManyBoundaryNodes;
      }
      for (std::size_t i = 0; i < splitter.Params.size(); ++i)
      {
        chains[k].push_back(static_cast<std::int32_t>(result.Points.size()));
        result.Points.push_back(a + splitter.Params[i] * (b - a));
        result.Sizes.push_back(splitter.Sizes[i]);
        result.Markers.push_back(s.Owner);
      }
    }
    chains[k].push_back(mv);
  }
  return {};
}

// Input vertices stay where they are, so where they are closer together than
// the size asks, the boundary's own spacing is the size there: each boundary
// node takes at most the mean length of its boundary edges, and the interior
// field grades away from that (a cosine-spaced airfoil's trailing edge).
void limitSizesToSpacing(const std::vector<std::vector<std::int32_t>>& chains, MeshResult& result)
{
  std::vector<double> lengthSum(result.Points.size(), 0.0);
  std::vector<int> edgeCount(result.Points.size(), 0);
  for (const auto& chain : chains)
  {
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    {
      const double len = dist(result.Points[chain[i]], result.Points[chain[i + 1]]);
      for (std::int32_t v : { chain[i], chain[i + 1] })
      {
        lengthSum[v] += len;
        ++edgeCount[v];
      }
    }
  }
  for (std::size_t v = 0; v < result.Points.size(); ++v)
  {
    if (edgeCount[v] > 0)
    {
      result.Sizes[v] = std::min(result.Sizes[v], lengthSum[v] / edgeCount[v]);
    }
  }
}

InitialFront initialFront(const CheckedBoundary& boundary, const LoopNesting& nesting,
  const std::vector<std::vector<std::int32_t>>& chains)
{
  const std::vector<Segment>& segs = boundary.Segments;
  const std::int32_t nLoops = boundary.LoopCount;
  const std::vector<double>& area = nesting.Area;
  const std::vector<int>& depth = nesting.Depth;
  InitialFront initial;
  auto& faces = initial.Faces;
  auto& frontFaces = initial.FrontFaces;
  auto& holeFaces = initial.HoleFaces;
  holeFaces.resize(nLoops);
  for (std::size_t k = 0; k < segs.size(); ++k)
  {
    const auto& chain = chains[k];
    const Segment& s = segs[k];
    bool forward = true;
    bool backward = false;
    if (s.Owner < nLoops)
    {
      forward = domainLeftOf(area, depth, s.Owner);
      backward = !forward;
    }
    else
    {
      backward = true;
    }
    auto& to = s.Owner < nLoops && depth[s.Owner] % 2 == 1 ? holeFaces[s.Owner] : frontFaces;
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    {
      if (forward)
      {
        faces.push_back({ chain[i], chain[i + 1] });
        to.push_back(faces.back());
      }
      if (backward)
      {
        faces.push_back({ chain[i + 1], chain[i] });
        to.push_back(faces.back());
      }
    }
  }
  return initial;
}

} // namespace mesher
} // namespace arm
