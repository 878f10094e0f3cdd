#include "WriterCells.h"

#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointSet.h"

#include <cmath>

namespace arm_vtk
{
vtkIdType readWriterCells(vtkPointSet* input, WriterCells& out, int& badType)
{
  const vtkIdType n = input->GetNumberOfPoints();
  out.Points.resize(3 * static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, &out.Points[3 * i]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    input->GetCellPoints(c, ids);
    if (type == VTK_TRIANGLE)
    {
      out.Triangles.push_back({ static_cast<std::int32_t>(ids->GetId(0)),
        static_cast<std::int32_t>(ids->GetId(1)), static_cast<std::int32_t>(ids->GetId(2)) });
      out.TriangleCells.push_back(c);
    }
    else if (type == VTK_LINE || type == VTK_POLY_LINE)
    {
      for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k)
      {
        out.Lines.push_back(
          { static_cast<std::int32_t>(ids->GetId(k)), static_cast<std::int32_t>(ids->GetId(k + 1)) });
        out.LineCells.push_back(c);
      }
    }
    else if (type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_EMPTY_CELL)
    {
      out.SkippedVertices = true;
    }
    else
    {
      badType = type;
      return c;
    }
  }
  return -1;
}

bool wholeNumbersAt(vtkDataArray* a, const std::vector<vtkIdType>& ids, double lowest,
  std::vector<std::int32_t>& out, vtkIdType& bad)
{
  out.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    const double v = a->GetComponent(ids[i], 0);
    if (!(v >= lowest && v <= 2147483647.0 && v == std::floor(v)))
    {
      bad = ids[i];
      return false;
    }
    out[i] = static_cast<std::int32_t>(v);
  }
  return true;
}
} // namespace arm_vtk
