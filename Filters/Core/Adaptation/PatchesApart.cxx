#include "Adaptation/PatchesApart.h"

#include "Parallel/ThreadPool.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <numeric>
#include <string>
#include <unordered_map>

namespace arm
{
namespace
{
std::uint64_t undirected(std::int32_t a, std::int32_t b)
{
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

std::int32_t root(std::vector<std::int32_t>& parent, std::int32_t x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
} // namespace

int meshPatchesApart(const BoundaryInput& boundary,
  const std::vector<std::array<std::int32_t, 3>>& patch, const std::vector<std::int32_t>& boundaryVertex,
  const std::vector<std::int32_t>& controlTriangle, const MesherOptions& options, int threads,
  MeshResult& mesh)
{
  // Patches: the selected triangles joined across shared edges.
  const auto nTri = static_cast<std::int32_t>(patch.size());
  std::vector<std::int32_t> parent(nTri);
  std::iota(parent.begin(), parent.end(), 0);
  std::unordered_map<std::uint64_t, std::int32_t> firstAt;
  firstAt.reserve(3 * patch.size());
  for (std::int32_t t = 0; t < nTri; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto it = firstAt.emplace(undirected(patch[t][k], patch[t][(k + 1) % 3]), t);
      if (!it.second)
      {
        parent[root(parent, t)] = root(parent, it.first->second);
      }
    }
  }
  std::vector<std::int32_t> component(nTri, -1);
  std::vector<std::int32_t> numberOf(nTri, -1);
  std::int32_t count = 0;
  for (std::int32_t t = 0; t < nTri; ++t)
  {
    const std::int32_t r = root(parent, t);
    if (numberOf[r] < 0)
    {
      numberOf[r] = count++;
    }
    component[t] = numberOf[r];
  }
  if (count < 2)
  {
    return 0;
  }
  const std::size_t nBackground = boundary.BackgroundPoints.size();
  std::vector<std::int32_t> componentOfPoint(nBackground, -1);
  for (std::int32_t t = 0; t < nTri; ++t)
  {
    for (std::int32_t v : patch[t])
    {
      componentOfPoint[v] = component[t];
    }
  }
  // Each loop belongs to the patch of one of its points that is a background
  // point (the patches do not touch, so any one tells).
  std::vector<std::int32_t> loopComponent(boundary.Loops.size(), -1);
  for (std::size_t l = 0; l < boundary.Loops.size(); ++l)
  {
    for (std::int32_t b : boundary.Loops[l])
    {
      if (boundaryVertex[b] >= 0)
      {
        loopComponent[l] = componentOfPoint[boundaryVertex[b]];
        break;
      }
    }
    if (loopComponent[l] < 0)
    {
      return 0;
    }
  }

  // One mesher input per patch: its loops, its control points, its triangles
  // as the background.
  std::vector<BoundaryInput> inputs(count);
  std::vector<std::vector<std::int32_t>> pointOf(count); // input point -> boundary point
  std::vector<std::vector<std::int32_t>> loopOf(count);  // input loop -> boundary loop
  {
    std::vector<std::int32_t> local(boundary.Points.size(), -1);
    for (std::size_t l = 0; l < boundary.Loops.size(); ++l)
    {
      const std::int32_t c = loopComponent[l];
      BoundaryInput& in = inputs[c];
      std::vector<std::int32_t> loop;
      for (std::int32_t b : boundary.Loops[l])
      {
        if (local[b] < 0)
        {
          local[b] = static_cast<std::int32_t>(in.Points.size());
          in.Points.push_back(boundary.Points[b]);
          in.Sizes.push_back(boundary.Sizes[b]);
          pointOf[c].push_back(b);
        }
        loop.push_back(local[b]);
      }
      in.Loops.push_back(std::move(loop));
      in.KeptLoopEdges.push_back(boundary.KeptLoopEdges[l]);
      loopOf[c].push_back(static_cast<std::int32_t>(l));
    }
  }
  for (std::size_t k = 0; k < boundary.ControlPoints.size(); ++k)
  {
    BoundaryInput& in = inputs[component[controlTriangle[k]]];
    in.ControlPoints.push_back(boundary.ControlPoints[k]);
    in.ControlSizes.push_back(boundary.ControlSizes[k]);
  }
  {
    std::vector<std::int32_t> local(nBackground, -1);
    for (std::int32_t t = 0; t < nTri; ++t)
    {
      BoundaryInput& in = inputs[component[t]];
      std::array<std::int32_t, 3> tri{};
      for (int k = 0; k < 3; ++k)
      {
        const std::int32_t v = patch[t][k];
        if (local[v] < 0)
        {
          local[v] = static_cast<std::int32_t>(in.BackgroundPoints.size());
          in.BackgroundPoints.push_back(boundary.BackgroundPoints[v]);
          in.BackgroundPointSizes.push_back(boundary.BackgroundPointSizes[v]);
        }
        tri[k] = local[v];
      }
      in.BackgroundTriangles.push_back(tri);
    }
  }

  // The patches, the largest first. The workers only store their progress
  // and read the abort flag; the calling thread reports the share of the
  // background triangles done through the caller's callback.
  std::vector<MeshResult> results(count);
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return inputs[a].BackgroundTriangles.size() > inputs[b].BackgroundTriangles.size();
  });
  std::unique_ptr<std::atomic<double>[]> fraction(new std::atomic<double>[count]);
  for (std::int32_t c = 0; c < count; ++c)
  {
    fraction[c].store(0.0);
  }
  std::atomic<bool> abort{ false };
  const auto& progress = options.Front.Progress;
  auto aborted = [&mesh, count]() {
    mesh = MeshResult();
    markAborted(mesh);
    return count;
  };
  if (progress && !progress(0.0))
  {
    return aborted();
  }
  ThreadPool pool(std::min(resolveThreadCount(threads), static_cast<int>(count)));
  pool.run(
    static_cast<std::size_t>(count),
    [&](std::size_t i) {
      const std::size_t c = order[i];
      MesherOptions each = options;
      each.Front.Progress = [&fraction, &abort, c](double f) {
        fraction[c].store(f);
        return !abort.load();
      };
      if (!abort.load())
      {
        results[c] = generateMesh(inputs[c], each);
      }
      fraction[c].store(1.0);
    },
    [&]() {
      double done = 0.0;
      for (std::int32_t c = 0; c < count; ++c)
      {
        done += fraction[c].load() * inputs[c].BackgroundTriangles.size() / patch.size();
      }
      if (progress && !progress(done))
      {
        abort.store(true);
      }
    });
  if (abort.load() || (progress && !progress(1.0)))
  {
    return aborted();
  }

  // The join: the patches' meshes one after the other, in patch order.
  MeshResult out;
  out.InputToMesh.assign(boundary.Points.size(), -1);
  for (std::int32_t c = 0; c < count; ++c)
  {
    const MeshResult& r = results[c];
    if (!r.Ok)
    {
      out.Error = r.Error;
      mesh = std::move(out);
      return count;
    }
    const auto offset = static_cast<std::int32_t>(out.Points.size());
    out.Points.insert(out.Points.end(), r.Points.begin(), r.Points.end());
    out.Sizes.insert(out.Sizes.end(), r.Sizes.begin(), r.Sizes.end());
    for (std::int32_t m : r.Markers)
    {
      out.Markers.push_back(m < 0 ? -1 : loopOf[c][m]);
    }
    for (const auto& tri : r.Triangles)
    {
      out.Triangles.push_back({ tri[0] + offset, tri[1] + offset, tri[2] + offset });
    }
    for (std::size_t i = 0; i < r.InputToMesh.size(); ++i)
    {
      if (r.InputToMesh[i] >= 0)
      {
        out.InputToMesh[pointOf[c][i]] = r.InputToMesh[i] + offset;
      }
    }
    out.DomainArea += r.DomainArea;
    out.Warnings.merge(r.Warnings);
  }
  out.Ok = true;
  mesh = std::move(out);
  return count;
}

} // namespace arm
