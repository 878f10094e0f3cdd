"""Measures the Advancing Front Mesher under MPI: the wall time of its update
on K ranks (each meshing its own parts) against the same update on one rank.
Not a test (nothing is asserted); the times go to docs/parallel.md.

usage: mpirun -np K pvbatch --symmetric MPIMesherTiming.py <plugin> <Data dir> [target_size threads repeats]

The unit square (Data/square.vtp) at a uniform Target Size (default 0.0015,
about 1e6 triangles) with Number Of Threads per rank (default 1). Each update
runs between barriers, `repeats` times (default 3) on a fresh filter; the
median wall time of rank 0 and every rank's CPU time of its last update are
printed, with the triangles of each rank.
"""
import os
import statistics
import sys
import time

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkParallelCore import vtkMultiProcessController

controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def main():
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    size, threads, repeats = 0.0015, 1, 3
    if len(sys.argv) > 5:
        size, threads, repeats = float(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
    reader = XMLPolyDataReader(FileName=[os.path.join(sys.argv[2], "square.vtp")])
    reader.UpdatePipeline()
    walls = []
    for _ in range(repeats):
        mesh = AdvancingFrontMesher(Input=reader, SizeArray=["POINTS", "None"], TargetSize=size,
                                    NumberOfThreads=threads)
        controller.Barrier()
        wall, cpu = time.perf_counter(), time.process_time()
        mesh.UpdatePipeline()
        cpu = time.process_time() - cpu
        controller.Barrier()
        walls.append(time.perf_counter() - wall)
        cells = mesh.GetClientSideObject().GetOutputDataObject(0).GetNumberOfCells()
        Delete(mesh)
    total = mesh_cells = cells
    print("rank %d of %d: %d triangles, last update %.2f s CPU" % (rank, ranks, mesh_cells, cpu), flush=True)
    controller.Barrier()
    if rank == 0:
        print("RESULT ranks=%d threads=%d target=%g median_wall=%.3f s (walls %s)"
              % (ranks, threads, size, statistics.median(walls), ["%.2f" % w for w in walls]),
              flush=True)
    return total


main()
