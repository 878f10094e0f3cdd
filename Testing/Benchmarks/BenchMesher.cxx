// Advancing-front mesher against Gmsh (Delaunay and Frontal-Delaunay) on the
// same geometry and sizes, in one run: time, triangles per second, peak heap
// and quality; then a summary with the rate ratios and the growth exponent of
// the advancing front's time against the triangle count.
#include "Meshing/Mesher2D.h"
#include "Meshing/Sizes/SizeField.h"

#include <benchmark/benchmark.h>
#include <gmsh.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <new>
#include <string>
#include <vector>

// Heap accounting through the global allocation functions (Gmsh's C++
// allocations go through them as well): current and peak bytes.
namespace
{
std::atomic<std::size_t> g_current{ 0 };
std::atomic<std::size_t> g_peak{ 0 };

void* countedAlloc(std::size_t n)
{
  void* p = std::malloc(n + 16);
  if (!p)
  {
    throw std::bad_alloc();
  }
  *static_cast<std::size_t*>(p) = n;
  const std::size_t now = g_current.fetch_add(n) + n;
  std::size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now))
  {
  }
  return static_cast<char*>(p) + 16;
}

// Over-aligned blocks (the project's huge-page arrays): the size sits in a
// header one alignment unit long, so the block handed out keeps the alignment.
void* countedAlignedAlloc(std::size_t n, std::align_val_t align)
{
  const auto a = static_cast<std::size_t>(align);
  void* p = std::aligned_alloc(a, (n + a + a - 1) / a * a);
  if (!p)
  {
    throw std::bad_alloc();
  }
  *static_cast<std::size_t*>(p) = n;
  const std::size_t now = g_current.fetch_add(n) + n;
  std::size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now))
  {
  }
  return static_cast<char*>(p) + a;
}

void countedAlignedFree(void* p, std::align_val_t align)
{
  if (p)
  {
    char* base = static_cast<char*>(p) - static_cast<std::size_t>(align);
    g_current.fetch_sub(*reinterpret_cast<std::size_t*>(base));
    std::free(base);
  }
}

void countedFree(void* p)
{
  if (p)
  {
    char* base = static_cast<char*>(p) - 16;
    g_current.fetch_sub(*reinterpret_cast<std::size_t*>(base));
    std::free(base);
  }
}
} // namespace

void* operator new(std::size_t n)
{
  return countedAlloc(n);
}
void* operator new[](std::size_t n)
{
  return countedAlloc(n);
}
void operator delete(void* p) noexcept
{
  countedFree(p);
}
void operator delete[](void* p) noexcept
{
  countedFree(p);
}
void operator delete(void* p, std::size_t) noexcept
{
  countedFree(p);
}
void operator delete[](void* p, std::size_t) noexcept
{
  countedFree(p);
}
void* operator new(std::size_t n, std::align_val_t align)
{
  return countedAlignedAlloc(n, align);
}
void* operator new[](std::size_t n, std::align_val_t align)
{
  return countedAlignedAlloc(n, align);
}
void operator delete(void* p, std::align_val_t align) noexcept
{
  countedAlignedFree(p, align);
}
void operator delete[](void* p, std::align_val_t align) noexcept
{
  countedAlignedFree(p, align);
}
void operator delete(void* p, std::size_t, std::align_val_t align) noexcept
{
  countedAlignedFree(p, align);
}
void operator delete[](void* p, std::size_t, std::align_val_t align) noexcept
{
  countedAlignedFree(p, align);
}

namespace
{
struct Shape
{
  std::vector<arm::Vec2> Points; // the outer loop
  std::vector<double> Sizes;
  std::vector<std::vector<arm::Vec2>> Holes; // clockwise loops inside, at HoleSize
  double HoleSize = 0.0;
};

Shape unitSquare(double h)
{
  return { { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } }, { h, h, h, h } };
}

// The paper's 4:1 contraction (Fig. 9), graded by vertex sizes.
Shape contraction(double scale)
{
  Shape s{ { { 0, 0 }, { 20, 0 }, { 20, 1 }, { 10, 1 }, { 10, 4 }, { 0, 4 } },
    { 0.5, 0.3, 0.3, 0.05, 0.4, 0.6 } };
  for (double& h : s.Sizes)
  {
    h *= scale;
  }
  return s;
}

// A perforated plate: the unit square with n x n holes (12-gons of radius
// 0.3 / n), uniform size h. The benchmark's h is a little longer than the
// holes' edges, so neither mesher splits them and both mesh about h (with
// h below the edge length Gmsh halves them and meshes twice as fine).
Shape perforated(int n, double h)
{
  Shape s = unitSquare(h);
  s.HoleSize = h;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      std::vector<arm::Vec2> hole;
      for (int k = 12; k > 0; --k)
      {
        const double a = 2.0 * M_PI * k / 12.0;
        hole.push_back({ (i + 0.5) / n + 0.3 / n * std::cos(a), (j + 0.5) / n + 0.3 / n * std::sin(a) });
      }
      s.Holes.push_back(hole);
    }
  }
  return s;
}

struct Result
{
  double Seconds = 0.0;
  std::size_t Triangles = 0;
  double MinAngle = 0.0;
  double MeanQuality = 0.0;
  double EdgesInRange = 0.0; // fraction within sqrt 2 of the size at their mid-points
  double SizeDeviation = 0.0; // mean |ln(length / size)| over the edges
  std::size_t PeakBytes = 0;
};

std::map<std::string, Result> g_results;

void quality(const std::vector<arm::Vec2>& p, const std::vector<std::array<std::size_t, 3>>& t,
  Result& r)
{
  double sum = 0.0;
  r.MinAngle = 180.0;
  for (const auto& tri : t)
  {
    sum += arm::radiusRatio(p[tri[0]], p[tri[1]], p[tri[2]]);
    r.MinAngle = std::min(r.MinAngle, arm::minAngleDeg(p[tri[0]], p[tri[1]], p[tri[2]]));
  }
  r.MeanQuality = t.empty() ? 0.0 : sum / t.size();
  r.Triangles = t.size();
}

// The fraction of edges whose length is within a factor sqrt 2 of the size
// asked at their mid-point (the edge bar), so that quality is compared at
// the same fidelity to the size field.
template <class Index>
void sizeFidelity(const std::vector<arm::Vec2>& p, const std::vector<std::array<Index, 3>>& t,
  const std::function<double(arm::Vec2)>& sizeAt, Result& result)
{
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(3 * t.size());
  for (const auto& tri : t)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.emplace_back(std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::size_t inRange = 0;
  double deviation = 0.0;
  for (const auto& e : edges)
  {
    const arm::Vec2 a = p[e.first];
    const arm::Vec2 b = p[e.second];
    const double r = arm::dist(a, b) / sizeAt(0.5 * (a + b));
    inRange += r >= M_SQRT1_2 && r <= M_SQRT2;
    deviation += std::fabs(std::log(r));
  }
  const double n = std::max<double>(1.0, static_cast<double>(edges.size()));
  result.EdgesInRange = inRange / n;
  result.SizeDeviation = deviation / n;
}

// The shape as the mesher's input: one loop through its points.
arm::BoundaryInput boundaryOf(const Shape& shape)
{
  arm::BoundaryInput in;
  in.Points = shape.Points;
  in.Sizes = shape.Sizes;
  std::vector<std::int32_t> loop(shape.Points.size());
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    loop[i] = static_cast<std::int32_t>(i);
  }
  in.Loops = { loop };
  for (const auto& hole : shape.Holes)
  {
    std::vector<std::int32_t> ids;
    for (const arm::Vec2& p : hole)
    {
      ids.push_back(static_cast<std::int32_t>(in.Points.size()));
      in.Points.push_back(p);
      in.Sizes.push_back(shape.HoleSize);
    }
    in.Loops.push_back(ids);
  }
  return in;
}

arm::SizeField frontField(const Shape& shape);

// The mesher at its defaults, or the front alone (no post-pass) with `alone`.
Result runFront(const Shape& shape, bool alone = false)
{
  const arm::BoundaryInput in = boundaryOf(shape);
  arm::MesherOptions options;
  options.OptimizePasses = alone ? 0 : options.OptimizePasses;
  g_peak = g_current.load();
  const std::size_t base = g_current.load();
  const auto start = std::chrono::steady_clock::now();
  const arm::MeshResult mesh = arm::generateMesh(in, options);
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.PeakBytes = g_peak.load() - base;
  if (!mesh.Ok)
  {
    std::fprintf(stderr, "advancing front failed: %s\n", mesh.Error.c_str());
    std::exit(1);
  }
  std::vector<std::array<std::size_t, 3>> tris;
  tris.reserve(mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    tris.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
      static_cast<std::size_t>(t[2]) });
  }
  quality(mesh.Points, tris, r);
  const double hMin = *std::min_element(shape.Sizes.begin(), shape.Sizes.end());
  const double hMax = *std::max_element(shape.Sizes.begin(), shape.Sizes.end());
  const arm::SizeField field = hMin < hMax ? frontField(shape) : arm::SizeField({}, {}, 1.25, hMax);
  sizeFidelity(mesh.Points, tris, [&field](arm::Vec2 x) { return field(x); }, r);
  return r;
}

// The advancing front's interior size field for a shape: the cone field over
// its boundary nodes (input vertices and the nodes that split the edges, with
// the sizes the mesher gave them), as Mesher2D builds it. Gmsh gets this very
// field, so both mesh the same sizes along the edges and inside.
arm::SizeField frontField(const Shape& shape)
{
  const arm::BoundaryInput in = boundaryOf(shape);
  arm::MesherOptions options;
  options.OptimizePasses = 0;
  const arm::MeshResult mesh = arm::generateMesh(in, options);
  std::vector<arm::Vec2> points;
  std::vector<double> sizes;
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (mesh.Markers[i] >= 0)
    {
      points.push_back(mesh.Points[i]);
      sizes.push_back(mesh.Sizes[i]);
    }
  }
  const double hMax = *std::max_element(shape.Sizes.begin(), shape.Sizes.end());
  return arm::SizeField(points, sizes, options.Gradation, hMax);
}

// algorithm: 5 = Delaunay, 6 = Frontal-Delaunay.
Result runGmsh(const Shape& shape, int algorithm)
{
  gmsh::model::add("bench");
  std::vector<int> points;
  for (std::size_t i = 0; i < shape.Points.size(); ++i)
  {
    points.push_back(
      gmsh::model::geo::addPoint(shape.Points[i].x, shape.Points[i].y, 0.0, shape.Sizes[i]));
  }
  std::vector<int> lines;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    lines.push_back(gmsh::model::geo::addLine(points[i], points[(i + 1) % points.size()]));
  }
  std::vector<int> loops = { gmsh::model::geo::addCurveLoop(lines) };
  for (const auto& hole : shape.Holes)
  {
    std::vector<int> holePoints;
    for (const arm::Vec2& p : hole)
    {
      holePoints.push_back(gmsh::model::geo::addPoint(p.x, p.y, 0.0, shape.HoleSize));
    }
    std::vector<int> holeLines;
    for (std::size_t i = 0; i < holePoints.size(); ++i)
    {
      holeLines.push_back(gmsh::model::geo::addLine(holePoints[i], holePoints[(i + 1) % holePoints.size()]));
    }
    loops.push_back(gmsh::model::geo::addCurveLoop(holeLines));
  }
  gmsh::model::geo::addPlaneSurface(loops);
  gmsh::model::geo::synchronize();
  gmsh::option::setNumber("Mesh.Algorithm", algorithm);
  // Gmsh meshes the same size field as the advancing front (frontField), on
  // the edges and inside. A uniform size needs no callback (it would only slow
  // Gmsh down).
  const double hMax = *std::max_element(shape.Sizes.begin(), shape.Sizes.end());
  const double hMin = *std::min_element(shape.Sizes.begin(), shape.Sizes.end());
  const bool graded = hMin < hMax;
  const arm::SizeField field = graded ? frontField(shape) : arm::SizeField(shape.Points, shape.Sizes, 1.25, hMax);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", graded ? 0 : 1);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", graded ? 0 : 1);
  if (graded)
  {
    gmsh::model::mesh::setSizeCallback(
      [&field](int, int, double x, double y, double) { return field({ x, y }); });
  }
  g_peak = g_current.load();
  const std::size_t base = g_current.load();
  const auto start = std::chrono::steady_clock::now();
  gmsh::model::mesh::generate(2);
  Result r;
  r.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.PeakBytes = g_peak.load() - base;
  std::vector<std::size_t> nodeTags;
  std::vector<double> coord;
  std::vector<double> parametric;
  gmsh::model::mesh::getNodes(nodeTags, coord, parametric, -1, -1, false, false);
  std::size_t maxTag = 0;
  for (auto tag : nodeTags)
  {
    maxTag = std::max(maxTag, tag);
  }
  std::vector<arm::Vec2> p(maxTag + 1);
  for (std::size_t i = 0; i < nodeTags.size(); ++i)
  {
    p[nodeTags[i]] = { coord[3 * i], coord[3 * i + 1] };
  }
  std::vector<std::size_t> elementTags;
  std::vector<std::size_t> elementNodes;
  gmsh::model::mesh::getElementsByType(2, elementTags, elementNodes);
  std::vector<std::array<std::size_t, 3>> tris(elementTags.size());
  for (std::size_t e = 0; e < elementTags.size(); ++e)
  {
    tris[e] = { elementNodes[3 * e], elementNodes[3 * e + 1], elementNodes[3 * e + 2] };
  }
  quality(p, tris, r);
  sizeFidelity(p, tris, [&field](arm::Vec2 x) { return field(x); }, r);
  if (graded)
  {
    gmsh::model::mesh::removeSizeCallback();
  }
  gmsh::model::remove();
  return r;
}

void report(benchmark::State& state, const std::string& key, const Result& r)
{
  state.SetIterationTime(r.Seconds);
  state.counters["triangles"] = static_cast<double>(r.Triangles);
  state.counters["tri_per_s"] = r.Triangles / r.Seconds;
  state.counters["min_angle"] = r.MinAngle;
  state.counters["mean_q"] = r.MeanQuality;
  state.counters["edges_in_range"] = r.EdgesInRange;
  state.counters["size_deviation"] = r.SizeDeviation;
  state.counters["peak_MB"] = r.PeakBytes / 1e6;
  state.counters["B_per_tri"] = static_cast<double>(r.PeakBytes) / r.Triangles;
  auto& best = g_results[key];
  if (best.Seconds == 0.0 || r.Seconds < best.Seconds)
  {
    best = r;
  }
}

// Target size for about n triangles in the unit square (equilateral: 0.433 h^2).
double sizeFor(double n)
{
  return std::sqrt(1.0 / (0.433 * n));
}

void BM_Square_AdvancingFront(benchmark::State& state)
{
  const double n = static_cast<double>(state.range(0));
  for (auto _ : state)
  {
    report(state, "square/" + std::to_string(state.range(0)) + "/front", runFront(unitSquare(sizeFor(n))));
  }
}

void BM_Square_FrontAlone(benchmark::State& state)
{
  const double n = static_cast<double>(state.range(0));
  for (auto _ : state)
  {
    report(state, "square/" + std::to_string(state.range(0)) + "/front alone",
      runFront(unitSquare(sizeFor(n)), true));
  }
}

void BM_Square_GmshDelaunay(benchmark::State& state)
{
  const double n = static_cast<double>(state.range(0));
  for (auto _ : state)
  {
    report(state, "square/" + std::to_string(state.range(0)) + "/delaunay", runGmsh(unitSquare(sizeFor(n)), 5));
  }
}

void BM_Square_GmshFrontal(benchmark::State& state)
{
  const double n = static_cast<double>(state.range(0));
  for (auto _ : state)
  {
    report(state, "square/" + std::to_string(state.range(0)) + "/frontal", runGmsh(unitSquare(sizeFor(n)), 6));
  }
}

void BM_Contraction_AdvancingFront(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "contraction/front", runFront(contraction(0.1)));
  }
}

void BM_Contraction_FrontAlone(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "contraction/front alone", runFront(contraction(0.1), true));
  }
}

void BM_Contraction_GmshDelaunay(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "contraction/delaunay", runGmsh(contraction(0.1), 5));
  }
}

void BM_Contraction_GmshFrontal(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "contraction/frontal", runGmsh(contraction(0.1), 6));
  }
}

#define SQUARE_SIZES ->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)
BENCHMARK(BM_Square_AdvancingFront) SQUARE_SIZES->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Square_FrontAlone)->Arg(100000)->Arg(1000000)->UseManualTime()
  ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Square_GmshDelaunay) SQUARE_SIZES->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Square_GmshFrontal) SQUARE_SIZES->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
void BM_Perforated_AdvancingFront(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "perforated 20x20/front", runFront(perforated(20, 0.008)));
  }
}

void BM_Perforated_FrontAlone(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "perforated 20x20/front alone", runFront(perforated(20, 0.008), true));
  }
}

void BM_Perforated_GmshDelaunay(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "perforated 20x20/delaunay", runGmsh(perforated(20, 0.008), 5));
  }
}

void BM_Perforated_GmshFrontal(benchmark::State& state)
{
  for (auto _ : state)
  {
    report(state, "perforated 20x20/frontal", runGmsh(perforated(20, 0.008), 6));
  }
}

BENCHMARK(BM_Perforated_AdvancingFront)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Perforated_FrontAlone)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Perforated_GmshDelaunay)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Perforated_GmshFrontal)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Contraction_AdvancingFront)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Contraction_FrontAlone)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Contraction_GmshDelaunay)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Contraction_GmshFrontal)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

void printSummary()
{
  std::printf("\n| case | mesher | triangles | time (s) | triangles/s | front / this | min angle | mean quality | edges in range | size deviation | peak MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> logN;
  std::vector<double> logT;
  for (const auto& [key, r] : g_results)
  {
    const std::string group = key.substr(0, key.rfind('/'));
    const std::string mesher = key.substr(key.rfind('/') + 1);
    const auto front = g_results.find(group + "/front");
    const double ratio = front == g_results.end()
      ? 0.0
      : (front->second.Triangles / front->second.Seconds) / (r.Triangles / r.Seconds);
    std::printf("| %s | %s | %zu | %.3f | %.0f | %.2f | %.1f | %.5f | %.1f%% | %.3f | %.1f |\n",
      group.c_str(), mesher.c_str(), r.Triangles, r.Seconds, r.Triangles / r.Seconds, ratio,
      r.MinAngle, r.MeanQuality, 100.0 * r.EdgesInRange, r.SizeDeviation, r.PeakBytes / 1e6);
    if (mesher == "front" && group.rfind("square/", 0) == 0)
    {
      logN.push_back(std::log(static_cast<double>(r.Triangles)));
      logT.push_back(std::log(r.Seconds));
    }
  }
  // Least-squares slope of log time against log N over the square sizes >= 1e4
  // (the smallest runs are dominated by fixed costs).
  if (logN.size() >= 3)
  {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int m = 0;
    for (std::size_t i = 0; i < logN.size(); ++i)
    {
      if (logN[i] < std::log(5000.0))
      {
        continue;
      }
      sx += logN[i];
      sy += logT[i];
      sxx += logN[i] * logN[i];
      sxy += logN[i] * logT[i];
      ++m;
    }
    const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx);
    std::printf("\nadvancing front: time ~ N^%.3f on the unit square (N >= 1e4)\n", slope);
  }
}
} // namespace

int main(int argc, char** argv)
{
  gmsh::initialize();
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printSummary();
  gmsh::finalize();
  return 0;
}
