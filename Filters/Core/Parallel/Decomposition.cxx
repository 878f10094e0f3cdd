#include "Parallel/Decomposition.h"

#include "Meshing/BackgroundSizes.h"
#include "Meshing/SizeField.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <unordered_map>

namespace arm
{
namespace
{

// Where a cut may go (see Decomposition.h).
const double MinCrossSine = std::sin(55.0 * M_PI / 180.0);
// An edge beside the cut, near it, must turn away from it at least this much.
const double AlongSine = std::sin(45.0 * M_PI / 180.0);
constexpr double VertexClearance = 1.5;
constexpr double SharpVertexClearance = 4.0;
constexpr double SharpCorner = 60.0; // degrees, as the angle bar counts them
constexpr double EndClearance = 0.4;
constexpr double JunctionClearance = 1.5;
// A cut's edge is at most this many times the smaller size at its ends (the
// serial mesher floors its field next to kept edges over 1.5 times them).
constexpr double MaxCutEdgeRatio = 1.3;
constexpr int CandidateSteps = 120; // on each side of the balanced place
const double RelaxedCrossSine = std::sin(40.0 * M_PI / 180.0);
constexpr int RelaxedCandidateSteps = 200;
constexpr double StepFraction = 1e-3; // of the cell's extent
constexpr double SideMargin = 0.05;   // of the cell's extent, from its sides
constexpr int GridCells = 128;
constexpr int PredictionGridCells = 64;
constexpr std::size_t MaxSamples = 20000000;
constexpr int MaxParts = 1024;
// Area of an equilateral triangle of side h over h^2.
constexpr double TriangleArea = 0.4330127018922193;

double coord(Vec2 p, int axis) { return axis == 0 ? p.x : p.y; }

Vec2 onAxes(int axis, double along, double across)
{
  return axis == 0 ? Vec2{ along, across } : Vec2{ across, along };
}

struct Segment
{
  std::int32_t U;
  std::int32_t V;
  std::int32_t Owner; // loop index, or loop count + constraint index
  bool Keep;
};

double signedArea(const std::vector<Vec2>& pts, const std::vector<std::int32_t>& loop)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    sum += cross(pts[loop[i]], pts[loop[(i + 1) % loop.size()]]);
  }
  return 0.5 * sum;
}

// Exact crossing-number test; p must not lie on the loop.
bool insideLoop(const std::vector<Vec2>& pts, const std::vector<std::int32_t>& loop, Vec2 p)
{
  bool inside = false;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Vec2 u = pts[loop[i]];
    const Vec2 v = pts[loop[(i + 1) % loop.size()]];
    if ((u.y > p.y) != (v.y > p.y))
    {
      const int o = orient(u, v, p);
      if ((v.y > u.y && o > 0) || (v.y < u.y && o < 0))
      {
        inside = !inside;
      }
    }
  }
  return inside;
}

// The input's geometry and the size field the decomposition works with.
struct Domain
{
  const BoundaryInput* In = nullptr;
  std::vector<Segment> Segs; // loops' edges, then constraints' edges
  std::vector<std::int32_t> UsedIds;
  std::vector<char> Used;
  std::vector<char> DomainLeft; // per loop: the domain lies left of its edges
  std::vector<double> InputSize; // per point: the size asked, at most its shortest edge
  std::vector<double> PointSize; // per used point: the field there
  std::vector<double> Corner;    // per point: corner angle in degrees
  std::int32_t NLoops = 0;
  double HMax = 0.0;
  Vec2 Lo{ 0.0, 0.0 };
  Vec2 Hi{ 0.0, 0.0 };
  std::shared_ptr<const BackgroundSizes> Background;
  std::unique_ptr<SizeField> Field;
};

std::vector<double> cornersOf(const BoundaryInput& in, const std::vector<char>& domainLeft)
{
  auto direction = [](Vec2 from, Vec2 to) { return std::atan2(to.y - from.y, to.x - from.x); };
  const std::vector<Vec2>& pts = in.Points;
  std::map<std::int32_t, std::vector<double>> rays;
  std::map<std::int32_t, std::pair<double, double>> loopSector; // from, width (radians)
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 v = pts[loop[i]];
      Vec2 u = pts[loop[(i + loop.size() - 1) % loop.size()]];
      Vec2 w = pts[loop[(i + 1) % loop.size()]];
      if (!domainLeft[l])
      {
        std::swap(u, w);
      }
      double width = std::atan2(cross(w - v, u - v), dot(w - v, u - v));
      width = width < 0.0 ? width + 2.0 * M_PI : width;
      loopSector[loop[i]] = { direction(v, w), width };
      rays[loop[i]].insert(rays[loop[i]].end(), { direction(v, w), direction(v, u) });
    }
  }
  for (const auto& line : in.Constraints)
  {
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      auto& around = rays[line[i]];
      if (i > 0)
      {
        around.push_back(direction(pts[line[i]], pts[line[i - 1]]));
      }
      if (i + 1 < line.size())
      {
        around.push_back(direction(pts[line[i]], pts[line[i + 1]]));
      }
    }
  }
  std::vector<double> corner(pts.size(), 360.0);
  for (auto& [id, around] : rays)
  {
    std::sort(around.begin(), around.end());
    const auto sector = loopSector.find(id);
    double smallest = 2.0 * M_PI;
    for (std::size_t k = 0; k < around.size() && around.size() > 1; ++k)
    {
      const double from = around[k];
      const double width = (k + 1 < around.size() ? around[k + 1] : around[0] + 2.0 * M_PI) - from;
      if (sector != loopSector.end())
      {
        double offset = from - sector->second.first; // inside the loop's angle only
        for (int turn = 0; turn < 4 && offset < -1e-12; ++turn)
        {
          offset += 2.0 * M_PI;
        }
        if (offset + width > sector->second.second + 1e-9)
        {
          continue;
        }
      }
      smallest = std::min(smallest, width);
    }
    corner[id] = smallest * 180.0 / M_PI;
  }
  return corner;
}

// Which loops have the domain on their left, from their nesting.
std::vector<char> domainLeftOfLoops(const BoundaryInput& in)
{
  const std::vector<Vec2>& pts = in.Points;
  std::vector<std::array<double, 4>> box(in.Loops.size(), { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL });
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    for (std::int32_t id : in.Loops[l])
    {
      auto& b = box[l];
      b = { std::min(b[0], pts[id].x), std::max(b[1], pts[id].x), std::min(b[2], pts[id].y),
        std::max(b[3], pts[id].y) };
    }
  }
  std::vector<char> left(in.Loops.size(), 1);
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    int depth = 0;
    const Vec2 probe = pts[in.Loops[l][0]];
    for (std::size_t m = 0; m < in.Loops.size(); ++m)
    {
      const auto& b = box[m];
      const bool inBox = probe.x >= b[0] && probe.x <= b[1] && probe.y >= b[2] && probe.y <= b[3];
      if (m != l && inBox && insideLoop(pts, in.Loops[m], probe))
      {
        ++depth;
      }
    }
    left[l] = (signedArea(pts, in.Loops[l]) > 0.0) == (depth % 2 == 0);
  }
  return left;
}

std::string buildDomain(const BoundaryInput& in, const MesherOptions& options, Domain& d)
{
  d.In = &in;
  const std::vector<Vec2>& pts = in.Points;
  const bool hasSizes = !in.Sizes.empty();
  d.NLoops = static_cast<std::int32_t>(in.Loops.size());
  d.Used.assign(pts.size(), 0);
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const bool keep = options.KeepBoundaryVertices ||
        (l < in.KeptLoopEdges.size() && i < in.KeptLoopEdges[l].size() && in.KeptLoopEdges[l][i] != 0);
      d.Segs.push_back({ loop[i], loop[(i + 1) % loop.size()], static_cast<std::int32_t>(l), keep });
      d.Used[loop[i]] = 1;
    }
  }
  for (std::size_t c = 0; c < in.Constraints.size(); ++c)
  {
    const auto& line = in.Constraints[c];
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      d.Used[line[i]] = 1;
      if (i + 1 < line.size())
      {
        d.Segs.push_back({ line[i], line[i + 1], d.NLoops + static_cast<std::int32_t>(c),
          options.KeepBoundaryVertices });
      }
    }
  }
  d.InputSize.assign(pts.size(), HUGE_VAL);
  for (const Segment& s : d.Segs)
  {
    const double len = dist(pts[s.U], pts[s.V]);
    d.InputSize[s.U] = std::min(d.InputSize[s.U], len);
    d.InputSize[s.V] = std::min(d.InputSize[s.V], len);
  }
  d.HMax = hasSizes ? 0.0 : options.TargetSize;
  bool first = true;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    if (!d.Used[i])
    {
      continue;
    }
    d.UsedIds.push_back(static_cast<std::int32_t>(i));
    const double asked = hasSizes ? in.Sizes[i] : options.TargetSize;
    d.InputSize[i] = std::min(d.InputSize[i], asked);
    d.HMax = std::max(d.HMax, asked);
    d.Lo = first ? pts[i] : Vec2{ std::min(d.Lo.x, pts[i].x), std::min(d.Lo.y, pts[i].y) };
    d.Hi = first ? pts[i] : Vec2{ std::max(d.Hi.x, pts[i].x), std::max(d.Hi.y, pts[i].y) };
    first = false;
  }
  if (d.UsedIds.empty())
  {
    return "the input has no loop";
  }
  d.DomainLeft = domainLeftOfLoops(in);
  d.Corner = cornersOf(in, d.DomainLeft);

  // The field: the input's vertices and control points, then samples along
  // the edges at the sizes the boundary is split by (interpolated between
  // the ends, limited by the field), as the serial mesher's boundary nodes.
  std::vector<Vec2> sourcePoints;
  std::vector<double> sourceSizes;
  for (std::int32_t id : d.UsedIds)
  {
    sourcePoints.push_back(pts[id]);
    sourceSizes.push_back(d.InputSize[id]);
  }
  sourcePoints.insert(sourcePoints.end(), in.ControlPoints.begin(), in.ControlPoints.end());
  sourceSizes.insert(sourceSizes.end(), in.ControlSizes.begin(), in.ControlSizes.end());
  if (!in.BackgroundTriangles.empty())
  {
    d.Background = std::make_shared<const BackgroundSizes>(
      in.BackgroundPoints, in.BackgroundTriangles, in.BackgroundPointSizes);
  }
  SizeField vertexField(sourcePoints, sourceSizes, options.Gradation, d.HMax);
  vertexField.setBackground(d.Background);
  for (const Segment& s : d.Segs)
  {
    if (s.Keep)
    {
      continue;
    }
    const Vec2 a = pts[s.U];
    const Vec2 b = pts[s.V];
    const double len = dist(a, b);
    const double ha = std::min(d.InputSize[s.U], vertexField(a));
    const double hb = std::min(d.InputSize[s.V], vertexField(b));
    double t = 0.0;
    for (std::size_t step = 0; t < 1.0; ++step)
    {
      const Vec2 p = a + t * (b - a);
      const double h = std::min(ha + (hb - ha) * t, vertexField(p));
      if (step > 0)
      {
        sourcePoints.push_back(p);
        sourceSizes.push_back(h);
      }
      if (sourcePoints.size() > MaxSamples)
      {
        return "the boundary would need more than twenty million nodes";
      }
      t += 0.5 * h / len;
    }
  }
  d.Field = std::make_unique<SizeField>(sourcePoints, sourceSizes, options.Gradation, d.HMax);
  d.Field->setBackground(d.Background);
  d.PointSize.assign(pts.size(), 0.0);
  for (std::int32_t id : d.UsedIds)
  {
    d.PointSize[id] = (*d.Field)(pts[id]);
  }
  return {};
}

// The work, integral of 1/h^2, per cell of a grid over the domain's bounds:
// the domain's share of each row of cells from the loops' crossings with the
// row's middle line, the field at the covered parts' mid-points (at nine
// points where the size is below two cells).
struct WorkGrid
{
  Vec2 Lo{ 0.0, 0.0 };
  double Cell = 1.0;
  int Nx = 1;
  int Ny = 1;
  std::vector<double> Work;
  double Total = 0.0;

  void build(const Domain& d, int cells)
  {
    const double extent = std::max(d.Hi.x - d.Lo.x, d.Hi.y - d.Lo.y);
    this->Lo = d.Lo;
    this->Cell = extent / cells;
    this->Nx = std::max(1, static_cast<int>(std::ceil((d.Hi.x - d.Lo.x) / this->Cell)));
    this->Ny = std::max(1, static_cast<int>(std::ceil((d.Hi.y - d.Lo.y) / this->Cell)));
    this->Work.assign(static_cast<std::size_t>(this->Nx) * this->Ny, 0.0);
    const std::vector<Vec2>& pts = d.In->Points;
    const SizeField& field = *d.Field;
    std::vector<double> xs;
    for (int j = 0; j < this->Ny; ++j)
    {
      const double yc = this->Lo.y + (j + 0.5) * this->Cell;
      xs.clear();
      for (const Segment& s : d.Segs)
      {
        const Vec2 u = pts[s.U];
        const Vec2 v = pts[s.V];
        if (s.Owner < d.NLoops && (u.y > yc) != (v.y > yc))
        {
          xs.push_back(u.x + (yc - u.y) * (v.x - u.x) / (v.y - u.y));
        }
      }
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
      {
        const int i0 = std::clamp(static_cast<int>((xs[k] - this->Lo.x) / this->Cell), 0, this->Nx - 1);
        const int i1 = std::clamp(static_cast<int>((xs[k + 1] - this->Lo.x) / this->Cell), 0, this->Nx - 1);
        for (int i = i0; i <= i1; ++i)
        {
          const double x0 = std::max(xs[k], this->Lo.x + i * this->Cell);
          const double x1 = std::min(xs[k + 1], this->Lo.x + (i + 1) * this->Cell);
          if (x1 <= x0)
          {
            continue;
          }
          const Vec2 mid{ 0.5 * (x0 + x1), yc };
          const double h = field(mid);
          double inverse = 1.0 / (h * h);
          if (h < 2.0 * this->Cell)
          {
            inverse = 0.0;
            for (int a = -1; a <= 1; ++a)
            {
              for (int b = -1; b <= 1; ++b)
              {
                const double hh = field({ mid.x + a * (x1 - x0) / 3.0, yc + b * this->Cell / 3.0 });
                inverse += 1.0 / (9.0 * hh * hh);
              }
            }
          }
          this->Work[static_cast<std::size_t>(j) * this->Nx + i] += (x1 - x0) * this->Cell * inverse;
        }
      }
    }
    this->Total = 0.0;
    for (double w : this->Work)
    {
      this->Total += w;
    }
  }

  // The work in a box (x min, x max, y min, y max), each cell's spread evenly over it.
  double in(const std::array<double, 4>& box) const
  {
    const int i0 = std::clamp(static_cast<int>(std::floor((box[0] - this->Lo.x) / this->Cell)), 0, this->Nx - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((box[1] - this->Lo.x) / this->Cell)), 0, this->Nx - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor((box[2] - this->Lo.y) / this->Cell)), 0, this->Ny - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((box[3] - this->Lo.y) / this->Cell)), 0, this->Ny - 1);
    double sum = 0.0;
    for (int j = j0; j <= j1; ++j)
    {
      const double y0 = this->Lo.y + j * this->Cell;
      const double fy = (std::min(box[3], y0 + this->Cell) - std::max(box[2], y0)) / this->Cell;
      if (fy <= 0.0)
      {
        continue;
      }
      for (int i = i0; i <= i1; ++i)
      {
        const double x0 = this->Lo.x + i * this->Cell;
        const double fx = (std::min(box[1], x0 + this->Cell) - std::max(box[0], x0)) / this->Cell;
        if (fx > 0.0)
        {
          sum += this->Work[static_cast<std::size_t>(j) * this->Nx + i] * fx * std::min(1.0, fy);
        }
      }
    }
    return sum;
  }
};

struct TreeNode
{
  std::array<double, 4> Box;
  int Parts = 1;
  int Parent = -1;
  int Axis = -1; // -1: a leaf
  double Coord = 0.0;
  int Low = -1;
  int High = -1;
  int Leaf = -1;
  int Cut = -1;
  std::vector<std::pair<double, double>> CrossAt; // crossings along the cut: place, size
};

// A point on a cut line: where it crosses an input edge, or where another cut ends on it.
struct CutPoint
{
  double Along;
  std::int32_t Id;
  bool Boundary; // crosses a loop's edge: the domain's inside changes there
};

struct DirectedEdge
{
  std::int32_t From;
  std::int32_t To;
  std::int32_t Owner; // input loop, or -1 for a cut edge
  bool Keep;
};

class Decomposer
{
public:
  Decomposer(const BoundaryInput& in, const MesherOptions& options, Decomposition& out)
    : In(in)
    , Options(options)
    , Out(out)
  {
  }

  void run(int parts);

private:
  std::string trouble(int axis, double c, int node, std::vector<std::pair<double, double>>& crossings);
  void split(int node, std::string& shortfall);
  int ancestorCut(int node, int axis, double coordinate) const;
  // The coordinates of the cuts along `axis` (but node's) that end on the line of cut node `line`.
  std::vector<double> endsOn(int line, int axis, int node) const
  {
    std::vector<double> ends;
    const double at = this->Nodes[line].Coord;
    const int b = 1 - axis;
    for (std::size_t k = 0; k < this->Nodes.size(); ++k)
    {
      const TreeNode& n = this->Nodes[k];
      if (static_cast<int>(k) != node && n.Axis == axis && (n.Box[2 * b] == at || n.Box[2 * b + 1] == at))
      {
        ends.push_back(n.Coord);
      }
    }
    return ends;
  }
  int locate(Vec2 p, int node) const;
  std::int32_t addPoint(Vec2 p, std::int32_t marker, Vec2 slide, double size, bool seam);
  std::string buildCutNodes();
  std::string buildParts();
  // The size at a + t (b - a) on a cut: the field, limited by the cones of
  // the end sizes (a crossing next to an input vertex is finer than the field).
  double splitSize(Vec2 a, Vec2 b, double ha, double hb, double t) const
  {
    const double len = dist(a, b);
    const double growth = this->Options.Gradation - 1.0;
    return std::min({ this->cutSize(a + t * (b - a)), ha + growth * t * len,
      hb + growth * (1.0 - t) * len });
  }
  // The size on a cut: the field and the cones of the crossed edges' pieces.
  double cutSize(Vec2 x) const
  {
    return std::min((*this->D.Field)(x), this->EndField ? (*this->EndField)(x) : HUGE_VAL);
  }
  std::unique_ptr<SizeField> EndField;

  const BoundaryInput& In;
  const MesherOptions& Options;
  Decomposition& Out;
  Domain D;
  WorkGrid Grid;
  std::vector<TreeNode> Nodes;
  std::vector<int> CutNode; // per cut: its tree node
  std::vector<char> Crossed;
  double CrossSine = MinCrossSine;
  // Per segment: (parameter, point) where cuts cross it.
  std::vector<std::vector<std::pair<double, std::int32_t>>> SegCross;
  std::vector<std::vector<CutPoint>> CutPoints;
  std::vector<std::vector<std::pair<double, double>>> Inside; // per cut: intervals in the domain
  std::vector<std::vector<std::array<std::int32_t, 2>>> CutEdges; // per cut, increasing along it
  std::map<std::pair<double, double>, std::int32_t> Junctions;
};

int Decomposer::ancestorCut(int node, int axis, double coordinate) const
{
  for (int n = this->Nodes[node].Parent, guard = 0; n >= 0 && guard < 64; n = this->Nodes[n].Parent, ++guard)
  {
    if (this->Nodes[n].Axis == axis && this->Nodes[n].Coord == coordinate)
    {
      return n;
    }
  }
  return -1;
}

int Decomposer::locate(Vec2 p, int node) const
{
  for (int guard = 0; this->Nodes[node].Axis >= 0 && guard < 64; ++guard)
  {
    const TreeNode& n = this->Nodes[node];
    node = coord(p, n.Axis) < n.Coord ? n.Low : n.High;
  }
  return node;
}

std::string Decomposer::trouble(
  int a, double c, int node, std::vector<std::pair<double, double>>& crossings)
{
  const int b = 1 - a;
  const auto& box = this->Nodes[node].Box;
  const double from = box[2 * b];
  const double to = box[2 * b + 1];
  const int fromCut = this->ancestorCut(node, b, from);
  const int toCut = this->ancestorCut(node, b, to);
  const std::vector<Vec2>& pts = this->In.Points;
  const SizeField& field = *this->D.Field;
  std::fill(this->Crossed.begin(), this->Crossed.end(), 0);
  crossings.clear();
  std::ostringstream why;
  why.precision(17);
  for (const Segment& s : this->D.Segs)
  {
    const Vec2 pu = pts[s.U];
    const Vec2 pv = pts[s.V];
    const double du = coord(pu, a) - c;
    const double dv = coord(pv, a) - c;
    if ((du < 0.0) == (dv < 0.0) && du != 0.0 && dv != 0.0)
    {
      // An edge on one side that runs along the cut close to it (a wall
      // next to the cut's crossing with the wall's neighbour) makes a gap.
      const std::int32_t near = std::fabs(du) < std::fabs(dv) ? s.U : s.V;
      const double along = coord(pts[near], b);
      if (along >= from && along <= to &&
        std::min(std::fabs(du), std::fabs(dv)) < VertexClearance * this->D.PointSize[near] &&
        std::fabs(du - dv) < AlongSine * dist(pu, pv))
      {
        why << "it runs along the input edge from (" << pu.x << ", " << pu.y << ")";
        return why.str();
      }
      continue;
    }
    if (du == 0.0 || dv == 0.0)
    {
      const Vec2 on = du == 0.0 ? pu : pv;
      if (coord(on, b) >= from && coord(on, b) <= to)
      {
        why << "it passes through the input vertex (" << on.x << ", " << on.y << ")";
        return why.str();
      }
      continue;
    }
    const double t = du / (du - dv);
    const double along = coord(pu, b) + t * (coord(pv, b) - coord(pu, b));
    if (along < from || along > to)
    {
      continue;
    }
    this->Crossed[s.U] = this->Crossed[s.V] = 1;
    const Vec2 x = onAxes(a, c, along);
    if (s.Keep)
    {
      why << "it crosses an edge kept whole at (" << x.x << ", " << x.y << ")";
      return why.str();
    }
    const double len = dist(pu, pv);
    if (std::fabs(du - dv) < this->CrossSine * len)
    {
      why << "it meets an input edge at a small angle at (" << x.x << ", " << x.y << ")";
      return why.str();
    }
    const double h = field(x);
    if (std::min(t, 1.0 - t) * len < EndClearance * std::min(len, h) ||
      (fromCut >= 0 && along - from < JunctionClearance * h) ||
      (toCut >= 0 && to - along < JunctionClearance * h))
    {
      why << "it crosses an input edge next to a vertex or another cut at (" << x.x << ", " << x.y << ")";
      return why.str();
    }
    crossings.emplace_back(along, h);
  }
  for (std::int32_t id : this->D.UsedIds)
  {
    const double along = coord(pts[id], b);
    if (along < from || along > to)
    {
      continue;
    }
    const double gap = std::fabs(coord(pts[id], a) - c);
    const double h = this->D.PointSize[id];
    if ((this->D.Corner[id] < SharpCorner && gap < SharpVertexClearance * h) ||
      (!this->Crossed[id] && gap < VertexClearance * h))
    {
      why << "it passes near the input vertex (" << pts[id].x << ", " << pts[id].y << ")";
      return why.str();
    }
  }
  for (const int n : { fromCut, toCut })
  {
    if (n < 0)
    {
      continue;
    }
    for (const auto& [along, h] : this->Nodes[n].CrossAt)
    {
      if (std::fabs(along - c) < JunctionClearance * h)
      {
        why << "it ends next to where another cut crosses an input edge";
        return why.str();
      }
    }
    // Another cut ending on the same line from the other side: at the same
    // place (a crossing of two cuts) or well apart.
    const double h = field(onAxes(a, c, this->Nodes[n].Coord));
    for (const double other : this->endsOn(n, a, node))
    {
      if (other != c && std::fabs(other - c) < JunctionClearance * h)
      {
        why << "it ends next to the end of another cut";
        return why.str();
      }
    }
  }
  return {};
}

void Decomposer::split(int node, std::string& shortfall)
{
  TreeNode& n0 = this->Nodes[node];
  if (n0.Parts <= 1)
  {
    return;
  }
  const std::array<double, 4> box = n0.Box;
  const int parts = n0.Parts;
  const int lowParts = parts / 2;
  const double total = this->Grid.in(box);
  const double ex = box[1] - box[0];
  const double ey = box[3] - box[2];
  std::string lastTrouble = total > 0.0 ? "" : "no part of the domain lies there";
  std::vector<std::pair<double, double>> crossings;
  // Both axes with the strict rules, then both with a wider window and
  // crossing angles down to RelaxedCrossSine.
  for (const int attempt : { 0, 1, 2, 3 })
  {
    const int axis = (attempt % 2 == 0) == (ex >= ey) ? 0 : 1;
    this->CrossSine = attempt < 2 ? MinCrossSine : RelaxedCrossSine;
    const int steps = attempt < 2 ? CandidateSteps : RelaxedCandidateSteps;
    if (!(total > 0.0))
    {
      break;
    }
    const double lo = box[2 * axis];
    const double hi = box[2 * axis + 1];
    // The place where the low side holds its share of the work.
    double a = lo;
    double b = hi;
    for (int it = 0; it < 60; ++it)
    {
      const double m = 0.5 * (a + b);
      std::array<double, 4> low = box;
      low[2 * axis + 1] = m;
      (this->Grid.in(low) < total * lowParts / parts ? a : b) = m;
    }
    const double balanced = 0.5 * (a + b);
    const double step = StepFraction * (hi - lo);
    // The balanced place, the ends of cuts on the lines this one ends on
    // (two cuts crossing) within the window, then steps to either side.
    std::vector<double> candidates{ balanced };
    for (const double side : { box[2 * (1 - axis)], box[2 * (1 - axis) + 1] })
    {
      const int line = this->ancestorCut(node, 1 - axis, side);
      for (const double other : line >= 0 ? this->endsOn(line, axis, node) : std::vector<double>())
      {
        if (std::fabs(other - balanced) <= steps * step)
        {
          candidates.push_back(other);
        }
      }
    }
    for (int j = 1; j <= 2 * steps; ++j)
    {
      candidates.push_back(balanced + (j + 1) / 2 * (j % 2 == 1 ? 1 : -1) * step);
    }
    for (const double c : candidates)
    {
      if (c < lo + SideMargin * (hi - lo) || c > hi - SideMargin * (hi - lo))
      {
        continue;
      }
      const std::string why = this->trouble(axis, c, node, crossings);
      if (!why.empty())
      {
        lastTrouble = why;
        continue;
      }
      TreeNode low;
      low.Box = box;
      low.Box[2 * axis + 1] = c;
      low.Parts = lowParts;
      low.Parent = node;
      TreeNode high = low;
      high.Box = box;
      high.Box[2 * axis] = c;
      high.Parts = parts - lowParts;
      TreeNode& n = this->Nodes[node];
      n.Axis = axis;
      n.Coord = c;
      n.CrossAt = crossings;
      n.Cut = static_cast<int>(this->CutNode.size());
      this->CutNode.push_back(node);
      n.Low = static_cast<int>(this->Nodes.size());
      n.High = n.Low + 1;
      this->Nodes.push_back(low);
      this->Nodes.push_back(high);
      const int lowNode = this->Nodes[node].Low;
      const int highNode = this->Nodes[node].High;
      this->split(lowNode, shortfall);
      this->split(highNode, shortfall);
      return;
    }
  }
  std::ostringstream msg;
  msg << "a cell of " << parts << " parts stays whole: " << lastTrouble;
  shortfall = shortfall.empty() ? msg.str() : shortfall;
  this->Nodes[node].Parts = 1;
}

std::int32_t Decomposer::addPoint(Vec2 p, std::int32_t marker, Vec2 slide, double size, bool seam)
{
  this->Out.Points.push_back(p);
  this->Out.Markers.push_back(marker);
  this->Out.Slide.push_back(slide);
  this->Out.Sizes.push_back(size);
  this->Out.Seam.push_back(seam ? 1 : 0);
  return static_cast<std::int32_t>(this->Out.Points.size() - 1);
}

std::string Decomposer::buildCutNodes()
{
  const std::vector<Vec2>& pts = this->In.Points;
  const SizeField& field = *this->D.Field;
  const std::size_t nCuts = this->CutNode.size();
  this->SegCross.assign(this->D.Segs.size(), {});
  this->CutPoints.assign(nCuts, {});
  this->Inside.assign(nCuts, {});
  this->CutEdges.assign(nCuts, {});
  // Crossings with the input's edges (parents' cuts come before their children's).
  for (std::size_t k = 0; k < nCuts; ++k)
  {
    const TreeNode& n = this->Nodes[this->CutNode[k]];
    const int a = n.Axis;
    const int b = 1 - a;
    for (std::size_t s = 0; s < this->D.Segs.size(); ++s)
    {
      const Segment& sg = this->D.Segs[s];
      const Vec2 pu = pts[sg.U];
      const Vec2 pv = pts[sg.V];
      const double du = coord(pu, a) - n.Coord;
      const double dv = coord(pv, a) - n.Coord;
      if (!((du < 0.0 && dv > 0.0) || (du > 0.0 && dv < 0.0)))
      {
        continue;
      }
      const double t = du / (du - dv);
      const double along = coord(pu, b) + t * (coord(pv, b) - coord(pu, b));
      if (along < n.Box[2 * b] || along > n.Box[2 * b + 1])
      {
        continue;
      }
      const Vec2 x = onAxes(a, n.Coord, along);
      const double hu = std::min(this->D.InputSize[sg.U], this->D.PointSize[sg.U]);
      const double hv = std::min(this->D.InputSize[sg.V], this->D.PointSize[sg.V]);
      // The size there: as the edge is split, and at most its pieces' lengths
      // (the serial mesher's size at an input vertex).
      const double len = dist(pu, pv);
      const double h = std::min({ hu + (hv - hu) * t, field(x), t * len, (1.0 - t) * len });
      const std::int32_t id = this->addPoint(x, sg.Owner, (1.0 / len) * (pv - pu), h, false);
      this->SegCross[s].emplace_back(t, id);
      this->CutPoints[k].push_back({ along, id, sg.Owner < this->D.NLoops });
    }
  }
  // Where a cut crosses an edge, the part's mesher sees the edge's pieces as
  // edges: its sizes at their ends are at most the pieces' lengths. Those ends
  // are sources of the field the cuts are split by, so cuts near them grade
  // as the parts will.
  std::vector<Vec2> endPoints;
  std::vector<double> endSizes;
  for (std::size_t s = 0; s < this->D.Segs.size(); ++s)
  {
    auto& list = this->SegCross[s];
    if (list.empty())
    {
      continue;
    }
    std::sort(list.begin(), list.end());
    std::vector<std::int32_t> chain{ this->D.Segs[s].U };
    for (const auto& c : list)
    {
      chain.push_back(c.second);
    }
    chain.push_back(this->D.Segs[s].V);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    {
      const double piece = dist(this->Out.Points[chain[i]], this->Out.Points[chain[i + 1]]);
      for (const std::int32_t v : { chain[i], chain[i + 1] })
      {
        const bool input = static_cast<std::size_t>(v) < this->Out.InputPoints;
        endPoints.push_back(this->Out.Points[v]);
        endSizes.push_back(std::min(input ? this->D.InputSize[v] : this->Out.Sizes[v], piece));
      }
    }
  }
  if (!endPoints.empty())
  {
    this->EndField = std::make_unique<SizeField>(endPoints, endSizes, this->Options.Gradation, this->D.HMax);
  }
  // Where each cut lies in the domain, top down: its start is inside where
  // it starts on an earlier cut inside the domain (a junction, a node of both).
  for (std::size_t k = 0; k < nCuts; ++k)
  {
    const int node = this->CutNode[k];
    const TreeNode& n = this->Nodes[node];
    const int a = n.Axis;
    const int b = 1 - a;
    auto& points = this->CutPoints[k];
    std::sort(points.begin(), points.end(),
      [](const CutPoint& p, const CutPoint& q) { return p.Along < q.Along || (p.Along == q.Along && p.Id < q.Id); });
    auto junction = [&](double along, int onNode) {
      const Vec2 x = onAxes(a, n.Coord, along);
      const auto key = std::make_pair(x.x, x.y);
      auto it = this->Junctions.find(key);
      if (it == this->Junctions.end())
      {
        it = this->Junctions.emplace(key, this->addPoint(x, -1, { 0.0, 0.0 }, this->cutSize(x), true)).first;
        this->CutPoints[this->Nodes[onNode].Cut].push_back({ n.Coord, it->second, false });
      }
      return it->second;
    };
    auto insideOn = [&](int onNode, double at) {
      for (const auto& iv : this->Inside[this->Nodes[onNode].Cut])
      {
        if (iv.first < at && at < iv.second)
        {
          return true;
        }
      }
      return false;
    };
    const double from = n.Box[2 * b];
    const double to = n.Box[2 * b + 1];
    const int fromCut = this->ancestorCut(node, b, from);
    const int toCut = this->ancestorCut(node, b, to);
    bool inside = fromCut >= 0 && insideOn(fromCut, n.Coord);
    double start = from;
    if (inside)
    {
      points.push_back({ from, junction(from, fromCut), false });
    }
    double previous = -HUGE_VAL;
    for (const CutPoint& p : std::vector<CutPoint>(points))
    {
      if (!p.Boundary)
      {
        continue;
      }
      if (p.Along == previous)
      {
        return "two input edges cross a cut at one point";
      }
      previous = p.Along;
      if (inside)
      {
        this->Inside[k].emplace_back(start, p.Along);
      }
      inside = !inside;
      start = p.Along;
    }
    if (inside)
    {
      if (toCut < 0 || !insideOn(toCut, n.Coord))
      {
        return "a cut ends inside the domain where no other cut is";
      }
      points.push_back({ to, junction(to, toCut), false });
      this->Inside[k].emplace_back(start, to);
    }
  }
  // The nodes of each cut: its points split by the size field in between.
  for (std::size_t k = 0; k < nCuts; ++k)
  {
    const TreeNode& n = this->Nodes[this->CutNode[k]];
    auto& points = this->CutPoints[k];
    std::sort(points.begin(), points.end(),
      [](const CutPoint& p, const CutPoint& q) { return p.Along < q.Along || (p.Along == q.Along && p.Id < q.Id); });
    std::size_t next = 0;
    for (const auto& [s0, s1] : this->Inside[k])
    {
      std::vector<std::int32_t> chain;
      for (; next < points.size() && points[next].Along <= s1; ++next)
      {
        if (points[next].Along >= s0)
        {
          if (!chain.empty() && points[next].Id == chain.back())
          {
            continue;
          }
          chain.push_back(points[next].Id);
        }
        else if (!points[next].Boundary)
        {
          return "a constraint or a cut's end lies outside the domain along a cut";
        }
      }
      if (chain.size() < 2)
      {
        return "a cut's stretch in the domain has no ends";
      }
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
      {
        const Vec2 pa = this->Out.Points[chain[i]];
        const Vec2 pb = this->Out.Points[chain[i + 1]];
        const double ha = this->Out.Sizes[chain[i]];
        const double hb = this->Out.Sizes[chain[i + 1]];
        const double len = dist(pa, pb);
        // n = round(integral of 1/h) edges of equal shares of it.
        std::vector<double> cumulative{ 0.0 };
        std::vector<double> steps{ 0.0 };
        double t = 0.0;
        for (std::size_t guard = 0; t < 1.0; ++guard)
        {
          if (guard > MaxSamples)
          {
            return "a cut would need more than twenty million nodes";
          }
          const double stepT = std::min(1.0 - t, 0.2 * this->splitSize(pa, pb, ha, hb, t) / len);
          const double tm = t + 0.5 * stepT;
          t = (1.0 - t - stepT <= 1e-12) ? 1.0 : t + stepT;
          cumulative.push_back(cumulative.back() + stepT * len / this->splitSize(pa, pb, ha, hb, tm));
          steps.push_back(t);
        }
        // Each edge stays whole in the parts, so none may be much longer than
        // the sizes at its ends (the parts' mesher would put a floor under
        // its field there): one more edge until none is.
        const double total = cumulative.back();
        std::vector<double> params;
        for (auto edges = static_cast<std::size_t>(std::max(1.0, std::round(total)));; ++edges)
        {
          params.assign(1, 0.0);
          std::size_t j = 0;
          for (std::size_t e = 1; e < edges; ++e)
          {
            const double target = total * static_cast<double>(e) / static_cast<double>(edges);
            while (cumulative[j + 1] < target)
            {
              ++j;
            }
            const double w = (target - cumulative[j]) / (cumulative[j + 1] - cumulative[j]);
            params.push_back(steps[j] + w * (steps[j + 1] - steps[j]));
          }
          params.push_back(1.0);
          bool even = true;
          for (std::size_t e = 0; e + 1 < params.size() && even; ++e)
          {
            const double h = std::min(this->splitSize(pa, pb, ha, hb, params[e]),
              this->splitSize(pa, pb, ha, hb, params[e + 1]));
            even = (params[e + 1] - params[e]) * len <= MaxCutEdgeRatio * h;
          }
          if (even || edges > 2 * total + 8)
          {
            break;
          }
        }
        std::int32_t last = chain[i];
        for (std::size_t e = 1; e + 1 < params.size(); ++e)
        {
          Vec2 p = pa + params[e] * (pb - pa);
          p = onAxes(n.Axis, n.Coord, coord(p, 1 - n.Axis)); // exactly on the line
          const std::int32_t id =
            this->addPoint(p, -1, { 0.0, 0.0 }, this->splitSize(pa, pb, ha, hb, params[e]), true);
          this->CutEdges[k].push_back({ last, id });
          last = id;
        }
        this->CutEdges[k].push_back({ last, chain[i + 1] });
      }
    }
  }
  return {};
}

std::string Decomposer::buildParts()
{
  const std::vector<Vec2>& pts = this->In.Points;
  int leaves = 0;
  for (TreeNode& n : this->Nodes)
  {
    if (n.Axis < 0)
    {
      n.Leaf = leaves++;
    }
  }
  std::vector<std::vector<DirectedEdge>> edges(leaves);
  std::vector<std::vector<std::pair<std::int32_t, std::vector<std::int32_t>>>> lines(leaves);
  auto leafOf = [&](Vec2 p, int from) { return this->Nodes[this->locate(p, from)].Leaf; };
  const Vec2* all = this->Out.Points.data();
  // The loops' edges, cut where cuts cross them, each piece to its leaf,
  // turned so that the domain lies on its left.
  for (std::size_t s = 0; s < this->D.Segs.size(); ++s)
  {
    const Segment& sg = this->D.Segs[s];
    if (sg.Owner >= this->D.NLoops)
    {
      continue;
    }
    std::vector<std::int32_t> chain{ sg.U };
    for (const auto& c : this->SegCross[s])
    {
      chain.push_back(c.second);
    }
    chain.push_back(sg.V);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
    {
      const int leaf = leafOf(0.5 * (all[chain[i]] + all[chain[i + 1]]), 0);
      const bool left = this->D.DomainLeft[sg.Owner] != 0;
      edges[leaf].push_back({ left ? chain[i] : chain[i + 1], left ? chain[i + 1] : chain[i], sg.Owner,
        sg.Keep && chain.size() == 2 });
    }
  }
  // Cut edges, to the leaves on both sides, each with the domain on its left.
  for (std::size_t k = 0; k < this->CutNode.size(); ++k)
  {
    const TreeNode& n = this->Nodes[this->CutNode[k]];
    for (const auto& e : this->CutEdges[k])
    {
      const Vec2 mid = 0.5 * (all[e[0]] + all[e[1]]);
      const int low = leafOf(mid, n.Low);
      const int high = leafOf(mid, n.High);
      // Along a line x = c the low side (x < c) lies left going up; along
      // y = c the high side lies left going along +x.
      const bool lowForward = n.Axis == 0;
      edges[low].push_back({ lowForward ? e[0] : e[1], lowForward ? e[1] : e[0], -1, true });
      edges[high].push_back({ lowForward ? e[1] : e[0], lowForward ? e[0] : e[1], -1, true });
    }
  }
  // Constraints, broken where cuts cross them.
  const std::int32_t nLoops = this->D.NLoops;
  {
    std::size_t s = 0;
    while (s < this->D.Segs.size() && this->D.Segs[s].Owner < nLoops)
    {
      ++s;
    }
    for (std::size_t c = 0; c < this->In.Constraints.size(); ++c)
    {
      const auto& line = this->In.Constraints[c];
      std::vector<std::int32_t> piece{ line[0] };
      auto finish = [&]() {
        const int leaf = leafOf(0.5 * (all[piece[0]] + all[piece[1]]), 0);
        lines[leaf].emplace_back(static_cast<std::int32_t>(c), piece);
      };
      for (std::size_t i = 0; i + 1 < line.size(); ++i, ++s)
      {
        for (const auto& x : this->SegCross[s])
        {
          piece.push_back(x.second);
          finish();
          piece = { x.second };
        }
        piece.push_back(line[i + 1]);
      }
      finish();
    }
  }
  // Each leaf's loops, traced through its edges, and its input.
  const bool hasSizes = !this->In.Sizes.empty();
  const double growth = this->Options.Gradation - 1.0;
  for (const TreeNode& node : this->Nodes)
  {
    if (node.Axis >= 0)
    {
      continue;
    }
    const auto& es = edges[node.Leaf];
    if (es.empty())
    {
      if (!lines[node.Leaf].empty())
      {
        return "a constraint lies in a part without loops";
      }
      continue;
    }
    std::unordered_map<std::int32_t, std::size_t> out;
    std::unordered_map<std::int32_t, int> incoming;
    for (std::size_t e = 0; e < es.size(); ++e)
    {
      if (!out.emplace(es[e].From, e).second || ++incoming[es[e].To] > 1)
      {
        return "the boundary of a part does not close into simple loops";
      }
    }
    Subdomain part;
    part.Box = node.Box;
    part.Work = this->Grid.in(node.Box);
    std::unordered_map<std::int32_t, std::int32_t> local;
    auto localId = [&](std::int32_t g) {
      const auto it = local.emplace(g, static_cast<std::int32_t>(part.GlobalPoint.size()));
      if (it.second)
      {
        part.GlobalPoint.push_back(g);
      }
      return it.first->second;
    };
    std::vector<char> visited(es.size(), 0);
    for (std::size_t e0 = 0; e0 < es.size(); ++e0)
    {
      if (visited[e0])
      {
        continue;
      }
      std::vector<std::int32_t> loop;
      std::vector<char> kept;
      std::vector<std::int32_t> owner;
      std::size_t e = e0;
      for (std::size_t guard = 0; !visited[e]; ++guard)
      {
        visited[e] = 1;
        loop.push_back(localId(es[e].From));
        kept.push_back(es[e].Keep ? 1 : 0);
        owner.push_back(es[e].Owner);
        const auto it = out.find(es[e].To);
        if (it == out.end() || guard > es.size())
        {
          return "the boundary of a part does not close into simple loops";
        }
        e = it->second;
      }
      if (e != e0 || loop.size() < 3)
      {
        return "the boundary of a part does not close into simple loops";
      }
      // The loop starts after its last cut edge, at an input edge: the serial
      // mesher's front starts at the first faces, and starting along the cut
      // it took a third longer on half of the unit square (docs/benchmarks.md).
      for (std::size_t i = 0; i < owner.size(); ++i)
      {
        if (owner[i] < 0 && owner[(i + 1) % owner.size()] >= 0)
        {
          const auto first = static_cast<std::ptrdiff_t>((i + 1) % owner.size());
          std::rotate(loop.begin(), loop.begin() + first, loop.end());
          std::rotate(kept.begin(), kept.begin() + first, kept.end());
          std::rotate(owner.begin(), owner.begin() + first, owner.end());
          break;
        }
      }
      part.Input.Loops.push_back(std::move(loop));
      part.Input.KeptLoopEdges.push_back(std::move(kept));
      part.LoopEdgeOwner.push_back(std::move(owner));
    }
    for (const auto& [c, piece] : lines[node.Leaf])
    {
      std::vector<std::int32_t> ids;
      for (std::int32_t g : piece)
      {
        ids.push_back(localId(g));
      }
      part.Input.Constraints.push_back(std::move(ids));
      part.ConstraintOwner.push_back(c);
    }
    // Points and sizes: new points get the largest size asked (the field's
    // cap stays the serial mesher's) and a control point of their own size.
    BoundaryInput& sub = part.Input;
    for (std::int32_t g : part.GlobalPoint)
    {
      sub.Points.push_back(all[g]);
      const bool input = static_cast<std::size_t>(g) < this->Out.InputPoints;
      sub.Sizes.push_back(input ? (hasSizes ? this->In.Sizes[g] : this->Options.TargetSize) : this->D.HMax);
    }
    sub.ControlPoints = this->In.ControlPoints;
    sub.ControlSizes = this->In.ControlSizes;
    for (std::int32_t g : part.GlobalPoint)
    {
      if (static_cast<std::size_t>(g) >= this->Out.InputPoints)
      {
        sub.ControlPoints.push_back(all[g]);
        sub.ControlSizes.push_back(this->Out.Sizes[g]);
      }
    }
    // The input vertices of other parts whose cones reach into this one.
    for (std::int32_t id : this->D.UsedIds)
    {
      if (local.count(id) != 0)
      {
        continue;
      }
      const Vec2 p = pts[id];
      const double dx = std::max({ node.Box[0] - p.x, 0.0, p.x - node.Box[1] });
      const double dy = std::max({ node.Box[2] - p.y, 0.0, p.y - node.Box[3] });
      if (this->D.InputSize[id] + growth * std::hypot(dx, dy) < 0.99 * this->D.HMax)
      {
        sub.ControlPoints.push_back(p);
        sub.ControlSizes.push_back(this->D.InputSize[id]);
      }
    }
    // The background's triangles that reach the part's cell (with a margin).
    if (!this->In.BackgroundTriangles.empty())
    {
      const double margin = 0.1 * std::max(node.Box[1] - node.Box[0], node.Box[3] - node.Box[2]);
      std::unordered_map<std::int32_t, std::int32_t> bgLocal;
      for (const auto& t : this->In.BackgroundTriangles)
      {
        double box[4] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
        for (std::int32_t v : t)
        {
          const Vec2 p = this->In.BackgroundPoints[v];
          box[0] = std::min(box[0], p.x);
          box[1] = std::max(box[1], p.x);
          box[2] = std::min(box[2], p.y);
          box[3] = std::max(box[3], p.y);
        }
        if (box[1] < node.Box[0] - margin || box[0] > node.Box[1] + margin ||
          box[3] < node.Box[2] - margin || box[2] > node.Box[3] + margin)
        {
          continue;
        }
        std::array<std::int32_t, 3> tri{};
        for (int k = 0; k < 3; ++k)
        {
          const auto it = bgLocal.emplace(t[k], static_cast<std::int32_t>(sub.BackgroundPoints.size()));
          if (it.second)
          {
            sub.BackgroundPoints.push_back(this->In.BackgroundPoints[t[k]]);
            sub.BackgroundPointSizes.push_back(this->In.BackgroundPointSizes[t[k]]);
          }
          tri[k] = it.first->second;
        }
        sub.BackgroundTriangles.push_back(tri);
      }
    }
    this->Out.Parts.push_back(std::move(part));
  }
  return {};
}

void Decomposer::run(int parts)
{
  this->Out = Decomposition();
  this->Out.RequestedParts = parts;
  const std::string bad = buildDomain(this->In, this->Options, this->D);
  if (!bad.empty())
  {
    this->Out.Error = bad;
    return;
  }
  this->Grid.build(this->D, GridCells);
  this->Out.Work = this->Grid.Total;
  this->Out.PredictedTriangles = this->Grid.Total / TriangleArea;
  if (this->Options.KeepBoundaryVertices)
  {
    this->Out.Error = "with kept boundary vertices every cut would split a kept edge";
    return;
  }
  // The shared points start with the input's, at their own indices.
  const std::size_t nIn = this->In.Points.size();
  this->Out.InputPoints = nIn;
  this->Out.Points = this->In.Points;
  this->Out.Markers.assign(nIn, -1);
  this->Out.Slide.assign(nIn, { 0.0, 0.0 });
  this->Out.Sizes.assign(nIn, 0.0);
  this->Out.Seam.assign(nIn, 0);
  // The serial mesher's markers: a loop's, else the lowest constraint's.
  for (const Segment& sg : this->D.Segs)
  {
    for (std::int32_t v : { sg.U, sg.V })
    {
      std::int32_t& m = this->Out.Markers[v];
      if (sg.Owner < this->D.NLoops || m < 0)
      {
        m = sg.Owner;
      }
      else if (m >= this->D.NLoops)
      {
        m = std::min(m, sg.Owner);
      }
    }
  }
  this->Crossed.assign(nIn, 0);
  TreeNode root;
  root.Box = { this->D.Lo.x, this->D.Hi.x, this->D.Lo.y, this->D.Hi.y };
  root.Parts = std::clamp(parts, 1, MaxParts);
  this->Nodes.reserve(2 * static_cast<std::size_t>(root.Parts));
  this->Nodes.push_back(root);
  std::string shortfall;
  this->split(0, shortfall);
  std::string error = this->buildCutNodes();
  if (error.empty())
  {
    error = this->buildParts();
  }
  if (!error.empty())
  {
    this->Out.Parts.clear();
    this->Out.Error = error;
    return;
  }
  this->Out.Shortfall = static_cast<int>(this->Out.Parts.size()) < parts ? shortfall : std::string();
  for (std::size_t k = 0; k < this->CutNode.size(); ++k)
  {
    const TreeNode& n = this->Nodes[this->CutNode[k]];
    CutLine line;
    line.Axis = n.Axis;
    line.Coordinate = n.Coord;
    line.From = n.Box[2 * (1 - n.Axis)];
    line.To = n.Box[2 * (1 - n.Axis) + 1];
    this->Out.Cuts.push_back(line);
  }
  this->Out.Ok = true;
}

} // namespace

Decomposition decomposeDomain(const BoundaryInput& in, const MesherOptions& options, int parts)
{
  Decomposition out;
  Decomposer decomposer(in, options, out);
  decomposer.run(parts);
  return out;
}

double predictTriangleCount(const BoundaryInput& in, const MesherOptions& options)
{
  Domain d;
  if (!buildDomain(in, options, d).empty())
  {
    return 0.0;
  }
  WorkGrid grid;
  grid.build(d, PredictionGridCells);
  return grid.Total / TriangleArea;
}

std::vector<double> inputCornerAngles(const BoundaryInput& in)
{
  return cornersOf(in, domainLeftOfLoops(in));
}

} // namespace arm
