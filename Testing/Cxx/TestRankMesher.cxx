// Meshing across ranks without MPI (Filters/Core/Parallel/RankMesher.h): every
// rank of a simulated run meshes its own parts; joined by their global ids the
// pieces must form one valid mesh of the domain (the independent checker),
// each id one place, each triangle id once, with the serial mesh's bars and
// a triangle count within 10% of it; every rank must mesh a share of the
// domain, and the borders between the ranks must lie on the cut lines.
#include "MeshChecker.h"
#include "ParallelCases.h"
#include "Parallel/ParallelMesher.h"
#include "Parallel/RankMesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{

struct Joined
{
  arm::MeshResult Mesh; // points by global id, triangles by global id
  std::vector<std::size_t> RankTriangles;
  std::vector<int> TriangleRank;
  std::string Error; // empty when the pieces fit together
};

// Runs every rank of a `ranks`-rank run and joins the pieces by global id.
Joined runRanks(const arm::BoundaryInput& in, const arm::MesherOptions& options, int ranks, int threads)
{
  Joined out;
  std::vector<arm::RankMesh> pieces;
  for (int r = 0; r < ranks; ++r)
  {
    arm::RankOptions ro;
    ro.Rank = r;
    ro.Ranks = ranks;
    ro.Threads = threads;
    pieces.push_back(arm::meshRankParts(in, options, ro));
    if (!pieces.back().Divided)
    {
      out.Error = "rank " + std::to_string(r) + " did not divide: " + pieces.back().Reason +
        pieces.back().Mesh.Error;
      return out;
    }
  }
  // The counts every rank would get from the sum over the ranks.
  std::vector<std::int64_t> nodes(pieces[0].PartNodes.size(), 0);
  std::vector<std::int64_t> triangles(nodes.size(), 0);
  for (const auto& p : pieces)
  {
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      nodes[k] += p.PartNodes[k];
      triangles[k] += p.PartTriangles[k];
    }
  }
  std::int64_t nPoints = pieces[0].SharedPoints;
  std::int64_t nTriangles = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k)
  {
    nPoints += nodes[k];
    nTriangles += triangles[k];
  }
  std::vector<char> placed(nPoints, 0);
  std::vector<char> filled(nTriangles, 0);
  out.Mesh.Points.resize(nPoints);
  out.Mesh.Triangles.resize(nTriangles);
  out.TriangleRank.resize(nTriangles, -1);
  for (int r = 0; r < ranks; ++r)
  {
    const arm::RankMesh& p = pieces[r];
    std::vector<std::int64_t> pointIds, cellIds;
    arm::rankGlobalIds(p, nodes, triangles, pointIds, cellIds);
    for (std::size_t v = 0; v < pointIds.size(); ++v)
    {
      const std::int64_t g = pointIds[v];
      if (g < 0 || g >= nPoints)
      {
        out.Error = "a point id out of range";
        return out;
      }
      const arm::Vec2 x = p.Mesh.Points[v];
      if (placed[g] && (out.Mesh.Points[g].x != x.x || out.Mesh.Points[g].y != x.y))
      {
        out.Error = "point id " + std::to_string(g) + " names two places";
        return out;
      }
      placed[g] = 1;
      out.Mesh.Points[g] = x;
    }
    for (std::size_t t = 0; t < cellIds.size(); ++t)
    {
      const std::int64_t c = cellIds[t];
      if (c < 0 || c >= nTriangles || filled[c])
      {
        out.Error = "cell id " + std::to_string(c) + " out of range or given twice";
        return out;
      }
      filled[c] = 1;
      const auto& tri = p.Mesh.Triangles[t];
      out.Mesh.Triangles[c] = { static_cast<std::int32_t>(pointIds[tri[0]]),
        static_cast<std::int32_t>(pointIds[tri[1]]), static_cast<std::int32_t>(pointIds[tri[2]]) };
      out.TriangleRank[c] = r;
    }
    out.RankTriangles.push_back(p.Mesh.Triangles.size());
    out.Mesh.DomainArea += p.Mesh.DomainArea;
  }
  if (std::count(placed.begin(), placed.end(), 0) > 0 || std::count(filled.begin(), filled.end(), 0) > 0)
  {
    out.Error = "the ids leave gaps";
    return out;
  }
  // One place, one id.
  std::map<std::pair<double, double>, std::int64_t> idAt;
  for (std::int64_t g = 0; g < nPoints; ++g)
  {
    if (!idAt.emplace(std::make_pair(out.Mesh.Points[g].x, out.Mesh.Points[g].y), g).second)
    {
      out.Error = "two ids at one place";
      return out;
    }
  }
  out.Mesh.InputToMesh.assign(in.Points.size(), -1);
  for (std::size_t i = 0; i < in.Points.size(); ++i)
  {
    const auto it = idAt.find({ in.Points[i].x, in.Points[i].y });
    out.Mesh.InputToMesh[i] = it == idAt.end() ? -1 : static_cast<std::int32_t>(it->second);
  }
  out.Mesh.Ok = true;
  return out;
}

// Whether every edge between triangles of two ranks lies on a line x = c or y = c.
bool bordersOnCuts(const Joined& j)
{
  std::map<std::pair<std::int32_t, std::int32_t>, int> rankOf;
  for (std::size_t t = 0; t < j.Mesh.Triangles.size(); ++t)
  {
    const auto& tri = j.Mesh.Triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = std::min(tri[k], tri[(k + 1) % 3]);
      const std::int32_t b = std::max(tri[k], tri[(k + 1) % 3]);
      const auto it = rankOf.emplace(std::make_pair(a, b), j.TriangleRank[t]);
      if (!it.second && it.first->second != j.TriangleRank[t])
      {
        const arm::Vec2 p = j.Mesh.Points[a];
        const arm::Vec2 q = j.Mesh.Points[b];
        if (p.x != q.x && p.y != q.y)
        {
          return false;
        }
      }
    }
  }
  return true;
}

struct RankCase
{
  const char* File;
  double TargetSize; // 0: the file's MeshSize
  int Ranks;
  int Threads;
};

void PrintTo(const RankCase& c, std::ostream* os)
{
  *os << c.File << " on " << c.Ranks << " ranks of " << c.Threads << " threads";
}

class RankMesher : public ::testing::TestWithParam<RankCase>
{
};

TEST_P(RankMesher, PiecesFormOneValidMeshWithTheSerialBars)
{
  const RankCase& c = GetParam();
  arm::BoundaryInput in = armtest::readInput(c.File);
  arm::MesherOptions options;
  if (c.TargetSize > 0.0)
  {
    in.Sizes.clear();
    options.TargetSize = c.TargetSize;
  }
  const arm::MeshResult serial = arm::generateMesh(in, options);
  ASSERT_TRUE(serial.Ok) << serial.Error;
  const Joined j = runRanks(in, options, c.Ranks, c.Threads);
  ASSERT_EQ(j.Error, "");
  EXPECT_EQ(armtest::checkMesh(armtest::checkInputOf(in, j.Mesh)), "");
  EXPECT_NEAR(j.Mesh.DomainArea, serial.DomainArea, 1e-9 * serial.DomainArea);
  EXPECT_NEAR(armtest::boundaryLength(j.Mesh), armtest::boundaryLength(serial),
    1e-9 * armtest::boundaryLength(serial));
  const double ratio = static_cast<double>(j.Mesh.Triangles.size()) / serial.Triangles.size();
  EXPECT_NEAR(ratio, 1.0, 0.1) << j.Mesh.Triangles.size() << " triangles, serial " << serial.Triangles.size();
  if (armtest::angleMargin(in, serial) >= 0.0)
  {
    EXPECT_GE(armtest::angleMargin(in, j.Mesh), 0.0);
  }
  // Each rank meshed a share of the domain, none most of it (the work
  // estimate of a graded mesh is rough: the shares are printed).
  std::cout << c.File << ", " << c.Ranks << " ranks: triangles per rank";
  for (std::size_t r = 0; r < j.RankTriangles.size(); ++r)
  {
    const double share = static_cast<double>(j.RankTriangles[r]) / j.Mesh.Triangles.size();
    std::cout << " " << j.RankTriangles[r];
    EXPECT_GT(share, 0.05) << "rank " << r;
    EXPECT_LT(share, 0.75) << "rank " << r;
  }
  std::cout << " of " << j.Mesh.Triangles.size() << "\n";
  EXPECT_TRUE(bordersOnCuts(j));
}

INSTANTIATE_TEST_SUITE_P(DataShapes, RankMesher,
  ::testing::Values(RankCase{ "square_holes.vtp", 0.01, 2, 1 }, RankCase{ "square_holes.vtp", 0.01, 3, 1 },
    RankCase{ "square_holes.vtp", 0.01, 2, 2 }, RankCase{ "contraction.vtp", 0.0, 2, 1 },
    RankCase{ "naca0012.vtp", 0.0, 3, 1 }));

TEST(RankMesherInput, BadInputGetsTheSerialMeshersErrorOnEveryRank)
{
  arm::BoundaryInput in = armtest::readInput("square.vtp");
  arm::MesherOptions options;
  options.TargetSize = -1.0;
  in.Sizes.clear();
  const arm::MeshResult serial = arm::generateMesh(in, options);
  ASSERT_FALSE(serial.Ok);
  for (int r = 0; r < 2; ++r)
  {
    arm::RankOptions ro;
    ro.Rank = r;
    ro.Ranks = 2;
    const arm::RankMesh m = arm::meshRankParts(in, options, ro);
    EXPECT_FALSE(m.Divided);
    EXPECT_EQ(m.Mesh.Error, serial.Error);
  }
}

TEST(RankMesherInput, SmallMeshesAreNotDivided)
{
  const arm::BoundaryInput in = armtest::readInput("square_holes.vtp");
  arm::RankOptions ro;
  ro.Ranks = 2;
  ro.MinTriangles = 1e9;
  const arm::RankMesh m = arm::meshRankParts(in, arm::MesherOptions(), ro);
  EXPECT_FALSE(m.Divided);
  EXPECT_EQ(m.Mesh.Error, "");
  EXPECT_EQ(m.Reason, "a small mesh");
}

TEST(RankMesherInput, TrianglesNearTheSeedsByRings)
{
  // A strip of squares 0..5 along x, two triangles each; the seed is the
  // node at x = 0, y = 0.
  std::vector<std::array<std::int32_t, 3>> tris;
  for (int i = 0; i < 5; ++i)
  {
    const std::int32_t a = 2 * i, b = 2 * i + 2, c = 2 * i + 3, d = 2 * i + 1; // (i,0) (i+1,0) (i+1,1) (i,1)
    tris.push_back({ a, b, c });
    tris.push_back({ a, c, d });
  }
  std::vector<char> seed(12, 0);
  seed[0] = 1;
  EXPECT_EQ(arm::triangleRings(12, tris, seed, 1), (std::vector<int>{ 1, 1, 0, 0, 0, 0, 0, 0, 0, 0 }));
  EXPECT_EQ(arm::triangleRings(12, tris, seed, 3), (std::vector<int>{ 1, 1, 2, 2, 3, 3, 0, 0, 0, 0 }));
  EXPECT_EQ(arm::triangleRings(12, tris, seed, 0), std::vector<int>(10, 0));
}

} // namespace

namespace
{
TEST(RankMesherInput, TrianglePiecesAreEqualAndCompact)
{
  // A 30 x 10 grid of squares, two triangles each.
  std::vector<arm::Vec2> points;
  std::vector<std::array<std::int32_t, 3>> tris;
  const int nx = 30, ny = 10;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      points.push_back({ static_cast<double>(i), static_cast<double>(j) });
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const std::int32_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      tris.push_back({ a, b, c });
      tris.push_back({ a, c, d });
    }
  }
  const std::vector<int> piece = arm::trianglePieces(points, tris, 3);
  std::vector<int> count(3, 0);
  std::vector<double> lo(3, 1e9), hi(3, -1e9);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    ASSERT_GE(piece[t], 0);
    ASSERT_LT(piece[t], 3);
    ++count[piece[t]];
    const double x = (points[tris[t][0]].x + points[tris[t][1]].x + points[tris[t][2]].x) / 3.0;
    lo[piece[t]] = std::min(lo[piece[t]], x);
    hi[piece[t]] = std::max(hi[piece[t]], x);
  }
  // 600 triangles: 200 each, in three bands along the long side (x).
  EXPECT_EQ(count, (std::vector<int>{ 200, 200, 200 }));
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_LT(hi[k] - lo[k], 11.0) << "piece " << k;
  }
  EXPECT_EQ(arm::trianglePieces(points, tris, 3), piece);
}
} // namespace
