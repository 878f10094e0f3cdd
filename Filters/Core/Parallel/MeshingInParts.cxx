#include "Parallel/MeshingInParts.h"

#include "Common/LargeArray.h"
#include "Meshing/MesherStages.h"
#include "Meshing/Optimizer/MeshOptimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace arm
{
namespace parallel
{

namespace
{

double seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The serial mesher's angle bar (Mesher2D): 30 degrees, half the corner at
// input corners sharper than 60 degrees.
constexpr double AngleBar = 30.0;
constexpr double SharpBelow = 60.0;
// A kept edge longer than this times the sizes at its ends puts a floor under
// the serial mesher's field, with Notice::KeptEdgeFloor (Mesher2D's
// KeptEdgeFloorRatio): a cut's edges must stay below it.
constexpr double KeptEdgeFloorRatio = 1.5;
// With every boundary vertex kept (a boundary its caller spaced at the sizes
// asked), the mesher's field, graded, can fall below those sizes: an input
// edge longer than the sizes at its ends already explains the warning.
constexpr double SpacedEdgeRatio = 1.0;


// Twice the signed area of triangle t of `mesh`.
double signedArea(const MeshResult& mesh, std::int32_t t)
{
  const auto& tri = mesh.Triangles[t];
  const Vec2 a = mesh.Points[tri[0]];
  return cross(mesh.Points[tri[1]] - a, mesh.Points[tri[2]] - a);
}

// The area of triangles [first, last) of `mesh`, summed with compensation.
double triangleArea(const MeshResult& mesh, std::size_t first, std::size_t last)
{
  double area = 0.0;
  double compensation = 0.0;
  for (std::size_t t = first; t < last; ++t)
  {
    const double y = 0.5 * signedArea(mesh, static_cast<std::int32_t>(t)) - compensation;
    const double s = area + y;
    compensation = (s - area) - y;
    area = s;
  }
  return area;
}

std::uint64_t edgeKey(std::int32_t a, std::int32_t b)
{
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

// For each node of a part's mesh that is not one of the part's input points
// and lies on one of its loops: the input loop (or -1 for a cut) and the
// direction of the part's loop edge it lies on. Walks the mesh's boundary
// (counter-clockwise triangles: the domain on the left of each boundary
// edge) from each of the part's loop vertices to the next.
void boundaryOwners(const Subdomain& part, const MeshResult& mesh, const std::vector<std::int32_t>& inputOf,
  std::vector<std::int32_t>& owner, std::vector<Vec2>& slide)
{
  const auto nLoops = static_cast<std::int32_t>(part.Input.Loops.size());
  const std::size_t n = mesh.Points.size();
  owner.assign(n, -1);
  slide.assign(n, { 0.0, 0.0 });
  auto onLoop = [&](std::int32_t v) { return mesh.Markers[v] >= 0 && mesh.Markers[v] < nLoops; };
  std::unordered_map<std::uint64_t, int> count;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (onLoop(t[k]) && onLoop(t[(k + 1) % 3]))
      {
        ++count[edgeKey(t[k], t[(k + 1) % 3])];
      }
    }
  }
  std::unordered_map<std::int32_t, std::int32_t> next;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = t[k];
      const std::int32_t b = t[(k + 1) % 3];
      if (onLoop(a) && onLoop(b) && count[edgeKey(a, b)] == 1)
      {
        next[a] = b;
      }
    }
  }
  std::unordered_map<std::uint64_t, std::int32_t> edgeOwner;
  for (std::size_t l = 0; l < part.Input.Loops.size(); ++l)
  {
    const auto& loop = part.Input.Loops[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      edgeOwner[edgeKey(loop[i], loop[(i + 1) % loop.size()])] = part.LoopEdgeOwner[l][i];
    }
  }
  for (const auto& loop : part.Input.Loops)
  {
    for (std::int32_t u : loop)
    {
      const std::int32_t mu = mesh.InputToMesh[u];
      std::vector<std::int32_t> between;
      std::int32_t v = mu;
      for (std::size_t guard = 0; guard <= n; ++guard)
      {
        const auto it = next.find(v);
        if (it == next.end())
        {
          break;
        }
        v = it->second;
        if (inputOf[v] >= 0)
        {
          break;
        }
        between.push_back(v);
      }
      if (between.empty() || inputOf[v] < 0)
      {
        continue;
      }
      const auto it = edgeOwner.find(edgeKey(u, inputOf[v]));
      const std::int32_t o = it == edgeOwner.end() ? -1 : it->second;
      const Vec2 d = mesh.Points[v] - mesh.Points[mu];
      for (std::int32_t w : between)
      {
        owner[w] = o;
        slide[w] = (1.0 / norm(d)) * d;
      }
    }
  }
}

} // namespace

PreparedParts prepareParts(const BoundaryInput& in, const MesherOptions& options, int parts,
  double minTriangles, bool splitKeptEdges)
{
  PreparedParts p;
  auto serial = [&p](const std::string& reason, bool warn) {
    p.Kind = PreparedParts::Serial;
    p.Reason = reason;
    p.Warn = warn;
    return std::move(p);
  };
  auto clock = std::chrono::steady_clock::now();
  p.Checked = validateBoundary(in, options);
  p.CheckSeconds = seconds(clock);
  if (!p.Checked.Ok)
  {
    p.Kind = PreparedParts::BadInput;
    return std::move(p);
  }
  p.Checked = MeshResult();
  if (minTriangles > 0.0)
  {
    p.PredictedTriangles = predictTriangleCount(in, options);
    if (p.PredictedTriangles < minTriangles)
    {
      return serial("a small mesh", false);
    }
  }
  clock = std::chrono::steady_clock::now();
  p.Dec = decomposeDomain(in, options, parts, splitKeptEdges);
  p.DecomposeSeconds = seconds(clock);
  p.PredictedTriangles = p.Dec.PredictedTriangles;
  if (!p.Dec.Ok)
  {
    return serial("the domain could not be cut: " + p.Dec.Error,
      !options.KeepBoundaryVertices || splitKeptEdges);
  }
  if (p.Dec.Parts.size() <= 1)
  {
    return serial("the domain could not be cut: " + p.Dec.Shortfall, true);
  }
  p.Kind = PreparedParts::Cut;
  return std::move(p);
}

void ProgressRelay::report(double fraction)
{
  this->Reported = std::max(this->Reported, fraction);
  if (this->Progress && !this->Progress(this->Reported))
  {
    this->Abort.store(true);
  }
}

bool meshParts(const Decomposition& dec, const std::vector<std::size_t>& parts,
  const MesherOptions& options, double share, ThreadPool& pool, ProgressRelay& relay,
  std::vector<MeshResult>& results)
{
  const std::size_t n = parts.size();
  results.resize(dec.Parts.size());
  std::unique_ptr<std::atomic<double>[]> fraction(new std::atomic<double>[n]);
  for (std::size_t i = 0; i < n; ++i)
  {
    fraction[i].store(0.0);
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return dec.Parts[parts[a]].Work > dec.Parts[parts[b]].Work;
  });
  double totalWork = 0.0;
  for (std::size_t k : parts)
  {
    totalWork += dec.Parts[k].Work;
  }
  const bool tracked = static_cast<bool>(relay.Progress);
  pool.run(
    n,
    [&](std::size_t o) {
      const std::size_t i = order[o];
      MesherOptions opt = options;
      if (tracked)
      {
        opt.Front.Progress = [&fraction, &relay, i](double f) {
          fraction[i].store(f);
          return !relay.Abort.load();
        };
      }
      if (!relay.Abort.load())
      {
        results[parts[i]] = generateMesh(dec.Parts[parts[i]].Input, opt);
      }
      fraction[i].store(1.0);
    },
    [&]() {
      double done = 0.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        const double w = dec.Parts[parts[i]].Work;
        done += (totalWork > 0.0 ? w / totalWork : 1.0 / n) * fraction[i].load();
      }
      relay.report(share * done);
    });
  return !relay.Abort.load();
}

JoinedParts joinParts(const BoundaryInput& in, const MesherOptions& options,
  const Decomposition& dec, const std::vector<std::size_t>& parts,
  std::vector<MeshResult>& results, const std::vector<char>& pinned, int seamRings,
  ThreadPool& pool, ProgressRelay& relay, double share)
{
  JoinedParts result;
  const std::size_t nParts = parts.size();
  auto fallback = [&result](const std::string& why) {
    result.Fallback = why;
    result.Mesh = MeshResult();
    return result;
  };
  for (std::size_t i = 0; i < nParts; ++i)
  {
    const MeshResult& r = results[parts[i]];
    if (!r.Ok)
    {
      std::ostringstream why;
      why << "part " << parts[i] + 1 << " of " << dec.Parts.size() << " failed (" << r.Error << ")";
      return fallback(why.str());
    }
  }
  // A part whose field got a floor next to its cut edges (the serial mesher
  // warns of kept edges longer than the sizes at their ends) is coarser there
  // than asked: unless the input's own kept edges explain the warning.
  for (std::size_t k : parts)
  {
    const Subdomain& part = dec.Parts[k];
    if (!results[k].Warnings.has(Notice::KeptEdgeFloor))
    {
      continue;
    }
    bool inputEdges = false;
    for (std::size_t l = 0; l < part.Input.Loops.size() && !inputEdges; ++l)
    {
      const auto& loop = part.Input.Loops[l];
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        const std::int32_t a = loop[i];
        const std::int32_t b = loop[(i + 1) % loop.size()];
        inputEdges = inputEdges ||
          (part.LoopEdgeOwner[l][i] >= 0 &&
            (options.KeepBoundaryVertices || part.Input.KeptLoopEdges[l][i] != 0) &&
            dist(part.Input.Points[a], part.Input.Points[b]) >
              (options.KeepBoundaryVertices ? SpacedEdgeRatio : KeptEdgeFloorRatio) *
                std::min(part.Input.Sizes[a], part.Input.Sizes[b]));
      }
    }
    if (!inputEdges)
    {
      return fallback("the sizes along a cut came out finer than its nodes");
    }
  }
  // The join: the shared points first (in their order), then each part's own nodes.
  MeshResult& out = result.Mesh;
  const std::size_t nShared = dec.Points.size();
  std::vector<std::int32_t> sharedOut(nShared, -1);
  {
    std::vector<char> used(nShared, 0);
    for (std::size_t k : parts)
    {
      for (std::int32_t g : dec.Parts[k].GlobalPoint)
      {
        used[g] = 1;
      }
    }
    for (std::size_t g = 0; g < nShared; ++g)
    {
      if (used[g])
      {
        sharedOut[g] = static_cast<std::int32_t>(out.Points.size());
        out.Points.push_back(dec.Points[g]);
        out.Sizes.push_back(HUGE_VAL);
        out.Markers.push_back(dec.Markers[g]);
      }
    }
  }
  std::vector<Vec2> slide(out.Points.size(), { 0.0, 0.0 });
  std::vector<char> seam(out.Points.size(), 0);
  std::vector<char> pin(out.Points.size(), 0);
  for (std::size_t g = 0; g < nShared; ++g)
  {
    if (sharedOut[g] >= 0)
    {
      slide[sharedOut[g]] = dec.Slide[g];
      // A pinned point seeds no band: its seam is the border with another rank.
      seam[sharedOut[g]] = dec.Seam[g] && (pinned.empty() || !pinned[g]);
      pin[sharedOut[g]] = pinned.empty() ? 0 : pinned[g];
    }
  }
  const auto nLoops = static_cast<std::int32_t>(in.Loops.size());
  // Each part's own nodes and its triangles go to ranges of their own, so the
  // parts are copied at the same time; the shared nodes' sizes (the smaller
  // of the parts') are merged after.
  std::vector<std::size_t> nodeStart(nParts + 1, out.Points.size());
  std::vector<std::size_t> triangleStart(nParts + 1, 0);
  bool partsMissTheBar = false;
  for (std::size_t k = 0; k < nParts; ++k)
  {
    const MeshResult& r = results[parts[k]];
    std::size_t shared = 0;
    for (std::int32_t m : r.InputToMesh)
    {
      shared += m >= 0 ? 1 : 0;
    }
    nodeStart[k + 1] = nodeStart[k] + r.Points.size() - shared;
    triangleStart[k + 1] = triangleStart[k] + r.Triangles.size();
    // The angle bar is judged again on the joined mesh.
    partsMissTheBar = partsMissTheBar || r.Warnings.has(Notice::AngleBar);
    out.DomainArea += r.DomainArea;
    WarningList w = r.Warnings;
    w.remove(Notice::AngleBar);
    out.Warnings.merge(w);
  }
  const std::size_t nOut = nodeStart[nParts];
  reserveLarge(out.Points, nOut);
  reserveLarge(out.Sizes, nOut);
  reserveLarge(out.Markers, nOut);
  reserveLarge(slide, nOut);
  reserveLarge(out.Triangles, triangleStart[nParts]);
  out.Points.resize(nOut);
  out.Sizes.resize(nOut);
  out.Markers.resize(nOut, -1);
  slide.resize(nOut, { 0.0, 0.0 });
  seam.resize(nOut, 0);
  pin.resize(nOut, 0);
  out.Triangles.resize(triangleStart[nParts]);
  std::vector<std::vector<std::pair<std::int32_t, double>>> sharedSizes(nParts);
  std::vector<double> partArea(nParts, 0.0);
  pool.run(nParts, [&](std::size_t k) {
    const Subdomain& part = dec.Parts[parts[k]];
    MeshResult& r = results[parts[k]];
    std::vector<std::int32_t> inputOf(r.Points.size(), -1);
    for (std::size_t i = 0; i < r.InputToMesh.size(); ++i)
    {
      if (r.InputToMesh[i] >= 0)
      {
        inputOf[r.InputToMesh[i]] = static_cast<std::int32_t>(i);
      }
    }
    std::vector<std::int32_t> owner;
    std::vector<Vec2> partSlide;
    boundaryOwners(part, r, inputOf, owner, partSlide);
    const auto subLoops = static_cast<std::int32_t>(part.Input.Loops.size());
    std::vector<std::int32_t> map(r.Points.size());
    auto next = static_cast<std::int32_t>(nodeStart[k]);
    for (std::size_t m = 0; m < r.Points.size(); ++m)
    {
      if (inputOf[m] >= 0)
      {
        map[m] = sharedOut[part.GlobalPoint[inputOf[m]]];
        sharedSizes[k].emplace_back(map[m], r.Sizes[m]);
        continue;
      }
      const std::int32_t o = next++;
      map[m] = o;
      out.Points[o] = r.Points[m];
      out.Sizes[o] = r.Sizes[m];
      const std::int32_t marker = r.Markers[m];
      out.Markers[o] = marker < 0 ? -1
        : marker < subLoops       ? owner[m]
                                  : nLoops + part.ConstraintOwner[marker - subLoops];
      slide[o] = marker >= 0 && marker < subLoops ? partSlide[m] : Vec2{ 0.0, 0.0 };
    }
    std::size_t t = triangleStart[k];
    for (const auto& tri : r.Triangles)
    {
      out.Triangles[t++] = { map[tri[0]], map[tri[1]], map[tri[2]] };
    }
    r = MeshResult(); // its memory goes as soon as it is copied
    partArea[k] = triangleArea(out, triangleStart[k], triangleStart[k + 1]);
  });
  for (const auto& list : sharedSizes)
  {
    for (const auto& [o, h] : list)
    {
      out.Sizes[o] = std::min(out.Sizes[o], h);
    }
  }
  out.InputToMesh.assign(in.Points.size(), -1);
  for (std::size_t i = 0; i < in.Points.size() && i < dec.InputPoints; ++i)
  {
    out.InputToMesh[i] = sharedOut[i];
  }
  result.NodeStart = nodeStart;
  result.TriangleStart = triangleStart;
  result.SharedNode = sharedOut;
  relay.report(share);
  if (relay.Abort.load())
  {
    result.Mesh = MeshResult();
    markAborted(result.Mesh);
    return result;
  }

  // The band along the seams: the triangles within SeamRings rings of a seam
  // node, reworked by the optimizer with the band's rim and the input's
  // boundary and constraints fixed (no collapses: the node count stays).
  std::vector<std::uint8_t> ring(nOut, 255);
  for (std::size_t v = 0; v < nOut; ++v)
  {
    if (seam[v])
    {
      ring[v] = 0;
    }
  }
  // Each ring: the triangles touching a node of the rings before are marked
  // in ranges on the pool, their new nodes then given the ring's number.
  const int rings = std::max(1, seamRings);
  const std::size_t nTri = out.Triangles.size();
  constexpr std::size_t Ranges = 64;
  std::vector<char> inBand(nTri, 0);
  std::vector<std::vector<std::int32_t>> found(Ranges);
  for (int r = 0; r < rings; ++r)
  {
    pool.run(Ranges, [&](std::size_t q) {
      found[q].clear();
      for (std::size_t t = nTri * q / Ranges; t < nTri * (q + 1) / Ranges; ++t)
      {
        const auto& tri = out.Triangles[t];
        if (!inBand[t] && (ring[tri[0]] <= r || ring[tri[1]] <= r || ring[tri[2]] <= r))
        {
          inBand[t] = 1;
          found[q].push_back(static_cast<std::int32_t>(t));
        }
      }
    });
    for (const auto& list : found)
    {
      for (std::int32_t t : list)
      {
        for (std::int32_t v : out.Triangles[t])
        {
          ring[v] = std::min<std::uint8_t>(ring[v], static_cast<std::uint8_t>(r + 1));
        }
      }
    }
  }
  // The band in triangle order, and its rim: the band's nodes that a
  // triangle outside it also has.
  std::vector<std::vector<std::int32_t>> rimFound(Ranges);
  pool.run(Ranges, [&](std::size_t q) {
    found[q].clear();
    rimFound[q].clear();
    for (std::size_t t = nTri * q / Ranges; t < nTri * (q + 1) / Ranges; ++t)
    {
      if (inBand[t])
      {
        found[q].push_back(static_cast<std::int32_t>(t));
        continue;
      }
      for (std::int32_t v : out.Triangles[t])
      {
        if (ring[v] != 255)
        {
          rimFound[q].push_back(v);
        }
      }
    }
  });
  std::vector<std::int32_t> band;
  std::vector<char> rim(nOut, 0);
  for (std::size_t q = 0; q < Ranges; ++q)
  {
    band.insert(band.end(), found[q].begin(), found[q].end());
    for (std::int32_t v : rimFound[q])
    {
      rim[v] = 1;
    }
  }
  // The band's area before its rework (the area check below).
  double bandAreaBefore = 0.0;
  for (std::int32_t t : band)
  {
    bandAreaBefore += 0.5 * signedArea(out, t);
  }
  result.SeamTriangles = band.size();
  if (options.OptimizePasses > 0 && !band.empty())
  {
    std::unordered_map<std::int32_t, std::int32_t> local;
    std::vector<std::int32_t> global;
    std::vector<std::array<std::int32_t, 3>> tris;
    for (std::int32_t t : band)
    {
      std::array<std::int32_t, 3> lt{};
      for (int k = 0; k < 3; ++k)
      {
        const std::int32_t g = out.Triangles[t][k];
        const auto it = local.emplace(g, static_cast<std::int32_t>(global.size()));
        if (it.second)
        {
          global.push_back(g);
        }
        lt[k] = it.first->second;
      }
      tris.push_back(lt);
    }
    std::vector<Vec2> pts;
    std::vector<double> sizes;
    std::vector<char> fixed;
    std::vector<Vec2> slides;
    for (std::int32_t g : global)
    {
      pts.push_back(out.Points[g]);
      sizes.push_back(out.Sizes[g]);
      fixed.push_back(out.Markers[g] >= 0 || rim[g] || pin[g] ? 1 : 0);
      slides.push_back(rim[g] || pin[g] ? Vec2{ 0.0, 0.0 } : slide[g]);
    }
    // Fixed edges: the band's own rim and every edge between two nodes of the
    // input's boundary or constraints (an extra chord among them stays as it is).
    std::unordered_map<std::uint64_t, int> count;
    for (const auto& t : tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        ++count[edgeKey(t[k], t[(k + 1) % 3])];
      }
    }
    std::vector<std::array<std::int32_t, 2>> fixedEdges;
    for (const auto& t : tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::int32_t a = t[k];
        const std::int32_t b = t[(k + 1) % 3];
        if (count[edgeKey(a, b)] == 1 || (out.Markers[global[a]] >= 0 && out.Markers[global[b]] >= 0))
        {
          fixedEdges.push_back({ a, b });
        }
      }
    }
    optimizeMesh(pts, tris, sizes, {}, fixed, fixedEdges, options.OptimizePasses, slides);
    if (pts.size() != global.size() || tris.size() != band.size())
    {
      return fallback("the seams' optimisation changed the node count");
    }
    for (std::size_t i = 0; i < global.size(); ++i)
    {
      out.Points[global[i]] = pts[i];
    }
    for (std::size_t i = 0; i < band.size(); ++i)
    {
      out.Triangles[band[i]] = { global[tris[i][0]], global[tris[i][1]], global[tris[i][2]] };
    }
  }

  // Checks of the joined mesh: the band's triangles counter-clockwise, the
  // area the parts' areas, and the angle bar along the seams.
  // Outside the band the triangles are the parts' own: their areas are the
  // parts' sums with the band's change.
  double area = 0.0;
  for (double a : partArea)
  {
    area += a;
  }
  double bandAreaAfter = 0.0;
  for (std::int32_t t : band)
  {
    bandAreaAfter += 0.5 * signedArea(out, t);
  }
  area += bandAreaAfter - bandAreaBefore;
  for (std::int32_t t : band)
  {
    const auto& tri = out.Triangles[t];
    if (orient(out.Points[tri[0]], out.Points[tri[1]], out.Points[tri[2]]) <= 0)
    {
      return fallback("a triangle along a seam is not counter-clockwise");
    }
  }
  if (!(std::fabs(area - out.DomainArea) <= 1e-9 * out.DomainArea))
  {
    return fallback("the joined triangles do not cover the domain once");
  }
  // Input points are shared points, which come first.
  std::vector<double> corner(nodeStart[0], 360.0);
  {
    const std::vector<double> inputCorner = inputCornerAngles(in);
    for (std::size_t i = 0; i < inputCorner.size(); ++i)
    {
      if (out.InputToMesh[i] >= 0)
      {
        corner[out.InputToMesh[i]] = inputCorner[i];
      }
    }
  }
  // The band's triangles must meet the angle bar; outside it they are the
  // parts' own, so the parts' misses are warned of as the serial mesher does.
  for (std::int32_t t : band)
  {
    const auto& tri = out.Triangles[t];
    double bar = AngleBar;
    for (std::int32_t v : tri)
    {
      const double angle = static_cast<std::size_t>(v) < corner.size() ? corner[v] : 360.0;
      if (angle < SharpBelow)
      {
        bar = std::min(bar, 0.5 * angle);
      }
    }
    if (minAngleDeg(out.Points[tri[0]], out.Points[tri[1]], out.Points[tri[2]]) < bar - 1e-9)
    {
      return fallback("a triangle along a seam misses the angle bar");
    }
  }
  if (partsMissTheBar)
  {
    corner.resize(out.Points.size(), 360.0);
    out.Warnings.add(Notice::AngleBar, mesher::angleBarWarning(corner, out));
  }
  out.Ok = true;
  return result;
}

} // namespace parallel
} // namespace arm
