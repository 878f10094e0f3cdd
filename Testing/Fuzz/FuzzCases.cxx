// Running the fuzz cases and keeping them: the verdict on a valid domain's
// mesh, on a bad input's refusal, and the case files (hexadecimal floats,
// exact). The cases themselves come from FuzzDomains.cxx and FuzzBadInputs.cxx.
#include "FuzzCases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace armfuzz
{
namespace
{
using arm::Vec2;

std::string hex(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}
} // namespace

ValidOutcome runValidCase(const ValidCase& c)
{
  ValidOutcome out;
  arm::MeshResult mesh;
  const armtest::Report report = armtest::meshAndCheck(c.Shape, c.Options, &mesh);
  if (!report.Validity.empty())
  {
    out.Failure = report.Validity;
    return out;
  }
  out.Triangles = mesh.Triangles.size();
  out.Warned = !mesh.Warnings.empty();
  out.Shortfall = report.AngleShortfall;
  out.MissedBar = report.AngleShortfall > 0.0;
  // Where the worst triangle is, and how far from a sharp loop corner.
  std::vector<Vec2> sharp;
  for (const auto& loop : c.Shape.Loops)
  {
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 u = loop[(i + loop.size() - 1) % loop.size()];
      const Vec2 v = loop[i];
      const Vec2 w = loop[(i + 1) % loop.size()];
      double angle = std::atan2(arm::cross(w - v, u - v), arm::dot(w - v, u - v));
      angle = angle < 0.0 ? angle + 2.0 * M_PI : angle;
      if (angle < M_PI / 3.0)
      {
        sharp.push_back(v);
      }
    }
  }
  double worst = 180.0;
  for (const auto& t : mesh.Triangles)
  {
    const Vec2 a = mesh.Points[t[0]];
    const Vec2 b = mesh.Points[t[1]];
    const Vec2 cc = mesh.Points[t[2]];
    const double angle = arm::minAngleDeg(a, b, cc);
    if (angle < worst)
    {
      worst = angle;
      out.WorstAt = (1.0 / 3.0) * (a + b + cc);
      const double h = (mesh.Sizes[t[0]] + mesh.Sizes[t[1]] + mesh.Sizes[t[2]]) / 3.0;
      double nearest = HUGE_VAL;
      for (Vec2 s : sharp)
      {
        nearest = std::min(nearest, arm::dist(s, out.WorstAt));
      }
      out.SizesFromSharpCorner = nearest / h;
    }
  }
  if (out.MissedBar && !out.Warned)
  {
    std::ostringstream msg;
    msg.precision(17);
    msg << "a triangle misses the angle bar by " << report.AngleShortfall
        << " degrees without a warning (smallest angle near (" << out.WorstAt.x << ", "
        << out.WorstAt.y << "), " << out.SizesFromSharpCorner << " sizes from a sharp corner)";
    out.UnwarnedMiss = msg.str();
  }
  return out;
}

std::string runBadCase(const BadCase& c)
{
  arm::MeshResult r;
  try
  {
    r = arm::generateMesh(c.Input, c.Options);
  }
  catch (const std::exception& e)
  {
    return std::string("the mesher threw: ") + e.what();
  }
  if (r.Ok || r.Error.empty())
  {
    return "the mesher accepted it (" + std::to_string(r.Triangles.size()) + " triangles)";
  }
  if (!r.Triangles.empty())
  {
    return "the mesher gave an error and triangles: " + r.Error;
  }
  return {};
}

void writeValidCase(const ValidCase& c, const std::string& path)
{
  std::ofstream f(path);
  const auto& s = c.Shape;
  f << "arm-fuzz-case valid\nkind " << c.Kind << "\noptions " << hex(c.Options.TargetSize) << " "
    << hex(c.Options.Gradation) << " " << c.Options.OptimizePasses << " "
    << (c.Options.KeepBoundaryVertices ? 1 : 0) << " " << c.Options.Front.MaxTriangles << "\n";
  auto writeLine = [&](const char* what, const std::vector<Vec2>& p, const std::vector<double>* h) {
    f << what << " " << p.size() << " " << (h ? 1 : 0) << "\n";
    for (std::size_t i = 0; i < p.size(); ++i)
    {
      f << hex(p[i].x) << " " << hex(p[i].y);
      if (h)
      {
        f << " " << hex((*h)[i]);
      }
      f << "\n";
    }
  };
  for (std::size_t l = 0; l < s.Loops.size(); ++l)
  {
    writeLine("loop", s.Loops[l], s.Sizes.empty() ? nullptr : &s.Sizes[l]);
  }
  for (std::size_t k = 0; k < s.Constraints.size(); ++k)
  {
    writeLine("constraint", s.Constraints[k],
      k < s.ConstraintSizes.size() ? &s.ConstraintSizes[k] : nullptr);
  }
  for (std::size_t i = 0; i < s.ControlPoints.size(); ++i)
  {
    f << "control " << hex(s.ControlPoints[i].x) << " " << hex(s.ControlPoints[i].y) << " "
      << hex(s.ControlSizes[i]) << "\n";
  }
  f << "end\n";
}

void writeBadCase(const BadCase& c, const std::string& path)
{
  std::ofstream f(path);
  const auto& in = c.Input;
  f << "arm-fuzz-case bad\nkind " << c.Kind << "\noptions " << hex(c.Options.TargetSize) << " "
    << hex(c.Options.Gradation) << " " << c.Options.OptimizePasses << " "
    << (c.Options.KeepBoundaryVertices ? 1 : 0) << " " << c.Options.Front.MaxTriangles << "\n";
  f << "points " << in.Points.size() << "\n";
  for (Vec2 p : in.Points)
  {
    f << hex(p.x) << " " << hex(p.y) << "\n";
  }
  f << "sizes " << in.Sizes.size() << "\n";
  for (double h : in.Sizes)
  {
    f << hex(h) << "\n";
  }
  auto ids = [&](const char* what, const std::vector<std::int32_t>& v) {
    f << what << " " << v.size();
    for (auto i : v)
    {
      f << " " << i;
    }
    f << "\n";
  };
  for (const auto& l : in.Loops)
  {
    ids("loop", l);
  }
  for (const auto& l : in.Constraints)
  {
    ids("constraint", l);
  }
  f << "controlpoints " << in.ControlPoints.size() << "\n";
  for (Vec2 p : in.ControlPoints)
  {
    f << hex(p.x) << " " << hex(p.y) << "\n";
  }
  f << "controlsizes " << in.ControlSizes.size() << "\n";
  for (double h : in.ControlSizes)
  {
    f << hex(h) << "\n";
  }
  f << "end\n";
}

bool readCase(const std::string& path, ValidCase& valid, BadCase& bad, bool& isValid, std::string& error)
{
  std::ifstream f(path);
  std::string word;
  auto number = [&]() {
    std::string w;
    f >> w;
    return std::strtod(w.c_str(), nullptr);
  };
  auto count = [&]() -> std::size_t {
    long long n = -1;
    f >> n;
    if (!f || n < 0 || n > 100000000)
    {
      throw std::runtime_error("bad count");
    }
    return static_cast<std::size_t>(n);
  };
  try
  {
    f >> word;
    if (word != "arm-fuzz-case")
    {
      error = path + " is not an arm-fuzz-case file";
      return false;
    }
    f >> word;
    isValid = word == "valid";
    std::string kind;
    f >> word >> kind;
    arm::MesherOptions o;
    f >> word;
    o.TargetSize = number();
    o.Gradation = number();
    f >> o.OptimizePasses;
    int keep = 0;
    f >> keep >> o.Front.MaxTriangles;
    o.KeepBoundaryVertices = keep != 0;
    valid = {};
    bad = {};
    valid.Kind = bad.Kind = kind;
    valid.Options = bad.Options = o;
    while (f >> word && word != "end")
    {
      if (isValid && (word == "loop" || word == "constraint"))
      {
        const std::size_t n = count();
        int sized = 0;
        f >> sized;
        std::vector<Vec2> p(n);
        std::vector<double> h(sized ? n : 0);
        for (std::size_t i = 0; i < n; ++i)
        {
          p[i].x = number();
          p[i].y = number();
          if (sized)
          {
            h[i] = number();
          }
        }
        auto& s = valid.Shape;
        (word == "loop" ? s.Loops : s.Constraints).push_back(p);
        if (sized)
        {
          (word == "loop" ? s.Sizes : s.ConstraintSizes).push_back(h);
        }
      }
      else if (isValid && word == "control")
      {
        const double x = number();
        const double y = number();
        valid.Shape.ControlPoints.push_back({ x, y });
        valid.Shape.ControlSizes.push_back(number());
      }
      else if (!isValid && (word == "points" || word == "controlpoints"))
      {
        auto& to = word == "points" ? bad.Input.Points : bad.Input.ControlPoints;
        to.resize(count());
        for (Vec2& p : to)
        {
          p.x = number();
          p.y = number();
        }
      }
      else if (!isValid && (word == "sizes" || word == "controlsizes"))
      {
        auto& to = word == "sizes" ? bad.Input.Sizes : bad.Input.ControlSizes;
        to.resize(count());
        for (double& h : to)
        {
          h = number();
        }
      }
      else if (!isValid && (word == "loop" || word == "constraint"))
      {
        std::vector<std::int32_t> ids(count());
        for (auto& i : ids)
        {
          f >> i;
        }
        (word == "loop" ? bad.Input.Loops : bad.Input.Constraints).push_back(ids);
      }
      else
      {
        error = path + ": unexpected '" + word + "'";
        return false;
      }
    }
  }
  catch (const std::exception& e)
  {
    error = path + ": " + e.what();
    return false;
  }
  if (word != "end")
  {
    error = path + " ends early";
    return false;
  }
  return true;
}

} // namespace armfuzz
