// The cuts' nodes and the subdomains' inputs (see Decomposition.h).
#include "Parallel/Decomposer.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace arm
{
namespace parallel
{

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
  // The leaves in depth-first order, so consecutive parts lie side by side
  // (an MPI rank takes a run of them).
  int leaves = 0;
  std::vector<int> leafNodes;
  std::vector<int> stack{ 0 };
  while (!stack.empty())
  {
    const int at = stack.back();
    stack.pop_back();
    TreeNode& n = this->Nodes[at];
    if (n.Axis < 0)
    {
      n.Leaf = leaves++;
      leafNodes.push_back(at);
      continue;
    }
    stack.push_back(n.High);
    stack.push_back(n.Low);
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
  for (int at : leafNodes)
  {
    const TreeNode& node = this->Nodes[at];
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
      // it is markedly slower (docs/parallel.md, Meshing in parts).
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

} // namespace parallel
} // namespace arm
