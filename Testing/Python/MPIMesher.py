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
  does it after Redistribute Dataset.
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


def check(pieces, boundary):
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
    outer = sum(math.dist(place_of[a], place_of[b]) for (a, b), n in edges.items() if n == 1)
    if abs(area - domain_area) > 1e-9 * domain_area:
        fail_everywhere("area %.12g, the domain's %.12g" % (area, domain_area))
    if abs(outer - boundary_length) > 1e-9 * boundary_length:
        fail_everywhere("boundary edges %.12g long, the boundary %.12g" % (outer, boundary_length))
    return total, domain_area


def run():
    assert ranks >= 2, "run with mpirun -np K, K >= 2"
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[os.path.join(sys.argv[2], "square_holes.vtp")])
    mesh = AdvancingFrontMesher(Input=reader, SizeArray=["POINTS", "None"], TargetSize=0.01)
    integrated = IntegrateVariables(Input=mesh)
    redistributed = IntegrateVariables(Input=RedistributeDataSet(Input=mesh))
    # Collective: every rank takes part in each update and fetch.
    mesh.UpdatePipeline()
    pieces = FetchData(mesh)
    reader.UpdatePipeline()
    boundary = FetchData(reader)
    integrated.UpdatePipeline()
    area_integrated = FetchData(integrated)
    redistributed.UpdatePipeline()
    area_redistributed = FetchData(redistributed)
    if rank != 0:
        return
    total, domain_area = check([pieces[r] for r in range(ranks)], boundary[0])
    for name, data in (("Integrate Variables", area_integrated), ("after Redistribute Dataset", area_redistributed)):
        a = data[0].GetCellData().GetArray("Area").GetValue(0)
        if abs(a - domain_area) > 1e-9 * domain_area:
            fail_everywhere("%s gives area %.12g, the domain's %.12g" % (name, a, domain_area))
    print("mesher under MPI: %d ranks, %d triangles in pieces of %s, area %.9f"
          % (ranks, total, [len(owned(pieces[r])) for r in range(ranks)], domain_area), flush=True)


try:
    run()
except Exception as error:  # any failure: every rank stops, none waits
    import traceback
    traceback.print_exc()
    fail_everywhere(repr(error))
