"""The smallest angle (degrees) and the mean 2r/R of the triangles of a
FreeFEM .msh file, by the same formulas as BenchAdaptiveStep's, printed as
"min_angle=<degrees> mean_quality=<2r/R>".

usage: python3 mesh_quality.py <mesh.msh>   (needs numpy)
"""
import sys

import numpy as np


def main():
    with open(sys.argv[1]) as f:
        nv, nt, _ = (int(w) for w in f.readline().split())
        lines = f.readlines()
    points = np.array([line.split()[:2] for line in lines[:nv]], dtype=float)
    triangles = np.array([line.split()[:3] for line in lines[nv:nv + nt]], dtype=np.int64) - 1
    p = points[triangles]
    side = np.stack([np.linalg.norm(p[:, (i + 1) % 3] - p[:, (i + 2) % 3], axis=1)
                     for i in range(3)], axis=1)
    e1, e2 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    s = 0.5 * side.sum(axis=1)
    quality = 8.0 * area ** 2 / (s * side.prod(axis=1))
    angles = []
    for i in range(3):
        a, b, c = side[:, i], side[:, (i + 1) % 3], side[:, (i + 2) % 3]
        angles.append(np.degrees(np.arccos(np.clip((b * b + c * c - a * a) / (2 * b * c),
                                                   -1.0, 1.0))))
    print("min_angle=%.3f mean_quality=%.5f" % (np.min(angles), quality.mean()))


if __name__ == "__main__":
    main()
