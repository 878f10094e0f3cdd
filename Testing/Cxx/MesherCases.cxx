#include "MesherCases.h"

#include <algorithm>
#include <map>

namespace armtest
{

std::vector<arm::Vec2> circleLoop(double cx, double cy, double r, int n, bool clockwise)
{
  std::vector<arm::Vec2> pts;
  for (int i = 0; i < n; ++i)
  {
    const double t = 2.0 * M_PI * i / n * (clockwise ? -1.0 : 1.0);
    pts.push_back({ cx + r * std::cos(t), cy + r * std::sin(t) });
  }
  return pts;
}

std::vector<arm::Vec2> rectLoop(double x0, double y0, double x1, double y1, bool clockwise)
{
  std::vector<arm::Vec2> pts{ { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  if (clockwise)
  {
    std::reverse(pts.begin(), pts.end());
  }
  return pts;
}

std::vector<double> starAngles(int n, bool spiky, const std::function<double()>& uniform)
{
  std::vector<double> angles;
  for (int i = 0; i < n; ++i)
  {
    angles.push_back(spiky ? 2.0 * M_PI * uniform() : 2.0 * M_PI * (i + 0.8 * uniform()) / n);
  }
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
  for (std::size_t i = 0; i < angles.size(); ++i)
  {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2.0 * M_PI;
    if (next - angles[i] > 0.9 * M_PI)
    {
      angles.insert(angles.begin() + static_cast<std::ptrdiff_t>(i) + 1, 0.5 * (angles[i] + next));
    }
  }
  std::sort(angles.begin(), angles.end());
  return angles;
}

std::vector<RandomHole> randomHoles(std::mt19937& rng, double hBase)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<RandomHole> out;
  std::vector<std::pair<arm::Vec2, double>> placed;
  const int holes = static_cast<int>(rng() % 4);
  for (int h = 0; h < holes; ++h)
  {
    const double r = 0.04 + 0.08 * u(rng);
    const double rho = (0.45 - r) * u(rng);
    const double phi = 2.0 * M_PI * u(rng);
    const arm::Vec2 c{ rho * std::cos(phi), rho * std::sin(phi) };
    bool apart = true;
    for (const auto& p : placed)
    {
      apart = apart && arm::dist(p.first, c) > p.second + r + 0.03;
    }
    if (!apart)
    {
      continue;
    }
    placed.emplace_back(c, r);
    const int m = 6 + static_cast<int>(rng() % 20);
    const double size = hBase * (0.2 + 0.8 * u(rng));
    out.push_back({ circleLoop(c.x, c.y, r, m, true), size });
  }
  return out;
}

arm::BoundaryInput toInput(const Shape& shape)
{
  arm::BoundaryInput in;
  const bool sized = !shape.Sizes.empty();
  for (std::size_t l = 0; l < shape.Loops.size(); ++l)
  {
    std::vector<std::int32_t> ids;
    for (std::size_t i = 0; i < shape.Loops[l].size(); ++i)
    {
      ids.push_back(static_cast<std::int32_t>(in.Points.size()));
      in.Points.push_back(shape.Loops[l][i]);
      if (sized)
      {
        in.Sizes.push_back(shape.Sizes[l][i]);
      }
    }
    in.Loops.push_back(ids);
  }
  // A constraint point at a loop's vertex is that vertex: the constraint meets the loop there.
  std::map<std::pair<double, double>, std::int32_t> loopVertex;
  for (std::size_t i = 0; i < in.Points.size(); ++i)
  {
    loopVertex[{ in.Points[i].x, in.Points[i].y }] = static_cast<std::int32_t>(i);
  }
  for (std::size_t c = 0; c < shape.Constraints.size(); ++c)
  {
    const auto& line = shape.Constraints[c];
    std::vector<std::int32_t> ids;
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const arm::Vec2 p = line[i];
      const auto at = loopVertex.find({ p.x, p.y });
      if (at != loopVertex.end())
      {
        ids.push_back(at->second);
        continue;
      }
      ids.push_back(static_cast<std::int32_t>(in.Points.size()));
      in.Points.push_back(p);
      if (sized)
      {
        in.Sizes.push_back(c < shape.ConstraintSizes.size() ? shape.ConstraintSizes[c][i] : 0.05);
      }
    }
    in.Constraints.push_back(ids);
  }
  in.ControlPoints = shape.ControlPoints;
  in.ControlSizes = shape.ControlSizes;
  return in;
}

double shapeArea(const Shape& shape)
{
  double a = 0.0;
  for (const auto& loop : shape.Loops)
  {
    double s = 0.0; // about the first vertex, as polygonArea
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      s += arm::cross(loop[i] - loop[0], loop[(i + 1) % loop.size()] - loop[0]);
    }
    a += 0.5 * s;
  }
  return a;
}

Report meshAndCheck(const Shape& shape, const arm::MesherOptions& options, arm::MeshResult* out)
{
  Report report;
  const arm::MeshResult mesh = arm::generateMesh(toInput(shape), options);
  if (!mesh.Ok)
  {
    report.Validity = "the mesher failed: " + mesh.Error;
    return report;
  }
  CheckInput check;
  check.Points = mesh.Points;
  for (const auto& t : mesh.Triangles)
  {
    check.Triangles.push_back({ t[0], t[1], t[2] });
  }
  std::map<std::pair<double, double>, double> cornerAngle;
  for (const auto& loop : shape.Loops)
  {
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const arm::Vec2 u = loop[(i + loop.size() - 1) % loop.size()];
      const arm::Vec2 v = loop[i];
      const arm::Vec2 w = loop[(i + 1) % loop.size()];
      check.BoundaryEdges.push_back({ v, w });
      check.InputVertices.push_back(v);
      double angle = std::atan2(arm::cross(w - v, u - v), arm::dot(w - v, u - v));
      if (angle < 0.0)
      {
        angle += 2.0 * M_PI;
      }
      cornerAngle[{ v.x, v.y }] = angle * 180.0 / M_PI;
    }
  }
  // At a vertex that a constraint touches, the corners are the sectors between
  // neighbouring input edges around it that lie in the domain (the quality bars'
  // "input corner"): a constraint's bend on either side, the angles between
  // a constraint and the loop it meets. A constraint's free end has one edge
  // (a sector of 360 degrees). Loop vertices keep the domain's side of their
  // loop: only the sectors inside the loop's own angle count.
  std::map<std::pair<double, double>, std::vector<double>> rays;
  std::map<std::pair<double, double>, std::pair<double, double>> loopSector; // from, width
  auto direction = [](arm::Vec2 from, arm::Vec2 to) { return std::atan2(to.y - from.y, to.x - from.x); };
  for (const auto& line : shape.Constraints)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      check.ConstraintEdges.push_back({ line[i], line[i + 1] });
    }
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      const arm::Vec2 p = line[i];
      check.InputVertices.push_back(p);
      auto& around = rays[{ p.x, p.y }];
      if (i > 0)
      {
        around.push_back(direction(p, line[i - 1]));
      }
      if (i + 1 < line.size())
      {
        around.push_back(direction(p, line[i + 1]));
      }
    }
  }
  for (const auto& loop : shape.Loops)
  {
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const arm::Vec2 v = loop[i];
      const auto it = rays.find({ v.x, v.y });
      if (it != rays.end())
      {
        const arm::Vec2 u = loop[(i + loop.size() - 1) % loop.size()];
        const arm::Vec2 w = loop[(i + 1) % loop.size()];
        it->second.push_back(direction(v, w));
        it->second.push_back(direction(v, u));
        loopSector[{ v.x, v.y }] = { direction(v, w), cornerAngle[{ v.x, v.y }] * M_PI / 180.0 };
      }
    }
  }
  for (auto& [key, around] : rays)
  {
    std::sort(around.begin(), around.end());
    const auto sector = loopSector.find(key);
    double smallest = 2.0 * M_PI;
    for (std::size_t k = 0; k < around.size() && around.size() > 1; ++k)
    {
      const double from = around[k];
      double width = (k + 1 < around.size() ? around[k + 1] : around[0] + 2.0 * M_PI) - from;
      if (sector != loopSector.end())
      {
        // Inside the loop's angle: from its start, counter-clockwise.
        double offset = from - sector->second.first;
        while (offset < -1e-12)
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
    cornerAngle[key] = smallest * 180.0 / M_PI;
  }
  check.DomainArea = shapeArea(shape);
  report.Validity = checkMesh(check);
  report.Quality = qualityOf(check.Points, check.Triangles);
  report.Triangles = mesh.Triangles.size();

  report.AngleShortfall = -180.0;
  for (const auto& t : check.Triangles)
  {
    double required = 30.0;
    for (auto v : t)
    {
      auto it = cornerAngle.find({ mesh.Points[v].x, mesh.Points[v].y });
      if (it != cornerAngle.end() && it->second < 60.0)
      {
        required = std::min(required, 0.5 * it->second);
      }
    }
    const double actual =
      arm::minAngleDeg(mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]);
    // 1e-9 degrees absorbs the rounding of an exact 30-degree angle.
    report.AngleShortfall = std::max(report.AngleShortfall, required - actual - 1e-9);
  }
  const EdgeSizeStats edgeSizes = edgeSizeStats(mesh.Points, mesh.Sizes, check.Triangles);
  report.EdgeFractionInRange = edgeSizes.FractionInBand;
  report.SizeDeviation = edgeSizes.MeanLogDeviation;
  if (out)
  {
    *out = mesh;
  }
  return report;
}

CheckInput unitSquareCheck(
  const std::vector<arm::Vec2>& points, const std::vector<std::array<std::int32_t, 3>>& triangles)
{
  CheckInput check;
  check.Points = points;
  for (const auto& t : triangles)
  {
    check.Triangles.push_back({ t[0], t[1], t[2] });
  }
  const auto corners = rectLoop(0, 0, 1, 1, false);
  for (std::size_t i = 0; i < corners.size(); ++i)
  {
    check.BoundaryEdges.push_back({ corners[i], corners[(i + 1) % corners.size()] });
  }
  check.InputVertices = corners;
  check.DomainArea = 1.0;
  return check;
}

} // namespace armtest
