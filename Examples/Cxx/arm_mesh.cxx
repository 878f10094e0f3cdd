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
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr,
      "usage: %s <boundary.vtp|.poly> [output.vtu] [--size h] [--gradation g]\n", argv[0]);
    return 2;
  }
  std::string input = argv[1];
  std::string output;
  vtkNew<vtkAdvancingFrontMesher> mesher;
  for (int i = 2; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--size" && i + 1 < argc)
    {
      mesher->SetTargetSize(std::atof(argv[++i]));
    }
    else if (arg == "--gradation" && i + 1 < argc)
    {
      mesher->SetGradation(std::atof(argv[++i]));
    }
    else
    {
      output = arg;
    }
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
