#!/usr/bin/env python3
"""Writes the boundary geometries in Data/ (plain Python, no VTK needed).

Each .vtp holds closed loops as polylines (first point repeated at the end),
optional open polylines (constraints) and a "MeshSize" point array when the
geometry is graded by vertex sizes. Run from anywhere: files go next to this
script.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write_vtp(name, loops, sizes=None, lines=()):
    """loops, lines: lists of [(x, y), ...]; sizes: parallel lists or None."""
    points, conn, offsets, point_sizes = [], [], [], []
    for k, loop in enumerate(list(loops) + list(lines)):
        start = len(points)
        points.extend(loop)
        if sizes is not None:
            point_sizes.extend(sizes[k])
        ids = list(range(start, start + len(loop)))
        if k < len(loops):
            ids.append(start)  # closed
        conn.extend(ids)
        offsets.append(len(conn))
    with open(os.path.join(HERE, name), "w") as f:
        f.write('<?xml version="1.0"?>\n')
        f.write('<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">\n')
        f.write('<PolyData>\n')
        f.write('<Piece NumberOfPoints="%d" NumberOfLines="%d">\n' % (len(points), len(offsets)))
        f.write('<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">\n')
        for x, y in points:
            f.write("%.17g %.17g 0\n" % (x, y))
        f.write('</DataArray></Points>\n')
        if sizes is not None:
            f.write('<PointData Scalars="MeshSize">'
                    '<DataArray type="Float64" Name="MeshSize" format="ascii">\n')
            f.write("\n".join("%.17g" % h for h in point_sizes))
            f.write('\n</DataArray></PointData>\n')
        f.write('<Lines><DataArray type="Int64" Name="connectivity" format="ascii">\n')
        f.write(" ".join(str(i) for i in conn))
        f.write('\n</DataArray><DataArray type="Int64" Name="offsets" format="ascii">\n')
        f.write(" ".join(str(i) for i in offsets))
        f.write('\n</DataArray></Lines>\n')
        f.write('</Piece></PolyData></VTKFile>\n')


def circle(cx, cy, r, n, clockwise=False):
    pts = [(cx + r * math.cos(2 * math.pi * i / n), cy + r * math.sin(2 * math.pi * i / n))
           for i in range(n)]
    return pts[::-1] if clockwise else pts


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def naca0012(n):
    """Closed NACA 0012 section of chord 1, n points, sharp trailing edge."""
    pts = []
    for i in range(n):
        beta = 2 * math.pi * i / n
        x = 0.5 * (1 + math.cos(beta))  # cosine spacing, 1 -> 0 -> 1
        t = 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2
                   + 0.2843 * x ** 3 - 0.1036 * x ** 4)
        y = t if i <= n // 2 else -t
        if i == n // 2:
            y = 0.0
        pts.append((x, y))
    return pts


def main():
    write_vtp("square.vtp", [rect(0, 0, 1, 1)])
    write_vtp("circle.vtp", [circle(0, 0, 1, 96)])
    write_vtp("square_holes.vtp", [rect(0, 0, 1, 1), circle(0.3, 0.3, 0.12, 40),
                                   circle(0.7, 0.3, 0.1, 36), rect(0.25, 0.6, 0.75, 0.8)])
    write_vtp("lshape.vtp", [[(0, 0), (1, 0), (1, 0.4), (0.4, 0.4), (0.4, 1), (0, 1)]])
    comb = [(0, 0), (1, 0), (1, 0.5)]
    for k in range(4):  # four slots of width 0.04 reaching down from the top
        x = 0.8 - 0.2 * k
        comb += [(x + 0.02, 0.5), (x + 0.02, 0.1), (x - 0.02, 0.1), (x - 0.02, 0.5)]
    comb += [(0, 0.5)]
    write_vtp("comb.vtp", [comb], sizes=[[0.05, 0.05, 0.05] + [0.02] * 16 + [0.05]])
    # The paper's 4:1 contraction (Fig. 9): a channel of half-width 4 narrowing
    # to 1, fine near the re-entrant corner.
    contraction = [(0, 0), (20, 0), (20, 1), (10, 1), (10, 4), (0, 4)]
    write_vtp("contraction.vtp", [contraction], sizes=[[0.5, 0.3, 0.3, 0.05, 0.4, 0.6]])
    # A letter "P": an outer outline with a hole in its bowl.
    letter = [(0, 0), (0.25, 0), (0.25, 0.4), (0.55, 0.4), (0.7, 0.47), (0.78, 0.6),
              (0.78, 0.8), (0.7, 0.93), (0.55, 1.0), (0, 1.0)]
    bowl = [(0.25, 0.55), (0.5, 0.55), (0.58, 0.62), (0.58, 0.78), (0.5, 0.85), (0.25, 0.85)]
    write_vtp("letter.vtp", [letter, bowl])
    # NACA 0012 in a far-field box: airfoil size 0.002, far field 0.4 (ratio 200).
    foil = naca0012(200)
    box = rect(-5, -5, 6, 5)
    write_vtp("naca0012.vtp", [box, foil], sizes=[[0.4] * 4, [0.002] * len(foil)])
    # The same square with holes as a Triangle .poly file.
    with open(os.path.join(HERE, "square_hole.poly"), "w") as f:
        outer = rect(0, 0, 1, 1)
        hole = rect(0.4, 0.4, 0.6, 0.6)
        f.write("# unit square with a square hole, first attribute = MeshSize\n")
        f.write("8 2 1 1\n")
        for i, (x, y) in enumerate(outer + hole):
            f.write("%d %g %g %g %d\n" % (i + 1, x, y, 0.05 if i < 4 else 0.02, 1 if i < 4 else 2))
        f.write("8 1\n")
        for i in range(4):
            f.write("%d %d %d 1\n" % (i + 1, i + 1, (i + 1) % 4 + 1))
        for i in range(4):
            f.write("%d %d %d 2\n" % (i + 5, i + 5, (i + 1) % 4 + 5))
        f.write("1\n1 0.5 0.5\n")


if __name__ == "__main__":
    main()
