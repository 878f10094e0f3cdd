// The mesher's output under MPI when the ranks divide the domain
// (arm::meshRankParts): each rank holds the triangles of its own parts. The
// ranks agree on the global ids (from every part's node and triangle counts)
// and on the size at each shared point (the smallest any rank's parts give
// it); with ghost levels asked, each rank sends the triangles within that
// many rings of its border with the others, and keeps those of the others'
// within that many rings of its own cells, marked in vtkGhostType.
// Private to the module's sources (not installed).
#pragma once

#include "Parallel/RankMesher.h"
#include "RankGroup.h"

class vtkUnstructuredGrid;

namespace arm_vtk
{
/// The smallest of every rank's `value`.
int minOverRanks(const RankGroup& ranks, int value);

/// This rank's piece of a divided mesh as `output` (see above): its own
/// triangles, then the ghosts; point arrays MeshSize, BoundaryMarker and
/// GlobalIds, cell arrays Quality, MinAngle and GlobalIds, and vtkGhostType
/// when ghost levels are asked. False if communication failed.
bool outputRankPiece(const RankGroup& ranks, const arm::RankMesh& rm, double z0, int piece,
  int ghostLevels, vtkUnstructuredGrid* output);
} // namespace arm_vtk
