#include "Private/TriangleOutput.h"

#include "Common/LargeArray.h"
#include "Parallel/ThreadPool.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cstddef>

namespace arm_vtk
{
void writeTriangles(const TriangleArrays& mesh, int threads, vtkUnstructuredGrid* output)
{
  const auto nPts = static_cast<vtkIdType>(mesh.Points.size());
  const auto nTri = static_cast<vtkIdType>(mesh.Triangles.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nPts);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * nTri);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(nTri + 1);
  vtkNew<vtkDoubleArray> quality;
  quality->SetName("Quality");
  quality->SetNumberOfValues(nTri);
  vtkNew<vtkDoubleArray> minAngle;
  minAngle->SetName("MinAngle");
  minAngle->SetNumberOfValues(nTri);
  vtkNew<vtkDoubleArray> meshSize;
  meshSize->SetName("MeshSize");
  meshSize->SetNumberOfValues(mesh.Sizes ? nPts : 0);
  vtkNew<vtkIntArray> marker;
  marker->SetName("BoundaryMarker");
  marker->SetNumberOfValues(mesh.Markers ? nPts : 0);

  double* xyz = static_cast<double*>(points->GetData()->GetVoidPointer(0));
  vtkIdType* conn = connectivity->GetPointer(0);
  vtkIdType* offs = offsets->GetPointer(0);
  double* q = quality->GetPointer(0);
  double* angle = minAngle->GetPointer(0);
  double* h = meshSize->GetPointer(0);
  int* m = marker->GetPointer(0);
  for (vtkDataArray* array : { points->GetData(), static_cast<vtkDataArray*>(connectivity),
         static_cast<vtkDataArray*>(offsets), static_cast<vtkDataArray*>(quality),
         static_cast<vtkDataArray*>(minAngle), static_cast<vtkDataArray*>(meshSize),
         static_cast<vtkDataArray*>(marker) })
  {
    if (array->GetNumberOfValues() > 0)
    {
      arm::adviseHugePages(array->GetVoidPointer(0),
        static_cast<std::size_t>(array->GetDataSize()) *
          static_cast<std::size_t>(array->GetDataTypeSize()));
    }
  }
  // In ranges, so threads can fill them (the per-triangle quality and angle
  // are a visible share of a one-thread mesh run).
  constexpr std::size_t Ranges = 64;
  const auto fill = [&](std::size_t r) {
    for (vtkIdType i = nPts * r / Ranges; i < nPts * (r + 1) / Ranges; ++i)
    {
      xyz[3 * i] = mesh.Points[i].x;
      xyz[3 * i + 1] = mesh.Points[i].y;
      xyz[3 * i + 2] = mesh.Z;
      if (mesh.Sizes)
      {
        h[i] = (*mesh.Sizes)[i];
      }
      if (mesh.Markers)
      {
        m[i] = (*mesh.Markers)[i];
      }
    }
    for (vtkIdType t = nTri * r / Ranges; t < nTri * (r + 1) / Ranges; ++t)
    {
      const auto& tri = mesh.Triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        conn[3 * t + k] = tri[k];
      }
      offs[t] = 3 * t;
      const arm::Vec2 a = mesh.Points[tri[0]];
      const arm::Vec2 b = mesh.Points[tri[1]];
      const arm::Vec2 c = mesh.Points[tri[2]];
      q[t] = arm::radiusRatio(a, b, c);
      angle[t] = arm::minAngleDeg(a, b, c);
    }
  };
  const int fillThreads = nTri >= 100000 ? arm::resolveThreadCount(threads) : 1;
  if (fillThreads > 1)
  {
    arm::ThreadPool pool(fillThreads);
    pool.run(Ranges, fill);
  }
  else
  {
    for (std::size_t r = 0; r < Ranges; ++r)
    {
      fill(r);
    }
  }
  offs[nTri] = 3 * nTri;

  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetCells(VTK_TRIANGLE, cells);
  vtkPointData* pd = output->GetPointData();
  vtkCellData* cd = output->GetCellData();
  if (mesh.Sizes)
  {
    pd->RemoveArray("MeshSize");
    pd->AddArray(meshSize);
  }
  if (mesh.Markers)
  {
    pd->RemoveArray("BoundaryMarker");
    pd->AddArray(marker);
  }
  cd->RemoveArray("Quality");
  cd->RemoveArray("MinAngle");
  cd->AddArray(quality);
  cd->AddArray(minAngle);
}
} // namespace arm_vtk
