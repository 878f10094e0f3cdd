// Meshing across the ranks of a distributed run (MPI), without MPI itself:
// every rank calls meshRankParts with the same input and options. Each cuts
// the domain the same way (Decomposition.h is deterministic) into
// Ranks x Threads parts, takes a run of consecutive parts of about a
// Ranks-th of the work, meshes them on its own threads and joins them
// (MeshingInParts.h). The points the parts of two ranks share are the same
// doubles on both, and stay where the decomposition put them, so the ranks'
// pieces conform exactly without a message between them.
//
// What the caller exchanges (the VTK side, vtkMultiProcessController):
// whether every rank succeeded (else all mesh the whole domain and take a
// piece of it), the parts' node and triangle counts (summed, for the global
// ids), the smallest size at each shared point, and for ghost cells the
// triangles near the borders (triangleRings).
#pragma once

#include "Meshing/Mesher2D.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{

struct RankOptions
{
  int Rank = 0;
  int Ranks = 1;
  /// Threads of this rank (at least 1; the same on every rank, since the
  /// decomposition depends on it).
  int Threads = 1;
  /// Below this predicted triangle count the domain is not divided (0: it
  /// always is).
  double MinTriangles = 0.0;
  int SeamRings = 3;
};

struct RankMesh
{
  /// Divided: Mesh holds this rank's piece. Else Mesh.Error, when set, is the
  /// serial mesher's error for bad input (the same on every rank); when it is
  /// empty the domain is not divided among the ranks, and Reason says why.
  bool Divided = false;
  std::string Reason;
  MeshResult Mesh;
  /// Per part of the decomposition: the rank that meshes it.
  std::vector<int> PartRank;
  /// Per part: its own nodes (not shared points) and its triangles; filled
  /// for this rank's parts, 0 for the others.
  std::vector<std::int64_t> PartNodes;
  std::vector<std::int64_t> PartTriangles;
  /// The shared points that some part uses (they come first in the ids).
  std::int64_t SharedPoints = 0;
  /// Per node of Mesh: its part, or -1 for a shared point; and its index
  /// among the shared points, or among its part's own nodes.
  std::vector<std::int32_t> NodePart;
  std::vector<std::int64_t> NodeIndex;
  /// Per node: the lowest rank whose parts use it, and whether the parts of
  /// another rank use it too (a node of the border between the ranks).
  std::vector<int> NodeOwner;
  std::vector<char> Border;
  /// Per triangle of Mesh: its part and its index among the part's triangles.
  std::vector<std::int32_t> TrianglePart;
  std::vector<std::int64_t> TriangleIndex;
};

RankMesh meshRankParts(const BoundaryInput& in, const MesherOptions& options, const RankOptions& rank);

/// The global ids of the rank's nodes and triangles: the shared points
/// first, then every part's own nodes in the order of the parts; the
/// triangles part by part. `partNodes` and `partTriangles` are every part's
/// counts (the sums of all ranks' PartNodes and PartTriangles).
void rankGlobalIds(const RankMesh& mesh, const std::vector<std::int64_t>& partNodes,
  const std::vector<std::int64_t>& partTriangles, std::vector<std::int64_t>& pointIds,
  std::vector<std::int64_t>& cellIds);

/// Splits the triangles of a mesh every rank holds whole (the whole-domain
/// way under MPI) into `pieces` groups of nearly equal size, each a compact
/// region: recursive bisection of the centroids at the median of the longer
/// side (ties by index, so every rank gets the same split).
std::vector<int> trianglePieces(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, int pieces);

/// Per triangle: its ring around the nodes with seed[v] set, up to `rings`
/// (ring 1 touches a seed, ring k a node of ring k - 1), 0 beyond.
std::vector<int> triangleRings(std::size_t nodes,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<char>& seed,
  int rings);

} // namespace arm
