#include "Parallel/ParallelMesher.h"

#include "Parallel/Decomposition.h"
#include "Parallel/MeshingInParts.h"
#include "Parallel/ThreadPool.h"

#include <chrono>

namespace arm
{
namespace
{

// Of the progress, the parts take this share and the join the rest.
constexpr double MeshShare = 0.95;

double seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

MeshResult generateMeshInParallel(const BoundaryInput& in, const MesherOptions& options,
  const ParallelOptions& parallel, ParallelStats* statsOut)
{
  ParallelStats localStats;
  ParallelStats& stats = statsOut ? *statsOut : localStats;
  stats = ParallelStats();
  stats.Threads = resolveThreadCount(parallel.Threads);
  auto serial = [&](const std::string& reason, bool warn) {
    stats.Parts = 1;
    stats.SerialReason = reason;
    MeshResult r = generateMesh(in, options);
    if (warn && r.Ok)
    {
      r.Warnings.add(Notice::OneThread, "meshed on one thread: " + reason);
    }
    return r;
  };
  if (stats.Threads <= 1)
  {
    return serial("one thread", false);
  }
  parallel::PreparedParts prepared =
    parallel::prepareParts(in, options, stats.Threads, parallel.MinTriangles, parallel.SplitKeptEdges);
  stats.CheckSeconds = prepared.CheckSeconds;
  stats.DecomposeSeconds = prepared.DecomposeSeconds;
  stats.PredictedTriangles = prepared.PredictedTriangles;
  stats.Shortfall = prepared.Dec.Shortfall;
  if (prepared.Kind == parallel::PreparedParts::BadInput)
  {
    stats.Parts = 0;
    stats.SerialReason = "bad input";
    return prepared.Checked;
  }
  if (prepared.Kind == parallel::PreparedParts::Serial)
  {
    return serial(prepared.Reason, prepared.Warn);
  }
  const Decomposition& dec = prepared.Dec;
  const std::size_t nParts = dec.Parts.size();
  stats.Parts = static_cast<int>(nParts);

  // The parts, the largest first, on the pool's threads; progress and abort
  // through atomics, reported on this thread.
  auto clock = std::chrono::steady_clock::now();
  std::vector<std::size_t> all(nParts);
  for (std::size_t k = 0; k < nParts; ++k)
  {
    all[k] = k;
  }
  parallel::ProgressRelay relay;
  relay.Progress = options.Front.Progress;
  ThreadPool pool(static_cast<int>(std::min<std::size_t>(nParts, stats.Threads)));
  std::vector<MeshResult> results;
  const bool done = parallel::meshParts(dec, all, options, MeshShare, pool, relay, results);
  stats.MeshSeconds = seconds(clock);
  if (!done)
  {
    MeshResult r;
    markAborted(r);
    return r;
  }
  clock = std::chrono::steady_clock::now();
  parallel::JoinedParts join =
    parallel::joinParts(in, options, dec, all, results, {}, parallel.SeamRings, pool, relay, MeshShare);
  stats.SeamTriangles = join.SeamTriangles;
  if (!join.Fallback.empty())
  {
    return serial(join.Fallback, true);
  }
  stats.JoinSeconds = seconds(clock);
  if (join.Mesh.Ok)
  {
    relay.report(1.0);
  }
  return std::move(join.Mesh);
}

} // namespace arm
