"""An adaptive step's output as a hash of its points, cells and arrays, in
both modes, for fingerprints.sh.
usage: pvpython adaptive_fingerprint.py <plugin> <Data dir>"""
import hashlib
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager
from vtk.util.numpy_support import vtk_to_numpy

LoadPlugin(sys.argv[1], remote=False, ns=globals())
boundary = XMLPolyDataReader(FileName=[os.path.join(sys.argv[2], "contraction.vtp")])
mesh = AdvancingFrontMesher(Input=boundary)
solution = Calculator(Input=mesh, ResultArrayName="u", Function="tanh(4*(coordsX-8))")
for mode in ("Whole Domain", "Patches"):
    step = AdaptiveRemesh(Input=solution, SolutionArray=["POINTS", "u"], Mode=mode,
                          TargetNumberOfPoints=3000)
    step.UpdatePipeline()
    out = servermanager.Fetch(step)
    h = hashlib.sha256(vtk_to_numpy(out.GetPoints().GetData()).tobytes())
    h.update(vtk_to_numpy(out.GetCells().GetConnectivityArray()).tobytes())
    for data in (out.GetPointData(), out.GetCellData()):
        for a in range(data.GetNumberOfArrays()):
            h.update(vtk_to_numpy(data.GetArray(a)).tobytes())
    print("adaptive %s %d %s" % (mode.replace(" ", ""), out.GetNumberOfPoints(), h.hexdigest()[:16]))
