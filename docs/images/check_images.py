"""Checks that PNG files exist and show something: at least 600 pixels wide,
at least 16 colours, and no single colour over 97% of the pixels (a blank
render, a black window or a lone background fails). With --manifest, also
that the numbers in the committed pictures' labels (the committed images.csv)
are those of the fresh render (<dir>/images.csv): a committed picture that
the code no longer makes fails, named with both numbers.

    pvpython check_images.py [--manifest <committed images.csv>] <dir> <name.png>...
"""
import csv
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def read_manifest(path):
    """{(picture, label): value} of an images.csv written by make_images.py."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {(row["picture"], row["label"]): row["value"] for row in rows}


def compare_manifests(committed_path, fresh_path):
    if not os.path.isfile(committed_path):
        return ["%s: missing (docs/images/make_all.sh writes it)" % committed_path]
    if not os.path.isfile(fresh_path):
        return ["%s: not written by make_images.py" % fresh_path]
    committed, fresh = read_manifest(committed_path), read_manifest(fresh_path)
    failures = []
    for key in sorted(set(committed) | set(fresh)):
        picture, label = key
        old, new = committed.get(key), fresh.get(key)
        if old == new:
            continue
        failures.append("%s: the committed picture shows %s %s (%s) but the current code"
                        " gives %s (%s); remake the pictures with docs/images/make_all.sh"
                        % (os.path.join(os.path.dirname(committed_path), picture),
                           old if old is not None else "no", label, committed_path,
                           new if new is not None else "none", fresh_path))
    print("%s: %d label numbers compared with %s" % (committed_path, len(committed), fresh_path))
    return failures


args = sys.argv[1:]
committed_manifest = None
if args[:1] == ["--manifest"]:
    committed_manifest, args = args[1], args[2:]
folder, names = args[0], args[1:]
failures = []
if committed_manifest:
    failures += compare_manifests(committed_manifest, os.path.join(folder, "images.csv"))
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
