#!/usr/bin/env python3
"""Plots and schematics of docs/images (matplotlib, no ParaView).

    python3 make_figures.py [output dir]

Reads bench_mesher.csv and bench_locator.csv next to this script (the
README's benchmark tables) and writes bench_mesher.png, bench_locator.png,
front_trees.png and segment_tree.png into the output folder (by default
this script's folder).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as mpatches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

DPI = 100  # figures are sized in inches at this resolution: 10 in = 1000 px


def read_csv(path):
    """Rows of a CSV whose leading '#' lines are comments; returns (comments, rows)."""
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    comments = [l[1:].strip() for l in lines if l.startswith("#")]
    rows = list(csv.DictReader(l for l in lines if not l.startswith("#")))
    return comments, rows


def machine_of(comments):
    for c in comments:
        if c.startswith("machine:"):
            return c[len("machine:"):].strip()
    return ""


# --------------------------------------------------------------------------
# Benchmarks


HERE = os.path.dirname(os.path.abspath(__file__))


def plot_mesher(folder):
    comments, rows = read_csv(os.path.join(HERE, "bench_mesher.csv"))
    styles = {
        "advancing front": dict(color="tab:red", marker="o", lw=2.2),
        "front alone (no post-pass)": dict(color="tab:red", marker="o", ls="--", lw=1.2,
                                           mfc="white"),
        "Gmsh Frontal-Delaunay": dict(color="tab:blue", marker="s", lw=1.8),
        "Gmsh Delaunay": dict(color="tab:green", marker="^", lw=1.8),
    }
    fig, ax = plt.subplots(figsize=(10, 5.6), dpi=DPI)
    for mesher, style in styles.items():
        pts = [(int(r["triangles"]), int(r["triangles_per_s"])) for r in rows
               if r["mesher"] == mesher and r["case"].startswith("square")]
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], label=mesher + " (unit square)",
                ms=7, **style)
    # The front's rate over each Gmsh algorithm's at the largest square.
    largest = max((r for r in rows if r["case"].startswith("square")),
                  key=lambda r: int(r["triangles"]))["case"]
    rate = {r["mesher"]: int(r["triangles_per_s"]) for r in rows if r["case"] == largest}
    for r in rows:
        if r["case"] == largest and r["mesher"].startswith("Gmsh"):
            ax.annotate("front %.1fx" % (rate["advancing front"] / rate[r["mesher"]]),
                        (int(r["triangles"]), int(r["triangles_per_s"])), xytext=(-12, 0),
                        textcoords="offset points", ha="right", va="center", fontsize=9,
                        color=styles[r["mesher"]]["color"])
    # The graded and perforated cases as single points of the same colours.
    others = {"4:1 contraction, graded": "*", "perforated plate, 20 x 20 holes": "P"}
    for case, marker in others.items():
        for r in rows:
            if r["case"] != case or r["mesher"] not in styles:
                continue
            st = styles[r["mesher"]]
            ax.plot(int(r["triangles"]), int(r["triangles_per_s"]), ls="none", marker=marker,
                    ms=13, color=st["color"], mec="black", mew=0.6,
                    mfc="white" if r["mesher"].startswith("front alone") else st["color"])
        ax.plot([], [], ls="none", marker=marker, ms=11, color="grey", mec="black", mew=0.6,
                label=case)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_yticks([1e4, 2e4, 5e4, 1e5, 2e5, 5e5, 1e6])
    ax.set_ylim(1.2e4, 7e5)
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(kilo))
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("triangles N")
    ax.set_ylabel("triangles per second (one thread)")
    ax.set_title("Mesher throughput: advancing front against Gmsh 4.8")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9, loc="lower left", ncol=2)
    fig.text(0.01, 0.01, machine_of(comments), fontsize=8, color="0.35")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(os.path.join(folder, "bench_mesher.png"))
    plt.close(fig)


def kilo(v, _pos=None):
    v = float(v)
    if v >= 1e6:
        return "%gM" % (v / 1e6)
    if v >= 1e3:
        return "%gk" % (v / 1e3)
    return "%g" % v


def plot_locator(folder):
    comments, rows = read_csv(os.path.join(HERE, "bench_locator.csv"))
    locators = ["segment tree", "vtkStaticCellLocator", "vtkCellTreeLocator", "vtkCellLocator",
                "brute force"]
    colors = ["tab:red", "tab:blue", "tab:green", "tab:purple", "0.5"]
    markers = ["o", "s", "^", "D", "x"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 5.2), dpi=DPI,
                                      gridspec_kw=dict(width_ratios=[1, 1.25]))

    # Left: uniform triangle grids of growing size, random and probe-order points.
    for loc, c, m in zip(locators, colors, markers):
        pts = sorted((int(r["cells"]), int(r["random_1t"]), int(r["probe_1t"])) for r in rows
                     if r["locator"] == loc and r["mesh"].startswith("uniform"))
        left.plot([p[0] for p in pts], [p[1] for p in pts], color=c, marker=m, lw=1.8, label=loc)
        left.plot([p[0] for p in pts], [p[2] for p in pts], color=c, marker=m, lw=1, ls=":",
                  mfc="white")
    left.plot([], [], color="k", lw=1.8, label="random points")
    left.plot([], [], color="k", lw=1, ls=":", label="probe order")
    left.set_xscale("log")
    left.set_yscale("log")
    left.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(kilo))
    left.set_xlabel("cells (uniform triangle grid)")
    left.set_ylabel("queries per second (one thread)")
    left.set_title("Uniform meshes")
    left.grid(True, which="both", alpha=0.3)
    left.legend(fontsize=8, loc="lower left")

    # Right: the graded meshes of about 1e6 cells, points like the mesh.
    meshes = ["uniform 999698", "graded", "graded h~r", "x^4 y^4"]
    names = ["uniform", "graded\n(gradation 1.25)", "graded h~r\n(1000:1, corner)",
             "x^4 y^4 grid"]
    width = 0.8 / (len(locators) - 1)
    for k, (loc, c) in enumerate(zip(locators[:-1], colors)):
        vals = []
        for mesh in meshes:
            vals.append(next(int(r["like_mesh_1t"]) for r in rows
                             if r["mesh"] == mesh and r["locator"] == loc))
        xs = [i + (k - 1.5) * width for i in range(len(meshes))]
        right.bar(xs, vals, width, color=c, label=loc)
        for x, v in zip(xs, vals):
            right.text(x, v * 1.08, kilo(v), ha="center", va="bottom", fontsize=7, rotation=90)
    right.set_yscale("log")
    right.set_ylim(1e3, 2e7)
    right.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(kilo))
    right.set_xticks(range(len(meshes)))
    right.set_xticklabels(names, fontsize=9)
    right.set_ylabel("queries per second (one thread)")
    right.set_title("About 1e6 triangles, points distributed like the mesh")
    right.grid(True, axis="y", which="both", alpha=0.3)
    right.legend(fontsize=8, loc="upper center", ncol=2)
    fig.suptitle("Point location: the segment tree against VTK's cell locators (FindCell)")
    fig.text(0.01, 0.01, machine_of(comments), fontsize=8, color="0.35")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(os.path.join(folder, "bench_locator.png"))
    plt.close(fig)


# --------------------------------------------------------------------------
# Schematics


def balanced(keys):
    """A balanced binary search tree over sorted (key, label) pairs: (node, left, right)."""
    if not keys:
        return None
    mid = len(keys) // 2
    return (keys[mid], balanced(keys[:mid]), balanced(keys[mid + 1:]))


def layout(tree, depth=0, counter=None, out=None):
    """In-order x positions and depths of the nodes of `tree`."""
    if counter is None:
        counter, out = [0], []
    if tree is None:
        return out
    node, left, right = tree
    layout(left, depth + 1, counter, out)
    out.append((node, counter[0], depth, left[0] if left else None, right[0] if right else None))
    counter[0] += 1
    layout(right, depth + 1, counter, out)
    return out


def draw_tree(ax, tree, fmt, highlight, hl_color, both, title):
    nodes = layout(tree)
    pos = {n[0]: (n[1], -n[2]) for n in nodes}
    for node, x, d, l, r in nodes:
        for child in (l, r):
            if child is not None:
                ax.plot([x, pos[child][0]], [-d, pos[child][1]], color="0.4", lw=1, zorder=1)
    for node, x, d, _l, _r in nodes:
        label = node[1]
        face = "white"
        if label in both:
            face = "tab:red"
        elif label in highlight:
            face = hl_color
        ax.add_patch(mpatches.FancyBboxPatch((x - 0.46, -d - 0.36), 0.92, 0.72,
                                             boxstyle="round,pad=0.02,rounding_size=0.25",
                                             fc=face, ec="black", lw=1, zorder=2))
        ax.text(x, -d + 0.13, label, ha="center", va="center", fontsize=11, weight="bold",
                color="white" if face == "tab:red" else "black", zorder=3)
        ax.text(x, -d - 0.18, fmt % node[0], ha="center", va="center", fontsize=8,
                color="white" if face == "tab:red" else "0.2", zorder=3)
    ax.set_xlim(-0.7, len(nodes) - 0.3)
    depth = max(n[2] for n in nodes)
    ax.set_ylim(-depth - 0.5, 0.5)
    ax.set_title(title, fontsize=10)
    ax.axis("off")


def front_trees(folder):
    # A front: an open chain of faces of a mesh growing from the bottom wall
    # (the mesh lies below it; the domain still to mesh above).
    pts = [(0.0, 0.4), (0.9, 0.55), (1.8, 0.35), (2.6, 1.1), (3.3, 1.9), (4.3, 2.0),
           (5.1, 1.3), (6.0, 0.8), (6.8, 1.6), (7.4, 2.6), (8.3, 2.9), (9.2, 2.4)]
    labels = "abcdefghijk"
    faces = []
    for i in range(len(pts) - 1):
        (x0, y0), (x1, y1) = pts[i], pts[i + 1]
        faces.append((labels[i], (x0, y0), (x1, y1), ((x0 + x1) / 2, (y0 + y1) / 2)))
    box = (2.4, 6.3, 1.25, 2.25)  # x0, x1, y0, y1 of the range around an ideal point
    in_x = {f[0] for f in faces if box[0] <= f[3][0] <= box[1]}
    in_y = {f[0] for f in faces if box[2] <= f[3][1] <= box[3]}
    both = in_x & in_y

    fig = plt.figure(figsize=(10, 7.0), dpi=DPI)
    ax = fig.add_axes([0.04, 0.43, 0.92, 0.51])
    xmin, xmax, ymin, ymax = -0.3, 9.6, -0.2, 3.4
    ax.add_patch(mpatches.Rectangle((box[0], ymin), box[1] - box[0], ymax - ymin,
                                    fc="tab:blue", alpha=0.12, ec="none"))
    ax.add_patch(mpatches.Rectangle((xmin, box[2]), xmax - xmin, box[3] - box[2],
                                    fc="tab:orange", alpha=0.15, ec="none"))
    ax.add_patch(mpatches.Rectangle((box[0], box[2]), box[1] - box[0], box[3] - box[2],
                                    fc="none", ec="tab:red", lw=2, ls="--"))
    ax.text(box[0] + 0.05, ymax - 0.12, "x slab  %.2f <= x <= %.2f" % box[:2], color="tab:blue",
            fontsize=9, va="top")
    ax.text(xmax - 0.05, box[3] - 0.05, "y slab  %.2f <= y <= %.2f" % box[2:], color="tab:orange",
            fontsize=9, ha="right", va="top")
    ax.text((box[0] + box[1]) / 2, box[3] + 0.05, "range query box", color="tab:red",
            fontsize=9, ha="center", va="bottom")
    ideal = ((box[0] + box[1]) / 2, (box[2] + box[3]) / 2)
    ax.plot(*ideal, marker="+", ms=12, color="tab:red", mew=2)
    ax.text(ideal[0], ideal[1] - 0.12, "ideal point", color="tab:red", fontsize=8, ha="center",
            va="top")
    # The meshed region below the front, as a light fill.
    ax.fill([p[0] for p in pts] + [pts[-1][0], pts[0][0]],
            [p[1] for p in pts] + [ymin, ymin], color="0.92", zorder=0)
    ax.text(0.5, 0.05, "meshed", color="0.5", fontsize=9)
    ax.text(0.3, 2.9, "to be meshed", color="0.5", fontsize=9)
    for name, p0, p1, m in faces:
        ax.annotate("", xy=p1, xytext=p0,
                    arrowprops=dict(arrowstyle="-|>", color="black", lw=1.6, mutation_scale=12))
        color = ("tab:red" if name in both else "tab:blue" if name in in_x
                 else "tab:orange" if name in in_y else "0.6")
        ax.plot(*m, "o", ms=8, color=color, mec="black", zorder=4)
        ax.text(m[0] - 0.12, m[1] + 0.12, name, fontsize=11, weight="bold", ha="right")
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "k.", ms=5)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title("Front faces (arrows), their mid-points (dots) and one range query", fontsize=11)

    keys_x = sorted((f[3][0], f[0]) for f in faces)
    keys_y = sorted((f[3][1], f[0]) for f in faces)
    tx = fig.add_axes([0.02, 0.10, 0.47, 0.28])
    ty = fig.add_axes([0.51, 0.10, 0.47, 0.28])
    draw_tree(tx, balanced(keys_x), "%.2f", in_x, "tab:blue", both,
              "balanced tree keyed on mid-point x: x slab {%s}" % ", ".join(sorted(in_x)))
    draw_tree(ty, balanced(keys_y), "%.2f", in_y, "tab:orange", both,
              "balanced tree keyed on mid-point y: y slab {%s}" % ", ".join(sorted(in_y)))
    fig.text(0.5, 0.015,
             "range answer = x slab  \u2229  y slab = {%s}  (red)\nthe mesher walks the shorter "
             "slab and keeps the faces whose other coordinate (kept in each node) is in range"
             % ", ".join(sorted(both)),
             ha="center", fontsize=10)
    fig.savefig(os.path.join(folder, "front_trees.png"))
    plt.close(fig)


def segment_tree(folder):
    # Four triangles; their boxes' x ends give the ranks of the x tree.
    tris = {
        "A": [(0.5, 2.2), (3.0, 1.6), (1.6, 4.0)],
        "B": [(2.2, 3.2), (5.6, 2.9), (4.1, 5.3)],
        "C": [(0.9, 0.4), (4.3, 0.8), (2.5, 2.5)],
        "D": [(4.8, 0.5), (6.8, 1.2), (6.2, 3.9)],
    }
    colors = {"A": "tab:blue", "B": "tab:green", "C": "tab:orange", "D": "tab:purple"}
    boxes = {k: (min(p[0] for p in v), max(p[0] for p in v), min(p[1] for p in v),
                 max(p[1] for p in v)) for k, v in tris.items()}
    xs = sorted({b[0] for b in boxes.values()} | {b[1] for b in boxes.values()})
    rank = {x: i for i, x in enumerate(xs)}

    # Skeleton: node over rank interval [lo, hi]; leaves are elementary intervals.
    def build(lo, hi):
        node = {"lo": lo, "hi": hi, "items": [], "children": []}
        if hi - lo > 1:
            mid = (lo + hi) // 2
            node["children"] = [build(lo, mid), build(mid, hi)]
        return node

    def insert(node, name, a, b):
        if a <= node["lo"] and node["hi"] <= b:
            node["items"].append(name)
            return
        for child in node["children"]:
            if a < child["hi"] and child["lo"] < b:
                insert(child, name, a, b)

    root = build(0, len(xs) - 1)
    for name, b in sorted(boxes.items()):
        insert(root, name, rank[b[0]], rank[b[1]])

    query = (2.7, 3.3)
    path = []
    node = root
    while True:
        path.append(node)
        if not node["children"]:
            break
        split = xs[node["children"][0]["hi"]]
        node = node["children"][0] if query[0] <= split else node["children"][1]
    candidates = [n for p in path for n in p["items"]
                  if boxes[n][2] <= query[1] <= boxes[n][3]]

    def inside(p, tri):
        def cross(a, b, c):
            return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        s = [cross(tri[i], tri[(i + 1) % 3], p) for i in range(3)]
        return all(v >= 0 for v in s) or all(v <= 0 for v in s)

    found = [n for n in candidates if inside(query, tris[n])]

    fig = plt.figure(figsize=(10, 8.6), dpi=DPI)
    ax = fig.add_axes([0.06, 0.47, 0.88, 0.48])
    for name, tri in tris.items():
        c = colors[name]
        ax.add_patch(mpatches.Polygon(tri, closed=True, fc=c, alpha=0.35, ec=c, lw=2))
        b = boxes[name]
        ax.add_patch(mpatches.Rectangle((b[0], b[2]), b[1] - b[0], b[3] - b[2], fc="none", ec=c,
                                        lw=1.3, ls="--"))
        cx = sum(p[0] for p in tri) / 3
        cy = sum(p[1] for p in tri) / 3
        ax.text(cx, cy, name, fontsize=14, weight="bold", ha="center", va="center", color=c)
    for x in xs:
        ax.axvline(x, color="0.75", lw=0.8, zorder=0)
        ax.text(x, -0.35, "%d" % rank[x], ha="center", va="top", fontsize=9, color="0.3")
    ax.text(xs[0] - 0.45, -0.35, "x rank", ha="right", va="top", fontsize=9, color="0.3")
    ax.plot(*query, marker="*", ms=16, color="red", mec="black", zorder=5)
    ax.text(query[0] + 0.12, query[1] + 0.1, "query point", fontsize=9, color="red")
    ax.set_xlim(xs[0] - 0.5, xs[-1] + 0.5)
    ax.set_ylim(-0.8, 5.6)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title("Triangles, their bounding boxes (dashed) and the ranks of the boxes' x ends",
                 fontsize=11)

    tree_ax = fig.add_axes([0.02, 0.07, 0.96, 0.36])
    leaves = []

    def place(node, depth):
        if not node["children"]:
            node["x"] = len(leaves)
            leaves.append(node)
        else:
            for child in node["children"]:
                place(child, depth + 1)
            node["x"] = sum(c["x"] for c in node["children"]) / 2
        node["y"] = -1.45 * depth

    place(root, 0)
    on_path = {id(p) for p in path}

    def draw(node):
        for child in node["children"]:
            hot = id(child) in on_path and id(node) in on_path
            tree_ax.plot([node["x"], child["x"]], [node["y"], child["y"]],
                         color="red" if hot else "0.4", lw=2.2 if hot else 1, zorder=1)
            draw(child)
        hot = id(node) in on_path
        tree_ax.add_patch(mpatches.Ellipse((node["x"], node["y"]), 0.95, 0.42,
                                           fc="mistyrose" if hot else "white",
                                           ec="red" if hot else "black", lw=2 if hot else 1,
                                           zorder=2))
        tree_ax.text(node["x"], node["y"], "[%d,%d]" % (node["lo"], node["hi"]), ha="center",
                     va="center", fontsize=9, zorder=3)
        if node["items"]:
            text = "  ".join("%s: y %.1f..%.1f" % (n, boxes[n][2], boxes[n][3])
                             for n in node["items"])
            tree_ax.text(node["x"], node["y"] - 0.3, "y list\n" + text.replace("  ", "\n"),
                         ha="center", va="top", fontsize=8,
                         bbox=dict(boxstyle="round,pad=0.25", fc="lightyellow",
                                   ec="red" if hot else "0.5"), zorder=3)

    draw(root)
    depth = -min(n["y"] for n in leaves)
    tree_ax.set_xlim(-0.7, len(leaves) - 0.3)
    tree_ax.set_ylim(-depth - 1.0, 0.4)
    tree_ax.axis("off")
    tree_ax.set_title("x tree over the rank intervals: a box is stored in the nodes it covers "
                      "(not in their children); each node's boxes form a y list (a y tree)",
                      fontsize=10)
    fig.text(0.5, 0.015,
             "query (%.1f, %.2f): the x walk (red) passes one node per level; their y lists give "
             "the boxes holding y = %.2f: {%s};\nthe exact triangle test keeps {%s}"
             % (query[0], query[1], query[1], ", ".join(candidates), ", ".join(found)),
             ha="center", fontsize=9.5)
    fig.savefig(os.path.join(folder, "segment_tree.png"))
    plt.close(fig)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else HERE
    os.makedirs(folder, exist_ok=True)
    plot_mesher(folder)
    plot_locator(folder)
    front_trees(folder)
    segment_tree(folder)
    for name in ("bench_mesher", "bench_locator", "front_trees", "segment_tree"):
        print(os.path.join(folder, name + ".png"))


if __name__ == "__main__":
    main()
