// Writes, with the Gmsh SDK itself, the unit square meshed by Gmsh with
// physical groups: sides 1 (y = 0), 2 (x = 1), 3 (y = 1), 4 (x = 0) and the
// surface 7, as <dir>/sdk22.msh (ASCII 2.2), <dir>/sdk41.msh (ASCII 4.1 with
// $NodeData "u" = x + 2y) and <dir>/sdk41b.msh (binary 4.1). A program of its
// own so that the tests' process holds only the reader's use of the SDK.
#include <gmsh.h>

#include <string>
#include <vector>

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    return 2;
  }
  const std::string dir = argv[1];
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("square");
  namespace geo = gmsh::model::geo;
  const int p1 = geo::addPoint(0, 0, 0, 0.2), p2 = geo::addPoint(1, 0, 0, 0.2),
            p3 = geo::addPoint(1, 1, 0, 0.2), p4 = geo::addPoint(0, 1, 0, 0.2);
  const int sides[4] = { geo::addLine(p1, p2), geo::addLine(p2, p3), geo::addLine(p3, p4),
    geo::addLine(p4, p1) };
  const int loop = geo::addCurveLoop({ sides[0], sides[1], sides[2], sides[3] });
  const int surface = geo::addPlaneSurface({ loop });
  geo::synchronize();
  for (int k = 0; k < 4; ++k)
  {
    gmsh::model::addPhysicalGroup(1, { sides[k] }, k + 1);
  }
  gmsh::model::addPhysicalGroup(2, { surface }, 7);
  gmsh::model::mesh::generate(2);

  gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
  gmsh::write(dir + "/sdk22.msh");
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::write(dir + "/sdk41.msh");
  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric, u;
  gmsh::model::mesh::getNodes(tags, coords, parametric);
  for (std::size_t i = 0; i < tags.size(); ++i)
  {
    u.push_back(coords[3 * i] + 2 * coords[3 * i + 1]);
  }
  const int view = gmsh::view::add("u");
  gmsh::view::addHomogeneousModelData(view, 0, "square", "NodeData", tags, u, 0, 1);
  gmsh::option::setNumber("PostProcessing.SaveMesh", 0);
  gmsh::option::setNumber("PostProcessing.SaveInterpolationMatrices", 0);
  gmsh::view::write(view, dir + "/sdk41.msh", true);
  gmsh::option::setNumber("Mesh.Binary", 1);
  gmsh::write(dir + "/sdk41b.msh");
  gmsh::finalize();
  return 0;
}
