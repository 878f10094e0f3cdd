#include "PlanarTriangles.h"

#include "vtkCellType.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointSet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace arm_vtk
{
std::string readPlanarTriangles(vtkPointSet* input, PlanarTriangles& out)
{
  std::ostringstream msg;
  msg.precision(17);
  if (!input || input->GetNumberOfCells() == 0)
  {
    return "The input has no cells.";
  }
  const vtkIdType nPoints = input->GetNumberOfPoints();
  const vtkIdType nCells = input->GetNumberOfCells();
  if (nPoints >= std::numeric_limits<std::int32_t>::max() ||
    nCells >= std::numeric_limits<std::int32_t>::max())
  {
    return "The input is too large: fewer than 2^31 points and cells are supported.";
  }
  double bounds[6];
  input->GetBounds(bounds);
  const double extent = std::max(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  out.Points.resize(nPoints);
  for (vtkIdType i = 0; i < nPoints; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      msg << "Point " << i << " has a non-finite coordinate.";
      return msg.str();
    }
    if (i == 0)
    {
      out.Z = p[2];
    }
    else if (std::fabs(p[2] - out.Z) > 1e-9 * extent)
    {
      msg << "Point " << i << " (" << p[0] << ", " << p[1] << ", " << p[2]
          << ") is off the plane z = " << out.Z << ": the mesh must be planar.";
      return msg.str();
    }
    out.Points[i] = { p[0], p[1] };
  }
  vtkNew<vtkIdList> ids;
  out.Triangles.resize(nCells);
  for (vtkIdType c = 0; c < nCells; ++c)
  {
    if (input->GetCellType(c) != VTK_TRIANGLE)
    {
      msg << "Cell " << c << " is not a triangle: only triangle meshes are supported.";
      return msg.str();
    }
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 3; ++k)
    {
      out.Triangles[c][k] = static_cast<std::int32_t>(ids->GetId(k));
    }
  }
  return {};
}
} // namespace arm_vtk
