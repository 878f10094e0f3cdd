#include "Adaptation/AdaptiveRemesh.h"

#include "Common/MemoryBudget.h"
#include "Parallel/ParallelMesher.h"

#include "Adaptation/BoundaryCurves.h"
#include "Adaptation/PatchRemesher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace arm
{
namespace
{
// The mesher's angle bar: a kept cell below it is remeshed (smoothSelection).
constexpr double KeptAngleBar = 30.0;
// How many times the patches are meshed again after a miss at the seam.
constexpr int SeamRepairs = 3;

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

AdaptiveRemeshResult fail(const std::string& message, Outcome code = Outcome::BadInput)
{
  AdaptiveRemeshResult r;
  r.Code = code;
  r.Error = message;
  return r;
}

// The whole domain: the old boundary split by the new sizes, the old mesh
// as the background of the size field.
// The boundary nodes a cut of the parallel mesher added (on a loop, not one
// of the split points): the marker of the split edge each lies on, and where
// on the old boundary (along the old edge when both ends of the split edge
// lie on it, else located in the old cells).
void markCutNodes(const SplitBoundary& split, const MeshResult& mesh, AdaptiveRemeshResult& r)
{
  std::vector<char> isSplitPoint(mesh.Points.size(), 0);
  for (std::int32_t v : mesh.InputToMesh)
  {
    if (v >= 0)
    {
      isSplitPoint[v] = 1;
    }
  }
  const auto nLoops = static_cast<std::int32_t>(split.Loops.size());
  for (std::size_t v = 0; v < mesh.Points.size(); ++v)
  {
    const std::int32_t l = mesh.Markers[v];
    if (isSplitPoint[v] || l < 0 || l >= nLoops)
    {
      continue;
    }
    const Vec2 p = mesh.Points[v];
    const auto& loop = split.Loops[l];
    double best = HUGE_VAL;
    std::size_t at = 0;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 a = split.Points[loop[i]];
      const Vec2 b = split.Points[loop[(i + 1) % loop.size()]];
      const Vec2 d = b - a;
      const double t = std::clamp(dot(p - a, d) / std::max(dot(d, d), 1e-300), 0.0, 1.0);
      const double gap = dist(p, a + t * d);
      if (gap < best)
      {
        best = gap;
        at = i;
      }
    }
    const std::int32_t a = loop[at];
    const std::int32_t b = loop[(at + 1) % loop.size()];
    const bool aCorner = split.From[a] == split.To[a] && split.T[a] == 0.0;
    r.Markers[v] = aCorner ? split.Markers[b] : split.Markers[a];
    const bool sameEdge = !aCorner && split.From[a] == split.From[b] && split.To[a] == split.To[b];
    if (sameEdge)
    {
      const double s = dist(split.Points[a], p) / std::max(dist(split.Points[a], split.Points[b]), 1e-300);
      r.From[v] = split.From[a];
      r.To[v] = split.To[a];
      r.T[v] = split.T[a] + s * (split.T[b] - split.T[a]);
    }
  }
}

AdaptiveRemeshResult remeshWhole(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<std::int32_t>& markers,
  const std::vector<double>& sizes, const AdaptiveRemeshOptions& options,
  const std::function<bool(double)>& progress)
{
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  const MeshBoundary boundary = meshBoundary(points, triangles, markers, options.FeatureAngle, error);
  if (!error.empty())
  {
    return fail(error);
  }
  SplitBoundary split = splitOldBoundary(points, boundary, sizes, markers);
  if (!options.Curves.empty())
  {
    projectOntoCurves(split, points, BoundaryCurves(options.Curves));
  }
  const double boundarySeconds = secondsSince(start);
  const auto meshStart = std::chrono::steady_clock::now();
  BoundaryInput in;
  in.Points = split.Points;
  in.Sizes = split.Sizes;
  in.Loops = split.Loops;
  // The old mesh with the new sizes is the background: the new mesh follows
  // them between the old points too.
  in.BackgroundPoints = points;
  in.BackgroundTriangles = triangles;
  in.BackgroundPointSizes = sizes;
  MesherOptions mo;
  mo.KeepBoundaryVertices = true; // the split above is the boundary's new spacing
  mo.Gradation = options.Size.Gradation;
  mo.OptimizePasses = options.OptimizePasses;
  mo.TargetSize = *std::max_element(sizes.begin(), sizes.end());
  mo.Front.Progress = progress;
  ParallelOptions parallel;
  parallel.Threads = options.Threads;
  parallel.MinTriangles = options.MinTriangles;
  parallel.SplitKeptEdges = true;
  const MeshResult mesh = generateMeshInParallel(in, mo, parallel);
  if (!mesh.Ok)
  {
    return fail("meshing the new domain failed: " + mesh.Error, mesh.Code);
  }
  AdaptiveRemeshResult r;
  r.BoundarySeconds = boundarySeconds;
  r.MeshSeconds = secondsSince(meshStart);
  r.Warnings = mesh.Warnings;
  r.Points = mesh.Points;
  r.Sizes = mesh.Sizes;
  r.Triangles = mesh.Triangles;
  const std::size_t n = mesh.Points.size();
  r.Markers.assign(n, -1);
  r.From.assign(n, -1);
  r.To.assign(n, -1);
  r.T.assign(n, 0.0);
  for (std::size_t i = 0; i < split.Points.size(); ++i)
  {
    const std::int32_t v = mesh.InputToMesh[i];
    if (v >= 0)
    {
      r.Markers[v] = split.Markers[i];
      r.From[v] = split.From[i];
      r.To[v] = split.To[i];
      r.T[v] = split.T[i];
    }
  }
  markCutNodes(split, mesh, r);
  r.KeptFrom.assign(r.Triangles.size(), -1);
  return r;
}

// The cell across each edge k (corner k to k + 1) of each triangle, -1 on
// the mesh's boundary; the triangles may have either orientation.
std::vector<std::array<std::int32_t, 3>> cellsAcross(const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::vector<std::int32_t>>& cellsAt)
{
  std::vector<std::array<std::int32_t, 3>> across(triangles.size(), { -1, -1, -1 });
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      for (std::int32_t u : cellsAt[a])
      {
        if (u != static_cast<std::int32_t>(t) &&
          std::find(triangles[u].begin(), triangles[u].end(), b) != triangles[u].end())
        {
          across[t][k] = u;
          break;
        }
      }
    }
  }
  return across;
}

// Adds every cell around each vertex where the selection's boundary passes
// more than once (two patches, or a patch and a kept island, touching at one
// vertex), until there is none: the patch mesher needs simple loops. The
// selection only grows, so this ends within the number of cells.
void closePinches(const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::vector<std::int32_t>>& cellsAt,
  const std::vector<std::array<std::int32_t, 3>>& across, std::vector<char>& selected)
{
  for (std::size_t round = 0; round <= triangles.size(); ++round)
  {
    // Boundary edges of the selection: a selected cell's edge whose other
    // cell is not selected (or absent); counted at both ends.
    std::vector<int> passes(cellsAt.size(), 0);
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      if (!selected[t])
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const std::int32_t u = across[t][k];
        if (u < 0 || !selected[u])
        {
          ++passes[triangles[t][k]];
          ++passes[triangles[t][(k + 1) % 3]];
        }
      }
    }
    bool changed = false;
    for (std::size_t v = 0; v < cellsAt.size(); ++v)
    {
      if (passes[v] > 2)
      {
        for (std::int32_t u : cellsAt[v])
        {
          changed = changed || !selected[u];
          selected[u] = 1;
        }
      }
    }
    if (!changed)
    {
      return;
    }
  }
}

// Kept cells that would make poor seams join the selection: a kept cell
// sharing two or three edges with selected cells (a strip one cell wide, or a
// tooth sticking into a patch), whose fixed corners force the patch's
// triangles to fit between them, and a kept cell below the angle bar, which
// otherwise stays bad in every later step. A worklist visits the neighbours
// of each cell that joins, so this ends within the number of cells.
void smoothSelection(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::array<std::int32_t, 3>>& across, double angleBar, std::vector<char>& selected)
{
  const std::size_t m = triangles.size();
  std::vector<std::int32_t> work;
  for (std::size_t t = 0; t < m; ++t)
  {
    const auto& tri = triangles[t];
    if (!selected[t] && minAngleDeg(points[tri[0]], points[tri[1]], points[tri[2]]) < angleBar)
    {
      selected[t] = 1;
    }
    if (selected[t])
    {
      work.push_back(static_cast<std::int32_t>(t));
    }
  }
  while (!work.empty())
  {
    const std::int32_t t = work.back();
    work.pop_back();
    for (std::int32_t u : across[t])
    {
      if (u < 0 || selected[u])
      {
        continue;
      }
      int selectedSides = 0;
      for (std::int32_t w : across[u])
      {
        selectedSides += w >= 0 && selected[w];
      }
      if (selectedSides >= 2)
      {
        selected[u] = 1;
        work.push_back(u);
      }
    }
  }
}

// Grows the selection where the kept cells would hold the patch coarser than
// asked: the patch mesher raises its sizes to h_b - (g - 1) d from every node
// b on the kept cells' border, h_b up to the longest of b's kept edges (an
// interface edge longer than the sizes at its ends floors the field from its
// mid-point, SizeField.h), so wherever that floor exceeds `factor` times the
// size asked at a patch node, the cells around the border node that set it
// join the patch. Distances run
// along the patch's edges (at least the straight ones). Each round adds cells
// or stops, so this ends within the number of cells.
void growForGradation(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::vector<std::int32_t>>& cellsAt, const std::vector<double>& sizes,
  double gradation, double factor, std::vector<char>& selected)
{
  const std::size_t n = points.size();
  const double slope = gradation - 1.0;
  for (std::size_t round = 0; round <= triangles.size(); ++round)
  {
    // Border nodes and their kept spacing; edges of the patch per node.
    std::vector<char> inPatch(n, 0), inKept(n, 0);
    std::vector<double> keptLength(n, 0.0); // the longest kept edge at each node
    std::vector<int> keptCount(n, 0);
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      const auto& tri = triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        (selected[t] ? inPatch : inKept)[tri[k]] = 1;
        if (!selected[t])
        {
          const double len = dist(points[tri[k]], points[tri[(k + 1) % 3]]);
          for (std::int32_t v : { tri[k], tri[(k + 1) % 3] })
          {
            keptLength[v] = std::max(keptLength[v], len);
            ++keptCount[v];
          }
        }
      }
    }
    using Item = std::pair<double, std::int32_t>; // floor, node (largest first)
    std::priority_queue<Item> queue;
    std::vector<double> floor(n, 0.0);
    std::vector<std::int32_t> source(n, -1);
    for (std::size_t v = 0; v < n; ++v)
    {
      if (inPatch[v] && inKept[v] && keptCount[v] > 0)
      {
        floor[v] = keptLength[v];
        source[v] = static_cast<std::int32_t>(v);
        queue.push({ floor[v], static_cast<std::int32_t>(v) });
      }
    }
    while (!queue.empty())
    {
      const auto [f, v] = queue.top();
      queue.pop();
      if (f < floor[v])
      {
        continue;
      }
      for (std::int32_t t : cellsAt[v])
      {
        if (!selected[t])
        {
          continue;
        }
        for (std::int32_t w : triangles[t])
        {
          const double reach = f - slope * dist(points[v], points[w]);
          if (reach > floor[w] && reach > 0.0)
          {
            floor[w] = reach;
            source[w] = source[v];
            queue.push({ reach, w });
          }
        }
      }
    }
    std::vector<char> violating(n, 0);
    bool any = false;
    for (std::size_t v = 0; v < n; ++v)
    {
      if (inPatch[v] && !inKept[v] && source[v] >= 0 && floor[v] > factor * sizes[v])
      {
        violating[source[v]] = 1;
        any = true;
      }
    }
    bool added = false;
    for (std::size_t v = 0; any && v < n; ++v)
    {
      if (violating[v])
      {
        for (std::int32_t t : cellsAt[v])
        {
          added = added || !selected[t];
          selected[t] = 1;
        }
      }
    }
    if (!added)
    {
      return;
    }
  }
}

// Patches: cells whose size changes by more than the factor, grown by rings.
AdaptiveRemeshResult remeshPatches(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<std::int32_t>& markers,
  const std::vector<double>& sizes, const AdaptiveRemeshOptions& options,
  const std::function<bool(double)>& progress)
{
  const auto start = std::chrono::steady_clock::now();
  std::vector<char> selected(triangles.size(), 0);
  std::size_t count = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    double current = 0.0, wanted = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      current += dist(points[tri[k]], points[tri[(k + 1) % 3]]) / 3.0;
      wanted += sizes[tri[k]] / 3.0;
    }
    const double ratio = std::max(current / wanted, wanted / current);
    if (ratio > options.PatchFactor)
    {
      selected[t] = 1;
      ++count;
    }
  }
  AdaptiveRemeshResult r;
  if (count == 0)
  {
    // Nothing changes by more than the factor: the old mesh is the new one.
    r.Points = points;
    r.Sizes = sizes;
    r.Triangles = triangles;
    for (auto& t : r.Triangles)
    {
      if (orient(points[t[0]], points[t[1]], points[t[2]]) < 0)
      {
        std::swap(t[1], t[2]);
      }
    }
    r.Markers = markers.empty() ? std::vector<std::int32_t>(points.size(), -1) : markers;
    r.From.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      r.From[i] = static_cast<std::int32_t>(i);
    }
    r.To = r.From;
    r.T.assign(points.size(), 0.0);
    r.KeptFrom = std::vector<std::int32_t>(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      r.KeptFrom[t] = static_cast<std::int32_t>(t);
    }
    r.KeptTriangles = triangles.size();
    return r;
  }
  // The sizes already grade (limitGradation), so the cells that change by
  // more than the factor hold the grading but its last step: one ring more
  // holds that, and the patch mesher raises the sizes next to the kept cells
  // to what the gradation allows from their spacing.
  const int rings = 1;
  std::vector<std::vector<std::int32_t>> cellsAt(points.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (std::int32_t v : triangles[t])
    {
      cellsAt[v].push_back(static_cast<std::int32_t>(t));
    }
  }
  const std::vector<std::array<std::int32_t, 3>> across = cellsAcross(triangles, cellsAt);
  auto grow = [&]() {
    std::vector<char> grown = selected;
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      if (selected[t])
      {
        for (std::int32_t v : triangles[t])
        {
          for (std::int32_t u : cellsAt[v])
          {
            grown[u] = 1;
          }
        }
      }
    }
    selected.swap(grown);
  };
  for (int k = 0; k < rings; ++k)
  {
    grow();
  }
  smoothSelection(points, triangles, across, KeptAngleBar, selected);
  growForGradation(points, triangles, cellsAt, sizes, options.Size.Gradation, options.PatchFactor, selected);
  smoothSelection(points, triangles, across, KeptAngleBar, selected);
  const double selectSeconds = secondsSince(start);
  const auto meshStart = std::chrono::steady_clock::now();
  closePinches(triangles, cellsAt, across, selected);
  PatchInput in{ points, sizes, triangles, selected };
  // Old boundary vertices closer than the new sizes go, but for corners and
  // marker changes: otherwise a boundary once refined stays fine behind a
  // moving front, and the coarse triangles beside it miss the angle bar.
  in.FeatureAngle = options.FeatureAngle;
  in.Markers = markers;
  in.Threads = options.Threads; // separate patches at the same time
  MesherOptions mo;
  mo.Gradation = options.Size.Gradation;
  mo.OptimizePasses = options.OptimizePasses;
  mo.TargetSize = *std::max_element(sizes.begin(), sizes.end());
  mo.Front.Progress = progress;
  // The old boundary's next vertex along its loop (-1 inside): a miss at an
  // old boundary point is the boundary's, not the seam's (a sharp corner has
  // a lower bar), and new boundary points are traced along it below.
  std::string error;
  std::vector<std::int32_t> nextOld(points.size(), -1);
  for (const auto& loop : meshBoundary(points, triangles, {}, 180.0, error).Loops)
  {
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      nextOld[loop[k]] = loop[(k + 1) % loop.size()];
    }
  }
  PatchResult patch;
  for (int repair = 0;; ++repair)
  {
    // A selection that pinches at a vertex is refused by the patch mesher;
    // one more ring closes most pinches, so a few are tried before giving up.
    for (int attempt = 0; attempt < 4; ++attempt)
    {
      in.Selected = selected;
      patch = remeshPatch(in, mo);
      if (patch.Ok || patch.Code != Outcome::MeetsItself)
      {
        break;
      }
      grow();
      closePinches(triangles, cellsAt, across, selected);
    }
    if (!patch.Ok || repair == SeamRepairs)
    {
      break;
    }
    // A new triangle below the bar at a kept point inside the domain: the
    // seam there forced it. The kept cells around that point join and the
    // patches are meshed again, at most SeamRepairs times.
    bool pulled = false;
    for (std::size_t t = patch.KeptTriangles; t < patch.Triangles.size(); ++t)
    {
      const auto& tri = patch.Triangles[t];
      if (minAngleDeg(patch.Points[tri[0]], patch.Points[tri[1]], patch.Points[tri[2]]) >= KeptAngleBar)
      {
        continue;
      }
      for (std::int32_t v : tri)
      {
        const std::int32_t old = patch.InputIndex[v];
        if (old < 0 || nextOld[old] >= 0)
        {
          continue;
        }
        for (std::int32_t u : cellsAt[old])
        {
          pulled = pulled || !selected[u];
          selected[u] = 1;
        }
      }
    }
    if (!pulled)
    {
      break;
    }
    smoothSelection(points, triangles, across, KeptAngleBar, selected);
    closePinches(triangles, cellsAt, across, selected);
  }
  if (!patch.Ok)
  {
    return fail("remeshing the patches failed: " + patch.Error, patch.Code);
  }
  r.BoundarySeconds = selectSeconds;
  r.MeshSeconds = secondsSince(meshStart);
  r.Warnings = patch.Warnings;
  r.Points = patch.Points;
  r.Sizes = patch.Sizes;
  r.Triangles = patch.Triangles;
  r.KeptTriangles = patch.KeptTriangles;
  const std::size_t n = r.Points.size();
  r.From = patch.EdgeFrom;
  r.To = patch.EdgeTo;
  r.T = patch.EdgeT;
  r.Markers.assign(n, -1);
  for (std::size_t i = 0; i < n && !markers.empty(); ++i)
  {
    // On an old point its marker; on an old boundary edge that of the
    // edge's first point in the boundary's order (the side starting there).
    if (r.From[i] >= 0)
    {
      r.Markers[i] = markers[r.From[i]];
    }
  }
  r.KeptFrom.assign(r.Triangles.size(), -1);
  for (std::size_t t = 0; t < r.KeptTriangles; ++t)
  {
    r.KeptFrom[t] = patch.SourceTriangle[t];
  }
  // Points the mesher added on the old boundary: on the old boundary edge
  // between the kept points before and after them along the new boundary.
  const MeshBoundary newBoundary = meshBoundary(r.Points, r.Triangles, {}, 180.0, error);
  auto kept = [&](std::int32_t v) { return r.From[v] >= 0 && r.From[v] == r.To[v]; };
  for (const auto& loop : newBoundary.Loops)
  {
    const std::size_t m = loop.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      if (r.From[loop[k]] >= 0)
      {
        continue;
      }
      std::size_t before = k, after = k;
      for (std::size_t s = 0; s < m && !kept(loop[before]); ++s)
      {
        before = (before + m - 1) % m;
      }
      for (std::size_t s = 0; s < m && !kept(loop[after]); ++s)
      {
        after = (after + 1) % m;
      }
      if (!kept(loop[before]) || !kept(loop[after]))
      {
        continue;
      }
      // The old edges from a to b (old vertices between them may have been
      // dropped): the point lies on the nearest, at its projection.
      const std::int32_t a = r.From[loop[before]], b = r.From[loop[after]];
      const std::int32_t v = loop[k];
      double best = std::numeric_limits<double>::infinity();
      std::int32_t c = a;
      for (std::size_t s = 0; s < points.size() && c >= 0 && c != b; ++s, c = nextOld[c])
      {
        const std::int32_t d = nextOld[c];
        if (d < 0)
        {
          break;
        }
        const double t = std::clamp(dot(r.Points[v] - points[c], points[d] - points[c]) / dist2(points[c], points[d]), 0.0, 1.0);
        const double gap = dist2(r.Points[v], points[c] + t * (points[d] - points[c]));
        if (gap < best)
        {
          best = gap;
          r.From[v] = c;
          r.To[v] = d;
          r.T[v] = t;
          r.Markers[v] = markers.empty() ? -1 : markers[c];
        }
      }
      if (c != b)
      {
        r.From[v] = -1; // not found along the old boundary: located instead
        r.To[v] = -1;
        r.T[v] = 0.0;
        r.Markers[v] = -1;
      }
    }
  }
  return r;
}
} // namespace

AdaptiveRemeshResult adaptiveRemesh(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<std::int32_t>& markers,
  const std::vector<std::vector<double>>& fields, const AdaptiveRemeshOptions& options)
{
  if (!markers.empty() && markers.size() != points.size())
  {
    return fail("the boundary markers need one value per point");
  }
  if (!(options.PatchFactor > 1.0) || !std::isfinite(options.PatchFactor))
  {
    return fail("the patch factor must be a finite number larger than 1");
  }
  if (const std::string bad = checkCurves(options.Curves); !bad.empty())
  {
    return fail(bad);
  }
  SizeFromSolutionOptions sizeOptions = options.Size;
  const bool byPoints = sizeOptions.TargetPoints > 0.0;
  const bool counted = byPoints || sizeOptions.TargetCells > 0.0;
  const double asked = byPoints ? sizeOptions.TargetPoints : sizeOptions.TargetCells;
  const int attempts = counted ? std::max(1, options.MaxCountAttempts) : 1;
  AdaptiveRemeshResult best;
  double bestMiss = HUGE_VAL;
  double sizeSeconds = 0.0, boundarySeconds = 0.0, meshSeconds = 0.0;
  for (int attempt = 0; attempt < attempts; ++attempt)
  {
    const double from = 0.1 + 0.9 * attempt / attempts, to = 0.1 + 0.9 * (attempt + 1) / attempts;
    if (options.Progress && !options.Progress(from))
    {
      return fail("adaptive remeshing was aborted", Outcome::Aborted);
    }
    const auto sizeStart = std::chrono::steady_clock::now();
    SizeFromSolutionResult field = sizeFromSolution(points, triangles, fields, sizeOptions);
    sizeSeconds += secondsSince(sizeStart);
    const bool outOfReach = field.Warnings.has(Notice::CountAboveLimits) ||
      field.Warnings.has(Notice::CountBelowLimits);
    if (attempt > 0 && (!field.Ok || outOfReach))
    {
      break; // the corrected count is out of reach: keep the closest mesh
    }
    if (!field.Ok)
    {
      return fail(field.Error);
    }
    // Refused before meshing when the predicted mesh cannot fit in memory.
    if (const std::string tooLarge = meshMemoryRefusal(field.PredictedCells,
          availableMemoryBytes(), "the sizes (a larger Target Error or Minimum Size, a smaller target count)");
        !tooLarge.empty())
    {
      return fail(tooLarge, Outcome::TooLarge);
    }
    std::function<bool(double)> progress;
    if (options.Progress)
    {
      progress = [&, from, to](double f) { return options.Progress(from + (to - from) * f); };
    }
    AdaptiveRemeshResult r = options.Patches
      ? remeshPatches(points, triangles, markers, field.Sizes, options, progress)
      : remeshWhole(points, triangles, markers, field.Sizes, options, progress);
    if (!r.Ok && !r.Error.empty())
    {
      return r;
    }
    r.Ok = true;
    // A count out of the limits' reach: this mesh is the closest one.
    WarningList warnings = field.Warnings;
    warnings.merge(r.Warnings);
    r.Warnings = std::move(warnings);
    r.SizeField = std::move(field);
    r.MeshesMade = attempt + 1;
    boundarySeconds += r.BoundarySeconds;
    meshSeconds += r.MeshSeconds;
    r.SizeSeconds = sizeSeconds;
    r.BoundarySeconds = boundarySeconds;
    r.MeshSeconds = meshSeconds;
    if (!counted)
    {
      return r;
    }
    const double made = byPoints ? double(r.Points.size()) : double(r.Triangles.size());
    const double miss = std::fabs(made - asked) / asked;
    const double target = byPoints ? sizeOptions.TargetPoints : sizeOptions.TargetCells;
    if (miss < bestMiss)
    {
      bestMiss = miss;
      best = std::move(r);
    }
    if (miss <= options.CountTolerance || outOfReach)
    {
      break;
    }
    // The mesh has made/target times the count its sizes predicted: ask for
    // proportionally fewer (or more) so the next one lands on the count.
    const double corrected = target * asked / made;
    (byPoints ? sizeOptions.TargetPoints : sizeOptions.TargetCells) = corrected;
  }
  best.SizeSeconds = sizeSeconds;
  best.BoundarySeconds = boundarySeconds;
  best.MeshSeconds = meshSeconds;
  return best;
}

} // namespace arm
