// The advancing-front mesher on several threads of one machine: the domain
// is cut into one subdomain per thread (see Decomposition.h), the subdomains
// are meshed at the same time by generateMesh, each on a thread of a
// ThreadPool, and joined with the nodes of the cuts merged; the optimizer
// then reworks a band of triangles along the seams (their nodes are free to
// move, their edges to flip), so the seams leave no mark in the quality.
//
// The input goes through the serial mesher's own checks first
// (validateBoundary), so bad input gets the serial mesher's error word for
// word. Where the domain cannot be cut,
// where a part fails, or where the joined mesh misses the angle bar along a
// seam, the serial mesher meshes the whole domain and the warning says so:
// never a wrong mesh. The result depends only on the thread count (the cuts
// depend on it, the meshes of the parts do not depend on the timing).
//
// Nothing mutable is shared between the threads: each part's generateMesh
// builds its own size field and background (BackgroundSizes keeps a mutable
// walk hint, so one instance must not serve two threads), and the
// decomposition's own field is used on the calling thread only.
//
// Progress: the subdomains' callbacks only store their fraction (an atomic
// per part) and read an abort flag; the calling thread reports the work-
// weighted sum through MesherOptions::Front.Progress every 50 ms, so a VTK
// filter's UpdateProgress runs on its own thread, and when that callback
// returns false every part stops and the result is Outcome::Aborted.
#pragma once

#include "Meshing/Mesher2D.h"

#include <string>

namespace arm
{

struct ParallelOptions
{
  /// Threads (and parts) to mesh with; 0 or less: all cores. 1 runs
  /// generateMesh as it is, with the same mesh.
  int Threads = 0;
  /// Below this predicted triangle count the serial mesher runs (0: the
  /// domain is always cut when there are several threads).
  double MinTriangles = 0.0;
  /// Rings of triangles on each side of the seams that the optimizer reworks.
  int SeamRings = 3;
  /// Cuts may cross kept edges, each crossing a boundary node more (see
  /// decomposeDomain); otherwise KeepBoundaryVertices meshes on one thread.
  bool SplitKeptEdges = false;
};

struct ParallelStats
{
  int Threads = 1;
  /// Subdomains meshed (1: the serial mesher meshed the whole domain).
  int Parts = 1;
  double PredictedTriangles = 0.0;
  /// Why the serial mesher ran (empty when the domain was meshed in parts),
  /// and why fewer parts than threads were made.
  std::string SerialReason;
  std::string Shortfall;
  /// Triangles in the band along the seams that the optimizer reworked.
  std::size_t SeamTriangles = 0;
  double CheckSeconds = 0.0;
  double DecomposeSeconds = 0.0;
  double MeshSeconds = 0.0;
  double JoinSeconds = 0.0;
};

/// generateMesh on `parallel.Threads` threads (see above); `stats`, when
/// given, tells how it went.
MeshResult generateMeshInParallel(const BoundaryInput& input, const MesherOptions& options,
  const ParallelOptions& parallel = {}, ParallelStats* stats = nullptr);

} // namespace arm
