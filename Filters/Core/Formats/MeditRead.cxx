// Parsing ASCII .mesh and .sol files: a tokenizer that knows its line, and
// one function per section. Every count is checked against the bytes left
// before anything is allocated; every index, reference and real is checked
// as it is read, and the first fault ends the parse with its line.
#include "Formats/MeditFormat.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <utility>

namespace arm
{
namespace medit
{
namespace
{

bool sameWord(std::string_view a, const char* b)
{
  const std::size_t n = std::strlen(b);
  if (a.size() != n)
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const char x = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    const char y = b[i] >= 'A' && b[i] <= 'Z' ? static_cast<char>(b[i] - 'A' + 'a') : b[i];
    if (x != y)
    {
      return false;
    }
  }
  return true;
}

bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

std::string shown(std::string_view token)
{
  return "'" + std::string(token.substr(0, 40)) + (token.size() > 40 ? "...'" : "'");
}

// Splits the text into words, skipping white space and '#' comments (kept
// when they name a field), and knows the line of the last word.
class Tokens
{
public:
  explicit Tokens(std::string_view text)
    : P(text.data())
    , End(text.data() + text.size())
  {
  }

  /// The next word, or an empty view at the end of the text.
  std::string_view next()
  {
    this->skipBlanks();
    const char* start = this->P;
    while (this->P < this->End && !isSpace(*this->P))
    {
      ++this->P;
    }
    return { start, static_cast<std::size_t>(this->P - start) };
  }

  /// Skips a string value (Identifier, Geometry): a quoted string, which may
  /// hold spaces, or one word. False at the end of the text.
  bool skipString()
  {
    this->skipBlanks();
    if (this->P >= this->End)
    {
      return false;
    }
    if (*this->P != '"')
    {
      this->next();
      return true;
    }
    for (++this->P; this->P < this->End && *this->P != '"'; ++this->P)
    {
      this->Line += *this->P == '\n';
    }
    if (this->P >= this->End)
    {
      return false;
    }
    ++this->P;
    return true;
  }

  std::size_t line() const { return this->TokenLine; }
  std::size_t bytesLeft() const { return static_cast<std::size_t>(this->End - this->P); }
  /// The "# field <section> <i>: <name>" comments seen, as (section i, name).
  const std::map<std::pair<std::string, int>, std::string>& names() const { return this->Names; }

private:
  void skipBlanks()
  {
    while (this->P < this->End)
    {
      if (*this->P == '\n')
      {
        ++this->Line;
        ++this->P;
      }
      else if (isSpace(*this->P))
      {
        ++this->P;
      }
      else if (*this->P == '#')
      {
        const char* start = this->P;
        while (this->P < this->End && *this->P != '\n')
        {
          ++this->P;
        }
        this->keepName({ start, static_cast<std::size_t>(this->P - start) });
      }
      else
      {
        break;
      }
    }
    // At the end the line stays the last word's, where the file ends.
    if (this->P < this->End)
    {
      this->TokenLine = this->Line;
    }
  }

  void keepName(std::string_view comment)
  {
    static constexpr std::string_view prefix = "# field ";
    if (comment.substr(0, prefix.size()) != prefix)
    {
      return;
    }
    comment.remove_prefix(prefix.size());
    const std::size_t space = comment.find(' ');
    const std::size_t colon = comment.find(": ");
    if (space == std::string_view::npos || colon == std::string_view::npos || colon < space)
    {
      return;
    }
    int index = 0;
    const std::string_view number = comment.substr(space + 1, colon - space - 1);
    if (std::from_chars(number.data(), number.data() + number.size(), index).ec != std::errc() ||
      index < 1)
    {
      return;
    }
    std::string_view name = comment.substr(colon + 2);
    while (!name.empty() && isSpace(name.back()))
    {
      name.remove_suffix(1);
    }
    this->Names[{ std::string(comment.substr(0, space)), index }] = std::string(name);
  }

  const char* P;
  const char* End;
  std::size_t Line = 1;
  std::size_t TokenLine = 1;
  std::map<std::pair<std::string, int>, std::string> Names;
};

// A section's entity in messages ("vertex", "triangle").
struct Entity
{
  const char* One;
  const char* Many;
};

// The parse of one file: the first fault is kept with its line.
class Parser
{
public:
  explicit Parser(std::string_view text)
    : In(text)
  {
  }

  bool fail(const std::string& what)
  {
    if (this->Status.ok())
    {
      this->Status.Code = Outcome::BadInput;
      this->Status.Message = "line " + std::to_string(this->In.line()) + ": " + what;
    }
    return false;
  }

  /// A whole number in [low, high], `what` naming it in messages.
  bool integer(const std::string& what, std::int64_t low, std::int64_t high, std::int64_t& value)
  {
    const std::string_view t = this->In.next();
    if (t.empty())
    {
      return this->fail("the file ends where " + what + " was expected");
    }
    const char* first = t.data() + (t[0] == '+' ? 1 : 0);
    const auto r = std::from_chars(first, t.data() + t.size(), value);
    if (r.ec == std::errc::result_out_of_range)
    {
      return this->fail(what + " " + shown(t) + " is out of range");
    }
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    {
      return this->fail("expected " + what + " (a whole number), found " + shown(t));
    }
    if (value < low || value > high)
    {
      return this->fail(what + " " + std::to_string(value) + " is outside [" +
        std::to_string(low) + ", " + std::to_string(high) + "]");
    }
    return true;
  }

  bool int32(const std::string& what, std::int32_t& value)
  {
    std::int64_t v = 0;
    if (!this->integer(
          what, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max(), v))
    {
      return false;
    }
    value = static_cast<std::int32_t>(v);
    return true;
  }

  /// A finite real; a leading '+' and Fortran's D exponent are accepted.
  bool real(const std::string& what, double& value)
  {
    const std::string_view t = this->In.next();
    if (t.empty())
    {
      return this->fail("the file ends where " + what + " was expected");
    }
    std::string_view s = t[0] == '+' ? t.substr(1) : t;
    std::string fortran;
    if (s.find_first_of("dD") != std::string_view::npos)
    {
      fortran = std::string(s);
      std::replace(fortran.begin(), fortran.end(), 'd', 'e');
      std::replace(fortran.begin(), fortran.end(), 'D', 'e');
      s = fortran;
    }
    const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
    if (r.ec == std::errc::result_out_of_range)
    {
      return this->fail(what + " " + shown(t) + " is out of the range of a double");
    }
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    {
      return this->fail("expected " + what + " (a number), found " + shown(t));
    }
    if (!std::isfinite(value))
    {
      return this->fail(what + " is " + shown(t) + ": values must be finite");
    }
    return true;
  }

  /// A section's entry count, refused when the bytes left cannot hold that
  /// many entries of `numbers` numbers each (a number takes two bytes at
  /// least, with its separator).
  bool count(const Entity& entity, std::size_t numbers, std::size_t& n)
  {
    std::int64_t v = 0;
    if (!this->integer(std::string("the number of ") + entity.Many, 0,
          std::numeric_limits<std::int32_t>::max() - 1, v))
    {
      return false;
    }
    n = static_cast<std::size_t>(v);
    const std::size_t room = (this->In.bytesLeft() + 1) / (2 * std::max<std::size_t>(numbers, 1));
    if (n > room)
    {
      return this->fail(std::to_string(n) + " " + entity.Many + " declared, but the " +
        std::to_string(this->In.bytesLeft()) + " bytes left hold at most " +
        std::to_string(room) + " (the file is truncated or the count is wrong)");
    }
    return true;
  }

  /// A 1-based vertex index in the file, checked against the vertex count
  /// when the vertices came first, as 0-based.
  bool vertex(const Entity& entity, std::size_t entry, std::int32_t& id)
  {
    std::int64_t v = 0;
    const std::string what =
      std::string("a vertex of ") + entity.One + " " + std::to_string(entry + 1);
    if (!this->integer(what, 1, std::numeric_limits<std::int32_t>::max(), v))
    {
      return false;
    }
    if (this->Vertices >= 0 && v > this->Vertices)
    {
      return this->fail(entity.One + std::string(" ") + std::to_string(entry + 1) +
        " refers to vertex " + std::to_string(v) + ", but the file has " +
        std::to_string(this->Vertices) + " vertices");
    }
    id = static_cast<std::int32_t>(v - 1);
    return true;
  }

  /// Skips a section of `n` entries of `numbers` numbers each, reals
  /// allowed everywhere (the section is not kept).
  bool skipNumbers(const Entity& entity)
  {
    std::size_t n = 0;
    if (!this->count(entity, this->SkipNumbers, n))
    {
      return false;
    }
    double ignored = 0.0;
    for (std::size_t i = 0; i < n * this->SkipNumbers; ++i)
    {
      if (!this->real(std::string("a number of the ") + entity.Many, ignored))
      {
        return false;
      }
    }
    return true;
  }

  /// MeshVersionFormatted and Dimension, which open every file.
  bool header(int& dimension)
  {
    std::string_view t = this->In.next();
    std::int64_t v = 0;
    if (sameWord(t, "MeshVersionFormatted"))
    {
      if (!this->integer("the version of MeshVersionFormatted", 1, 4, v))
      {
        return false;
      }
      t = this->In.next();
    }
    if (!sameWord(t, "Dimension"))
    {
      return this->fail(t.empty() ? "the file is empty: expected 'MeshVersionFormatted'"
                                  : "expected 'MeshVersionFormatted' or 'Dimension', found " +
            shown(t));
    }
    if (!this->integer("the dimension (2 or 3)", 2, 3, v))
    {
      return false;
    }
    dimension = static_cast<int>(v);
    return true;
  }

  /// Keeps the section's name once; a second section of a kind is an error.
  bool once(std::string_view keyword)
  {
    for (const std::string& seen : this->Seen)
    {
      if (sameWord(keyword, seen.c_str()))
      {
        return this->fail("a second " + std::string(keyword) + " section");
      }
    }
    this->Seen.emplace_back(keyword);
    return true;
  }

  Tokens In;
  ReadStatus Status;
  std::int64_t Vertices = -1;
  std::size_t SkipNumbers = 0;
  std::vector<std::string> Seen;
};

// Sections read and dropped: their numbers per entry (reals in multiples of
// the dimension), and whether dropping them deserves a warning.
struct Dropped
{
  const char* Keyword;
  int Numbers;
  int DimensionNumbers;
  bool Warn;
};

constexpr Dropped dropped[] = {
  { "Quadrilaterals", 5, 0, true },
  { "Tetrahedra", 5, 0, true },
  { "Prisms", 7, 0, true },
  { "Pyramids", 6, 0, true },
  { "Hexahedra", 9, 0, true },
  { "Hexaedra", 9, 0, true },
  { "Ridges", 1, 0, true },
  { "RequiredEdges", 1, 0, true },
  { "RequiredTriangles", 1, 0, true },
  { "RequiredQuadrilaterals", 1, 0, true },
  { "Normals", 0, 1, true },
  { "Tangents", 0, 1, true },
  { "NormalAtVertices", 2, 0, true },
  { "TangentAtVertices", 2, 0, true },
  // FreeFEM's links to its own geometry file (.gmsh), meaningless without it.
  { "SubDomainFromMesh", 4, 0, false },
  { "SubDomainFromGeom", 4, 0, false },
  { "VertexOnGeometricVertex", 2, 0, false },
  { "VertexOnGeometricEdge", 3, 0, false },
  { "EdgeOnGeometricEdge", 2, 0, false },
};

template <std::size_t N>
bool readCells(Parser& p, const Entity& entity, std::vector<std::array<std::int32_t, N>>& cells,
  std::vector<std::int32_t>& refs)
{
  std::size_t n = 0;
  if (!p.count(entity, N + 1, n))
  {
    return false;
  }
  cells.resize(n);
  refs.resize(n);
  for (std::size_t e = 0; e < n; ++e)
  {
    for (std::size_t k = 0; k < N; ++k)
    {
      if (!p.vertex(entity, e, cells[e][k]))
      {
        return false;
      }
    }
    if (!p.int32(std::string("the reference of ") + entity.One + " " + std::to_string(e + 1),
          refs[e]))
    {
      return false;
    }
  }
  return true;
}

bool readVertexList(Parser& p, const Entity& entity, std::vector<std::int32_t>& ids)
{
  std::size_t n = 0;
  if (!p.count(entity, 1, n))
  {
    return false;
  }
  ids.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!p.vertex(entity, i, ids[i]))
    {
      return false;
    }
  }
  return true;
}

bool readVertices(Parser& p, Mesh& mesh)
{
  static constexpr Entity entity{ "vertex", "vertices" };
  const int d = mesh.Dimension;
  std::size_t n = 0;
  if (!p.count(entity, d + 1, n))
  {
    return false;
  }
  mesh.Points.assign(3 * n, 0.0);
  mesh.PointRefs.resize(n);
  static const char* const axes[] = { "x", "y", "z" };
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < d; ++k)
    {
      if (!p.real(std::string(axes[k]) + " of vertex " + std::to_string(i + 1),
            mesh.Points[3 * i + k]))
      {
        return false;
      }
    }
    if (!p.int32("the reference of vertex " + std::to_string(i + 1), mesh.PointRefs[i]))
    {
      return false;
    }
  }
  p.Vertices = static_cast<std::int64_t>(n);
  return true;
}

// One SolAt... section: its count, its field types, then the values.
bool readSolSection(Parser& p, const char* keyword, int dimension, std::size_t& count,
  std::vector<Field>& fields)
{
  static constexpr Entity entity{ "solution entry", "solution entries" };
  std::int64_t kinds = 0;
  std::size_t n = 0;
  if (!p.count(entity, 1, n) || !p.integer("the number of fields", 1, 1000, kinds))
  {
    return false;
  }
  fields.resize(static_cast<std::size_t>(kinds));
  std::size_t perEntry = 0;
  for (std::int64_t f = 0; f < kinds; ++f)
  {
    std::int64_t type = 0;
    if (!p.integer("the type of field " + std::to_string(f + 1) +
            " (1 scalar, 2 vector, 3 symmetric tensor, 4 tensor)",
          1, 4, type))
    {
      return false;
    }
    Field& field = fields[static_cast<std::size_t>(f)];
    field.Type = static_cast<FieldType>(type);
    field.Components = componentsOf(field.Type, dimension);
    perEntry += static_cast<std::size_t>(field.Components);
  }
  const std::size_t room = (p.In.bytesLeft() + 1) / (2 * perEntry);
  if (n > room)
  {
    return p.fail(std::to_string(n) + " entries of " + std::to_string(perEntry) +
      " values declared in " + keyword + ", but the " + std::to_string(p.In.bytesLeft()) +
      " bytes left hold at most " + std::to_string(room) + " entries");
  }
  for (Field& field : fields)
  {
    field.Values.resize(n * static_cast<std::size_t>(field.Components));
  }
  for (std::size_t e = 0; e < n; ++e)
  {
    for (std::size_t f = 0; f < fields.size(); ++f)
    {
      for (int c = 0; c < fields[f].Components; ++c)
      {
        if (!p.real("value " + std::to_string(c + 1) + " of field " + std::to_string(f + 1) +
                " at entry " + std::to_string(e + 1) + " of " + keyword,
              fields[f].Values[e * fields[f].Components + c]))
        {
          return false;
        }
      }
    }
  }
  count = n;
  return true;
}

} // namespace

bool isBinary(std::string_view bytes)
{
  if (bytes.size() < 4)
  {
    return false;
  }
  std::int32_t code = 0;
  std::memcpy(&code, bytes.data(), 4);
  return code == 1 || code == 0x01000000;
}

bool looksLikeMedit(std::string_view head)
{
  if (isBinary(head))
  {
    return true;
  }
  Tokens t(head);
  const std::string_view first = t.next();
  return sameWord(first, "MeshVersionFormatted") || sameWord(first, "Dimension");
}

namespace
{
// The keyword loop of both files: the header, then each keyword once until
// End or the end of the text; `section` reads one keyword's section and
// returns whether it went well. Returns whether the whole file did.
template <typename Section>
bool keywordLoop(Parser& p, int& dimension, Section&& section)
{
  bool ended = false;
  bool ok = p.header(dimension);
  while (ok)
  {
    const std::string_view k = p.In.next();
    if (k.empty())
    {
      break;
    }
    if (sameWord(k, "End"))
    {
      ended = true;
      break;
    }
    const bool numeric = (k[0] >= '0' && k[0] <= '9') || k[0] == '-' || k[0] == '+' || k[0] == '.';
    if (numeric)
    {
      return p.fail("expected a keyword, found " + shown(k) +
        " (more numbers than the section's count says?)");
    }
    ok = p.once(k) && section(k);
  }
  if (ok && !ended)
  {
    p.Status.Warnings.add(Notice::Other, "the file has no End keyword: it may be truncated");
  }
  return ok;
}
} // namespace

ReadStatus readMesh(std::string_view bytes, Mesh& mesh)
{
  mesh = Mesh();
  if (isBinary(bytes))
  {
    return readBinaryMesh(bytes, mesh);
  }
  Parser p(bytes);
  bool ok = keywordLoop(p, mesh.Dimension, [&](std::string_view k) {
    if (sameWord(k, "Vertices"))
    {
      const std::string bent = readVertices(p, mesh) ? planarProblem(mesh) : std::string();
      return p.Status.ok() && (bent.empty() || p.fail(bent));
    }
    if (sameWord(k, "Triangles"))
    {
      return readCells(p, { "triangle", "triangles" }, mesh.Triangles, mesh.TriangleRefs);
    }
    if (sameWord(k, "Edges"))
    {
      return readCells(p, { "edge", "edges" }, mesh.Edges, mesh.EdgeRefs);
    }
    if (sameWord(k, "Corners"))
    {
      mesh.HasCorners = true;
      return readVertexList(p, { "corner", "corners" }, mesh.Corners);
    }
    if (sameWord(k, "RequiredVertices"))
    {
      mesh.HasRequiredVertices = true;
      return readVertexList(p, { "required vertex", "required vertices" }, mesh.RequiredVertices);
    }
    if (sameWord(k, "Identifier") || sameWord(k, "Geometry"))
    {
      return p.In.skipString() ||
        p.fail("the file ends where the string of " + std::string(k) + " was expected");
    }
    const Dropped* drop = nullptr;
    for (const Dropped& d : dropped)
    {
      drop = sameWord(k, d.Keyword) ? &d : drop;
    }
    if (!drop)
    {
      return p.fail("unknown keyword " + shown(k) +
        " (the reader knows Vertices, Edges, Triangles, Corners, RequiredVertices and the "
        "sections it skips)");
    }
    p.SkipNumbers = static_cast<std::size_t>(drop->Numbers + drop->DimensionNumbers * mesh.Dimension);
    const std::string many = std::string("entries of ") + drop->Keyword;
    const std::size_t line = p.In.line();
    if (!p.skipNumbers({ many.c_str(), many.c_str() }))
    {
      return false;
    }
    if (drop->Warn)
    {
      p.Status.Warnings.add(Notice::Other,
        "the file's " + std::string(drop->Keyword) + " section is not kept (line " +
          std::to_string(line) + ")");
    }
    return true;
  });
  const std::string badIndex = ok ? indexProblem(mesh) : std::string();
  ok = ok && (badIndex.empty() || p.fail(badIndex));
  if (!ok)
  {
    mesh = Mesh();
  }
  return p.Status;
}

ReadStatus readSolution(std::string_view bytes, Solution& solution)
{
  solution = Solution();
  if (isBinary(bytes))
  {
    return readBinarySolution(bytes, solution);
  }
  Parser p(bytes);
  const struct
  {
    const char* Keyword;
    std::vector<Field>* Fields;
    std::size_t* Count;
  } kept[] = { { "SolAtVertices", &solution.AtVertices, &solution.NumberOfVertices },
    { "SolAtEdges", &solution.AtEdges, &solution.NumberOfEdges },
    { "SolAtTriangles", &solution.AtTriangles, &solution.NumberOfTriangles } };
  const bool ok = keywordLoop(p, solution.Dimension, [&](std::string_view k) {
    for (const auto& s : kept)
    {
      if (sameWord(k, s.Keyword))
      {
        return readSolSection(p, s.Keyword, solution.Dimension, *s.Count, *s.Fields);
      }
    }
    if (k.substr(0, 5) != "SolAt")
    {
      return p.fail("unknown keyword " + shown(k) +
        " (expected SolAtVertices, SolAtEdges, SolAtTriangles or End)");
    }
    std::vector<Field> ignored;
    std::size_t n = 0;
    const std::string keyword(k);
    if (!readSolSection(p, keyword.c_str(), solution.Dimension, n, ignored))
    {
      return false;
    }
    p.Status.Warnings.add(Notice::Other, "the file's " + keyword + " section is not kept");
    return true;
  });
  if (!ok)
  {
    solution = Solution();
    return p.Status;
  }
  for (const auto& s : kept)
  {
    for (std::size_t f = 0; f < s.Fields->size(); ++f)
    {
      const auto name = p.In.names().find({ s.Keyword, static_cast<int>(f + 1) });
      if (name != p.In.names().end())
      {
        (*s.Fields)[f].Name = name->second;
      }
    }
  }
  return p.Status;
}

} // namespace medit
} // namespace arm
