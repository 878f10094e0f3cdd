// vtkSegmentTreeCellLocator against VTK's own locators (vtkStaticCellLocator,
// vtkCellTreeLocator, vtkCellLocator) and brute force, in one run: build time,
// memory, and queries per second on one thread and on all threads, for query
// points uniform in the bounding box, distributed like the mesh, and taken from
// a second mesh in its storage order (a real probe). Then the paper's case
// (20,000 points in an 800-element graded mesh against a straightforward
// search) and a whole probe of a graded mesh against vtkProbeFilter.
#include "BenchLocator.h"
#include "vtkAdvancingFrontMesher.h"
#include "vtkSegmentTreeCellLocator.h"
#include "vtkSegmentTreeProbeFilter.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkSMPTools.h"

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

using namespace armbench;

namespace
{
// The fastest of `runs` timings of f(): the paper's case takes milliseconds,
// where one run on this shared machine is mostly noise.
template <class F>
double fastestOf(int runs, F&& f)
{
  double best = HUGE_VAL;
  for (int r = 0; r < runs; ++r)
  {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds(t0));
  }
  return best;
}

std::size_t heapInUse()
{
  // Large arrays come from mmap (aligned, huge-page advised): count those too.
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

struct Row
{
  std::string Mesh;
  std::string Locator;
  vtkIdType Cells = 0;
  double Build = 0.0;
  double BytesPerCell = 0.0;
  std::map<std::string, double> Rate; // query set (and threads) -> queries per second
};
std::vector<Row> g_rows;

struct MeshCase
{
  std::string Name;
  std::function<vtkSmartPointer<vtkUnstructuredGrid>()> Make;
  // Query sets: name -> points.
  std::function<std::map<std::string, Points>(vtkDataSet*)> Queries;
};

std::map<std::string, vtkSmartPointer<vtkUnstructuredGrid>> g_meshCache;
std::map<std::string, std::map<std::string, Points>> g_queryCache;

vtkUnstructuredGrid* cachedMesh(const MeshCase& mc)
{
  auto& mesh = g_meshCache[mc.Name];
  if (!mesh)
  {
    mesh = mc.Make();
    g_queryCache[mc.Name] = mc.Queries(mesh);
  }
  return mesh;
}

// Queries per second of every query set of the mesh on one and two threads
// into the row and the counters; rateOf(set, points, threads, &found)
// measures one.
template <class RateOf>
void measureRates(benchmark::State& state, const MeshCase& mc, Row& row, RateOf&& rateOf)
{
  for (const auto& [set, points] : g_queryCache[mc.Name])
  {
    for (int threads : { 1, 2 })
    {
      vtkIdType found = 0;
      const double rate = rateOf(set, points, threads, &found);
      const std::string key = set + (threads == 1 ? "/1t" : "/2t");
      row.Rate[key] = rate;
      state.counters[key] = rate;
      state.counters[set + "_found"] = static_cast<double>(found);
    }
  }
  state.counters["cells"] = static_cast<double>(row.Cells);
  state.counters["B_per_cell"] = row.BytesPerCell;
  g_rows.push_back(row);
}

void runBruteForce(benchmark::State& state, const MeshCase& mc)
{
  for (auto _ : state)
  {
    vtkUnstructuredGrid* mesh = cachedMesh(mc);
    BruteForceSearch search;
    const auto t0 = Clock::now();
    search.build(mesh);
    Row row;
    row.Build = seconds(t0);
    row.BytesPerCell = static_cast<double>(search.bytes()) / mesh->GetNumberOfCells();
    row.Mesh = mc.Name;
    row.Locator = "BruteForce";
    row.Cells = mesh->GetNumberOfCells();
    state.SetIterationTime(row.Build);
    measureRates(state, mc, row,
      [&](const std::string& set, const Points& points, int threads, vtkIdType* found) {
        state.counters[set + "_asked"] = static_cast<double>(search.queryCount(points.size()));
        return bruteForceRate(search, points, threads, found);
      });
  }
}

void runLocator(benchmark::State& state, const MeshCase& mc, const std::string& name)
{
  for (auto _ : state)
  {
    vtkUnstructuredGrid* mesh = cachedMesh(mc);
    auto locator = makeLocator(name);
    locator->SetDataSet(mesh);
    const std::size_t before = heapInUse();
    const auto t0 = Clock::now();
    locator->BuildLocator();
    Row row;
    row.Build = seconds(t0);
    row.BytesPerCell = static_cast<double>(heapInUse() - before) / mesh->GetNumberOfCells();
    row.Mesh = mc.Name;
    row.Locator = name;
    row.Cells = mesh->GetNumberOfCells();
    state.SetIterationTime(row.Build);
    measureRates(state, mc, row,
      [&](const std::string&, const Points& points, int threads, vtkIdType* found) {
        return queryRate(locator, points, threads, found);
      });
  }
}

std::map<std::string, Points> standardQueries(vtkDataSet* ds, int count, vtkDataSet* second)
{
  std::map<std::string, Points> q;
  q["random"] = uniformInBox(ds, count, 1);
  q["like_mesh"] = likeTheMesh(ds, count, 2);
  if (second)
  {
    q["probe_order"] = pointsOf(second, count);
  }
  return q;
}

// The paper's case: 20,000 points in an 800-element graded mesh, segment tree
// against a straightforward search over all cells with the same exact test.
void BM_PaperCase(benchmark::State& state)
{
  for (auto _ : state)
  {
    // The 4:1 contraction meshed to about 800 triangles.
    vtkNew<vtkPoints> pts;
    const double xy[6][2] = { { 0, 0 }, { 20, 0 }, { 20, 1 }, { 10, 1 }, { 10, 4 }, { 0, 4 } };
    const double sizes[6] = { 0.592, 0.359, 0.359, 0.052, 0.458, 0.655 };
    vtkNew<vtkDoubleArray> h;
    h->SetName("MeshSize");
    for (int i = 0; i < 6; ++i)
    {
      pts->InsertNextPoint(xy[i][0], xy[i][1], 0);
      h->InsertNextValue(sizes[i]);
    }
    vtkNew<vtkCellArray> lines;
    const vtkIdType loop[7] = { 0, 1, 2, 3, 4, 5, 0 };
    lines->InsertNextCell(7, loop);
    vtkNew<vtkPolyData> boundary;
    boundary->SetPoints(pts);
    boundary->SetLines(lines);
    boundary->GetPointData()->AddArray(h);
    vtkNew<vtkAdvancingFrontMesher> mesher;
    mesher->SetInputData(boundary);
    mesher->Update();
    vtkUnstructuredGrid* mesh = mesher->GetOutput();
    const Points queries = uniformInBox(mesh, 20000, 7);

    const auto t0 = Clock::now();
    vtkNew<vtkSegmentTreeCellLocator> locator;
    locator->SetDataSet(mesh);
    locator->BuildLocator();
    const double build = seconds(t0);
    // Both searches only find the cell (and its points): FindCellPoints, not
    // FindCell, which would also copy the cell into a vtkGenericCell.
    vtkNew<vtkGenericCell> cell;
    vtkNew<vtkIdList> cellPoints;
    double weights[3];
    vtkIdType treeHits = 0;
    const double tree = fastestOf(5, [&] {
      treeHits = 0;
      for (const auto& q : queries)
      {
        const double x[3] = { q[0], q[1], q[2] };
        treeHits += locator->FindCellPoints(x, 0.0, cell, weights, cellPoints) >= 0;
      }
    });

    // Straightforward: every cell until one holds the point.
    std::vector<arm::Vec2> corners(3 * mesh->GetNumberOfCells());
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      mesh->GetCellPoints(c, ids);
      for (int k = 0; k < 3; ++k)
      {
        double p[3];
        mesh->GetPoint(ids->GetId(k), p);
        corners[3 * c + k] = { p[0], p[1] };
      }
    }
    const vtkIdType nCells = mesh->GetNumberOfCells(); // not a virtual call per cell
    auto scan = [&](const Points& points, vtkIdType& hits) {
      hits = 0;
      for (const auto& q : points)
      {
        const arm::Vec2 p{ q[0], q[1] };
        for (vtkIdType c = 0; c < nCells; ++c)
        {
          const arm::Vec2 a = corners[3 * c], b = corners[3 * c + 1], d = corners[3 * c + 2];
          if (arm::orient(a, b, p) >= 0 && arm::orient(b, d, p) >= 0 && arm::orient(d, a, p) >= 0)
          {
            ++hits;
            break;
          }
        }
      }
    };
    vtkIdType bruteHits = 0;
    const double brute = fastestOf(5, [&] { scan(queries, bruteHits); });

    // The straightforward search a VTK user would write: every cell's own
    // vtkCell::EvaluatePosition until one holds the point.
    vtkIdType vtkHits = 0;
    vtkNew<vtkGenericCell> scanCell;
    const auto t3 = Clock::now();
    for (const auto& q : queries)
    {
      double x[3] = { q[0], q[1], q[2] };
      double closest[3], pcoords[3], dist2, w[3];
      int subId;
      for (vtkIdType c = 0; c < nCells; ++c)
      {
        mesh->GetCell(c, scanCell);
        if (scanCell->EvaluatePosition(x, closest, subId, pcoords, dist2, w) == 1)
        {
          ++vtkHits;
          break;
        }
      }
    }
    const double bruteVtk = seconds(t3);

    // The paper does not say how its 20,000 points lie; the method of [19],
    // where the case comes from, interpolates through a fine regular mesh. So
    // a second set: the nodes of a regular 400 x 50 grid over the bounding box
    // in row order, each query starting from the cell the previous one found
    // (FindCellPoints' hint), then the tree.
    const double* bounds = mesh->GetBounds();
    Points grid;
    for (int j = 0; j < 50; ++j)
    {
      for (int i = 0; i < 400; ++i)
      {
        grid.push_back({ bounds[0] + (i + 0.5) * (bounds[1] - bounds[0]) / 400,
          bounds[2] + (j + 0.5) * (bounds[3] - bounds[2]) / 50, 0.0 });
      }
    }
    vtkIdType gridHits = 0;
    const double treeGrid = fastestOf(5, [&] {
      gridHits = 0;
      vtkIdType hint = -1;
      for (const auto& q : grid)
      {
        const double x[3] = { q[0], q[1], q[2] };
        const vtkIdType c = locator->FindCellPoints(x, 0.0, cell, weights, cellPoints, hint);
        gridHits += c >= 0;
        hint = c >= 0 ? c : hint;
      }
    });
    vtkIdType gridBruteHits = 0;
    const double bruteGrid = fastestOf(5, [&] { scan(grid, gridBruteHits); });
    state.counters["grid_speedup"] = bruteGrid / treeGrid;
    state.counters["grid_hits_equal"] = gridHits == gridBruteHits ? 1 : 0;
    std::printf("paper case, 20000 grid points in row order with the previous cell as hint: "
                "segment tree %.4f s, straightforward %.4f s: speedup %.0f (%.0f with the "
                "build); hits %lld vs %lld\n",
      treeGrid, bruteGrid, bruteGrid / treeGrid, bruteGrid / (treeGrid + build),
      static_cast<long long>(gridHits), static_cast<long long>(gridBruteHits));
    state.SetIterationTime(tree);
    state.counters["cells"] = static_cast<double>(mesh->GetNumberOfCells());
    state.counters["speedup"] = brute / tree;
    state.counters["speedup_with_build"] = brute / (tree + build);
    state.counters["speedup_vs_evaluate_position"] = bruteVtk / tree;
    state.counters["hits_equal"] = treeHits == bruteHits ? 1 : 0;
    std::printf("paper case: %lld cells, 20000 points: segment tree %.4f s (+%.4f s build), "
                "straightforward %.4f s: speedup %.0f (%.0f with the build); hits %lld vs %lld; "
                "straightforward with vtkCell::EvaluatePosition %.4f s: speedup %.0f (%.0f with "
                "the build), hits %lld\n",
      static_cast<long long>(mesh->GetNumberOfCells()), tree, build, brute, brute / tree,
      brute / (tree + build), static_cast<long long>(treeHits), static_cast<long long>(bruteHits),
      bruteVtk, bruteVtk / tree, bruteVtk / (tree + build), static_cast<long long>(vtkHits));
  }
}

// A whole probe of a graded mesh from a graded mesh, build included.
void BM_WholeProbe(benchmark::State& state, const std::string& how)
{
  for (auto _ : state)
  {
    auto& source = g_meshCache["graded"];
    if (!source)
    {
      source = frontMesh(0.0015, 1000.0);
      g_queryCache["graded"] = standardQueries(source, 50000, nullptr);
    }
    auto& target = g_meshCache["whole_probe_target"]; // not the locator case's second mesh
    if (!target)
    {
      target = frontMesh(0.00107, 1000.0); // about 1e6 points
    }
    vtkNew<vtkDoubleArray> f;
    f->SetName("f");
    f->SetNumberOfValues(source->GetNumberOfPoints());
    for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
    {
      double x[3];
      source->GetPoint(i, x);
      f->SetValue(i, x[0] + 2 * x[1]);
    }
    source->GetPointData()->AddArray(f);
    const auto t0 = Clock::now();
    vtkIdType points = 0;
    if (how.rfind("SegmentTreeProbe", 0) == 0)
    {
      const int threads = how == "SegmentTreeProbe" ? 1 : 2;
      vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false }, [&]() {
        vtkNew<vtkSegmentTreeProbeFilter> probe;
        probe->SetInputData(target);
        probe->SetSourceData(source);
        probe->SampleSourceCellDataOff();
        probe->Update();
        points = probe->GetOutput()->GetNumberOfPoints();
      });
    }
    else
    {
      vtkNew<vtkProbeFilter> probe;
      probe->SetInputData(target);
      probe->SetSourceData(source);
      auto locator = makeLocator(how);
      probe->SetCellLocatorPrototype(locator);
      probe->Update();
      points = probe->GetOutput()->GetNumberOfPoints();
    }
    const double s = seconds(t0);
    state.SetIterationTime(s);
    state.counters["points"] = static_cast<double>(points);
    Row row;
    row.Mesh = "whole probe";
    row.Locator = how;
    row.Cells = source->GetNumberOfCells();
    row.Build = s;
    g_rows.push_back(row);
  }
}

std::vector<MeshCase> meshCases()
{
  std::vector<MeshCase> cases;
  for (int n : { 22, 71, 224, 707 })
  {
    const std::string name = "uniform " + std::to_string(2 * n * n);
    cases.push_back({ name, [n]() { return gridTriangles(n, [](double&, double&) {}); },
      [n](vtkDataSet* ds) {
        auto second = gridTriangles(n - 1, [](double& x, double& y) {
          x = 0.999 * x + 0.0005;
          y = 0.999 * y + 0.0005;
        });
        return standardQueries(ds, 100000, second);
      } });
  }
  cases.push_back({ "graded", []() { return frontMesh(0.0015, 1000.0); },
    [](vtkDataSet* ds) {
      auto second = frontMesh(0.0014, 1000.0);
      g_meshCache["graded_second"] = second;
      return standardQueries(ds, 50000, second);
    } });
  // Graded everywhere, as adaptive FEM grades toward a corner singularity:
  // h grows from 4.05e-6 at (0, 0) in proportion to the distance (gradation
  // 1.005) up to 4.05e-3, a ratio of 1000 across the whole square (just over
  // 1e6 cells, the size of the targets).
  cases.push_back({ "graded h~r", []() { return frontMesh(0.00405, 1000.0, 1.005, 0.0, 0.0); },
    [](vtkDataSet* ds) {
      auto second = frontMesh(0.0037, 1000.0, 1.005, 0.0, 0.0);
      return standardQueries(ds, 50000, second);
    } });
  cases.push_back({ "x^4 y^4", []() {
                     return gridTriangles(707, [](double& x, double& y) {
                       x = x * x * x * x;
                       y = y * y * y * y;
                     });
                   },
    [](vtkDataSet* ds) {
      auto q = standardQueries(ds, 50000, nullptr);
      // Uniform random points mapped the same way: where a probe onto a mesh of
      // the same grading asks.
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> u(0.0, 1.0);
      Points mapped(50000);
      for (auto& p : mapped)
      {
        const double x = u(rng), y = u(rng);
        p = { x * x * x * x, y * y * y * y, 0.0 };
      }
      q["like_mesh"] = mapped;
      auto second = gridTriangles(600, [](double& x, double& y) {
        x = x * x * x * x;
        y = y * y * y * y;
      });
      q["probe_order"] = pointsOf(second, 50000);
      return q;
    } });
  for (int n : { 26, 55 })
  {
    const std::string name = "tets " + std::to_string(6 * n * n * n);
    cases.push_back({ name, [n]() { return cubeTets(n); },
      [n](vtkDataSet* ds) { return standardQueries(ds, 50000, cubeTets(n - 1)); } });
  }
  return cases;
}

void printSummary()
{
  std::printf("\n| mesh | locator | cells | build (s) | bytes/cell | random 1t | random 2t | like mesh 1t | like mesh 2t | probe order 1t | probe order 2t |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : g_rows)
  {
    auto rate = [&](const std::string& k) {
      auto it = r.Rate.find(k);
      return it == r.Rate.end() ? std::string("-") : std::to_string(static_cast<long long>(it->second));
    };
    std::printf("| %s | %s | %lld | %.3f | %.0f | %s | %s | %s | %s | %s | %s |\n", r.Mesh.c_str(),
      r.Locator.c_str(), static_cast<long long>(r.Cells), r.Build, r.BytesPerCell,
      rate("random/1t").c_str(), rate("random/2t").c_str(), rate("like_mesh/1t").c_str(),
      rate("like_mesh/2t").c_str(), rate("probe_order/1t").c_str(), rate("probe_order/2t").c_str());
  }
  // Ratios of the segment tree to each peer, per mesh and query set.
  std::printf("\n| mesh | query set | vs Static | vs CellTree | vs CellLocator | vs brute force |\n|---|---|---|---|---|---|\n");
  std::map<std::string, std::map<std::string, const Row*>> byMesh;
  for (const Row& r : g_rows)
  {
    byMesh[r.Mesh][r.Locator] = &r;
  }
  for (const auto& [mesh, rows] : byMesh)
  {
    auto ours = rows.find("SegmentTree");
    if (ours == rows.end())
    {
      continue;
    }
    for (const auto& [set, rate] : ours->second->Rate)
    {
      std::printf("| %s | %s |", mesh.c_str(), set.c_str());
      for (const char* peer : { "Static", "CellTree", "Cell", "BruteForce" })
      {
        auto it = rows.find(peer);
        if (it != rows.end() && it->second->Rate.count(set))
        {
          std::printf(" %.2f |", rate / it->second->Rate.at(set));
        }
        else
        {
          std::printf(" - |");
        }
      }
      std::printf("\n");
    }
  }
}
} // namespace

int main(int argc, char** argv)
{
  static const std::vector<MeshCase> cases = meshCases();
  for (const MeshCase& mc : cases)
  {
    for (const char* name : { "SegmentTree", "Static", "CellTree", "Cell" })
    {
      benchmark::RegisterBenchmark(("Locator/" + mc.Name + "/" + name).c_str(),
        [&mc, name](benchmark::State& s) { runLocator(s, mc, name); })
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark(("Locator/" + mc.Name + "/BruteForce").c_str(),
      [&mc](benchmark::State& s) { runBruteForce(s, mc); })
      ->Iterations(1)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("PaperCase", BM_PaperCase)->Iterations(1)->UseManualTime();
  for (const char* how : { "SegmentTreeProbe", "SegmentTreeProbe/2t", "Static", "CellTree" })
  {
    benchmark::RegisterBenchmark((std::string("WholeProbe/") + how).c_str(),
      [how](benchmark::State& s) { BM_WholeProbe(s, how); })
      ->Iterations(1)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printSummary();
  return 0;
}
