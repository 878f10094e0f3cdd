// The stages of meshing in parts that the threads of one machine and the MPI
// ranks share (ParallelMesher.cxx, RankMesher.cxx): check the input and cut
// the domain, mesh a set of the decomposition's parts on a thread pool, and
// join them into one mesh with the shared points merged and a band along
// their seams reworked by the optimizer. Private to Filters/Core/Parallel.
#pragma once

#include "Meshing/Mesher2D.h"
#include "Parallel/Decomposition.h"
#include "Parallel/ThreadPool.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace arm
{
namespace parallel
{

// The input checked (the serial mesher's checks, word for word) and the
// domain cut into `parts`, or why not.
struct PreparedParts
{
  enum Route
  {
    BadInput, // Checked holds the serial mesher's error (validateBoundary)
    Serial,   // the serial mesher must mesh the domain: Reason says why
    Cut       // Dec holds two parts or more
  } Kind = BadInput;
  MeshResult Checked;
  std::string Reason;
  bool Warn = false; // whether the serial mesh's warning should give Reason
  Decomposition Dec;
  double PredictedTriangles = 0.0;
  double CheckSeconds = 0.0;
  double DecomposeSeconds = 0.0;
};

/// Below `minTriangles` predicted triangles (when positive) the domain is
/// not cut.
PreparedParts prepareParts(const BoundaryInput& in, const MesherOptions& options, int parts,
  double minTriangles, bool splitKeptEdges = false);

// Progress of the calling thread (see ParallelMesher.h): the largest fraction
// reported so far goes to the user's callback; its "stop" sets Abort, which
// the parts' callbacks read.
struct ProgressRelay
{
  std::function<bool(double)> Progress;
  std::atomic<bool> Abort{ false };
  double Reported = 0.0;
  void report(double fraction);
};

/// Meshes dec.Parts[k] for each k in `parts` on `pool` (the largest first)
/// into results[k]; their work-weighted progress goes to `relay` scaled by
/// `share`. False when aborted.
bool meshParts(const Decomposition& dec, const std::vector<std::size_t>& parts,
  const MesherOptions& options, double share, ThreadPool& pool, ProgressRelay& relay,
  std::vector<MeshResult>& results);

struct JoinedParts
{
  /// The joined mesh (Ok), or Code Outcome::Aborted.
  MeshResult Mesh;
  /// Not empty when the join cannot stand and the serial mesher must mesh
  /// the domain instead: why.
  std::string Fallback;
  /// Per point of the decomposition: its node in Mesh, or -1 (not used by
  /// the parts joined).
  std::vector<std::int32_t> SharedNode;
  /// Parallel to `parts`, plus one: the ranges of each part's own nodes (the
  /// shared points come first) and of its triangles in Mesh.
  std::vector<std::size_t> NodeStart;
  std::vector<std::size_t> TriangleStart;
  std::size_t SeamTriangles = 0;
};

/// Joins results[k], k in `parts` (meshes of dec.Parts[k]): the shared points
/// in the decomposition's order, then each part's own nodes and triangles in
/// the order of `parts`. The band within `seamRings` rings of the seam nodes
/// is reworked by the optimizer, except around points with pinned[g] set
/// (points the parts of another rank share: they stay where they are, and so
/// do the edges between them). Checks the area, the band's orientation and
/// the angle bar; warns of the parts' misses as the serial mesher does.
JoinedParts joinParts(const BoundaryInput& in, const MesherOptions& options,
  const Decomposition& dec, const std::vector<std::size_t>& parts,
  std::vector<MeshResult>& results, const std::vector<char>& pinned, int seamRings,
  ThreadPool& pool, ProgressRelay& relay, double share);

} // namespace parallel
} // namespace arm
