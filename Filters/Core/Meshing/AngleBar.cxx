// The angle bar generateMesh holds its meshes to: a smallest angle of 30
// degrees, or half the corner's own angle at a triangle's vertex that is an
// input corner sharper than 60 degrees (the smallest sector between
// neighbouring input edges there, inside the domain). The mesher cannot meet
// it everywhere (next to sharp corners, narrow gaps, kept edges); where it
// does not, the mesh carries a warning that says so.
#include "Meshing/MesherStages.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace arm
{
namespace mesher
{
namespace
{
constexpr double AngleBar = 30.0;
constexpr double SharpBelow = 60.0;
} // namespace

std::vector<double> inputCornerDegrees(const BoundaryInput& in, const std::vector<char>& domainLeft)
{
  auto direction = [](Vec2 from, Vec2 to) { return std::atan2(to.y - from.y, to.x - from.x); };
  const std::vector<Vec2>& pts = in.Points;
  std::map<std::int32_t, std::vector<double>> rays;
  std::map<std::int32_t, std::pair<double, double>> loopSector; // from, width (radians)
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    const auto& loop = in.Loops[l];
    const bool left = domainLeft[l] != 0;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Vec2 v = pts[loop[i]];
      Vec2 u = pts[loop[(i + loop.size() - 1) % loop.size()]];
      Vec2 w = pts[loop[(i + 1) % loop.size()]];
      if (!left)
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

std::vector<double> cornerAngles(const BoundaryInput& in, const std::vector<double>& area,
  const std::vector<int>& depth, const std::vector<std::int32_t>& inputToMesh, std::size_t nPoints)
{
  std::vector<char> left(in.Loops.size(), 0);
  for (std::size_t l = 0; l < in.Loops.size(); ++l)
  {
    left[l] = domainLeftOf(area, depth, static_cast<std::int32_t>(l)) ? 1 : 0;
  }
  const std::vector<double> atInput = inputCornerDegrees(in, left);
  std::vector<double> corner(nPoints, 360.0);
  for (std::size_t id = 0; id < atInput.size(); ++id)
  {
    if (atInput[id] < 360.0 && inputToMesh[id] >= 0)
    {
      corner[inputToMesh[id]] = atInput[id];
    }
  }
  return corner;
}

double triangleBar(const std::vector<double>& corner, const std::array<std::int32_t, 3>& t)
{
  double bar = AngleBar;
  for (const std::int32_t v : t)
  {
    if (static_cast<std::size_t>(v) < corner.size() && corner[v] < SharpBelow)
    {
      bar = std::min(bar, 0.5 * corner[v]);
    }
  }
  return bar;
}

// A warning naming the worst triangle below the bar and the sharp corner
// nearest to it, or an empty string, for a mesh in the user's coordinates
// (where the angles are judged): the mesher cannot meet the bar everywhere
// (next to sharp corners, narrow gaps, kept edges), and then it says so.
std::string angleBarWarning(const std::vector<double>& corner, const MeshResult& mesh)
{
  std::size_t below = 0;
  double worstShortfall = 0.0;
  double worstAngle = 0.0;
  double worstBar = AngleBar;
  double worstSize = 0.0;
  Vec2 worstAt{ 0.0, 0.0 };
  for (const auto& t : mesh.Triangles)
  {
    const double bar = triangleBar(corner, t);
    const Vec2 a = mesh.Points[t[0]];
    const Vec2 b = mesh.Points[t[1]];
    const Vec2 c = mesh.Points[t[2]];
    const double angle = minAngleDeg(a, b, c);
    // 1e-9 degrees: the rounding of an exact 30-degree angle.
    if (angle < bar - 1e-9)
    {
      ++below;
      if (bar - angle > worstShortfall)
      {
        worstShortfall = bar - angle;
        worstAngle = angle;
        worstBar = bar;
        worstAt = (1.0 / 3.0) * (a + b + c);
        worstSize = (mesh.Sizes[t[0]] + mesh.Sizes[t[1]] + mesh.Sizes[t[2]]) / 3.0;
      }
    }
  }
  if (below == 0)
  {
    return {};
  }
  auto at = [](Vec2 p) {
    std::ostringstream s;
    s.precision(17);
    s << "(" << p.x << ", " << p.y << ")";
    return s.str();
  };
  std::ostringstream msg;
  msg.precision(3);
  msg << below << " triangle" << (below == 1 ? " has" : "s have")
      << " a smallest angle below the bar of " << AngleBar
      << " degrees (half the corner's angle at input corners sharper than " << SharpBelow
      << "): the worst, " << worstAngle << " degrees where " << worstBar << " is asked, lies near "
      << at(worstAt);
  double nearest = HUGE_VAL;
  std::int32_t nearestPoint = -1;
  for (std::size_t v = 0; v < corner.size(); ++v)
  {
    if (corner[v] < SharpBelow && dist(mesh.Points[v], worstAt) < nearest)
    {
      nearest = dist(mesh.Points[v], worstAt);
      nearestPoint = static_cast<std::int32_t>(v);
    }
  }
  if (nearestPoint >= 0)
  {
    msg << ", " << nearest / worstSize << " sizes from the input corner of " << corner[nearestPoint]
        << " degrees at " << at(mesh.Points[nearestPoint]);
  }
  else
  {
    msg << ", with no input corner sharper than " << SharpBelow << " degrees";
  }
  return msg.str();
}

} // namespace mesher
} // namespace arm
