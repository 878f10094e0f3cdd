// What both Medit parsers and both writers share: field kinds and names,
// the solution file beside a mesh, and the checks of a whole mesh.
#include "Formats/MeditFormat.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace arm
{
namespace medit
{

// A 3D file is kept only when its z is constant (to 1e-9 of its extent), the
// test the module's planar filters apply.
std::string planarProblem(const Mesh& mesh)
{
  const std::size_t n = mesh.numberOfPoints();
  if (mesh.Dimension != 3 || n == 0)
  {
    return {};
  }
  double lo[3] = { mesh.Points[0], mesh.Points[1], mesh.Points[2] };
  double hi[3] = { lo[0], lo[1], lo[2] };
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], mesh.Points[3 * i + k]);
      hi[k] = std::max(hi[k], mesh.Points[3 * i + k]);
    }
  }
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  if (hi[2] - lo[2] <= 1e-9 * extent)
  {
    return {};
  }
  for (std::size_t i = 1; i < n; ++i)
  {
    if (std::fabs(mesh.Points[3 * i + 2] - mesh.Points[2]) > 1e-9 * extent)
    {
      return std::string("Dimension 3 mesh is not planar: vertex " + std::to_string(i + 1) +
        " has z = " + std::to_string(mesh.Points[3 * i + 2]) + " where vertex 1 has z = " +
        std::to_string(mesh.Points[2]) + " (the reader takes 2D meshes, or 3D ones of constant z)");
    }
  }
  return {};
}

// Every index against the vertex count (the ASCII parser checks those
// after the vertices as it reads them, with their line).
std::string indexProblem(const Mesh& mesh)
{
  const auto n = static_cast<std::int32_t>(mesh.numberOfPoints());
  std::string problem;
  auto check = [&](std::int32_t id, const char* what) {
    if (id < 0 || id >= n)
    {
      problem = std::string("a ") + what + " section refers to vertex " + std::to_string(id + 1) +
        ", but the file has " + std::to_string(n) + " vertices";
    }
    return problem.empty();
  };
  for (const auto& t : mesh.Triangles)
  {
    if (!check(t[0], "Triangles") || !check(t[1], "Triangles") || !check(t[2], "Triangles"))
    {
      return problem;
    }
  }
  for (const auto& e : mesh.Edges)
  {
    if (!check(e[0], "Edges") || !check(e[1], "Edges"))
    {
      return problem;
    }
  }
  for (const std::int32_t v : mesh.Corners)
  {
    if (!check(v, "Corners"))
    {
      return problem;
    }
  }
  for (const std::int32_t v : mesh.RequiredVertices)
  {
    if (!check(v, "RequiredVertices"))
    {
      return problem;
    }
  }
  return {};
}

int componentsOf(FieldType type, int dimension)
{
  switch (type)
  {
    case FieldType::Scalar:
      return 1;
    case FieldType::Vector:
      return dimension;
    case FieldType::SymmetricTensor:
      return dimension * (dimension + 1) / 2;
    case FieldType::Tensor:
      return dimension * dimension;
  }
  return 1;
}

bool fieldTypeOf(int components, int dimension, FieldType& type)
{
  for (FieldType t : { FieldType::Scalar, FieldType::Vector, FieldType::SymmetricTensor,
         FieldType::Tensor })
  {
    if (componentsOf(t, dimension) == components)
    {
      type = t;
      return true;
    }
  }
  return false;
}

void nameFields(std::vector<Field>& fields)
{
  static const char* const kinds[] = { "Solution", "Vector", "Metric", "Tensor" };
  std::vector<std::string> taken;
  for (Field& f : fields)
  {
    std::string name = f.Name;
    if (name.empty())
    {
      name = kinds[std::clamp(static_cast<int>(f.Type), 1, 4) - 1];
    }
    const std::string base = name;
    for (int k = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++k)
    {
      name = base + std::to_string(k);
    }
    f.Name = name;
    taken.push_back(name);
  }
}

std::string solutionPathBeside(const std::string& meshPath)
{
  auto endsWith = [&](const char* tail) {
    const std::size_t n = std::char_traits<char>::length(tail);
    if (meshPath.size() < n)
    {
      return false;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const char c = meshPath[meshPath.size() - n + i];
      if ((c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c) != tail[i])
      {
        return false;
      }
    }
    return true;
  };
  if (endsWith(".mesh"))
  {
    return meshPath.substr(0, meshPath.size() - 5) + ".sol";
  }
  if (endsWith(".meshb"))
  {
    return meshPath.substr(0, meshPath.size() - 6) + ".solb";
  }
  return meshPath + ".sol";
}

} // namespace medit
} // namespace arm
