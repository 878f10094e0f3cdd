"""pvpython test: Segment Tree Probe between two meshes, and Resample With
Dataset with the Segment Tree cell locator.

usage: pvpython --force-offscreen-rendering TestSegmentTreeProbe.py <plugin> <Data dir>
"""
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

plugin, data = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=False, ns=globals())

boundary = XMLPolyDataReader(FileName=[os.path.join(data, "square_holes.vtp")])
old = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"], TargetSize=0.03)
new = AdvancingFrontMesher(Input=boundary, SizeArray=["POINTS", "None"], TargetSize=0.02)
# A linear field on the old mesh: interpolation must reproduce it exactly.
field = Calculator(Input=old, ResultArrayName="f", Function="3*coordsX - 2*coordsY + 1")


def check(result, label):
    mesh = servermanager.Fetch(result)
    f = mesh.GetPointData().GetArray("f")
    mask = mesh.GetPointData().GetArray("vtkValidPointMask")
    assert f is not None and mask is not None, label + ": arrays missing"
    found = 0
    for i in range(mesh.GetNumberOfPoints()):
        if mask.GetTuple1(i) != 1:
            continue
        found += 1
        x, y, _ = mesh.GetPoint(i)
        expected = 3 * x - 2 * y + 1
        assert abs(f.GetTuple1(i) - expected) < 1e-9 * max(1.0, abs(expected)), (label, i)
    # Both meshes cover the same domain: every point is found.
    assert found == mesh.GetNumberOfPoints(), "%s: %d of %d found" % (label, found, mesh.GetNumberOfPoints())
    return found


n1 = check(SegmentTreeProbe(Input=new, Source=field), "SegmentTreeProbe")

resample = ResampleWithDataset(SourceDataArrays=field, DestinationMesh=new)
resample.CellLocator = "Segment Tree"
n2 = check(resample, "ResampleWithDataset")
# The locator's own property, from the XML: without the last-cell walk the
# answers are the same.
assert resample.CellLocator.UseLastCellHint == 1
resample.CellLocator.UseLastCellHint = 0
assert check(resample, "ResampleWithDataset without the hint") == n2

# Points outside the source get NaN from the probe, never a silent zero.
outside = Transform(Input=new)
outside.Transform.Translate = [0.5, 0.0, 0.0]
shifted = servermanager.Fetch(SegmentTreeProbe(Input=outside, Source=field))
values = shifted.GetPointData().GetArray("f")
mask = shifted.GetPointData().GetArray("vtkValidPointMask")
misses = [i for i in range(shifted.GetNumberOfPoints()) if mask.GetTuple1(i) == 0]
assert misses, "a shifted mesh must stick out of the source"
assert all(math.isnan(values.GetTuple1(i)) for i in misses), "misses must be NaN"
print("pvpython probe test passed: %d and %d points, %d misses as NaN" % (n1, n2, len(misses)))
