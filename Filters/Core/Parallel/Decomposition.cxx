#include "Parallel/Decomposition.h"

#include "Parallel/Decomposer.h"
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace arm
{
namespace parallel
{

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
    if (s.Keep && !this->SplitKept)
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
    const double clearance = s.Keep && this->SplitKept ? KeptEndClearance : EndClearance;
    if (std::min(t, 1.0 - t) * len < clearance * std::min(len, h) ||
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
      (!this->Crossed[id] && gap < (this->SplitKept ? KeptVertexClearance : VertexClearance) * h))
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
  if (this->Options.KeepBoundaryVertices && !this->SplitKept)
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

} // namespace parallel

Decomposition decomposeDomain(
  const BoundaryInput& in, const MesherOptions& options, int parts, bool splitKeptEdges)
{
  Decomposition out;
  parallel::Decomposer decomposer(in, options, out, splitKeptEdges);
  decomposer.run(parts);
  return out;
}

double predictTriangleCount(const BoundaryInput& in, const MesherOptions& options)
{
  parallel::Domain d;
  if (!parallel::buildDomain(in, options, d).empty())
  {
    return 0.0;
  }
  parallel::WorkGrid grid;
  grid.build(d, parallel::PredictionGridCells);
  return grid.Total / parallel::TriangleArea;
}

std::vector<double> inputCornerAngles(const BoundaryInput& in)
{
  return mesher::inputCornerDegrees(in, mesher::domainLeftOfLoops(in));
}

} // namespace arm
