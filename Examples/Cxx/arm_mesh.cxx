// Meshes a boundary file with vtkAdvancingFrontMesher in a plain VTK pipeline.
//   arm_mesh <boundary.vtp|.poly> [output.vtu] [--size h] [--gradation g]
#include "vtkAdvancingFrontMesher.h"
#include "vtkTrianglePolyReader.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace
{
void usage(const char* program, std::FILE* to)
{
  std::fprintf(to,
    "usage: %s <boundary.vtp|.poly> [output.vtu] [--size h] [--gradation g]\n"
    "  Meshes the closed loops (and open constraint lines) of a boundary file and\n"
    "  writes the triangle mesh (default: <input name>_mesh.vtu in this folder).\n"
    "  --size h       target edge length where the input has no MeshSize array\n"
    "                 (default: a twentieth of the boundary's larger side)\n"
    "  --gradation g  largest ratio between neighbouring sizes (above 1, at most 10)\n",
    program);
}

// The number after an option, or NaN when there is none or it is not a number.
double numberAfter(int& i, int argc, char* argv[])
{
  if (i + 1 >= argc)
  {
    return std::nan("");
  }
  const char* text = argv[++i];
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  return end != text && *end == '\0' ? value : std::nan("");
}
} // namespace

int main(int argc, char* argv[])
{
  std::string input;
  std::string output;
  vtkNew<vtkAdvancingFrontMesher> mesher;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      usage(argv[0], stdout);
      return 0;
    }
    if (arg == "--size" || arg == "--gradation")
    {
      const double value = numberAfter(i, argc, argv);
      // The filter clamps Gradation to [1.001, 10]; say so rather than clamp.
      const bool size = arg == "--size";
      if (!std::isfinite(value) || !(value > (size ? 0.0 : 1.0)) || (!size && value > 10.0))
      {
        std::fprintf(stderr, "%s: %s needs a number %s\n", argv[0], arg.c_str(),
          size ? "above 0" : "above 1 and at most 10");
        return 2;
      }
      if (arg == "--size")
      {
        mesher->SetTargetSize(value);
      }
      else
      {
        mesher->SetGradation(value);
      }
    }
    else if (arg.size() > 1 && arg[0] == '-')
    {
      std::fprintf(stderr, "%s: unknown option %s\n", argv[0], arg.c_str());
      usage(argv[0], stderr);
      return 2;
    }
    else if (input.empty())
    {
      input = arg;
    }
    else if (output.empty())
    {
      output = arg;
    }
    else
    {
      std::fprintf(stderr, "%s: one input and one output only (%s is a third file)\n", argv[0],
        arg.c_str());
      return 2;
    }
  }
  if (input.empty())
  {
    usage(argv[0], stderr);
    return 2;
  }
  if (!std::ifstream(input).good())
  {
    std::fprintf(stderr, "%s: cannot read %s\n", argv[0], input.c_str());
    return 1;
  }
  if (output.empty())
  {
    const auto slash = input.find_last_of('/');
    std::string base = input.substr(slash == std::string::npos ? 0 : slash + 1);
    base = base.substr(0, base.find_last_of('.'));
    output = base + "_mesh.vtu";
  }

  vtkSmartPointer<vtkAlgorithm> reader;
  if (input.size() > 5 && input.substr(input.size() - 5) == ".poly")
  {
    auto poly = vtkSmartPointer<vtkTrianglePolyReader>::New();
    poly->SetFileName(input.c_str());
    reader = poly;
  }
  else
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(input.c_str());
    reader = xml;
  }
  mesher->SetInputConnection(reader->GetOutputPort());
  reader->Update();

  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  if (mesh->GetNumberOfCells() == 0)
  {
    std::fprintf(stderr, "%s: no mesh was made (see the error above)\n", input.c_str());
    return 1;
  }
  vtkDataArray* quality = mesh->GetCellData()->GetArray("Quality");
  vtkDataArray* angle = mesh->GetCellData()->GetArray("MinAngle");
  double meanQuality = 0.0;
  double minAngle = 180.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    meanQuality += quality->GetTuple1(c);
    minAngle = std::min(minAngle, angle->GetTuple1(c));
  }
  meanQuality /= static_cast<double>(mesh->GetNumberOfCells());

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(output.c_str());
  writer->SetInputData(mesh);
  writer->SetDataModeToBinary();
  if (!writer->Write())
  {
    std::fprintf(stderr, "cannot write %s\n", output.c_str());
    return 1;
  }
  std::printf("%s: %lld triangles, %lld points, min angle %.2f deg, mean quality %.4f, "
              "%.3f s (%.0f triangles/s) -> %s\n",
    input.c_str(), static_cast<long long>(mesh->GetNumberOfCells()),
    static_cast<long long>(mesh->GetNumberOfPoints()), minAngle, meanQuality, seconds,
    mesh->GetNumberOfCells() / seconds, output.c_str());
  return 0;
}
