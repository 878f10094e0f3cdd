// One adaptive step as a user runs it (vtkAdaptiveRemesher::Update) from an
// old mesh of about N triangles to a new one of about N, with the time of each
// stage, against the mesher's own time (vtkAdvancingFrontMesher::Update) for a
// mesh of the same count on the same square. The solution has a circular front
// (tanh of width 0.02) and a smooth part, so the new sizes grade over a factor
// of about 20. The step's time is given as wall time and as the process's CPU
// time (std::clock), which a shared machine disturbs less, and the new mesh's
// smallest angle and mean 2r/R; the last line, "RESULT key=value ...", is for
// FreeFem/run_adaptive_step.sh.
//   BenchAdaptiveStep [triangles (1e6)] [whole|patches] [threads (1)]
// The step's Number Of Threads is 1 unless given (the FreeFEM comparison is
// single-threaded); the uniform meshes are made on one thread.
#include "vtkAdaptiveRemesher.h"
#include "vtkAdvancingFrontMesher.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

namespace
{
vtkSmartPointer<vtkPolyData> unitSquare()
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  lines->InsertNextCell(5);
  for (const auto& c : corners)
  {
    lines->InsertCellPoint(pts->InsertNextPoint(c[0], c[1], 0.0));
  }
  lines->InsertCellPoint(0);
  pd->SetPoints(pts);
  pd->SetLines(lines);
  return pd;
}

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double cpuSeconds(std::clock_t start)
{
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// The smallest angle (degrees) and the mean 2r/R of a mesh's triangles, by
// the same formulas as FreeFem/mesh_quality.py for FreeFEM's meshes.
void quality(vtkUnstructuredGrid* mesh, double& minAngle, double& meanQuality)
{
  minAngle = 180.0;
  double sum = 0.0;
  vtkIdType triangles = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, count, ids);
    if (count != 3)
    {
      continue;
    }
    double p[3][3];
    for (int i = 0; i < 3; ++i)
    {
      mesh->GetPoint(ids[i], p[i]);
    }
    double side[3];
    for (int i = 0; i < 3; ++i)
    {
      side[i] =
        std::hypot(p[(i + 1) % 3][0] - p[(i + 2) % 3][0], p[(i + 1) % 3][1] - p[(i + 2) % 3][1]);
    }
    const double area = 0.5 * std::abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) -
                                       (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]));
    const double s = 0.5 * (side[0] + side[1] + side[2]);
    sum += 8.0 * area * area / (s * side[0] * side[1] * side[2]);
    for (int i = 0; i < 3; ++i)
    {
      const double a = side[i], b = side[(i + 1) % 3], d = side[(i + 2) % 3];
      const double cosine = std::max(-1.0, std::min(1.0, (b * b + d * d - a * a) / (2.0 * b * d)));
      minAngle = std::min(minAngle, std::acos(cosine) * 180.0 / 3.14159265358979323846);
    }
    ++triangles;
  }
  meanQuality = triangles ? sum / triangles : 0.0;
}

// The size of an equilateral mesh of the unit square with about n triangles.
double uniformSize(double n)
{
  return std::sqrt(4.0 / (std::sqrt(3.0) * n));
}
}

int main(int argc, char** argv)
{
  const double n = argc > 1 ? std::atof(argv[1]) : 1e6;
  const bool patches = argc > 2 && std::string(argv[2]) == "patches";
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  if (!(n >= 100.0) || threads < 0)
  {
    std::fprintf(stderr, "usage: BenchAdaptiveStep [triangles >= 100] [whole|patches] [threads]\n");
    return 2;
  }

  // The old mesh: uniform, with the solution on it.
  vtkNew<vtkAdvancingFrontMesher> oldMesher;
  oldMesher->SetInputData(unitSquare());
  oldMesher->SetTargetSize(uniformSize(n));
  oldMesher->SetNumberOfThreads(1); // the step meshes on one thread: compare like with like
  auto t0 = std::chrono::steady_clock::now();
  oldMesher->Update();
  const double oldSeconds = seconds(t0);
  auto old = vtkSmartPointer<vtkUnstructuredGrid>::New();
  old->ShallowCopy(oldMesher->GetOutput());
  vtkNew<vtkDoubleArray> u;
  u->SetName("u");
  u->SetNumberOfValues(old->GetNumberOfPoints());
  for (vtkIdType i = 0; i < old->GetNumberOfPoints(); ++i)
  {
    double p[3];
    old->GetPoint(i, p);
    const double r = std::hypot(p[0] - 0.5, p[1] - 0.5);
    u->SetValue(i, std::tanh((r - 0.3) / 0.02) + 0.5 * p[0] * p[0]);
  }
  old->GetPointData()->AddArray(u);

  vtkNew<vtkAdaptiveRemesher> step;
  step->SetInputData(old);
  step->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  step->SetTargetNumberOfCells(static_cast<vtkIdType>(n));
  step->SetMode(patches ? vtkAdaptiveRemesher::PATCHES : vtkAdaptiveRemesher::WHOLE_DOMAIN);
  step->SetNumberOfThreads(threads);
  t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  step->Update();
  const double stepCpuSeconds = cpuSeconds(c0);
  const double stepSeconds = seconds(t0);
  const vtkIdType made = step->GetOutput()->GetNumberOfCells();
  if (made == 0)
  {
    std::fprintf(stderr, "the adaptive step made no mesh\n");
    return 1;
  }

  // The mesher alone on the same square, for a uniform mesh of the count made.
  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputData(unitSquare());
  mesher->SetTargetSize(uniformSize(static_cast<double>(made)));
  mesher->SetNumberOfThreads(1);
  t0 = std::chrono::steady_clock::now();
  mesher->Update();
  const double meshSeconds = seconds(t0);
  const vtkIdType uniformMade = mesher->GetOutput()->GetNumberOfCells();

  std::printf("old mesh: %lld triangles (%.2f s)\n",
    static_cast<long long>(old->GetNumberOfCells()), oldSeconds);
  std::printf("adaptive step (%s, %lld cells asked, %d thread(s)): %lld triangles in %.2f s, %d "
              "mesh(es) made\n",
    patches ? "patches" : "whole domain", static_cast<long long>(n), threads,
    static_cast<long long>(made), stepSeconds, step->GetMeshesMade());
  std::printf("  CPU %.2f s\n", stepCpuSeconds);
  std::printf("  size field %.2f s, boundary %.2f s, mesh %.2f s, transfer %.2f s, other %.2f s\n",
    step->GetSizeFieldSeconds(), step->GetBoundarySeconds(), step->GetMeshSeconds(),
    step->GetTransferSeconds(),
    stepSeconds - step->GetSizeFieldSeconds() - step->GetBoundarySeconds() -
      step->GetMeshSeconds() - step->GetTransferSeconds());
  std::printf("mesher alone: %lld uniform triangles in %.2f s\n",
    static_cast<long long>(uniformMade), meshSeconds);
  const double perTriangle = (stepSeconds / made) / (meshSeconds / uniformMade);
  std::printf("step / mesher per triangle: %.2f (step's mesh stage alone: %.2f)\n", perTriangle,
    (step->GetMeshSeconds() / made) / (meshSeconds / uniformMade));
  double minAngle, meanQuality;
  quality(step->GetOutput(), minAngle, meanQuality);
  std::printf("new mesh: min angle %.2f degrees, mean quality (2r/R) %.5f\n", minAngle,
    meanQuality);
  std::printf("RESULT old_triangles=%lld triangles=%lld vertices=%lld seconds=%.4f "
              "cpu_seconds=%.4f size_field_seconds=%.4f boundary_seconds=%.4f "
              "mesh_seconds=%.4f transfer_seconds=%.4f min_angle=%.3f mean_quality=%.5f\n",
    static_cast<long long>(old->GetNumberOfCells()), static_cast<long long>(made),
    static_cast<long long>(step->GetOutput()->GetNumberOfPoints()), stepSeconds, stepCpuSeconds,
    step->GetSizeFieldSeconds(), step->GetBoundarySeconds(), step->GetMeshSeconds(),
    step->GetTransferSeconds(), minAngle, meanQuality);
  return 0;
}
