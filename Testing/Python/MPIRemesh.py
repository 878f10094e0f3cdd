"""MPI test: Adaptive Remesh (both modes) and the Patch Remesher in pvbatch
--symmetric on K ranks, on a mesh the mesher distributes over the ranks.

usage: mpirun -np K pvbatch --symmetric MPIRemesh.py <plugin> <Data dir>   (K >= 2)

The old mesh: the L-shape (Data/lshape.vtp) meshed at size 0.05, with
u = exp(-30 ((x - 0.3)^2 + (y - 0.6)^2)) + 2x from a Calculator, each rank
holding its piece. Checked on rank 0 from the pieces of all ranks, as in
MPIMesher.py: every rank holds cells, the global ids partition one mesh, a
global id is one place, no edge has three triangles, the area and boundary
length are the domain's. And: Adaptive Remesh gives about the target number
of points (10%) and carries u within 0.05 of the exact function at every
point; in Patches mode some cells are kept and some remeshed; the Patch
Remesher with Remesh All gives a valid mesh of the domain.
Any failure ends all ranks with exit code 1.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from MPIMesher import check, fail_everywhere, owned, rank, ranks  # noqa: E402
from paraview.simple import *  # noqa: F401,F403,E402


def exact(x, y):
    return math.exp(-30 * ((x - 0.3) ** 2 + (y - 0.6) ** 2)) + 2 * x


def run():
    assert ranks >= 2, "run with mpirun -np K, K >= 2"
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[os.path.join(sys.argv[2], "lshape.vtp")])
    reader.UpdatePipeline()
    boundary = FetchData(reader)
    mesh = AdvancingFrontMesher(Input=reader, SizeArray=["POINTS", "None"], TargetSize=0.05)
    old = Calculator(Input=mesh, ResultArrayName="u",
                     Function="exp(-30*((coordsX-0.3)^2+(coordsY-0.6)^2)) + 2*coordsX")
    target = 2000
    cases = (
        ("Adaptive Remesh, whole domain",
         AdaptiveRemesh(Input=old, SolutionArray=["POINTS", "u"], TargetNumberOfPoints=target)),
        ("Adaptive Remesh, patches",
         AdaptiveRemesh(Input=old, SolutionArray=["POINTS", "u"], TargetError=0.002, Mode="Patches")),
        ("Patch Remesher, all cells",
         PatchRemesher(Input=Calculator(Input=mesh, ResultArrayName="MeshSize", Function="0.03"),
                       RemeshAll=1)),
    )
    for label, proxy in cases:
        proxy.UpdatePipeline()
        pieces = FetchData(proxy)  # collective
        if rank != 0:
            continue
        pieces = [pieces[r] for r in range(ranks)]
        total, _ = check(pieces, boundary[0], False)
        points = {}
        for p in pieces:
            gids = p.GetPointData().GetGlobalIds()
            u = p.GetPointData().GetArray("u")
            for i in range(p.GetNumberOfPoints()):
                points[int(gids.GetValue(i))] = (p.GetPoint(i), u.GetValue(i) if u else None)
        if label.endswith("whole domain") and abs(len(points) - target) > 0.1 * target:
            fail_everywhere("%s: %d points for a target of %d" % (label, len(points), target))
        if label.startswith("Adaptive"):
            worst = max(abs(u - exact(x[0], x[1])) for x, u in points.values())
            if worst > 0.05:
                fail_everywhere("%s: the carried u differs from the exact by %g" % (label, worst))
        if label.endswith("patches"):
            flags = {int(p.GetCellData().GetArray("Remeshed").GetTuple1(c)) for p in pieces for c in owned(p)}
            if flags != {0, 1}:
                fail_everywhere("%s: Remeshed takes the values %r, not both 0 and 1" % (label, flags))
        print("%s under MPI: %d ranks, %d triangles, %d points, pieces of %s" % (
            label, ranks, total, len(points), [len(owned(p)) for p in pieces]), flush=True)


try:
    run()
except Exception as error:  # any failure: every rank stops, none waits
    import traceback
    traceback.print_exc()
    fail_everywhere(repr(error))
