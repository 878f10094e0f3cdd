"""MPI test: the Advancing Front Mesher in pvbatch --symmetric on K ranks.

usage: mpirun -np K pvbatch --symmetric MPIMesher.py <plugin> <Data dir>   (K >= 2)

The boundary (Data/square_holes.vtp: a square with three holes) is read on
rank 0 only, as a single-file reader gives it. Checked on rank 0 from the
pieces of all ranks:
- every rank holds cells of its own, none more than twice its share (ghost
  cells, which the downstream filters ask for, are left out of the checks);
- the cells' global ids are 0 .. N-1, each once: the pieces partition one mesh;
- a point's global id names one place on every rank, and one place has one id;
- joined by global id, no edge has more than two triangles, and the edges with
  one triangle add up to the boundary's length;
- the pieces' areas add up to the domain's (the loops' areas, holes taken off);
- Integrate Variables over the distributed mesh gives that area too, and so
  does it after Redistribute Dataset;
- Resample With Dataset (Segment Tree locator) of f = 2x - 3y + 1 from it
  onto another distributed mesh of the domain finds every point and gives f
  exactly (1e-9); with Keep Boundary Vertices (a mesh of a few long
  triangles, where Resample's own exchange leaves a corner point unfound on
  2 ranks) Segment Tree Probe is checked the same way;
- the filter itself, updated with one and with two ghost levels on every
  rank, gives the same own cells plus, as ghosts, exactly the other ranks'
  cells within one (two) rings of point-sharing around them, with their
  points and global ids.
This runs twice: by default, where each rank meshes its own parts of the cut
domain, so every edge between two ranks' cells lies on a cut (a line x = c
or y = c); and with Keep Boundary Vertices, which the cuts cannot honour, so
every rank meshes the whole domain and keeps a piece.
Any failure ends all ranks with exit code 1.
"""
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkParallelCore import vtkMultiProcessController

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def fail_everywhere(message):
    print("rank %d: FAILED: %s" % (rank, message), flush=True)
    os._exit(1)


def loops_of(polydata):
    """The boundary's loops as lists of (x, y)."""
    loops = []
    lines = polydata.GetLines()
    lines.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList
    ids = vtkIdList()
    while lines.GetNextCell(ids):
        loops.append([polydata.GetPoint(ids.GetId(k))[:2] for k in range(ids.GetNumberOfIds())])
    return loops


def signed_area(loop):
    return 0.5 * sum(loop[i][0] * loop[(i + 1) % len(loop)][1] - loop[(i + 1) % len(loop)][0] * loop[i][1]
                     for i in range(len(loop)))


def length(loop):
    return sum(math.dist(loop[i], loop[(i + 1) % len(loop)]) for i in range(len(loop)))


def owned(piece):
    """The piece's own cells (not ghosts from other pieces)."""
    ghosts = piece.GetCellData().GetArray("vtkGhostType")
    return [c for c in range(piece.GetNumberOfCells()) if not ghosts or ghosts.GetValue(c) == 0]


def check(pieces, boundary, on_cuts):
    loops = [l[:-1] if l[0] == l[-1] else l for l in loops_of(boundary)]
    areas = sorted((abs(signed_area(l)) for l in loops), reverse=True)
    domain_area = areas[0] - sum(areas[1:])  # one outer loop, the others holes
    boundary_length = sum(length(l) for l in loops)
    counts = [len(owned(p)) for p in pieces]
    total = sum(counts)
    if min(counts) == 0 or max(counts) > 2 * total / ranks:
        fail_everywhere("cells per rank %r" % counts)
    cell_ids = sorted(int(p.GetCellData().GetGlobalIds().GetValue(c)) for p in pieces for c in owned(p))
    if cell_ids != list(range(total)):
        fail_everywhere("the cells' global ids are not 0 .. %d once each (counts %r, %d distinct, max %d)" % (total - 1, counts, len(set(cell_ids)), cell_ids[-1]))
    place_of, id_of = {}, {}
    area = 0.0
    edges = {}
    for p in pieces:
        gids = p.GetPointData().GetGlobalIds()
        for i in range(p.GetNumberOfPoints()):
            g, x = int(gids.GetValue(i)), p.GetPoint(i)[:2]
            if place_of.setdefault(g, x) != x or id_of.setdefault(x, g) != g:
                fail_everywhere("global id %d is not one place on every rank" % g)
        for c in owned(p):
            ids = p.GetCell(c).GetPointIds()
            tri = [int(gids.GetValue(ids.GetId(k))) for k in range(3)]
            a, b, d = (place_of[t] for t in tri)
            area += 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]))
            for k in range(3):
                e = tuple(sorted((tri[k], tri[(k + 1) % 3])))
                edges[e] = edges.get(e, 0) + 1
    if max(edges.values()) > 2:
        fail_everywhere("an edge has more than two triangles")
    if on_cuts:
        rank_of = {}
        for r, p in enumerate(pieces):
            gids = p.GetPointData().GetGlobalIds()
            for c in owned(p):
                ids = p.GetCell(c).GetPointIds()
                tri = [int(gids.GetValue(ids.GetId(k))) for k in range(3)]
                for k in range(3):
                    e = tuple(sorted((tri[k], tri[(k + 1) % 3])))
                    if rank_of.setdefault(e, r) != r:
                        a, b = place_of[e[0]], place_of[e[1]]
                        if a[0] != b[0] and a[1] != b[1]:
                            fail_everywhere("an edge between ranks %d and %d, %r-%r, is on no cut"
                                            % (rank_of[e], r, a, b))
    outer = sum(math.dist(place_of[a], place_of[b]) for (a, b), n in edges.items() if n == 1)
    if abs(area - domain_area) > 1e-9 * domain_area:
        fail_everywhere("area %.12g, the domain's %.12g" % (area, domain_area))
    if abs(outer - boundary_length) > 1e-9 * boundary_length:
        fail_everywhere("boundary edges %.12g long, the boundary %.12g" % (outer, boundary_length))
    return total, domain_area


def cells_by_id(piece, ghosts_wanted):
    """{cell global id: tuple of point global ids} of the own (or ghost) cells."""
    gids = piece.GetPointData().GetGlobalIds()
    cids = piece.GetCellData().GetGlobalIds()
    ghosts = piece.GetCellData().GetArray("vtkGhostType")
    out = {}
    for c in range(piece.GetNumberOfCells()):
        if (ghosts is not None and ghosts.GetValue(c) != 0) == ghosts_wanted:
            ids = piece.GetCell(c).GetPointIds()
            out[int(cids.GetValue(c))] = tuple(int(gids.GetValue(ids.GetId(k))) for k in range(3))
    return out


def check_ghosts(pieces, ghosted, levels):
    """ghosted[r]: rank r's output with `levels` ghost levels, as (own, ghost)
    cell maps. The ghosts must be the other ranks' cells within that many
    rings of point-sharing around the own cells."""
    whole = {}
    for p in pieces:
        whole.update(cells_by_id(p, False))
    for r, (own, ghost) in enumerate(ghosted):
        if own != cells_by_id(pieces[r], False):
            fail_everywhere("rank %d's own cells differ with %d ghost levels" % (r, levels))
        reached, expected = set(own), {}
        points = {g for tri in own.values() for g in tri}
        for _ in range(levels):
            ring = {c: tri for c, tri in whole.items() if c not in reached and points.intersection(tri)}
            expected.update(ring)
            reached.update(ring)
            points.update(g for tri in ring.values() for g in tri)
        if ghost != expected:
            fail_everywhere("rank %d has %d ghost cells at %d levels, %d expected (%d in common)"
                            % (r, len(ghost), levels, len(expected), len(set(ghost.items()) & set(expected.items()))))


def run_case(reader, boundary, label, **properties):
    mesh = AdvancingFrontMesher(Input=reader, SizeArray=["POINTS", "None"], TargetSize=0.01, **properties)
    integrated = IntegrateVariables(Input=mesh)
    redistributed = IntegrateVariables(Input=RedistributeDataSet(Input=mesh))
    # Collective: every rank takes part in each update and fetch.
    mesh.UpdatePipeline()
    pieces = FetchData(mesh)
    integrated.UpdatePipeline()
    area_integrated = FetchData(integrated)
    redistributed.UpdatePipeline()
    area_redistributed = FetchData(redistributed)
    # Resample With Dataset from the distributed mesh onto another distributed
    # mesh of the domain: f = 2x - 3y + 1 must be found at every point, exactly.
    source = Calculator(Input=mesh, ResultArrayName="f", Function="2*coordsX-3*coordsY+1")
    other = AdvancingFrontMesher(Input=reader, SizeArray=["POINTS", "None"], TargetSize=0.023)
    if properties.get("KeepBoundaryVertices", 0):
        # Its few long triangles leave a corner point unfound by Resample With
        # Dataset's own exchange on 2 ranks: the plugin's probe is checked.
        resampled = SegmentTreeProbe(Input=other, Source=source)
    else:
        resampled = ResampleWithDataset(SourceDataArrays=source, DestinationMesh=other)
        # VTK's default locator misses points on the boundary (docs/parallel.md).
        resampled.CellLocator = "Segment Tree"
    resampled.UpdatePipeline()
    resampled_pieces = FetchData(resampled)
    # The filter itself with one and two ghost levels; each rank's (own, ghost) cells to rank 0.
    algorithm = mesh.GetClientSideObject()
    ghosted = {}
    for levels in (1, 2):
        algorithm.UpdatePiece(rank, ranks, levels)
        ghosted[levels] = controller_gather_cells(algorithm.GetOutputDataObject(0))
    if rank != 0:
        return
    on_cuts = not properties.get("KeepBoundaryVertices", 0)
    total, domain_area = check([pieces[r] for r in range(ranks)], boundary[0], on_cuts)
    for name, data in (("Integrate Variables", area_integrated), ("after Redistribute Dataset", area_redistributed)):
        a = data[0].GetCellData().GetArray("Area").GetValue(0)
        if abs(a - domain_area) > 1e-9 * domain_area:
            fail_everywhere("%s gives area %.12g, the domain's %.12g" % (name, a, domain_area))
    for levels, cells in ghosted.items():
        check_ghosts([pieces[r] for r in range(ranks)], cells, levels)
    found = 0
    for r in range(ranks):
        p = resampled_pieces[r]
        mask, f = p.GetPointData().GetArray("vtkValidPointMask"), p.GetPointData().GetArray("f")
        for i in range(p.GetNumberOfPoints()):
            x, y, _ = p.GetPoint(i)
            if mask.GetTuple1(i) != 1:
                fail_everywhere("%s: the probe did not find (%r, %r) on rank %d" % (label, x, y, r))
            if abs(f.GetValue(i) - (2 * x - 3 * y + 1)) > 1e-9:
                fail_everywhere("%s: the probe gives f = %r at (%r, %r)" % (label, f.GetValue(i), x, y))
            found += 1
    if found == 0:
        fail_everywhere("%s: the probe gave no points" % label)
    print("mesher under MPI, %s: %d ranks, %d triangles in pieces of %s, area %.9f"
          % (label, ranks, total, [len(owned(pieces[r])) for r in range(ranks)], domain_area), flush=True)


def controller_gather_cells(piece):
    """Every rank's (own, ghost) cell maps, on rank 0 (None elsewhere)."""
    from vtkmodules.vtkCommonCore import vtkIdTypeArray
    send = vtkIdTypeArray()
    for flag in (False, True):
        for c, tri in cells_by_id(piece, flag).items():
            for value in (int(flag), c) + tri:
                send.InsertNextValue(value)
    received, lengths, offsets = vtkIdTypeArray(), vtkIdTypeArray(), vtkIdTypeArray()
    controller.GatherV(send, received, lengths, offsets, 0)
    if rank != 0:
        return None
    out = []
    for r in range(ranks):
        own, ghost = {}, {}
        start = offsets.GetValue(r)
        for at in range(start, start + lengths.GetValue(r), 5):
            flag, c, *tri = (int(received.GetValue(at + k)) for k in range(5))
            (ghost if flag else own)[c] = tuple(tri)
        out.append((own, ghost))
    return out


def run():
    assert ranks >= 2, "run with mpirun -np K, K >= 2"
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[os.path.join(sys.argv[2], "square_holes.vtp")])
    reader.UpdatePipeline()
    boundary = FetchData(reader)
    run_case(reader, boundary, "divided among the ranks")
    run_case(reader, boundary, "whole domain on every rank", KeepBoundaryVertices=1)


if __name__ == "__main__":
    try:
        run()
    except Exception as error:  # any failure: every rank stops, none waits
        import traceback
        traceback.print_exc()
        fail_everywhere(repr(error))
