// Reading and writing a mesh through the module's Medit and Gmsh classes,
// side by side with VTK's XML .vtu reader and writer (the peer the formats
// are held to), on one mesh of the unit square with its MeshSize and
// BoundaryMarker point arrays and Quality and MinAngle cell arrays.
//   BenchFormats [--triangles N] [google benchmark flags]
#include "vtkAdvancingFrontMesher.h"
#include "vtkGmshWriter.h"
#include "vtkMeditReader.h"
#include "vtkMeditWriter.h"
#ifdef ARM_BENCH_GMSH_READER
#include "vtkGmshReader.h"
#endif

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLUnstructuredGridReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>
#include <unistd.h>

namespace
{
double Triangles = 1e6;

vtkSmartPointer<vtkUnstructuredGrid> squareMesh()
{
  vtkNew<vtkPolyData> square;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> loop;
  loop->InsertNextCell(5);
  const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  for (const auto& c : corners)
  {
    loop->InsertCellPoint(points->InsertNextPoint(c[0], c[1], 0.0));
  }
  loop->InsertCellPoint(0);
  square->SetPoints(points);
  square->SetLines(loop);
  vtkNew<vtkAdvancingFrontMesher> mesher;
  mesher->SetInputData(square);
  // Equilateral triangles of side h fill the unit area with 4 / (sqrt 3 h^2).
  mesher->SetTargetSize(std::sqrt(4.0 / (std::sqrt(3.0) * Triangles)));
  mesher->Update();
  auto mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  mesh->ShallowCopy(mesher->GetOutput());
  return mesh;
}

vtkUnstructuredGrid* theMesh()
{
  static vtkSmartPointer<vtkUnstructuredGrid> mesh = squareMesh();
  return mesh;
}

std::string scratch(const char* extension)
{
  return "/tmp/arm_bench_formats_" + std::to_string(getpid()) + extension;
}

// version: the Gmsh file version, or for .vtu 1 to write without compression.
template <class Writer>
void write(benchmark::State& state, const char* extension, int version = 0)
{
  const std::string path = scratch(extension);
  for (auto _ : state)
  {
    vtkNew<Writer> writer;
    writer->SetInputData(theMesh());
    writer->SetFileName(path.c_str());
    if constexpr (std::is_same_v<Writer, vtkGmshWriter>)
    {
      writer->SetFileVersion(version);
    }
    if constexpr (std::is_same_v<Writer, vtkXMLUnstructuredGridWriter>)
    {
      if (version == 1)
      {
        writer->SetCompressorTypeToNone();
      }
    }
    const auto start = std::chrono::steady_clock::now();
    writer->Write();
    state.SetIterationTime(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["triangles"] = static_cast<double>(theMesh()->GetNumberOfCells());
}

template <class Reader>
void read(benchmark::State& state, const char* extension)
{
  const std::string path = scratch(extension);
  vtkIdType cells = 0;
  for (auto _ : state)
  {
    vtkNew<Reader> reader;
    reader->SetFileName(path.c_str());
    const auto start = std::chrono::steady_clock::now();
    reader->Update();
    state.SetIterationTime(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cells = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0))->GetNumberOfCells();
  }
  if (cells != theMesh()->GetNumberOfCells())
  {
    state.SkipWithError("the file read back has another number of cells");
  }
  state.counters["triangles"] = static_cast<double>(cells);
}

// VTK's defaults (zlib-compressed appended data), then uncompressed.
void WriteVtu(benchmark::State& s) { write<vtkXMLUnstructuredGridWriter>(s, ".vtu"); }
void ReadVtu(benchmark::State& s) { read<vtkXMLUnstructuredGridReader>(s, ".vtu"); }
void WriteVtuUncompressed(benchmark::State& s)
{
  write<vtkXMLUnstructuredGridWriter>(s, ".vtu", 1);
}
void ReadVtuUncompressed(benchmark::State& s) { read<vtkXMLUnstructuredGridReader>(s, ".vtu"); }
void WriteMedit(benchmark::State& s) { write<vtkMeditWriter>(s, ".mesh"); }
void ReadMedit(benchmark::State& s) { read<vtkMeditReader>(s, ".mesh"); }
void WriteMeditBinary(benchmark::State& s) { write<vtkMeditWriter>(s, ".meshb"); }
void ReadMeditBinary(benchmark::State& s) { read<vtkMeditReader>(s, ".meshb"); }
void WriteGmsh41(benchmark::State& s) { write<vtkGmshWriter>(s, ".msh", 41); }
#ifdef ARM_BENCH_GMSH_READER
void ReadGmsh41(benchmark::State& s) { read<vtkGmshReader>(s, ".msh"); }
#endif
} // namespace

// Each reader reads what the writer before it wrote.
BENCHMARK(WriteVtu)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(ReadVtu)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(WriteVtuUncompressed)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(ReadVtuUncompressed)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(WriteMedit)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(ReadMedit)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(WriteMeditBinary)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(ReadMeditBinary)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(WriteGmsh41)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
#ifdef ARM_BENCH_GMSH_READER
BENCHMARK(ReadGmsh41)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
#endif

int main(int argc, char** argv)
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "--triangles") == 0)
    {
      Triangles = std::atof(argv[i + 1]);
      for (int j = i; j + 2 < argc + 1; ++j)
      {
        argv[j] = argv[j + 2];
      }
      argc -= 2;
      break;
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  for (const char* extension : { ".vtu", ".mesh", ".meshb", ".msh", ".sol", ".solb" })
  {
    std::remove(scratch(extension).c_str());
  }
  return 0;
}
