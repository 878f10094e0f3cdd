#include "Adaptation/PatchRemesher.h"

#include "Adaptation/PatchesApart.h"

#include "Location/SimplexLocator.h"
#include "Meshing/Sizes/BackgroundSizes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace arm
{
namespace
{
std::uint64_t directed(std::int32_t a, std::int32_t b)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

std::string where(Vec2 p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}
// Where a point of the mesher's input comes from: an input point (From =
// To, T = 0) or a point on the input edge From-To at T.
struct InputOrigin
{
  std::int32_t From = -1;
  std::int32_t To = -1;
  double T = 0.0;
};

// Drops vertices of the patch's loops on the mesh's own boundary where the
// new sizes are coarser than their spacing, so a patch can coarsen the
// boundary (see PatchInput::FeatureAngle); the edges left are split by the
// mesher. A vertex stays where the boundary turns by more than the feature
// angle, where the markers change, where a kept triangle uses it, or where
// dropping it would make an edge longer than the new sizes at the ends of
// the chord and at the vertex; a loop keeps at least three vertices.
// `local` maps input points to the mesher's input (-1 for a dropped vertex).
// Relative distance from a chord below which boundary vertices count as on
// it: the rounding of points split off a straight edge, far below any area
// the tests resolve.
constexpr double StraightTolerance = 1e-12;
constexpr std::size_t StraightRun = 4096;

void coarsenOwnBoundary(const PatchInput& in, const std::vector<char>& usedByKept,
  BoundaryInput& boundary, std::vector<InputOrigin>& origin, std::vector<std::int32_t>& local)
{
  const double featureCos = std::cos(in.FeatureAngle * M_PI / 180.0);
  BoundaryInput out;
  std::vector<InputOrigin> outOrigin;
  std::fill(local.begin(), local.end(), -1);
  for (std::size_t l = 0; l < boundary.Loops.size(); ++l)
  {
    const auto& loop = boundary.Loops[l];
    const auto& kept = boundary.KeptLoopEdges[l];
    const std::size_t m = loop.size();
    std::vector<std::int32_t> id(m); // input point of each loop vertex
    for (std::size_t i = 0; i < m; ++i)
    {
      id[i] = origin[loop[i]].From;
    }
    std::vector<int> stays(m, 0); // 1 stays, 0 may go, -1 dropped
    for (std::size_t i = 0; i < m; ++i)
    {
      const std::size_t before = (i + m - 1) % m, after = (i + 1) % m;
      const Vec2 d1 = in.Points[id[i]] - in.Points[id[before]];
      const Vec2 d2 = in.Points[id[after]] - in.Points[id[i]];
      const bool turns = dot(d1, d2) < featureCos * norm(d1) * norm(d2);
      const bool markerChanges = !in.Markers.empty() &&
        (in.Markers[id[i]] != in.Markers[id[before]] || in.Markers[id[i]] != in.Markers[id[after]]);
      stays[i] = kept[before] || kept[i] || usedByKept[id[i]] || turns || markerChanges;
    }
    if (std::find(stays.begin(), stays.end(), 1) == stays.end())
    {
      stays[0] = 1;
    }
    // Greedy along each run between vertices that stay: a vertex goes while
    // the vertices from the last one kept to the next one lie on one line
    // (to rounding: the mesher then splits that edge by the sizes, as the
    // whole-domain step does), or, on a curve, while the chord from the last
    // vertex kept to the next one is no longer than the new sizes at the
    // three.
    std::size_t left = m;
    const std::size_t first = static_cast<std::size_t>(std::find(stays.begin(), stays.end(), 1) - stays.begin());
    std::size_t anchor = first;
    for (std::size_t s = 1; s < m; ++s)
    {
      const std::size_t i = (first + s) % m, after = (i + 1) % m;
      if (stays[i] || left <= 3)
      {
        anchor = i;
        continue;
      }
      const Vec2 a = in.Points[id[anchor]], b = in.Points[id[after]];
      const double h = std::min({ in.Sizes[id[anchor]], in.Sizes[id[i]], in.Sizes[id[after]] });
      // At most StraightRun vertices are checked against one chord, so a
      // long straight side costs linear time (one vertex stays per run).
      bool straight = (i + m - anchor) % m < StraightRun;
      for (std::size_t k = (anchor + 1) % m; k != after && straight; k = (k + 1) % m)
      {
        straight = std::fabs(cross(b - a, in.Points[id[k]] - a)) <= StraightTolerance * dist2(a, b);
      }
      if (straight || dist(a, b) <= h)
      {
        stays[i] = -1; // dropped
        --left;
      }
      else
      {
        anchor = i;
      }
    }
    std::vector<std::int32_t> newLoop;
    std::vector<char> newKept;
    for (std::size_t s = 0; s < m; ++s)
    {
      const std::size_t i = (first + s) % m;
      if (stays[i] < 0)
      {
        continue;
      }
      local[id[i]] = static_cast<std::int32_t>(out.Points.size());
      out.Points.push_back(in.Points[id[i]]);
      out.Sizes.push_back(boundary.Sizes[loop[i]]);
      outOrigin.push_back(origin[loop[i]]);
      newLoop.push_back(local[id[i]]);
      newKept.push_back(kept[i]); // dropped vertices only ever follow own edges
    }
    out.Loops.push_back(std::move(newLoop));
    out.KeptLoopEdges.push_back(std::move(newKept));
  }
  boundary.Points = std::move(out.Points);
  boundary.Sizes = std::move(out.Sizes);
  boundary.Loops = std::move(out.Loops);
  boundary.KeptLoopEdges = std::move(out.KeptLoopEdges);
  origin = std::move(outOrigin);
}
} // namespace

PatchResult remeshPatch(const PatchInput& in, MesherOptions options)
{
  PatchResult result;
  auto fail = [&result](const std::string& message, Outcome code = Outcome::BadInput) {
    result = PatchResult();
    result.Code = code;
    result.Error = message;
    return result;
  };
  const auto nPoints = static_cast<std::int32_t>(in.Points.size());
  if (in.Selected.size() != in.Triangles.size() || in.Sizes.size() != in.Points.size())
  {
    return fail("the selection needs one flag per triangle and the sizes one value per point");
  }

  // The selected triangles, counter-clockwise, and their directed edges.
  std::vector<std::array<std::int32_t, 3>> patch;
  std::vector<std::int32_t> patchSource; // input index of each
  for (std::size_t t = 0; t < in.Triangles.size(); ++t)
  {
    if (!in.Selected[t])
    {
      continue;
    }
    std::array<std::int32_t, 3> tri = in.Triangles[t];
    for (auto v : tri)
    {
      if (v < 0 || v >= nPoints)
      {
        return fail("triangle " + std::to_string(t) + " refers to a point that does not exist");
      }
      if (!(in.Sizes[v] > 0.0) || !std::isfinite(in.Sizes[v]))
      {
        std::ostringstream msg;
        msg << "the size at point " << v << " of the patch is " << in.Sizes[v]
            << "; sizes must be positive and finite";
        return fail(msg.str());
      }
    }
    const int o = orient(in.Points[tri[0]], in.Points[tri[1]], in.Points[tri[2]]);
    if (o == 0)
    {
      return fail("the patch holds a degenerate triangle at " + where(in.Points[tri[0]]));
    }
    if (o < 0)
    {
      std::swap(tri[1], tri[2]);
    }
    patch.push_back(tri);
    patchSource.push_back(static_cast<std::int32_t>(t));
  }
  if (patch.empty())
  {
    return fail("no triangle is selected");
  }
  // Directed edges of the kept triangles, counter-clockwise: a patch edge whose
  // twin is among them is an interface the new mesh must meet as it is.
  std::unordered_map<std::uint64_t, int> keptEdges;
  for (std::size_t t = 0; t < in.Triangles.size(); ++t)
  {
    if (in.Selected[t])
    {
      continue;
    }
    std::array<std::int32_t, 3> tri = in.Triangles[t];
    bool valid = true;
    for (auto v : tri)
    {
      valid = valid && v >= 0 && v < nPoints;
    }
    if (!valid)
    {
      return fail("triangle " + std::to_string(t) + " refers to a point that does not exist");
    }
    if (orient(in.Points[tri[0]], in.Points[tri[1]], in.Points[tri[2]]) < 0)
    {
      std::swap(tri[1], tri[2]);
    }
    for (int k = 0; k < 3; ++k)
    {
      keptEdges[directed(tri[k], tri[(k + 1) % 3])] = 1;
    }
  }
  std::unordered_map<std::uint64_t, int> edges;
  edges.reserve(3 * patch.size());
  for (const auto& tri : patch)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (++edges[directed(tri[k], tri[(k + 1) % 3])] > 1)
      {
        return fail("two selected triangles overlap at the edge from " +
          where(in.Points[tri[k]]) + " to " + where(in.Points[tri[(k + 1) % 3]]));
      }
    }
  }
  // The patch's boundary: directed edges whose twin is not in the patch, with
  // the patch on their left. Each boundary vertex must start exactly one.
  std::vector<std::int32_t> next(in.Points.size(), -1);
  std::vector<std::int32_t> boundaryVertices;
  for (const auto& tri : patch)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = tri[k];
      const std::int32_t b = tri[(k + 1) % 3];
      if (edges.count(directed(b, a)) != 0)
      {
        continue;
      }
      if (next[a] >= 0)
      {
        return fail("the patch meets itself at the single vertex " + where(in.Points[a]) +
          "; select or deselect a triangle there so that its boundary is simple loops",
          Outcome::MeetsItself);
      }
      next[a] = b;
      boundaryVertices.push_back(a);
    }
  }

  // Loops, with the boundary vertices numbered in the mesher's input.
  std::vector<std::int32_t> local(in.Points.size(), -1);
  BoundaryInput boundary;
  for (std::int32_t v : boundaryVertices)
  {
    if (local[v] >= 0)
    {
      continue;
    }
    std::vector<std::int32_t> loop;
    std::vector<char> kept;
    std::int32_t u = v;
    // Each step takes a new vertex (next[] is a permutation of the boundary
    // vertices), so the walk ends within boundaryVertices.size() steps.
    while (local[u] < 0)
    {
      local[u] = static_cast<std::int32_t>(boundary.Points.size());
      boundary.Points.push_back(in.Points[u]);
      boundary.Sizes.push_back(0.0); // set below from the boundary's spacing
      loop.push_back(local[u]);
      kept.push_back(keptEdges.count(directed(next[u], u)) != 0);
      u = next[u];
    }
    if (u != v)
    {
      return fail("the patch's boundary does not close at " + where(in.Points[v]));
    }
    boundary.Loops.push_back(std::move(loop));
    boundary.KeptLoopEdges.push_back(std::move(kept));
  }
  // Each mesher input point's origin; with a feature angle, the runs on the
  // mesh's own boundary split again.
  std::vector<InputOrigin> origin(boundary.Points.size());
  for (std::size_t v = 0; v < in.Points.size(); ++v)
  {
    if (local[v] >= 0)
    {
      origin[local[v]] = { static_cast<std::int32_t>(v), static_cast<std::int32_t>(v), 0.0 };
    }
  }
  if (in.FeatureAngle >= 0.0)
  {
    if (!in.Markers.empty() && in.Markers.size() != in.Points.size())
    {
      return fail("the markers need one value per point");
    }
    std::vector<char> usedByKept(in.Points.size(), 0);
    for (std::size_t t = 0; t < in.Triangles.size(); ++t)
    {
      if (!in.Selected[t])
      {
        for (std::int32_t v : in.Triangles[t])
        {
          usedByKept[v] = 1;
        }
      }
    }
    coarsenOwnBoundary(in, usedByKept, boundary, origin, local);
    boundaryVertices.clear();
    for (std::size_t v = 0; v < in.Points.size(); ++v)
    {
      if (local[v] >= 0)
      {
        boundaryVertices.push_back(static_cast<std::int32_t>(v));
      }
    }
  }
  // Interface edges cannot be split, so their spacing is the size there: a
  // node on one gets the mean length of its interface edges. Nodes only on the
  // mesh's own boundary, whose edges the mesher may split, get the new sizes.
  std::vector<char> onInterface(boundary.Points.size(), 0);
  {
    std::vector<double> lengthSum(boundary.Points.size(), 0.0);
    std::vector<int> count(boundary.Points.size(), 0);
    for (std::size_t l = 0; l < boundary.Loops.size(); ++l)
    {
      const auto& loop = boundary.Loops[l];
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        if (!boundary.KeptLoopEdges[l][i])
        {
          continue;
        }
        const std::int32_t a = loop[i];
        const std::int32_t b = loop[(i + 1) % loop.size()];
        const double len = dist(boundary.Points[a], boundary.Points[b]);
        for (std::int32_t w : { a, b })
        {
          lengthSum[w] += len;
          ++count[w];
        }
      }
    }
    for (std::int32_t v : boundaryVertices)
    {
      const std::int32_t b = local[v];
      onInterface[b] = count[b] > 0;
      boundary.Sizes[b] = count[b] > 0 ? lengthSum[b] / count[b] : in.Sizes[v];
    }
  }
  // The patch's inner points carry the new sizes inside it, raised where they
  // are finer than the gradation allows next to the kept boundary:
  //   h(x) >= h_b - (g - 1) |x - x_b|   for every boundary node b.
  // A bucket grid of the boundary nodes, cells as wide as the farthest reach
  // h_b / (g - 1), so only the 3 x 3 cells around a point can matter.
  const double slope = options.Gradation - 1.0;
  double reach = 0.0;
  Vec2 lo{ std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity() };
  for (std::size_t b = 0; b < boundary.Points.size(); ++b)
  {
    if (onInterface[b])
    {
      reach = std::max(reach, boundary.Sizes[b] / slope);
    }
    lo = { std::min(lo.x, boundary.Points[b].x), std::min(lo.y, boundary.Points[b].y) };
  }
  reach = reach > 0.0 ? reach : 1.0; // no interface: nothing to raise
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> buckets;
  auto cellOf = [&](Vec2 p) {
    return std::make_pair(static_cast<std::int64_t>(std::floor((p.x - lo.x) / reach)),
      static_cast<std::int64_t>(std::floor((p.y - lo.y) / reach)));
  };
  auto key = [](std::int64_t i, std::int64_t j) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) |
      static_cast<std::uint32_t>(j);
  };
  for (std::size_t b = 0; b < boundary.Points.size(); ++b)
  {
    if (!onInterface[b])
    {
      continue;
    }
    const auto c = cellOf(boundary.Points[b]);
    buckets[key(c.first, c.second)].push_back(static_cast<std::int32_t>(b));
  }
  std::vector<char> inner(in.Points.size(), 0);
  std::vector<double> innerSize(in.Points.size(), 1.0); // read only at the patch's points
  std::vector<std::int32_t> controlTriangle; // the patch triangle of each control point
  for (std::size_t t = 0; t < patch.size(); ++t)
  {
    const auto& tri = patch[t];
    for (auto v : tri)
    {
      if (local[v] >= 0 || inner[v])
      {
        continue;
      }
      inner[v] = 1;
      const Vec2 p = in.Points[v];
      double h = in.Sizes[v];
      const auto c = cellOf(p);
      for (std::int64_t i = c.first - 1; i <= c.first + 1; ++i)
      {
        for (std::int64_t j = c.second - 1; j <= c.second + 1; ++j)
        {
          const auto found = buckets.find(key(i, j));
          if (found == buckets.end())
          {
            continue;
          }
          for (std::int32_t b : found->second)
          {
            h = std::max(h, boundary.Sizes[b] - slope * dist(p, boundary.Points[b]));
          }
        }
      }
      innerSize[v] = h;
      // As cones too: they keep sizes asked without gradation graded.
      boundary.ControlPoints.push_back(p);
      boundary.ControlSizes.push_back(h);
      controlTriangle.push_back(static_cast<std::int32_t>(t));
    }
  }
  // The patch with these sizes is also the mesher's background, so the mesh
  // follows them between the points: its points inside with their raised
  // sizes, its boundary nodes with their spacing.
  for (std::int32_t v : boundaryVertices)
  {
    innerSize[v] = boundary.Sizes[local[v]];
  }
  boundary.BackgroundPoints = in.Points;
  boundary.BackgroundTriangles = patch;
  boundary.BackgroundPointSizes = std::move(innerSize);

  options.KeepBoundaryVertices = false; // only the interface edges stay whole
  // Several patches on several threads: each on its own (PatchesApart.h).
  MeshResult mesh;
  std::vector<std::int32_t> boundaryVertex(boundary.Points.size(), -1);
  for (std::size_t b = 0; b < origin.size(); ++b)
  {
    boundaryVertex[b] = origin[b].From == origin[b].To ? origin[b].From : -1;
  }
  result.Meshes = in.Threads == 1
    ? 0
    : meshPatchesApart(boundary, patch, boundaryVertex, controlTriangle, options, in.Threads, mesh);
  if (result.Meshes == 0)
  {
    result.Meshes = 1;
    mesh = generateMesh(boundary, options);
  }
  if (!mesh.Ok)
  {
    return fail("meshing the patch failed: " + mesh.Error, mesh.Code);
  }
  result.Warnings = mesh.Warnings;

  // Kept points: every input point but the patch's inner ones, in order.
  std::vector<std::int32_t> outIndex(in.Points.size(), -1);
  for (std::int32_t v = 0; v < nPoints; ++v)
  {
    if (!inner[v])
    {
      outIndex[v] = static_cast<std::int32_t>(result.Points.size());
      result.Points.push_back(in.Points[v]);
      result.Sizes.push_back(in.Sizes[v]);
      result.InputIndex.push_back(v);
      result.EdgeFrom.push_back(v);
      result.EdgeTo.push_back(v);
      result.EdgeT.push_back(0.0);
    }
  }
  // The mesh's nodes that are input points of the mesher (boundary nodes).
  std::vector<InputOrigin> nodeOrigin(mesh.Points.size());
  for (std::size_t b = 0; b < origin.size(); ++b)
  {
    if (mesh.InputToMesh[b] >= 0)
    {
      nodeOrigin[mesh.InputToMesh[b]] = origin[b];
    }
  }
  // The patch mesh's points: its boundary nodes are the input's, exactly.
  std::vector<std::int32_t> fromMesh(mesh.Points.size(), -1);
  for (std::int32_t v : boundaryVertices)
  {
    fromMesh[mesh.InputToMesh[local[v]]] = outIndex[v];
  }
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (fromMesh[i] < 0)
    {
      fromMesh[i] = static_cast<std::int32_t>(result.Points.size());
      result.Points.push_back(mesh.Points[i]);
      result.Sizes.push_back(mesh.Sizes[i]);
      result.InputIndex.push_back(-1);
      result.EdgeFrom.push_back(nodeOrigin[i].From);
      result.EdgeTo.push_back(nodeOrigin[i].To);
      result.EdgeT.push_back(nodeOrigin[i].T);
    }
  }
  for (std::size_t t = 0; t < in.Triangles.size(); ++t)
  {
    if (!in.Selected[t])
    {
      const auto& tri = in.Triangles[t];
      result.Triangles.push_back({ outIndex[tri[0]], outIndex[tri[1]], outIndex[tri[2]] });
      result.SourceTriangle.push_back(static_cast<std::int32_t>(t));
      for (auto v : result.Triangles.back())
      {
        if (v < 0)
        {
          return fail("an unselected triangle uses an inner point of the patch");
        }
      }
    }
  }
  result.KeptTriangles = result.Triangles.size();
  // Each new triangle's source: the selected triangle under its centroid
  // (the new triangles tile the same region, so one holds it; the first
  // selected triangle should rounding put a centroid on no triangle at all).
  std::vector<double> xy;
  xy.reserve(2 * in.Points.size());
  for (const Vec2& p : in.Points)
  {
    xy.push_back(p.x);
    xy.push_back(p.y);
  }
  std::vector<std::int32_t> corners;
  corners.reserve(3 * patch.size());
  for (const auto& tri : patch)
  {
    corners.insert(corners.end(), tri.begin(), tri.end());
  }
  TriangleLocator locator;
  locator.build(std::move(xy), std::move(corners), 0.0);
  for (const auto& tri : mesh.Triangles)
  {
    result.Triangles.push_back({ fromMesh[tri[0]], fromMesh[tri[1]], fromMesh[tri[2]] });
    const Vec2 c = (1.0 / 3.0) * (mesh.Points[tri[0]] + mesh.Points[tri[1]] + mesh.Points[tri[2]]);
    const double at[2] = { c.x, c.y };
    double weights[3];
    const std::int32_t holder = locator.locate(at, 0.0, -1, weights);
    result.SourceTriangle.push_back(patchSource[holder >= 0 ? holder : 0]);
  }
  result.Ok = true;
  return result;
}

} // namespace arm
