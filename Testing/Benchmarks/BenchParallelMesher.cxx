// The mesher on one thread against two (Filters/Core/Parallel) on the unit
// square at about 1e6 and 1e7 triangles, through the Core (generateMesh and
// generateMeshInParallel) and through what a user runs, the VTK filter's
// Update (vtkAdvancingFrontMesher with NumberOfThreads 1 and 2): time,
// triangles per second, the ratio of two threads to one in the same run, and
// peak memory per triangle: the heap through the allocation functions (all of
// the Core's memory; VTK's arrays are allocated with malloc and not counted
// there, so the VTK rows also give the output's own size per triangle, which
// is held after the Core's arrays are freed).
//
//   ./build/bin/BenchParallelMesher [--triangles 1e6,1e7] [--repeat n]
//                                   [--paths core,filter] [--threads 1,2]
//
// (--paths core --threads 2 --triangles 1e8: the largest run, alone.)
// Each configuration runs `repeat` times (default 3 below 5e6 triangles, 1
// above) and keeps the fastest run, since other work on a shared machine
// only ever slows a run down.
#include "Meshing/Mesher2D.h"
#include "Parallel/ParallelMesher.h"
#include "vtkAdvancingFrontMesher.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

// Heap accounting through the global allocation functions: current and peak bytes.
namespace
{
std::atomic<std::size_t> g_current{ 0 };
std::atomic<std::size_t> g_peak{ 0 };

void* countedAlloc(std::size_t n, std::size_t align)
{
  const std::size_t header = std::max<std::size_t>(16, align);
  void* p = align > 16 ? std::aligned_alloc(align, (n + header + align - 1) / align * align)
                       : std::malloc(n + header);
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
  return static_cast<char*>(p) + header;
}

void countedFree(void* p, std::size_t align)
{
  if (p)
  {
    char* base = static_cast<char*>(p) - std::max<std::size_t>(16, align);
    g_current.fetch_sub(*reinterpret_cast<std::size_t*>(base));
    std::free(base);
  }
}
} // namespace

void* operator new(std::size_t n) { return countedAlloc(n, 16); }
void* operator new[](std::size_t n) { return countedAlloc(n, 16); }
void operator delete(void* p) noexcept { countedFree(p, 16); }
void operator delete[](void* p) noexcept { countedFree(p, 16); }
void operator delete(void* p, std::size_t) noexcept { countedFree(p, 16); }
void operator delete[](void* p, std::size_t) noexcept { countedFree(p, 16); }
void* operator new(std::size_t n, std::align_val_t a) { return countedAlloc(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return countedAlloc(n, static_cast<std::size_t>(a)); }
void operator delete(void* p, std::align_val_t a) noexcept { countedFree(p, static_cast<std::size_t>(a)); }
void operator delete[](void* p, std::align_val_t a) noexcept { countedFree(p, static_cast<std::size_t>(a)); }
void operator delete(void* p, std::size_t, std::align_val_t a) noexcept
{
  countedFree(p, static_cast<std::size_t>(a));
}
void operator delete[](void* p, std::size_t, std::align_val_t a) noexcept
{
  countedFree(p, static_cast<std::size_t>(a));
}

namespace
{
std::string machine()
{
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  std::string model = "unknown CPU";
  while (std::getline(cpuinfo, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  std::ostringstream s;
  s << model << ", " << std::thread::hardware_concurrency() << " cores";
  return s.str();
}

struct Run
{
  double Seconds = HUGE_VAL;
  std::size_t Triangles = 0;
  double HeapPerTriangle = 0.0;
  double OutputPerTriangle = 0.0;
  int Parts = 1;
};

// The fastest of `repeat` runs of `mesh` (which returns the triangle count
// and sets the parts and the VTK output's bytes).
template <typename F>
Run measure(int repeat, F mesh)
{
  Run best;
  for (int r = 0; r < repeat; ++r)
  {
    const std::size_t heapBefore = g_current.load();
    g_peak.store(heapBefore);
    const auto start = std::chrono::steady_clock::now();
    int parts = 1;
    double outputBytes = 0.0;
    const std::size_t triangles = mesh(parts, outputBytes);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double heap = static_cast<double>(g_peak.load() - heapBefore);
    if (seconds < best.Seconds)
    {
      best.Seconds = seconds;
      best.Triangles = triangles;
      best.HeapPerTriangle = heap / std::max<std::size_t>(1, triangles);
      best.OutputPerTriangle = outputBytes / std::max<std::size_t>(1, triangles);
      best.Parts = parts;
    }
  }
  return best;
}
} // namespace

int main(int argc, char** argv)
{
  std::vector<double> counts{ 1e6, 1e7 };
  int repeat = 0;
  bool corePath = true, filterPath = true;
  std::vector<int> threadCounts{ 1, 2 };
  auto items = [](const std::string& text) {
    std::vector<std::string> out;
    std::stringstream list(text);
    std::string item;
    while (std::getline(list, item, ','))
    {
      out.push_back(item);
    }
    return out;
  };
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string option = argv[i];
    if (option == "--triangles")
    {
      counts.clear();
      std::stringstream list(argv[i + 1]);
      std::string item;
      while (std::getline(list, item, ','))
      {
        counts.push_back(std::atof(item.c_str()));
      }
    }
    else if (option == "--repeat")
    {
      repeat = std::max(1, std::atoi(argv[i + 1]));
    }
    else if (option == "--paths")
    {
      corePath = filterPath = false;
      for (const std::string& path : items(argv[i + 1]))
      {
        corePath = corePath || path == "core";
        filterPath = filterPath || path == "filter";
      }
    }
    else if (option == "--threads")
    {
      threadCounts.clear();
      for (const std::string& t : items(argv[i + 1]))
      {
        threadCounts.push_back(std::max(1, std::atoi(t.c_str())));
      }
    }
    else
    {
      std::fprintf(stderr,
        "usage: %s [--triangles 1e6,1e7] [--repeat n] [--paths core,filter] [--threads 1,2]\n",
        argv[0]);
      return 2;
    }
  }
  std::printf("Machine: %s\n\n", machine().c_str());
  std::printf("| triangles asked | path | threads | parts | triangles | time (s) | triangles/s | "
              "2 threads / 1 | peak heap B/triangle | VTK output B/triangle |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const double count : counts)
  {
    // An equilateral triangle of side h covers 0.433 h^2.
    const double h = std::sqrt(1.0 / (0.4330127018922193 * count));
    const int runs = repeat > 0 ? repeat : (count < 5e6 ? 3 : 1);
    arm::BoundaryInput square;
    square.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    square.Loops = { { 0, 1, 2, 3 } };
    arm::MesherOptions options;
    options.TargetSize = h;
    vtkNew<vtkPolyData> boundary;
    {
      vtkNew<vtkPoints> points;
      for (const arm::Vec2& p : square.Points)
      {
        points->InsertNextPoint(p.x, p.y, 0.0);
      }
      vtkNew<vtkCellArray> polys;
      const vtkIdType ids[4] = { 0, 1, 2, 3 };
      polys->InsertNextCell(4, ids);
      boundary->SetPoints(points);
      boundary->SetPolys(polys);
    }
    for (const char* path : { "Core", "VTK filter Update" })
    {
      const bool core = std::string(path) == "Core";
      if (!(core ? corePath : filterPath))
      {
        continue;
      }
      double oneThread = 0.0;
      for (const int threads : threadCounts)
      {
        const Run run = measure(runs, [&](int& parts, double& outputBytes) -> std::size_t {
          if (core)
          {
            arm::ParallelOptions parallel;
            parallel.Threads = threads;
            arm::ParallelStats stats;
            const arm::MeshResult mesh = threads == 1
              ? arm::generateMesh(square, options)
              : arm::generateMeshInParallel(square, options, parallel, &stats);
            parts = stats.Parts;
            if (threads > 1)
            {
              std::fprintf(stderr, "  stages: check %.2f s, decomposition %.2f s, parts %.2f s, join %.2f s\n",
                stats.CheckSeconds, stats.DecomposeSeconds, stats.MeshSeconds, stats.JoinSeconds);
            }
            if (!mesh.Ok)
            {
              std::fprintf(stderr, "meshing failed: %s\n", mesh.Error.c_str());
              std::exit(1);
            }
            return mesh.Triangles.size();
          }
          vtkNew<vtkAdvancingFrontMesher> mesher;
          mesher->SetInputData(boundary);
          mesher->SetTargetSize(h);
          mesher->SetNumberOfThreads(threads);
          mesher->Update();
          parts = threads;
          outputBytes = 1024.0 * static_cast<double>(mesher->GetOutput()->GetActualMemorySize());
          return static_cast<std::size_t>(mesher->GetOutput()->GetNumberOfCells());
        });
        if (threads == 1)
        {
          oneThread = run.Seconds;
        }
        char ratio[32] = "1.00";
        if (threads > 1 && oneThread <= 0.0)
        {
          std::snprintf(ratio, sizeof(ratio), "-");
        }
        else if (threads > 1)
        {
          std::snprintf(ratio, sizeof(ratio), "%.2f", oneThread / run.Seconds);
        }
        std::printf("| %.0e | %s | %d | %d | %zu | %.2f | %.0f | %s | %.0f | %.0f |\n", count, path, threads,
          run.Parts, run.Triangles, run.Seconds, run.Triangles / run.Seconds, ratio, run.HeapPerTriangle,
          run.OutputPerTriangle);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
