"""Draws singularity graphs as thesis Fig. 7.18 does: before and after the repair, side by side.

Reads the files of `hexable check FIELD --graph-out G.vtk` (legacy VTK, ASCII; the cell array
`part` tells arcs 0, nodes 1, non-meshable edges 2, feature curve edges 3, boundary triangles 4;
docs/formats.md, "Check graph") and writes one PNG: matplotlib 3D lines over a faint boundary,
arcs of index -1/4 green, +1/4 blue, other arcs and non-meshable edges black, zipper and other
invalid nodes red, feature curves grey.

Usage: render_graph.py --out PICTURE.png --title TITLE [--panel LABEL GRAPH.vtk]...
"""
import argparse
import sys

MAX_TRIANGLES = 20000  # the boundary is context: past this many, every k-th triangle is drawn


def read_vtk(path):
    """points, cells (lists of ids), cell types and cell arrays of an ASCII legacy VTK file."""
    with open(path) as f:
        tokens = f.read().split()
    i = tokens.index("POINTS")
    n = int(tokens[i + 1])
    xyz = [float(t) for t in tokens[i + 3:i + 3 + 3 * n]]
    points = [tuple(xyz[3 * k:3 * k + 3]) for k in range(n)]
    i = tokens.index("CELLS")
    ncells, cells, k = int(tokens[i + 1]), [], i + 3
    for _ in range(ncells):
        size = int(tokens[k])
        cells.append([int(t) for t in tokens[k + 1:k + 1 + size]])
        k += size + 1
    i = tokens.index("CELL_TYPES")
    types = [int(t) for t in tokens[i + 2:i + 2 + ncells]]
    arrays = {}
    if "CELL_DATA" in tokens:
        k = tokens.index("CELL_DATA") + 2
        while k < len(tokens) and tokens[k] == "SCALARS":
            # SCALARS name type [components] LOOKUP_TABLE table values... (one component here)
            name = tokens[k + 1]
            k += 3 if tokens[k + 3] == "LOOKUP_TABLE" else 4
            k += 2
            arrays[name] = [float(t) for t in tokens[k:k + ncells]]
            k += ncells
    return points, cells, types, arrays


def layers(path):
    """The graph file as what to draw: segments per colour, red and other nodes, triangles."""
    points, cells, types, a = read_vtk(path)
    part, index, node_class = a["part"], a["index"], a["node_class"]
    out = {"green": [], "blue": [], "black": [], "grey": [], "nodes": [], "red": [], "triangles": [], "non_meshable": 0}
    for c, ids in enumerate(cells):
        p = int(part[c])
        if p == 0 or p == 2 or p == 3:
            colour = "grey" if p == 3 else "black"
            if p == 0:
                colour = {-0.25: "green", 0.25: "blue"}.get(index[c], "black")
            out[colour] += [(points[ids[j]], points[ids[j + 1]]) for j in range(len(ids) - 1)]
            out["non_meshable"] += p == 2
        elif p == 1:
            out["red" if node_class[c] != 0 else "nodes"].append(points[ids[0]])
        elif p == 4:
            out["triangles"].append([points[v] for v in ids])
    return out


def draw(ax, label, path):
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection
    d = layers(path)
    tris = d["triangles"][::max(1, len(d["triangles"]) // MAX_TRIANGLES)]
    if tris:
        ax.add_collection3d(Poly3DCollection(tris, facecolor="0.85", edgecolor="none", alpha=0.08))
    styles = (("grey", "0.6", 0.6), ("black", "black", 1.2), ("green", "tab:green", 1.6), ("blue", "tab:blue", 1.6))
    for key, colour, width in styles:
        if d[key]:
            ax.add_collection3d(Line3DCollection(d[key], colors=colour, linewidths=width))
    for key, colour, size in (("nodes", "0.2", 4), ("red", "red", 14)):
        if d[key]:
            xs, ys, zs = zip(*d[key])
            ax.scatter(xs, ys, zs, c=colour, s=size, depthshade=False)
    every = [p for t in d["triangles"] for p in t] or [p for k in ("grey", "black", "green", "blue") for s in d[k] for p in s]
    if every:
        lo = [min(p[i] for p in every) for i in range(3)]
        hi = [max(p[i] for p in every) for i in range(3)]
        r = max(h - l for l, h in zip(lo, hi)) / 2 or 1
        for i, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            mid = (lo[i] + hi[i]) / 2
            setter(mid - r, mid + r)
    ax.set_axis_off()
    ax.set_title("%s\n%d non-meshable edges, %d invalid nodes" % (label, d["non_meshable"], len(d["red"])), fontsize=9)


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    ap.add_argument("--panel", nargs=2, action="append", metavar=("LABEL", "GRAPH"), required=True)
    a = ap.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(5 * len(a.panel), 5))
    for k, (label, path) in enumerate(a.panel):
        draw(fig.add_subplot(1, len(a.panel), k + 1, projection="3d"), label, path)
    fig.suptitle(a.title + "\n(green -1/4, blue +1/4, black non-meshable, red invalid nodes, grey features)",
                 fontsize=9)
    fig.savefig(a.out, dpi=100, bbox_inches="tight")
    plt.close(fig)
    print('{"picture": "%s", "panels": %d}' % (a.out, len(a.panel)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
