"""Writes the uniform L-shape mesh of Examples/Python/lshape_convergence.py
(the plugin's mesher, one size everywhere) as a FreeFEM .msh file, every
boundary edge labelled 1, so lshape_adapt.edp -check can measure its error
routine on the very mesh whose error the example prints.

usage: pvpython --force-offscreen-rendering write_lshape_msh.py <plugin>
           <out.msh> [size (0.05)]
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)),
                                "..", "..", "..", "Examples", "Python"))
import lshape_convergence as example  # noqa: E402
from paraview.simple import LoadPlugin  # noqa: E402


def write_msh(path, points, triangles):
    p = points[triangles]
    twice_area = ((p[:, 1, 0] - p[:, 0, 0]) * (p[:, 2, 1] - p[:, 0, 1])
                  - (p[:, 1, 1] - p[:, 0, 1]) * (p[:, 2, 0] - p[:, 0, 0]))
    triangles = np.where((twice_area < 0)[:, None], triangles[:, [0, 2, 1]], triangles)
    edges = np.sort(triangles[:, [[0, 1], [1, 2], [2, 0]]].reshape(-1, 2), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = unique[counts == 1]
    on_boundary = np.zeros(len(points), dtype=int)
    on_boundary[boundary.ravel()] = 1
    with open(path, "w") as f:
        f.write("%d %d %d\n" % (len(points), len(triangles), len(boundary)))
        for (x, y), label in zip(points, on_boundary):
            f.write("%.17g %.17g %d\n" % (x, y, label))
        for a, b, c in triangles + 1:
            f.write("%d %d %d 0\n" % (a, b, c))
        for a, b in boundary + 1:
            f.write("%d %d 1\n" % (a, b))


def main():
    plugin, out = sys.argv[1], sys.argv[2]
    size = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    LoadPlugin(plugin, remote=False, ns=vars(example))
    boundary = example.polygon_source(example.CORNERS, example.COARSE_SIZE)
    grid = example.uniform_mesh(boundary, size)
    points, triangles = example.mesh_arrays(grid)
    uh = example.solve_laplace(points, triangles, example.exact_u)
    error = example.h1_error(points, triangles, uh, example.exact_gradient)
    write_msh(out, points, triangles)
    print("%s: %d nodes, |e|_1 = %.6g (the example's routine)" % (out, len(points), error))


if __name__ == "__main__":
    main()
