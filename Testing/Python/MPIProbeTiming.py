"""Measures Segment Tree Probe against Resample With Dataset (VTK's default
locator and the Segment Tree locator) on distributed meshes, in one run.
Not a test (nothing is asserted); the times go to docs/parallel.md.

usage: mpirun -np K pvbatch --symmetric MPIProbeTiming.py <plugin> [n_source n_input repeats]

The meshes are those of MPIMeshes.py (source spread by RedistributeDataSet,
input in K angular sectors) with n x n grid cells (2 n^2 triangles). With
K = 1 everything is on one rank and the probe runs serially. Each filter is
run `repeats` times between barriers; the median wall time of rank 0 is
printed, with the points each rank could not find in its own source piece
and the points of rank 0 each filter did not find.
"""
import builtins
import os
import statistics
import sys
import time
import traceback

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkParallelCore import vtkMultiProcessController

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import MPIMeshes  # noqa: E402

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def main():
    # Locals and builtins by module: ProgrammableSource scripts rebind names in
    # the main namespace.
    n_source, n_input, repeats = (int(a) for a in (sys.argv[2:5] if len(sys.argv) > 4
                                                   else ("200", "300", "5")))
    LoadPlugin(sys.argv[1], remote=False, ns=globals())

    whole = MPIMeshes.programmable("first", n_source, 1)
    source = RedistributeDataSet(Input=whole) if ranks > 1 else whole
    target = MPIMeshes.programmable("sectors", n_input, 2)
    source.UpdatePipeline()
    target.UpdatePipeline()
    local_source = source.GetClientSideObject().GetOutputDataObject(0)
    local_target = target.GetClientSideObject().GetOutputDataObject(0)
    misses = MPIMeshes.local_misses(local_target, local_source)

    probe = SegmentTreeProbe(Input=target, Source=source)
    default = ResampleWithDataset(SourceDataArrays=source, DestinationMesh=target)
    segment = ResampleWithDataset(SourceDataArrays=source, DestinationMesh=target)
    segment.CellLocator = "Segment Tree"
    rows = []
    for label, proxy in (("Segment Tree Probe", probe),
                         ("Resample With Dataset, default locator", default),
                         ("Resample With Dataset, Segment Tree locator", segment)):
        times = []
        for r in range(repeats):
            # A changed (unused: ComputeTolerance is on) Tolerance makes the
            # filter execute again.
            proxy.Tolerance = 1e-6 * (1 + r)
            controller.Barrier()
            start = time.perf_counter()
            proxy.UpdatePipeline()
            controller.Barrier()
            times.append(time.perf_counter() - start)
        output = proxy.GetClientSideObject().GetOutputDataObject(0)
        mask = output.GetPointData().GetArray("vtkValidPointMask")
        found = builtins.sum(int(mask.GetTuple1(i)) for i in range(output.GetNumberOfPoints()))
        rows.append((label, statistics.median(times), output.GetNumberOfPoints() - found))
    counts = MPIMeshes.gathered_counts(controller,
                                       [local_target.GetNumberOfPoints(), misses])
    if rank == 0:
        print("%d rank(s); source %d x %d cells x 2 triangles, input %d points, %s of them "
              "in no source cell of their own rank" % (
                  ranks, n_source, n_source, builtins.sum(c[0] for c in counts),
                  "+".join(str(c[1]) for c in counts)))
        for label, seconds, lost in rows:
            print("  %-45s %8.3f s  (%.2f x the probe), %d point(s) of rank 0 not found"
                  % (label, seconds, seconds / rows[0][1], lost))


try:
    main()
except Exception:  # noqa: BLE001
    traceback.print_exc()
    sys.stdout.flush()
    os._exit(1)  # mpirun then ends the other ranks instead of leaving them waiting
