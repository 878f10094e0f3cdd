// The filters under MPI (pvbatch --symmetric, pvserver) that work on the
// whole data: the mesher's boundary, small, is gathered on rank 0 from
// whatever ranks hold it and broadcast to all; so is the old mesh of Adaptive
// Remesh and the Patch Remesher. Where the ranks cannot divide the domain
// (RankPieces.h), every rank meshes the whole domain (the same input and
// thread count give the same mesh on every rank) and keeps one piece of it
// (keepPiece), so the pieces conform exactly and a point has the same global
// id on every rank.
// Private to the module's sources (not installed).
#pragma once

#include "RankGroup.h"

class vtkDataSet;
class vtkInformation;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace arm_vtk
{
/// The union of every rank's `local` polydata (points, lines, polygons and
/// the point arrays all non-empty pieces have), on every rank. Points at the
/// same place in different pieces become one, and so do cells on the same
/// points in the same order. False if communication failed.
bool gatherOnAll(const RankGroup& ranks, vtkPolyData* local, vtkPolyData* whole);

/// The union of every rank's `local` cells, on every rank: ghost cells
/// (vtkGhostType) are left out, points at the same place in different pieces
/// become one and so do cells on the same points, and the point and cell
/// arrays all non-empty pieces have are kept, except the pieces' own
/// GlobalIds and vtkGhostType. False if communication failed.
bool gatherCellsOnAll(const RankGroup& ranks, vtkDataSet* local, vtkUnstructuredGrid* whole);

struct PieceRequest
{
  int Piece = 0;
  int Pieces = 1;
  int GhostLevels = 0;
};

/// The piece the pipeline asks of an output.
PieceRequest pieceRequest(vtkInformation* outInfo);

/// The same int on every rank: rank 0's.
int fromRankZero(const RankGroup& ranks, int value);

/// The triangles of `whole` in piece `piece` of `pieces` (arm::trianglePieces),
/// with `ghostLevels` rings of the other pieces' triangles around them marked
/// in vtkGhostType as duplicate cells (and their points owned by a lower
/// piece as duplicate points), as `output`. Every point and cell array of
/// `whole` comes along; point and cell "GlobalIds" are the indices in
/// `whole`, so they agree on every rank.
void keepPiece(vtkUnstructuredGrid* whole, int piece, int pieces, int ghostLevels,
  vtkUnstructuredGrid* output);
} // namespace arm_vtk
