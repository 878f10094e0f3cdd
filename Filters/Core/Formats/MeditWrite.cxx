// Writing ASCII .mesh and .sol files, the boundary-marker rule between edges
// and vertices, and whole-file input and output.
#include "Formats/MeditFormat.h"
#include "Formats/NumberText.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

namespace arm
{
namespace medit
{
namespace
{

// Text built by appending numbers in their shortest exact form.
class Text
{
public:
  void real(double v) { formats::appendReal(this->S, v); }
  void integer(std::int64_t v) { formats::appendInteger(this->S, v); }
  void word(std::string_view w) { this->S.append(w); }
  void space() { this->S.push_back(' '); }
  void newline() { this->S.push_back('\n'); }
  /// "Keyword\n<count>\n", as every Medit reader expects (meshio wants the
  /// count on a line of its own).
  void section(std::string_view keyword, std::size_t count)
  {
    this->S.append("\n");
    this->S.append(keyword);
    this->S.append("\n");
    this->integer(static_cast<std::int64_t>(count));
    this->newline();
  }
  void header(int dimension)
  {
    this->S.append("MeshVersionFormatted 2\n\nDimension ");
    this->integer(dimension);
    this->newline();
  }
  std::string take() { return std::move(this->S); }

private:
  std::string S;
};

// One side of a triangle in the triangle's vertex order, keyed by its
// unordered ends.
struct Side
{
  std::uint64_t Key;
  std::int32_t From;
  std::int32_t To;
  bool operator<(const Side& o) const { return this->Key < o.Key; }
};

std::uint64_t edgeKey(std::int32_t a, std::int32_t b)
{
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

std::vector<Side> sortedSides(const std::vector<std::array<std::int32_t, 3>>& triangles)
{
  std::vector<Side> sides;
  sides.reserve(3 * triangles.size());
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = t[k], b = t[(k + 1) % 3];
      sides.push_back({ edgeKey(a, b), a, b });
    }
  }
  std::sort(sides.begin(), sides.end());
  return sides;
}

// The side with the key when exactly one triangle has it (a boundary edge).
const Side* boundarySide(const std::vector<Side>& sides, std::uint64_t key)
{
  const auto range = std::equal_range(sides.begin(), sides.end(), Side{ key, 0, 0 });
  return range.second - range.first == 1 ? &*range.first : nullptr;
}

bool checkIds(const std::int32_t* ids, std::size_t n, std::size_t points, const char* what,
  std::size_t entry, std::string& error)
{
  for (std::size_t k = 0; k < n; ++k)
  {
    if (ids[k] < 0 || static_cast<std::size_t>(ids[k]) >= points)
    {
      error = std::string(what) + " " + std::to_string(entry + 1) + " refers to point " +
        std::to_string(ids[k]) + ", but there are " + std::to_string(points) + " points";
      return false;
    }
  }
  return true;
}

} // namespace

std::string writeMesh(const Mesh& mesh, std::string& error)
{
  error.clear();
  const std::size_t n = mesh.numberOfPoints();
  const int d = mesh.Dimension;
  if ((d != 2 && d != 3) || mesh.PointRefs.size() != n || mesh.Points.size() != 3 * n ||
    mesh.TriangleRefs.size() != mesh.Triangles.size() || mesh.EdgeRefs.size() != mesh.Edges.size())
  {
    error = "the mesh's arrays do not match (a bug in the caller)";
    return {};
  }
  if (n >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
  {
    error = "too many points for a Medit file of 32-bit indices: " + std::to_string(n);
    return {};
  }
  Text out;
  out.header(d);
  out.section("Vertices", n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < d; ++k)
    {
      const double v = mesh.Points[3 * i + k];
      if (!std::isfinite(v))
      {
        error = "point " + std::to_string(i) + " has a coordinate that is not finite";
        return {};
      }
      out.real(v);
      out.space();
    }
    out.integer(mesh.PointRefs[i]);
    out.newline();
  }
  auto cells = [&](const char* keyword, const char* what, const auto& list,
                 const std::vector<std::int32_t>& refs) {
    if (list.empty())
    {
      return true;
    }
    out.section(keyword, list.size());
    for (std::size_t c = 0; c < list.size(); ++c)
    {
      if (!checkIds(list[c].data(), list[c].size(), n, what, c, error))
      {
        return false;
      }
      for (const std::int32_t id : list[c])
      {
        out.integer(static_cast<std::int64_t>(id) + 1);
        out.space();
      }
      out.integer(refs[c]);
      out.newline();
    }
    return true;
  };
  auto vertexList = [&](const char* keyword, const char* what,
                      const std::vector<std::int32_t>& ids) {
    out.section(keyword, ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
      if (!checkIds(&ids[i], 1, n, what, i, error))
      {
        return false;
      }
      out.integer(static_cast<std::int64_t>(ids[i]) + 1);
      out.newline();
    }
    return true;
  };
  if (!cells("Edges", "edge", mesh.Edges, mesh.EdgeRefs) ||
    !cells("Triangles", "triangle", mesh.Triangles, mesh.TriangleRefs) ||
    (mesh.HasCorners && !vertexList("Corners", "corner", mesh.Corners)) ||
    (mesh.HasRequiredVertices &&
      !vertexList("RequiredVertices", "required vertex", mesh.RequiredVertices)))
  {
    return {};
  }
  out.word("\nEnd\n");
  return out.take();
}

std::string writeSolution(const Solution& solution, std::string& error)
{
  error.clear();
  const int d = solution.Dimension;
  if (d != 2 && d != 3)
  {
    error = "a solution's dimension must be 2 or 3";
    return {};
  }
  Text out;
  out.header(d);
  struct Section
  {
    const char* Keyword;
    const std::vector<Field>* Fields;
    std::size_t Count;
  };
  const Section sections[] = { { "SolAtVertices", &solution.AtVertices, solution.NumberOfVertices },
    { "SolAtEdges", &solution.AtEdges, solution.NumberOfEdges },
    { "SolAtTriangles", &solution.AtTriangles, solution.NumberOfTriangles } };
  for (const Section& s : sections)
  {
    const std::vector<Field>& fields = *s.Fields;
    if (fields.empty())
    {
      continue;
    }
    out.newline();
    for (std::size_t f = 0; f < fields.size(); ++f)
    {
      const Field& field = fields[f];
      if (field.Components != componentsOf(field.Type, d) ||
        field.Values.size() != s.Count * static_cast<std::size_t>(field.Components))
      {
        error = "field " + std::to_string(f + 1) + " of " + s.Keyword + " (" + field.Name +
          ") has " + std::to_string(field.Values.size()) + " values where " +
          std::to_string(s.Count) + " entries of " + std::to_string(componentsOf(field.Type, d)) +
          " were expected";
        return {};
      }
      if (field.Name.find('\n') != std::string::npos)
      {
        error = "a field's name holds a line break: " + field.Name;
        return {};
      }
      if (!field.Name.empty())
      {
        out.word("# field ");
        out.word(s.Keyword);
        out.space();
        out.integer(static_cast<std::int64_t>(f + 1));
        out.word(": ");
        out.word(field.Name);
        out.newline();
      }
    }
    out.word(s.Keyword);
    out.newline();
    out.integer(static_cast<std::int64_t>(s.Count));
    out.newline();
    out.integer(static_cast<std::int64_t>(fields.size()));
    for (const Field& field : fields)
    {
      out.space();
      out.integer(static_cast<int>(field.Type));
    }
    out.newline();
    for (std::size_t e = 0; e < s.Count; ++e)
    {
      for (std::size_t f = 0; f < fields.size(); ++f)
      {
        const Field& field = fields[f];
        for (int c = 0; c < field.Components; ++c)
        {
          const double v = field.Values[e * field.Components + c];
          if (!std::isfinite(v))
          {
            error = "field " + field.Name + " has a value that is not finite at entry " +
              std::to_string(e);
            return {};
          }
          if (f + c > 0)
          {
            out.space();
          }
          out.real(v);
        }
      }
      out.newline();
    }
  }
  out.word("\nEnd\n");
  return out.take();
}

std::vector<std::int32_t> boundaryMarkers(const Mesh& mesh, std::size_t& unkept)
{
  std::vector<std::int32_t> markers(mesh.numberOfPoints(), -1);
  unkept = 0;
  const std::vector<Side> sides = sortedSides(mesh.Triangles);
  for (std::size_t e = 0; e < mesh.Edges.size(); ++e)
  {
    const Side* side = boundarySide(sides, edgeKey(mesh.Edges[e][0], mesh.Edges[e][1]));
    if (!side || static_cast<std::size_t>(side->From) >= markers.size() ||
      markers[side->From] != -1)
    {
      ++unkept;
      continue;
    }
    markers[side->From] = mesh.EdgeRefs[e];
  }
  return markers;
}

void boundaryEdges(const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::int32_t>& markers, std::vector<std::array<std::int32_t, 2>>& edges,
  std::vector<std::int32_t>& refs)
{
  edges.clear();
  refs.clear();
  const std::vector<Side> sides = sortedSides(triangles);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = t[k], b = t[(k + 1) % 3];
      if (!boundarySide(sides, edgeKey(a, b)))
      {
        continue;
      }
      const std::int32_t marker =
        static_cast<std::size_t>(a) < markers.size() ? markers[a] : (markers.empty() ? 0 : -1);
      if (marker >= 0)
      {
        edges.push_back({ a, b });
        refs.push_back(marker);
      }
    }
  }
}

bool readFile(const std::string& path, std::string& bytes, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open " + path;
    return false;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size < 0)
  {
    error = "cannot read " + path;
    return false;
  }
  bytes.resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(&bytes[0], size))
  {
    error = "cannot read " + path;
    return false;
  }
  return true;
}

bool writeFile(const std::string& path, std::string_view bytes, std::string& error)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())) ||
    !out.flush())
  {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

} // namespace medit
} // namespace arm
