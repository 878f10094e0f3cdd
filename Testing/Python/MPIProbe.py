"""MPI test: Segment Tree Probe, and Resample With Dataset with the Segment
Tree locator, between two distributed meshes.

usage: mpirun -np K pvbatch --symmetric MPIProbe.py <plugin>   (K >= 2)

The source (a triangulated unit square with f = 2x - 3y + 1 and g = x y^2) is
made on rank 0 and spread by RedistributeDataSet; the input (another
triangulation of the square) is made by piece requests, in angular sectors,
so that its pieces cut across the source's. Checked on rank 0 from the
pieces of all ranks:
- every input point is found (vtkValidPointMask 1), f is exact (1e-9), the
  sampled cell "cid" is a source cell that holds the point;
- some points are found only on another rank than their own (a probe of
  each rank's own source piece, with VTK's vtkStaticCellLocator, misses them);
- the distributed result equals a serial probe of all input pieces in all
  source pieces (mask identical, f and g within 1e-12);
- Resample With Dataset with CellLocator "Segment Tree" finds every point
  with the probe's values;
- with the whole source on rank 0 (empty pieces elsewhere) the probe gives
  the same values;
- an array on the last rank's source piece only is sampled on no rank;
- a NaN in the last rank's input gives an error and an empty output on every
  rank (no rank waits for the others).
Any failure ends all ranks with exit code 1 (os._exit, so that mpirun stops
the others instead of leaving them waiting).
"""
import builtins
import os
import sys
import traceback

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import MPIMeshes  # noqa: E402

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
folder = os.path.dirname(os.path.abspath(__file__))


def fail_everywhere(message):
    print("rank %d: FAILED: %s" % (rank, message), flush=True)
    sys.stderr.flush()
    os._exit(1)


def pieces(proxy):
    """Each rank's piece of proxy's output, on rank 0 (rank order); None elsewhere."""
    proxy.UpdatePipeline()
    data = FetchData(proxy)
    return [data[r] for r in range(ranks)] if rank == 0 else None


def run():
    """Builds and updates the pipeline on every rank; on rank 0 checks the
    pieces. Returns 0 when the checks pass (or on ranks other than 0)."""
    # Locals only, and builtins by their module: a ProgrammableSource's script
    # runs in this interpreter's main namespace and rebinds names there (the
    # source proxies, sum, all).
    assert ranks >= 2, "run with mpirun -np K, K >= 2 (got %d rank)" % ranks
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    whole_source = MPIMeshes.programmable("first", 27, 1)
    source = RedistributeDataSet(Input=whole_source)
    target = MPIMeshes.programmable("sectors", 41, 2)
    probe = SegmentTreeProbe(Input=target, Source=source)
    resample = ResampleWithDataset(SourceDataArrays=source, DestinationMesh=target)
    resample.CellLocator = "Segment Tree"
    # The source on rank 0 only: every other rank's points go there.
    probe_rank0 = SegmentTreeProbe(Input=target, Source=whole_source)
    # An array on the last rank's source piece only: not sampled anywhere.
    partial = ProgrammableFilter(Input=source, Script="import sys\nsys.path.insert(0, %r)\n"
                                 "import MPIMeshes\nMPIMeshes.add_partial_array(self)\n" % folder)
    probe_partial = SegmentTreeProbe(Input=target, Source=partial)
    # A NaN on the last rank's input: an error, and no output on any rank.
    bad = SegmentTreeProbe(Input=MPIMeshes.programmable("sectors-nan-last", 41, 2), Source=source)

    # Collective: every rank takes part in each update and fetch.
    source_pieces, target_pieces = pieces(source), pieces(target)
    probe_pieces, resample_pieces = pieces(probe), pieces(resample)
    first_piece, rank0_pieces = pieces(whole_source), pieces(probe_rank0)
    partial_pieces = pieces(probe_partial)
    if rank == 0:
        print("A warning about the array 'partial' above and an error about a non-finite "
              "input point on rank %d below are expected:" % (ranks - 1), flush=True)
    bad_pieces = pieces(bad)
    if rank != 0:
        return 0
    assert builtins.all(p.GetNumberOfPoints() == 0 for p in bad_pieces), \
        "bad input on one rank: %s points out" % [p.GetNumberOfPoints() for p in bad_pieces]
    mesh = first_piece[0]
    assert builtins.all(p.GetNumberOfCells() > 0 for p in source_pieces), "a source piece is empty"
    assert builtins.sum(p.GetNumberOfCells() for p in source_pieces) == mesh.GetNumberOfCells()
    total = builtins.sum(p.GetNumberOfPoints() for p in target_pieces)
    found = builtins.sum(MPIMeshes.check_probe(p, mesh, "probe rank %d" % r)
                         for r, p in enumerate(probe_pieces))
    assert found == total, "probe: %d of %d points found" % (found, total)
    misses = [MPIMeshes.local_misses(t, s) for t, s in zip(target_pieces, source_pieces)]
    assert builtins.sum(misses) > 0, "no point needs another rank: the exchange is not tested"

    # A serial probe on rank 0 with the plugin's own class: a plain Update()
    # asks for one piece, so the filter does not exchange points.
    serial_probe = SegmentTreeProbe(Input=target, Source=target).GetClientSideObject()
    serial_probe.SetInputDataObject(0, MPIMeshes.appended(target_pieces))
    serial_probe.SetInputDataObject(1, MPIMeshes.appended(source_pieces))
    serial_probe.Update()
    serial = serial_probe.GetOutputDataObject(0)
    distributed = MPIMeshes.appended(probe_pieces)
    MPIMeshes.same_values(distributed, serial, ["vtkValidPointMask", "f", "g"],
                          "distributed vs serial")
    g_distributed = distributed.GetPointData().GetArray("g")
    g_serial = serial.GetPointData().GetArray("g")
    identical = builtins.sum(1 for i in range(serial.GetNumberOfPoints())
                    if g_distributed.GetValue(i) == g_serial.GetValue(i))

    for r, p in enumerate(partial_pieces):
        assert p.GetPointData().GetArray("partial") is None, "rank %d sampled 'partial'" % r
        assert p.GetPointData().GetArray("f") is not None, "rank %d lacks f" % r
    for r, (p, s, z) in enumerate(zip(probe_pieces, resample_pieces, rank0_pieces)):
        MPIMeshes.check_probe(s, mesh, "resample rank %d" % r)
        MPIMeshes.same_values(s, p, ["f", "g"], "resample vs probe, rank %d" % r)
        MPIMeshes.check_probe(z, mesh, "source on rank 0, rank %d" % r)
        MPIMeshes.same_values(z, p, ["f", "g"], "source on rank 0 vs spread, rank %d" % r)
    print("MPI probe test passed on %d ranks: %d input points, all found; %s of them in no "
          "source cell of their own rank; g bit-identical to the serial probe at %d of %d "
          "points (the rest within 1e-12); Resample With Dataset (Segment Tree) and a source on "
          "rank 0 only agree; bad input on one rank stops all"
          % (ranks, total, "+".join(map(str, misses)), identical, total), flush=True)
    return 0


status = vtkIntArray()
status.SetNumberOfTuples(1)
try:
    status.SetValue(0, run())
except Exception:  # noqa: BLE001
    traceback.print_exc()
    if rank != 0:
        fail_everywhere("building or updating the pipeline")
    status.SetValue(0, 1)
# Every rank ends with rank 0's verdict.
controller.Broadcast(status, 0)
if status.GetValue(0) != 0:
    fail_everywhere("see the messages above")
