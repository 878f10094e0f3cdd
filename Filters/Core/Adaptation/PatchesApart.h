// The patch remesher on several threads: the selection's connected patches
// are separate domains (the selection's boundary is simple loops that do not
// touch), so each is meshed on its own, at the same time, and the meshes are
// joined into the one result generateMesh gives for all of them. A patch is
// never cut: its boundary is made of kept interface edges. Private to
// Filters/Core/Adaptation.
#pragma once

#include "Meshing/Mesher2D.h"

#include <array>
#include <cstdint>
#include <vector>

namespace arm
{

/// `boundary` is the mesher's input for the whole selection, its background
/// the selected triangles `patch` (on `boundary.BackgroundPoints`);
/// `boundaryVertex[b]`: the background point that boundary point b is, or -1;
/// `controlTriangle[k]`: the patch triangle control point k comes from.
/// Meshes each connected patch on `threads` threads (0 or less: all cores).
/// Returns the number of patches meshed apart, or 0, leaving `mesh` alone,
/// where there is a single patch or a loop none of whose points is a
/// background point: then the caller meshes them as one.
int meshPatchesApart(const BoundaryInput& boundary,
  const std::vector<std::array<std::int32_t, 3>>& patch, const std::vector<std::int32_t>& boundaryVertex,
  const std::vector<std::int32_t>& controlTriangle, const MesherOptions& options, int threads,
  MeshResult& mesh);

} // namespace arm
