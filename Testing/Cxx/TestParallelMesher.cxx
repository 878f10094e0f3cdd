// The mesher on several threads (Filters/Core/Parallel): on the Data shapes
// and on random domains with holes, with 2 and 4 threads, every mesh must be
// valid by the independent checker, cover the same area and boundary as the
// serial mesh, meet the angle bar, come out the same in two runs and have a
// triangle count within 10% of the serial mesh's; the domain must really be
// meshed in parts. Then the decomposition's shared nodes, bad input, progress
// and abort, and the VTK filter's NumberOfThreads.
#include "MeshChecker.h"
#include "MesherCases.h"
#include "ParallelCases.h"
#include "Meshing/Boundary/BoundaryGraph.h"
#include "Parallel/Decomposition.h"
#include "Parallel/ParallelMesher.h"
#include "vtkAdvancingFrontMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

using armtest::angleMargin;
using armtest::boundaryLength;
using armtest::checkInputOf;
using armtest::readInput;

namespace
{
bool sameMesh(const arm::MeshResult& a, const arm::MeshResult& b)
{
  if (a.Points.size() != b.Points.size() || a.Triangles != b.Triangles)
  {
    return false;
  }
  for (std::size_t i = 0; i < a.Points.size(); ++i)
  {
    if (a.Points[i].x != b.Points[i].x || a.Points[i].y != b.Points[i].y)
    {
      return false;
    }
  }
  return a.Markers == b.Markers && a.Sizes == b.Sizes;
}

// Every bar the task sets for a parallel mesh of `in` against the serial one.
// Returns whether the domain was meshed in parts (asked for with `requireParts`).
bool expectLikeSerial(const std::string& what, const arm::BoundaryInput& in,
  const arm::MesherOptions& options, int threads, bool qualityBars, bool requireParts = true)
{
  const arm::MeshResult serial = arm::generateMesh(in, options);
  EXPECT_TRUE(serial.Ok) << what << ": " << serial.Error;
  if (!serial.Ok)
  {
    return false;
  }
  arm::ParallelOptions parallel;
  parallel.Threads = threads;
  arm::ParallelStats stats;
  const arm::MeshResult mesh = arm::generateMeshInParallel(in, options, parallel, &stats);
  EXPECT_TRUE(mesh.Ok) << what << ": " << mesh.Error;
  if (!mesh.Ok)
  {
    return false;
  }
  const std::string where = what + ", " + std::to_string(threads) + " threads";
  if (requireParts)
  {
    EXPECT_EQ(stats.SerialReason, "") << where;
    EXPECT_GE(stats.Parts, 2) << where;
  }
  EXPECT_EQ(armtest::checkMesh(checkInputOf(in, mesh)), "") << where;
  EXPECT_NEAR(mesh.DomainArea, serial.DomainArea, 1e-12 * serial.DomainArea) << where;
  EXPECT_NEAR(boundaryLength(mesh), boundaryLength(serial), 1e-9 * boundaryLength(serial)) << where;
  const double ratio = static_cast<double>(mesh.Triangles.size()) / serial.Triangles.size();
  EXPECT_NEAR(ratio, 1.0, 0.1) << where << ": " << mesh.Triangles.size() << " triangles against "
                               << serial.Triangles.size();
  // Input vertices keep their markers.
  for (std::size_t i = 0; i < in.Points.size(); ++i)
  {
    if (serial.InputToMesh[i] >= 0)
    {
      EXPECT_GE(mesh.InputToMesh[i], 0) << where;
      if (mesh.InputToMesh[i] < 0)
      {
        return false;
      }
      EXPECT_EQ(mesh.Markers[mesh.InputToMesh[i]], serial.Markers[serial.InputToMesh[i]]) << where;
    }
  }
  const double margin = angleMargin(in, mesh);
  const armtest::QualityStats q = armtest::qualityOf(checkInputOf(in, mesh).Points, checkInputOf(in, mesh).Triangles);
  const double serialMargin = angleMargin(in, serial);
  std::printf("  %s: %zu triangles (serial %zu), %d parts, min angle %.2f, mean quality %.4f"
              " (serial %.4f), angle margin %.2f (serial %.2f)\n",
    where.c_str(), mesh.Triangles.size(), serial.Triangles.size(), stats.Parts, q.MinAngle,
    q.MeanQuality, armtest::qualityOf(checkInputOf(in, serial).Points, checkInputOf(in, serial).Triangles).MeanQuality,
    margin, serialMargin);
  if (!stats.SerialReason.empty() || !stats.Shortfall.empty())
  {
    std::printf("    (%s%s)\n", stats.SerialReason.c_str(), stats.Shortfall.c_str());
  }
  if (serialMargin >= 0.0 || qualityBars)
  {
    EXPECT_TRUE(margin >= 0.0 || mesh.Warnings.text().find("below the bar") != std::string::npos)
      << where << ": angle margin " << margin;
  }
  if (qualityBars)
  {
    EXPECT_GE(q.MeanQuality, 0.9) << where;
    EXPECT_GE(margin, 0.0) << where;
  }
  const arm::MeshResult again = arm::generateMeshInParallel(in, options, parallel);
  EXPECT_TRUE(sameMesh(mesh, again)) << where << ": two runs differ";
  return stats.Parts >= 2;
}

struct DataCase
{
  const char* File;
  double TargetSize;
};

class ParallelDataFiles : public ::testing::TestWithParam<DataCase>
{
};

void PrintTo(const DataCase& c, std::ostream* os)
{
  *os << c.File;
}
} // namespace

// Every Data shape (those with holes among them) at its test size and three
// times finer, on 2 and 4 threads.
TEST_P(ParallelDataFiles, MeetTheSerialMeshersBars)
{
  const DataCase c = GetParam();
  const arm::BoundaryInput input = readInput(c.File);
  ASSERT_FALSE(input.Loops.empty()) << c.File;
  for (const double scale : { 1.0, 1.0 / 3.0 })
  {
    arm::BoundaryInput in = input;
    for (double& h : in.Sizes)
    {
      h *= scale;
    }
    arm::MesherOptions options;
    options.TargetSize = c.TargetSize * scale;
    for (const int threads : { 2, 4 })
    {
      expectLikeSerial(std::string(c.File) + " at " + std::to_string(options.TargetSize), in, options,
        threads, true);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ParallelMesher, ParallelDataFiles,
  ::testing::Values(DataCase{ "square.vtp", 0.05 }, DataCase{ "lshape.vtp", 0.04 },
    DataCase{ "contraction.vtp", 0.5 }, DataCase{ "letter.vtp", 0.03 }, DataCase{ "comb.vtp", 0.05 },
    DataCase{ "circle.vtp", 0.05 }, DataCase{ "square_holes.vtp", 0.03 },
    DataCase{ "naca0012.vtp", 0.4 }, DataCase{ "square_hole.poly", 0.05 }),
  [](const ::testing::TestParamInfo<DataCase>& info) {
    std::string name = info.param.File;
    return name.substr(0, name.find('.')) + (name.find(".poly") != std::string::npos ? "_poly" : "");
  });

namespace
{
// A star-shaped polygon (angles jittered around an even spacing) with up to
// three circular holes inside the disc of radius 0.45 and random vertex sizes.
arm::BoundaryInput randomDomain(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  arm::BoundaryInput in;
  const int n = 5 + static_cast<int>(rng() % 40);
  const double hBase = 0.015 + 0.03 * u(rng);
  std::vector<std::int32_t> outer;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * M_PI * (i + 0.8 * u(rng)) / n;
    const double r = 0.6 + 0.4 * u(rng);
    outer.push_back(static_cast<std::int32_t>(in.Points.size()));
    in.Points.push_back({ r * std::cos(a), r * std::sin(a) });
    in.Sizes.push_back(hBase * (0.3 + 0.7 * u(rng)));
  }
  in.Loops.push_back(outer);
  for (const armtest::RandomHole& hole : armtest::randomHoles(rng, hBase))
  {
    std::vector<std::int32_t> loop;
    for (const arm::Vec2& p : hole.Loop)
    {
      loop.push_back(static_cast<std::int32_t>(in.Points.size()));
      in.Points.push_back(p);
      in.Sizes.push_back(hole.Size);
    }
    in.Loops.push_back(loop);
  }
  return in;
}
} // namespace

// Random domains with holes: every mesh valid and like the serial one; nearly
// all meshed in parts (a domain where no cut meets the rules is meshed whole).
TEST(ParallelMesher, RandomDomainsWithHolesMeetTheSerialMeshersBars)
{
  int inParts = 0;
  int cases = 0;
  for (unsigned seed = 1; seed <= 30; ++seed)
  {
    std::mt19937 rng(seed);
    const arm::BoundaryInput in = randomDomain(rng);
    arm::MesherOptions options;
    for (const int threads : { 2, 4 })
    {
      ++cases;
      inParts += expectLikeSerial("seed " + std::to_string(seed), in, options, threads, false, false);
    }
  }
  EXPECT_GE(inParts, cases * 9 / 10);
}

// One thread is the serial mesher itself.
TEST(ParallelMesher, OneThreadGivesTheSerialMesh)
{
  std::mt19937 rng(7);
  const arm::BoundaryInput in = randomDomain(rng);
  arm::ParallelOptions parallel;
  parallel.Threads = 1;
  EXPECT_TRUE(sameMesh(arm::generateMeshInParallel(in, {}, parallel), arm::generateMesh(in, {})));
}

// Below MinTriangles the serial mesher runs, whatever the thread count.
TEST(ParallelMesher, SmallMeshesStaySerialUnderTheThreshold)
{
  const arm::BoundaryInput in = readInput("square.vtp");
  arm::MesherOptions options;
  options.TargetSize = 0.05;
  arm::ParallelOptions parallel;
  parallel.Threads = 4;
  parallel.MinTriangles = 20000;
  arm::ParallelStats stats;
  const arm::MeshResult mesh = arm::generateMeshInParallel(in, options, parallel, &stats);
  EXPECT_EQ(stats.Parts, 1);
  EXPECT_GT(stats.PredictedTriangles, 700);
  EXPECT_LT(stats.PredictedTriangles, 1100);
  EXPECT_TRUE(sameMesh(mesh, arm::generateMesh(in, options)));
}

// The subdomains share every node of the cuts exactly, and tile the domain.
TEST(ParallelMesher, SubdomainsShareTheCutsNodesExactly)
{
  const arm::BoundaryInput in = readInput("square_holes.vtp");
  arm::MesherOptions options;
  options.TargetSize = 0.02;
  const arm::Decomposition dec = arm::decomposeDomain(in, options, 4);
  ASSERT_TRUE(dec.Ok) << dec.Error;
  ASSERT_EQ(dec.Parts.size(), 4u) << dec.Shortfall;
  EXPECT_EQ(dec.Cuts.size(), 3u);
  std::map<std::int32_t, int> users; // seam points and the parts that use them
  double area = 0.0;
  for (const arm::Subdomain& part : dec.Parts)
  {
    ASSERT_EQ(part.GlobalPoint.size(), part.Input.Points.size());
    for (std::size_t i = 0; i < part.GlobalPoint.size(); ++i)
    {
      const arm::Vec2 p = part.Input.Points[i];
      const arm::Vec2 q = dec.Points[part.GlobalPoint[i]];
      EXPECT_TRUE(p.x == q.x && p.y == q.y);
      if (dec.Seam[part.GlobalPoint[i]])
      {
        ++users[part.GlobalPoint[i]];
      }
    }
    const arm::MeshResult mesh = arm::generateMesh(part.Input, options);
    ASSERT_TRUE(mesh.Ok) << mesh.Error;
    area += mesh.DomainArea;
    EXPECT_GT(part.Work, 0.2 * dec.Work / 4);
  }
  EXPECT_NEAR(area, arm::generateMesh(in, options).DomainArea, 1e-12);
  ASSERT_FALSE(users.empty());
  for (const auto& [id, count] : users)
  {
    EXPECT_GE(count, 2) << "seam point " << id << " used by one part";
  }
}

// Bad input gets the serial mesher's error, word for word.
TEST(ParallelMesher, BadInputGetsTheSerialMeshersError)
{
  std::vector<arm::BoundaryInput> bad(4);
  bad[0].Points = { { 0, 0 }, { 1, 0 }, { 1, 1 } }; // no loop
  bad[1].Points = { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } }; // a bow tie
  bad[1].Loops = { { 0, 1, 2, 3 } };
  bad[2].Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  bad[2].Loops = { { 0, 1, 2, 3 } };
  bad[2].Sizes = { 0.1, 0.1, -1.0, 0.1 }; // a negative size
  bad[3] = bad[2];
  bad[3].Sizes.clear();
  bad[3].Points[2] = { 0.0, 0.0 }; // coincident points
  for (std::size_t k = 0; k < bad.size(); ++k)
  {
    const arm::MeshResult serial = arm::generateMesh(bad[k], {});
    ASSERT_FALSE(serial.Ok) << k;
    arm::ParallelOptions parallel;
    parallel.Threads = 2;
    const arm::MeshResult mesh = arm::generateMeshInParallel(bad[k], {}, parallel);
    EXPECT_FALSE(mesh.Ok) << k;
    EXPECT_EQ(mesh.Error, serial.Error) << k;
    EXPECT_TRUE(mesh.Triangles.empty()) << k;
  }
  arm::MesherOptions zero;
  zero.TargetSize = 0.0;
  arm::ParallelOptions parallel;
  parallel.Threads = 2;
  EXPECT_EQ(arm::generateMeshInParallel(readInput("square.vtp"), zero, parallel).Error,
    arm::generateMesh(readInput("square.vtp"), zero).Error);
}

// Progress is reported on the calling thread, rising to 1; a false answer
// stops every part.
TEST(ParallelMesher, ProgressOnTheCallersThreadAndAbort)
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  in.Loops = { { 0, 1, 2, 3 } };
  arm::MesherOptions options;
  options.TargetSize = 0.002;
  std::vector<double> seen;
  bool otherThread = false;
  const auto caller = std::this_thread::get_id();
  options.Front.Progress = [&](double f) {
    otherThread = otherThread || std::this_thread::get_id() != caller;
    seen.push_back(f);
    return true;
  };
  arm::ParallelOptions parallel;
  parallel.Threads = 2;
  const arm::MeshResult mesh = arm::generateMeshInParallel(in, options, parallel);
  ASSERT_TRUE(mesh.Ok) << mesh.Error;
  EXPECT_FALSE(otherThread);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  int calls = 0;
  options.Front.Progress = [&](double) { return ++calls < 2; };
  const arm::MeshResult aborted = arm::generateMeshInParallel(in, options, parallel);
  EXPECT_FALSE(aborted.Ok);
  EXPECT_EQ(aborted.Error, "meshing was aborted");
  EXPECT_TRUE(aborted.Triangles.empty());
}

// The VTK filter: NumberOfThreads 1 and the default 0 give the serial mesh
// below 20,000 predicted triangles; 2 threads mesh a finer square in parts.
TEST(ParallelMesher, FilterNumberOfThreads)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(ARM_DATA_DIR) + "/square_holes.vtp").c_str());
  reader->Update();
  auto meshWith = [&](int threads, double size) {
    vtkNew<vtkAdvancingFrontMesher> mesher;
    mesher->SetInputData(reader->GetOutput());
    mesher->SetTargetSize(size);
    if (threads >= 0)
    {
      mesher->SetNumberOfThreads(threads);
    }
    mesher->Update();
    vtkSmartPointer<vtkUnstructuredGrid> out = mesher->GetOutput();
    return out;
  };
  auto same = [](vtkUnstructuredGrid* a, vtkUnstructuredGrid* b) {
    if (a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfCells() != b->GetNumberOfCells())
    {
      return false;
    }
    for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      a->GetPoint(i, p);
      b->GetPoint(i, q);
      if (p[0] != q[0] || p[1] != q[1])
      {
        return false;
      }
    }
    return true;
  };
  {
    vtkNew<vtkAdvancingFrontMesher> mesher;
    EXPECT_EQ(mesher->GetNumberOfThreads(), 0);
    mesher->SetNumberOfThreads(-3);
    EXPECT_EQ(mesher->GetNumberOfThreads(), 0);
  }
  const auto one = meshWith(1, 0.03);
  EXPECT_TRUE(same(one, meshWith(-1, 0.03)));
  EXPECT_TRUE(same(one, meshWith(0, 0.03)));
  const auto serialFine = meshWith(1, 0.005);
  const auto parallelFine = meshWith(2, 0.005);
  EXPECT_FALSE(same(serialFine, parallelFine)); // meshed in parts
  EXPECT_NEAR(static_cast<double>(parallelFine->GetNumberOfCells()) / serialFine->GetNumberOfCells(), 1.0, 0.1);
  vtkDataArray* minAngle = parallelFine->GetCellData()->GetArray("MinAngle");
  ASSERT_NE(minAngle, nullptr);
  EXPECT_GE(minAngle->GetRange()[0], 30.0);
  ASSERT_NE(parallelFine->GetPointData()->GetArray("BoundaryMarker"), nullptr);
}

// Constraints that the cuts cross (one from a wall's vertex, one free inside,
// one bent), with the post-pass and with the front alone (which has no
// post-pass for the seams: where a seam misses the bar the serial mesher
// meshes the whole, so parts are not asked of it).
TEST(ParallelMesher, ConstraintsCrossedByCutsStayConforming)
{
  arm::BoundaryInput in;
  in.Points = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, // the square
    { 0.15, 0.3 }, { 0.85, 0.75 },                      // a free segment
    { 0.3, 0.1 }, { 0.62, 0.35 }, { 0.9, 0.2 },         // a bent polyline
    { 0.7, 0.95 } };                                    // from (0, 1) to here
  in.Loops = { { 0, 1, 2, 3 } };
  in.Constraints = { { 4, 5 }, { 6, 7, 8 }, { 3, 9 } };
  arm::MesherOptions options;
  options.TargetSize = 0.01;
  for (const int passes : { 2, 0 })
  {
    options.OptimizePasses = passes;
    for (const int threads : { 2, 4 })
    {
      const bool inParts = expectLikeSerial(
        "constraints, " + std::to_string(passes) + " passes", in, options, threads, false, passes > 0);
      EXPECT_TRUE(inParts || passes == 0);
    }
  }
}
