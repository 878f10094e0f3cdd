#include "Formats/GmshFormat.h"
#include "Formats/NumberText.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>

namespace arm
{
namespace msh
{
namespace
{

// Text built by appending numbers in their shortest exact form.
class Text
{
public:
  void real(double v) { formats::appendReal(this->S, v); }
  void integer(std::int64_t v) { formats::appendInteger(this->S, v); }
  Text& operator<<(std::int64_t v)
  {
    this->integer(v);
    return *this;
  }
  Text& operator<<(const char* w)
  {
    this->S.append(w);
    return *this;
  }
  Text& operator<<(const std::string& w)
  {
    this->S.append(w);
    return *this;
  }
  std::string S;
};

// The entities of one dimension: one per distinct physical tag, numbered
// from 1 in the order the tags first appear.
struct Entities
{
  std::vector<std::int32_t> PhysicalTag;           // by entity - 1
  std::vector<std::int32_t> OfElement;             // entity of each element
  std::vector<std::array<double, 6>> Box;          // min xyz, max xyz
  std::vector<std::vector<std::size_t>> Elements;  // element indices by entity
};

template <std::size_t N>
Entities entitiesOf(const std::vector<std::array<std::int32_t, N>>& cells,
  const std::vector<std::int32_t>& tags, const std::vector<double>& points)
{
  Entities e;
  std::map<std::int32_t, std::int32_t> byTag;
  e.OfElement.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    auto found = byTag.find(tags[i]);
    if (found == byTag.end())
    {
      found = byTag.emplace(tags[i], static_cast<std::int32_t>(e.PhysicalTag.size()) + 1).first;
      e.PhysicalTag.push_back(tags[i]);
      const double inf = std::numeric_limits<double>::infinity();
      e.Box.push_back({ inf, inf, inf, -inf, -inf, -inf });
      e.Elements.emplace_back();
    }
    const std::int32_t entity = found->second;
    e.OfElement[i] = entity;
    e.Elements[entity - 1].push_back(i);
    std::array<double, 6>& box = e.Box[entity - 1];
    for (const std::int32_t p : cells[i])
    {
      for (int k = 0; k < 3; ++k)
      {
        box[k] = std::min(box[k], points[3 * p + k]);
        box[3 + k] = std::max(box[3 + k], points[3 * p + k]);
      }
    }
  }
  return e;
}

template <std::size_t N>
std::string checkCells(const std::vector<std::array<std::int32_t, N>>& cells,
  const std::vector<std::int32_t>& tags, std::size_t points, const char* what)
{
  if (tags.size() != cells.size())
  {
    return std::string("the ") + what + " and their physical tags differ in number";
  }
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    if (tags[i] < 0)
    {
      return std::string("the physical tag of ") + what + " " + std::to_string(i) + " is " +
        std::to_string(tags[i]) + "; Gmsh's physical tags are positive (0 for none)";
    }
    for (const std::int32_t p : cells[i])
    {
      if (p < 0 || static_cast<std::size_t>(p) >= points)
      {
        return std::string(what) + " " + std::to_string(i) + " uses point " + std::to_string(p) +
          " of " + std::to_string(points);
      }
    }
  }
  return {};
}

std::string checkFields(const std::vector<Field>& fields, std::size_t tuples, const char* what)
{
  for (const Field& f : fields)
  {
    if (f.Components < 1 || f.Values.size() != tuples * static_cast<std::size_t>(f.Components))
    {
      return std::string("the ") + what + " field " + f.Name + " holds " +
        std::to_string(f.Values.size()) + " values, not " + std::to_string(tuples) + " tuples";
    }
    if (f.Name.find_first_of("\"\n\r") != std::string::npos)
    {
      return std::string("the ") + what + " field name " + f.Name +
        " holds a quote or a line break, which a .msh string cannot";
    }
  }
  return {};
}

void writeField(Text& t, const Field& f, const char* section, std::size_t tuples)
{
  t << "$" << section << "\n1\n\"" << f.Name << "\"\n1\n0\n3\n0\n" << f.Components << "\n"
    << static_cast<std::int64_t>(tuples) << "\n";
  for (std::size_t i = 0; i < tuples; ++i)
  {
    t.integer(static_cast<std::int64_t>(i) + 1);
    for (int c = 0; c < f.Components; ++c)
    {
      t << " ";
      t.real(f.Values[i * f.Components + c]);
    }
    t << "\n";
  }
  t << "$End" << section << "\n";
}

void writeEntity(Text& t, std::size_t index, const Entities& e)
{
  t.integer(static_cast<std::int64_t>(index) + 1);
  for (const double b : e.Box[index])
  {
    t << " ";
    t.real(b);
  }
  if (e.PhysicalTag[index] > 0)
  {
    t << " 1 " << e.PhysicalTag[index];
  }
  else
  {
    t << " 0";
  }
  t << " 0\n";
}
} // namespace

std::string writeMsh(const Mesh& mesh, int version, std::string& error)
{
  error.clear();
  if (version != 22 && version != 41)
  {
    error = "the version " + std::to_string(version) + " is not 22 (2.2) or 41 (4.1)";
    return {};
  }
  const std::size_t np = mesh.Points.size() / 3;
  const std::size_t nt = mesh.Triangles.size();
  const std::size_t nl = mesh.Lines.size();
  if (nt == 0)
  {
    error = "there are no triangles to write";
    return {};
  }
  error = checkCells(mesh.Triangles, mesh.TriangleTags, np, "triangle");
  if (error.empty())
  {
    error = checkCells(mesh.Lines, mesh.LineTags, np, "line");
  }
  if (error.empty())
  {
    error = checkFields(mesh.NodeData, np, "point");
  }
  if (error.empty())
  {
    error = checkFields(mesh.ElementData, nt, "cell");
  }
  if (!error.empty())
  {
    return {};
  }
  const Entities surfaces = entitiesOf(mesh.Triangles, mesh.TriangleTags, mesh.Points);
  const Entities curves = entitiesOf(mesh.Lines, mesh.LineTags, mesh.Points);
  Text t;
  t << (version == 22 ? "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" : "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  auto point = [&](std::size_t i) {
    for (int k = 0; k < 3; ++k)
    {
      t << " ";
      t.real(mesh.Points[3 * i + k]);
    }
    t << "\n";
  };
  if (version == 22)
  {
    t << "$Nodes\n" << static_cast<std::int64_t>(np) << "\n";
    for (std::size_t i = 0; i < np; ++i)
    {
      t.integer(static_cast<std::int64_t>(i) + 1);
      point(i);
    }
    t << "$EndNodes\n$Elements\n" << static_cast<std::int64_t>(nt + nl) << "\n";
    // number, type, 2 tags (physical, elementary), nodes.
    for (std::size_t i = 0; i < nt; ++i)
    {
      t << static_cast<std::int64_t>(i + 1) << " 2 2 " << mesh.TriangleTags[i] << " "
        << surfaces.OfElement[i];
      for (const std::int32_t p : mesh.Triangles[i])
      {
        t << " " << p + 1;
      }
      t << "\n";
    }
    for (std::size_t i = 0; i < nl; ++i)
    {
      t << static_cast<std::int64_t>(nt + i + 1) << " 1 2 " << mesh.LineTags[i] << " "
        << curves.OfElement[i];
      for (const std::int32_t p : mesh.Lines[i])
      {
        t << " " << p + 1;
      }
      t << "\n";
    }
    t << "$EndElements\n";
  }
  else
  {
    t << "$Entities\n0 " << static_cast<std::int64_t>(curves.PhysicalTag.size()) << " "
      << static_cast<std::int64_t>(surfaces.PhysicalTag.size()) << " 0\n";
    for (std::size_t e = 0; e < curves.PhysicalTag.size(); ++e)
    {
      writeEntity(t, e, curves);
    }
    for (std::size_t e = 0; e < surfaces.PhysicalTag.size(); ++e)
    {
      writeEntity(t, e, surfaces);
    }
    // Every node in one block on the first surface: the elements of the
    // other entities refer to them by tag.
    t << "$EndEntities\n$Nodes\n1 " << static_cast<std::int64_t>(np) << " 1 "
      << static_cast<std::int64_t>(np) << "\n2 1 0 " << static_cast<std::int64_t>(np) << "\n";
    for (std::size_t i = 0; i < np; ++i)
    {
      t << static_cast<std::int64_t>(i + 1) << "\n";
    }
    for (std::size_t i = 0; i < np; ++i)
    {
      t.real(mesh.Points[3 * i]);
      t << " ";
      t.real(mesh.Points[3 * i + 1]);
      t << " ";
      t.real(mesh.Points[3 * i + 2]);
      t << "\n";
    }
    const std::size_t blocks = surfaces.PhysicalTag.size() + curves.PhysicalTag.size();
    t << "$EndNodes\n$Elements\n" << static_cast<std::int64_t>(blocks) << " "
      << static_cast<std::int64_t>(nt + nl) << " 1 " << static_cast<std::int64_t>(nt + nl) << "\n";
    for (std::size_t e = 0; e < surfaces.Elements.size(); ++e)
    {
      t << "2 " << static_cast<std::int64_t>(e + 1) << " 2 "
        << static_cast<std::int64_t>(surfaces.Elements[e].size()) << "\n";
      for (const std::size_t i : surfaces.Elements[e])
      {
        t << static_cast<std::int64_t>(i + 1);
        for (const std::int32_t p : mesh.Triangles[i])
        {
          t << " " << p + 1;
        }
        t << "\n";
      }
    }
    for (std::size_t e = 0; e < curves.Elements.size(); ++e)
    {
      t << "1 " << static_cast<std::int64_t>(e + 1) << " 1 "
        << static_cast<std::int64_t>(curves.Elements[e].size()) << "\n";
      for (const std::size_t i : curves.Elements[e])
      {
        t << static_cast<std::int64_t>(nt + i + 1);
        for (const std::int32_t p : mesh.Lines[i])
        {
          t << " " << p + 1;
        }
        t << "\n";
      }
    }
    t << "$EndElements\n";
  }
  for (const Field& f : mesh.NodeData)
  {
    writeField(t, f, "NodeData", np);
  }
  for (const Field& f : mesh.ElementData)
  {
    writeField(t, f, "ElementData", nt);
  }
  return std::move(t.S);
}

} // namespace msh
} // namespace arm
