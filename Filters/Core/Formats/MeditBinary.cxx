// Binary Medit files (.meshb, .solb), as libMeshb writes them: a 32-bit
// code 1 (which gives the byte order), the version, then keywords. Each
// keyword is a 32-bit code and the absolute position of the next keyword
// (32 bits up to version 2, 64 from version 3), then for a section its count
// (64 bits in version 4), for a solution its field count and types (32 bits)
// and the entries: reals are floats in version 1, doubles after; integers
// 64 bits in version 4. A section this module does not keep is skipped by
// its next position.
#include "Formats/MeditFormat.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace arm
{
namespace medit
{
namespace
{

enum Keyword : std::int32_t
{
  KwDimension = 3,
  KwVertices = 4,
  KwEdges = 5,
  KwTriangles = 6,
  KwCorners = 13,
  KwRequiredVertices = 15,
  KwEnd = 54,
  KwSolAtVertices = 62,
  KwSolAtEdges = 63,
  KwSolAtTriangles = 64,
};

// The name of a keyword a warning mentions.
std::string keywordName(std::int32_t k)
{
  switch (k)
  {
    case 7:
      return "Quadrilaterals";
    case 8:
      return "Tetrahedra";
    case 9:
      return "Prisms";
    case 10:
      return "Hexahedra";
    case 14:
      return "Ridges";
    case 16:
      return "RequiredEdges";
    case 17:
      return "RequiredTriangles";
    case 20:
      return "NormalAtVertices";
    case 49:
      return "Pyramids";
    case 59:
      return "Tangents";
    case 60:
      return "Normals";
    default:
      return "keyword " + std::to_string(k);
  }
}

// Reads words of the file's version and byte order; the first fault is kept
// with its byte offset.
class Words
{
public:
  explicit Words(std::string_view bytes)
    : B(bytes)
  {
    std::int32_t code = 0;
    std::memcpy(&code, bytes.data(), 4);
    this->Swap = code != 1;
    this->P = 4;
  }

  bool fail(const std::string& what)
  {
    if (this->Status.ok())
    {
      this->Status.Code = Outcome::BadInput;
      this->Status.Message = "byte " + std::to_string(this->At) + ": " + what;
    }
    return false;
  }

  template <typename T>
  bool raw(T& value, const std::string& what)
  {
    this->At = this->P;
    if (this->B.size() - this->P < sizeof(T))
    {
      return this->fail("the file ends where " + what + " was expected");
    }
    unsigned char b[sizeof(T)];
    std::memcpy(b, this->B.data() + this->P, sizeof(T));
    if (this->Swap)
    {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      {
        std::swap(b[i], b[sizeof(T) - 1 - i]);
      }
    }
    std::memcpy(&value, b, sizeof(T));
    this->P += sizeof(T);
    return true;
  }

  bool word(std::int32_t& v, const std::string& what) { return this->raw(v, what); }

  /// An integer of the version's size in [low, high].
  bool integer(std::int64_t& v, std::int64_t low, std::int64_t high, const std::string& what)
  {
    if (this->Version >= 4)
    {
      if (!this->raw(v, what))
      {
        return false;
      }
    }
    else
    {
      std::int32_t w = 0;
      if (!this->raw(w, what))
      {
        return false;
      }
      v = w;
    }
    return (v >= low && v <= high) ||
      this->fail(what + " " + std::to_string(v) + " is outside [" + std::to_string(low) + ", " +
        std::to_string(high) + "]");
  }

  bool int32(std::int32_t& v, const std::string& what)
  {
    std::int64_t w = 0;
    if (!this->integer(w, std::numeric_limits<std::int32_t>::min(),
          std::numeric_limits<std::int32_t>::max(), what))
    {
      return false;
    }
    v = static_cast<std::int32_t>(w);
    return true;
  }

  bool real(double& v, const std::string& what)
  {
    if (this->Version == 1)
    {
      float f = 0.0f;
      if (!this->raw(f, what))
      {
        return false;
      }
      v = f;
    }
    else if (!this->raw(v, what))
    {
      return false;
    }
    return std::isfinite(v) || this->fail(what + " is not finite");
  }

  /// The next keyword's position (ignored: sections are read in order).
  bool position(std::uint64_t& pos)
  {
    if (this->Version >= 3)
    {
      std::int64_t p = 0;
      const bool ok = this->raw(p, "a keyword's next position");
      pos = static_cast<std::uint64_t>(p);
      return ok;
    }
    std::int32_t p = 0;
    const bool ok = this->raw(p, "a keyword's next position");
    pos = static_cast<std::uint32_t>(p);
    return ok;
  }

  /// A section's count, refused when the bytes left cannot hold that many
  /// entries of `entryBytes` each.
  bool count(std::size_t& n, std::size_t entryBytes, const char* many)
  {
    std::int64_t v = 0;
    if (!this->integer(v, 0, std::numeric_limits<std::int32_t>::max() - 1,
          std::string("the number of ") + many))
    {
      return false;
    }
    n = static_cast<std::size_t>(v);
    const std::size_t room = this->left() / std::max<std::size_t>(entryBytes, 1);
    return n <= room ||
      this->fail(std::to_string(n) + " " + many + " declared, but the " +
        std::to_string(this->left()) + " bytes left hold at most " + std::to_string(room));
  }

  std::size_t intBytes() const { return this->Version >= 4 ? 8 : 4; }
  std::size_t realBytes() const { return this->Version == 1 ? 4 : 8; }
  std::size_t left() const { return this->B.size() - this->P; }
  bool atEnd() const { return this->P >= this->B.size(); }

  /// Jumps to a skipped section's next keyword, which must lie ahead.
  bool skipTo(std::uint64_t pos, std::int32_t keyword)
  {
    if (pos <= this->P || pos > this->B.size())
    {
      return this->fail("the next position " + std::to_string(pos) + " of " +
        keywordName(keyword) + " is outside the rest of the file (" + std::to_string(this->P) +
        " to " + std::to_string(this->B.size()) + ")");
    }
    this->P = static_cast<std::size_t>(pos);
    return true;
  }

  std::string_view B;
  std::size_t P = 0;
  std::size_t At = 0;
  bool Swap = false;
  int Version = 0;
  ReadStatus Status;
};

bool header(Words& w)
{
  std::int32_t version = 0;
  if (!w.word(version, "the version"))
  {
    return false;
  }
  if (version < 1 || version > 4)
  {
    return w.fail("version " + std::to_string(version) + " is not one of libMeshb's 1 to 4");
  }
  w.Version = version;
  return true;
}

bool dimension(Words& w, int& d)
{
  std::int32_t v = 0;
  if (!w.word(v, "the dimension"))
  {
    return false;
  }
  if (v != 2 && v != 3)
  {
    return w.fail("the dimension " + std::to_string(v) + " is not 2 or 3");
  }
  d = v;
  return true;
}

template <std::size_t N>
bool cells(Words& w, const char* one, const char* many, std::vector<std::array<std::int32_t, N>>& ids,
  std::vector<std::int32_t>& refs)
{
  std::size_t n = 0;
  if (!w.count(n, (N + 1) * w.intBytes(), many))
  {
    return false;
  }
  ids.resize(n);
  refs.resize(n);
  for (std::size_t e = 0; e < n; ++e)
  {
    const std::string what = std::string("a vertex of ") + one + " " + std::to_string(e + 1);
    for (std::size_t k = 0; k < N; ++k)
    {
      std::int64_t v = 0;
      if (!w.integer(v, 1, std::numeric_limits<std::int32_t>::max(), what))
      {
        return false;
      }
      ids[e][k] = static_cast<std::int32_t>(v - 1);
    }
    if (!w.int32(refs[e], std::string("the reference of ") + one + " " + std::to_string(e + 1)))
    {
      return false;
    }
  }
  return true;
}

bool vertexList(Words& w, const char* many, std::vector<std::int32_t>& ids)
{
  std::size_t n = 0;
  if (!w.count(n, w.intBytes(), many))
  {
    return false;
  }
  ids.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::int64_t v = 0;
    if (!w.integer(v, 1, std::numeric_limits<std::int32_t>::max(),
          std::string("entry ") + std::to_string(i + 1) + " of the " + many))
    {
      return false;
    }
    ids[i] = static_cast<std::int32_t>(v - 1);
  }
  return true;
}

bool solSection(Words& w, int d, std::size_t& count, std::vector<Field>& fields)
{
  std::size_t n = 0;
  std::int32_t kinds = 0;
  if (!w.count(n, 1, "solution entries") || !w.word(kinds, "the number of fields"))
  {
    return false;
  }
  if (kinds < 1 || kinds > 1000)
  {
    return w.fail("the number of fields " + std::to_string(kinds) + " is outside [1, 1000]");
  }
  fields.assign(static_cast<std::size_t>(kinds), Field());
  std::size_t perEntry = 0;
  for (Field& f : fields)
  {
    std::int32_t type = 0;
    if (!w.word(type, "a field's type"))
    {
      return false;
    }
    if (type < 1 || type > 4)
    {
      return w.fail("the field type " + std::to_string(type) + " is not 1 to 4");
    }
    f.Type = static_cast<FieldType>(type);
    f.Components = componentsOf(f.Type, d);
    perEntry += static_cast<std::size_t>(f.Components);
  }
  if (n > w.left() / (perEntry * w.realBytes()))
  {
    return w.fail(std::to_string(n) + " entries of " + std::to_string(perEntry) +
      " values declared, but the " + std::to_string(w.left()) + " bytes left hold fewer");
  }
  for (Field& f : fields)
  {
    f.Values.resize(n * static_cast<std::size_t>(f.Components));
  }
  for (std::size_t e = 0; e < n; ++e)
  {
    for (Field& f : fields)
    {
      for (int c = 0; c < f.Components; ++c)
      {
        if (!w.real(f.Values[e * f.Components + c], "value " + std::to_string(c + 1) +
              " of entry " + std::to_string(e + 1)))
        {
          return false;
        }
      }
    }
  }
  count = n;
  return true;
}

// The keyword loop both files share: `section` reads a keyword it keeps and
// returns false for one to skip.
template <typename Section>
void keywords(Words& w, int& d, Section&& section)
{
  std::vector<std::int32_t> seen;
  bool ended = false;
  bool ok = header(w);
  while (ok && !w.atEnd())
  {
    std::int32_t k = 0;
    std::uint64_t next = 0;
    ok = w.word(k, "a keyword");
    if (!ok || k == KwEnd)
    {
      ended = ok;
      break;
    }
    if (k <= 0 || k > 200)
    {
      ok = w.fail(std::to_string(k) + " is not a Medit keyword code");
      break;
    }
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
    {
      ok = w.fail("a second " + keywordName(k) + " section");
      break;
    }
    seen.push_back(k);
    ok = w.position(next);
    if (ok && k == KwDimension)
    {
      ok = dimension(w, d);
    }
    else if (ok && !section(k, ok))
    {
      const std::size_t at = w.At;
      ok = w.skipTo(next, k);
      if (ok)
      {
        w.Status.Warnings.add(Notice::Other, "the file's " + keywordName(k) +
            " section is not kept (byte " + std::to_string(at) + ")");
      }
    }
  }
  if (ok && !ended)
  {
    w.Status.Warnings.add(Notice::Other, "the file has no End keyword: it may be truncated");
  }
}

// Binary output in the version's word sizes, each section's next position
// filled in when it ends.
class Output
{
public:
  explicit Output(int version)
    : Version(version)
  {
    this->word(1);
    this->word(version);
  }
  void word(std::int32_t v) { this->raw(v); }
  void integer(std::int64_t v)
  {
    if (this->Version >= 4)
    {
      this->raw(v);
    }
    else
    {
      this->raw(static_cast<std::int32_t>(v));
    }
  }
  void real(double v) { this->raw(v); }
  /// Opens a keyword; the count is written when `count` >= 0.
  void keyword(std::int32_t k, std::int64_t count)
  {
    this->close();
    this->word(k);
    this->Open = this->S.size();
    if (this->Version >= 3)
    {
      this->raw(std::int64_t(0));
    }
    else
    {
      this->raw(std::int32_t(0));
    }
    if (count >= 0)
    {
      this->integer(count);
    }
  }
  std::string finish()
  {
    this->keyword(KwEnd, -1);
    this->Open = std::string::npos;
    return std::move(this->S);
  }

private:
  template <typename T>
  void raw(T v)
  {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    this->S.append(b, sizeof(T));
  }
  void close()
  {
    if (this->Open == std::string::npos)
    {
      return;
    }
    const std::uint64_t end = this->S.size();
    if (this->Version >= 3)
    {
      std::memcpy(&this->S[this->Open], &end, 8);
    }
    else
    {
      const auto e32 = static_cast<std::uint32_t>(end);
      std::memcpy(&this->S[this->Open], &e32, 4);
    }
  }
  int Version;
  std::string S;
  std::size_t Open = std::string::npos;
};

// Version 2 unless the file would pass the 32-bit positions' 2 GB.
int versionFor(std::size_t bytes)
{
  return bytes < 2000000000u ? 2 : 3;
}

} // namespace

ReadStatus readBinaryMesh(std::string_view bytes, Mesh& mesh)
{
  mesh = Mesh();
  Words w(bytes);
  keywords(w, mesh.Dimension, [&](std::int32_t k, bool& ok) {
    switch (k)
    {
      case KwVertices:
      {
        std::size_t n = 0;
        ok = w.count(n, mesh.Dimension * w.realBytes() + w.intBytes(), "vertices");
        mesh.Points.assign(ok ? 3 * n : 0, 0.0);
        mesh.PointRefs.resize(ok ? n : 0);
        for (std::size_t i = 0; ok && i < n; ++i)
        {
          for (int c = 0; ok && c < mesh.Dimension; ++c)
          {
            ok = w.real(mesh.Points[3 * i + c], "a coordinate of vertex " + std::to_string(i + 1));
          }
          ok = ok && w.int32(mesh.PointRefs[i], "the reference of vertex " + std::to_string(i + 1));
        }
        const std::string bent = ok ? planarProblem(mesh) : std::string();
        ok = ok && (bent.empty() || w.fail(bent));
        return true;
      }
      case KwEdges:
        ok = cells(w, "edge", "edges", mesh.Edges, mesh.EdgeRefs);
        return true;
      case KwTriangles:
        ok = cells(w, "triangle", "triangles", mesh.Triangles, mesh.TriangleRefs);
        return true;
      case KwCorners:
        mesh.HasCorners = true;
        ok = vertexList(w, "corners", mesh.Corners);
        return true;
      case KwRequiredVertices:
        mesh.HasRequiredVertices = true;
        ok = vertexList(w, "required vertices", mesh.RequiredVertices);
        return true;
      default:
        return false;
    }
  });
  const std::string badIndex = w.Status.ok() ? indexProblem(mesh) : std::string();
  if (!badIndex.empty())
  {
    w.fail(badIndex);
  }
  if (!w.Status.ok())
  {
    mesh = Mesh();
  }
  return w.Status;
}

ReadStatus readBinarySolution(std::string_view bytes, Solution& solution)
{
  solution = Solution();
  Words w(bytes);
  keywords(w, solution.Dimension, [&](std::int32_t k, bool& ok) {
    const int d = solution.Dimension;
    switch (k)
    {
      case KwSolAtVertices:
        ok = solSection(w, d, solution.NumberOfVertices, solution.AtVertices);
        return true;
      case KwSolAtEdges:
        ok = solSection(w, d, solution.NumberOfEdges, solution.AtEdges);
        return true;
      case KwSolAtTriangles:
        ok = solSection(w, d, solution.NumberOfTriangles, solution.AtTriangles);
        return true;
      default:
        return false;
    }
  });
  if (!w.Status.ok())
  {
    solution = Solution();
  }
  return w.Status;
}

std::string writeBinaryMesh(const Mesh& mesh, std::string& error)
{
  // The ASCII writer's checks (indices, finite values, array sizes) first.
  if (writeMesh(mesh, error).empty())
  {
    return {};
  }
  const std::size_t n = mesh.numberOfPoints();
  const std::size_t estimate = n * (3 * 8 + 4) + 16 * (mesh.Triangles.size() + mesh.Edges.size()) +
    4 * (mesh.Corners.size() + mesh.RequiredVertices.size()) + 256;
  Output out(versionFor(estimate));
  out.keyword(KwDimension, -1);
  out.word(mesh.Dimension);
  out.keyword(KwVertices, static_cast<std::int64_t>(n));
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < mesh.Dimension; ++c)
    {
      out.real(mesh.Points[3 * i + c]);
    }
    out.integer(mesh.PointRefs[i]);
  }
  auto cellSection = [&](std::int32_t k, const auto& ids, const std::vector<std::int32_t>& refs) {
    if (ids.empty())
    {
      return;
    }
    out.keyword(k, static_cast<std::int64_t>(ids.size()));
    for (std::size_t e = 0; e < ids.size(); ++e)
    {
      for (const std::int32_t id : ids[e])
      {
        out.integer(static_cast<std::int64_t>(id) + 1);
      }
      out.integer(refs[e]);
    }
  };
  cellSection(KwEdges, mesh.Edges, mesh.EdgeRefs);
  cellSection(KwTriangles, mesh.Triangles, mesh.TriangleRefs);
  auto listSection = [&](std::int32_t k, const std::vector<std::int32_t>& ids) {
    out.keyword(k, static_cast<std::int64_t>(ids.size()));
    for (const std::int32_t id : ids)
    {
      out.integer(static_cast<std::int64_t>(id) + 1);
    }
  };
  if (mesh.HasCorners)
  {
    listSection(KwCorners, mesh.Corners);
  }
  if (mesh.HasRequiredVertices)
  {
    listSection(KwRequiredVertices, mesh.RequiredVertices);
  }
  return out.finish();
}

std::string writeBinarySolution(const Solution& solution, std::string& error)
{
  if (writeSolution(solution, error).empty())
  {
    return {};
  }
  std::size_t values = 0;
  for (const auto* fields : { &solution.AtVertices, &solution.AtEdges, &solution.AtTriangles })
  {
    for (const Field& f : *fields)
    {
      values += f.Values.size();
    }
  }
  Output out(versionFor(8 * values + 4096));
  out.keyword(KwDimension, -1);
  out.word(solution.Dimension);
  const struct
  {
    std::int32_t Keyword;
    const std::vector<Field>* Fields;
    std::size_t Count;
  } sections[] = { { KwSolAtVertices, &solution.AtVertices, solution.NumberOfVertices },
    { KwSolAtEdges, &solution.AtEdges, solution.NumberOfEdges },
    { KwSolAtTriangles, &solution.AtTriangles, solution.NumberOfTriangles } };
  for (const auto& s : sections)
  {
    if (s.Fields->empty())
    {
      continue;
    }
    out.keyword(s.Keyword, static_cast<std::int64_t>(s.Count));
    out.word(static_cast<std::int32_t>(s.Fields->size()));
    for (const Field& f : *s.Fields)
    {
      out.word(static_cast<std::int32_t>(f.Type));
    }
    for (std::size_t e = 0; e < s.Count; ++e)
    {
      for (const Field& f : *s.Fields)
      {
        for (int c = 0; c < f.Components; ++c)
        {
          out.real(f.Values[e * f.Components + c]);
        }
      }
    }
  }
  return out.finish();
}

} // namespace medit
} // namespace arm
