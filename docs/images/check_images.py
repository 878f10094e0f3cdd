"""Checks that PNG files exist and show something: at least 600 pixels wide,
at least 16 colours, and no single colour over 97% of the pixels (a blank
render, a black window or a lone background fails).

    pvpython check_images.py <dir> <name.png>...
"""
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

folder, names = sys.argv[1], sys.argv[2:]
failures = []
for name in names:
    path = os.path.join(folder, name)
    if not os.path.isfile(path):
        failures.append("%s: not written" % path)
        continue
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or width < 600:
        failures.append("%s: unreadable or narrow (%d x %d)" % (path, width, height))
        continue
    pixels = vtk_to_numpy(scalars).reshape(width * height, -1).astype(numpy.uint32)
    codes = numpy.zeros(width * height, dtype=numpy.uint32)
    for channel in range(min(3, pixels.shape[1])):  # grey, grey + alpha, RGB, RGBA
        codes = (codes << 8) | pixels[:, channel]
    _, counts = numpy.unique(codes, return_counts=True)
    top = counts.max() / float(len(codes))
    print("%s: %d x %d, %d colours, commonest %.1f%%, %d bytes"
          % (name, width, height, len(counts), 100 * top, os.path.getsize(path)))
    if len(counts) < 16 or top > 0.97:
        failures.append("%s: blank (%d colours, one covers %.1f%%)"
                        % (path, len(counts), 100 * top))
for failure in failures:
    print(failure, file=sys.stderr)
sys.exit(1 if failures else 0)
