"""Triangle 1.6 (`triangle -pq30`) against the Advancing Front Mesher on the
unit square, in the same run. Not a test: nothing is asserted.

usage: pvpython compare_square.py <plugin> <Data dir> [triangles ...]   (default 1e6 1e7)

Triangle: the `triangle` program of Debian's triangle-bin (non-free), on a
.poly of the square with `-pq30a<A>NEP` (quality mesh, 30-degree bar, area
bound A in fixed notation since "e" is a switch, no output files), A chosen
so that the mesh has about the asked triangle count; its wall time includes starting the program and reading
four points. Ours: `AdvancingFrontMesher(...).UpdatePipeline()` in pvpython
with Target Size h chosen the same way, Number Of Threads 1 and 2. Wall times
with `time.perf_counter`; best of 3 below 2e6 triangles, one run above.
"""
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

from paraview.simple import *  # noqa: F401,F403

# Triangles per unit area: Triangle's mean triangle is about 0.63 of its area
# bound; the front's mesh of size h has about 2.31 / h^2 triangles.
TRIANGLE_MEAN_AREA = 0.63
FRONT_DENSITY = 2.31


def triangle_run(folder, count):
    area = 1.0 / (TRIANGLE_MEAN_AREA * count)
    poly = os.path.join(folder, "square.poly")
    with open(poly, "w") as f:
        f.write("4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n")
    start = time.perf_counter()
    out = subprocess.run(["triangle", "-pq30a%.15fNEP" % area, poly], capture_output=True, text=True,
                         check=True).stdout
    wall = time.perf_counter() - start
    triangles = int(re.search(r"Mesh triangles: (\d+)", out).group(1))
    return triangles, wall


def front_run(reader, count, threads):
    h = (FRONT_DENSITY / count) ** 0.5
    mesh = AdvancingFrontMesher(Input=reader, SizeArray=["POINTS", "None"], TargetSize=h,
                                NumberOfThreads=threads)
    start = time.perf_counter()
    mesh.UpdatePipeline()
    wall = time.perf_counter() - start
    triangles = mesh.GetDataInformation().GetNumberOfCells()
    Delete(mesh)
    return triangles, wall


def best(run, repeats):
    results = [run() for _ in range(repeats)]
    return min(results, key=lambda r: r[1])


def main():
    if shutil.which("triangle") is None:
        sys.exit("triangle not found: install Debian's triangle-bin (non-free component)")
    LoadPlugin(sys.argv[1], remote=False, ns=globals())
    reader = XMLPolyDataReader(FileName=[os.path.join(sys.argv[2], "square.vtp")])
    reader.UpdatePipeline()
    counts = [float(a) for a in sys.argv[3:]] or [1e6, 1e7]
    print("| triangles asked | mesher | triangles | time (s) | triangles/s | / Triangle |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        for count in counts:
            repeats = 3 if count < 2e6 else 1
            t_tri, w_tri = best(lambda: triangle_run(folder, int(count)), repeats)
            rate_tri = t_tri / w_tri
            print("| %.0e | Triangle 1.6 -pq30 | %d | %.2f | %.0f | 1.00 |" % (count, t_tri, w_tri, rate_tri),
                  flush=True)
            for threads in (1, 2):
                t, w = best(lambda: front_run(reader, count, threads), repeats)
                print("| %.0e | advancing front, %d thread%s | %d | %.2f | %.0f | %.2f |"
                      % (count, threads, "s" if threads > 1 else "", t, w, t / w, (t / w) / rate_tri),
                      flush=True)
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    print("Triangle's peak resident memory (largest run): %d KB" % peak)


main()
