// libFuzzer target: arm::generateMesh on raw arrays decoded from the bytes.
// Whatever the bytes, the mesher must return (an error or a mesh), never
// crash, hang or trip a sanitizer; a mesh must have counter-clockwise
// triangles. Sizes are kept at 1/200 of the extent or more and the triangle
// count bounded, so no case runs long.
#include "Meshing/Mesher2D.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace
{
class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  bool empty() const { return this->At >= this->Size; }
  std::uint8_t byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  // A coordinate: a small grid value (exact, collinear and coincident points
  // are common) or, when `raw`, any 8 bytes as a double (NaN, inf, huge).
  double coordinate(bool raw)
  {
    if (!raw)
    {
      const auto v = static_cast<std::int16_t>(this->byte() | (this->byte() << 8));
      return v / 64.0;
    }
    std::uint8_t b[8];
    for (auto& x : b)
    {
      x = this->byte();
    }
    double v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Bytes in(data, size);
  const std::uint8_t flags = in.byte();
  const bool raw = (flags & 1) != 0;
  arm::BoundaryInput input;
  arm::MesherOptions options;
  options.KeepBoundaryVertices = (flags & 2) != 0;
  options.OptimizePasses = (flags & 4) != 0 ? 0 : 2;
  const int nPoints = 3 + in.byte() % 62;
  for (int i = 0; i < nPoints; ++i)
  {
    const double x = in.coordinate(raw);
    input.Points.push_back({ x, in.coordinate(raw) });
  }
  double lo[2] = { HUGE_VAL, HUGE_VAL };
  double hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (const arm::Vec2& p : input.Points)
  {
    if (std::isfinite(p.x) && std::isfinite(p.y))
    {
      lo[0] = std::min(lo[0], p.x);
      lo[1] = std::min(lo[1], p.y);
      hi[0] = std::max(hi[0], p.x);
      hi[1] = std::max(hi[1], p.y);
    }
  }
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  // Loops and constraints: runs of point indices, any of them out of range.
  const int nLoops = 1 + in.byte() % 4;
  for (int l = 0; l < nLoops && !in.empty(); ++l)
  {
    std::vector<std::int32_t> loop(in.byte() % 12);
    for (auto& id : loop)
    {
      id = static_cast<std::int32_t>(in.byte()) - 2; // -2 and -1 do not exist
    }
    input.Loops.push_back(loop);
  }
  if ((flags & 8) != 0)
  {
    std::vector<std::int32_t> line(in.byte() % 6);
    for (auto& id : line)
    {
      id = static_cast<std::int32_t>(in.byte() % nPoints);
    }
    input.Constraints.push_back(line);
  }
  const double h = std::isfinite(extent) && extent > 0.0 ? extent : 1.0;
  options.TargetSize = h * (1.0 / 200.0 + in.byte() / 255.0);
  if ((flags & 16) != 0)
  {
    for (int i = 0; i < nPoints; ++i)
    {
      input.Sizes.push_back(h * (1.0 / 200.0 + in.byte() / 255.0));
    }
  }
  if ((flags & 32) != 0)
  {
    const double g[4] = { 1.01, 1.25, 2.0, 10.0 };
    options.Gradation = g[in.byte() % 4];
  }
  options.Front.MaxTriangles = 200000;
  const arm::MeshResult r = arm::generateMesh(input, options);
  if (r.Ok != r.Error.empty() || (!r.Ok && !r.Triangles.empty()))
  {
    std::abort(); // Ok with an error, neither, or an error with triangles
  }
  for (const auto& t : r.Triangles)
  {
    for (auto v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= r.Points.size())
      {
        std::abort();
      }
    }
    if (arm::orient(r.Points[t[0]], r.Points[t[1]], r.Points[t[2]]) <= 0)
    {
      std::abort();
    }
  }
  return 0;
}
