#!/usr/bin/env python3
"""Writes slivers.vtk, slivers.mesh and slivers.ovm: a bipyramid over two unit squares of the plane
z = 0, apexes (1, 0.5, +-1), with each square also a flat tetrahedron between its two
triangulations (top diagonal to the apex above, the other diagonal below). The first square's
tetrahedron t0 has zero volume; vertex 5 is lowered by 1e-7 so that the second's, t1, has
slightly negative volume in the orientation its faces give it (the one its neighbours agree
with). Every other tetrahedron is positive. The combinatorics is valid: each flat tetrahedron is a
degenerate 2-3 flip (docs/formats.md, "Degenerate tetrahedra"). slivers_inconsistent.ovm has one
boundary half-face of polyhedron 4 reversed. The OVM files follow OpenVolumeMesh's tetrahedral kernel
(cell (v0 v1 v2 v3) with half-faces (v0 v1 v2), (v0 v2 v3), (v0 v3 v1), (v1 v3 v2)), libSCOF
properties all regular. Written independently of hexable's writers."""

P = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, -1e-7), (1, 0.5, 1), (1, 0.5, -1)]
E, F = 6, 7  # apexes


def sub(a, b): return tuple(p - q for p, q in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def dot(a, b): return sum(p * q for p, q in zip(a, b))
def vol(t): return dot(cross(sub(P[t[1]], P[t[0]]), sub(P[t[2]], P[t[0]])), sub(P[t[3]], P[t[0]])) / 6


def positive(t):
    return t if vol(t) > 0 else [t[0], t[1], t[3], t[2]]


# Square (a b c d) counter-clockwise seen from above; top triangles share diagonal a-c, bottom b-d.
cells = []
flat = []
for a, b, c, d in ((0, 1, 4, 3), (1, 2, 5, 4)):
    top = [positive([a, b, c, E]), positive([a, c, d, E])]
    bottom = [positive([a, b, d, F]), positive([b, c, d, F])]
    # The flat tetrahedron is oriented against top and bottom: seen from its top neighbours its
    # face (a b c) must point up, i.e. the cell lists (a c b) as an outward face... written as the
    # cell (a b c d) or its mirror, whichever has the top faces opposite to the top tets'.
    flat.append([a, b, c, d])
    cells += top + bottom


def outward_faces(t):
    """Outward cycles of a tetrahedron given positive in hexable's convention (kTetFace)."""
    return [(t[1], t[2], t[3]), (t[0], t[3], t[2]), (t[0], t[1], t[3]), (t[0], t[2], t[1])]


def same_cycle(f, g):
    return any(tuple(g[k:] + g[:k]) == tuple(f) for k in range(3))


def orient_flat(t):
    """Swap two vertices if t shares a face with some cell with the same orientation."""
    for c in cells:
        for f in outward_faces(c):
            for g in outward_faces(t):
                if same_cycle(f, list(g)):
                    return [t[0], t[1], t[3], t[2]]
    return t


flat = [orient_flat(t) for t in flat]
cells = flat + cells
assert abs(vol(cells[0])) < 1e-15 and -1e-7 < vol(cells[1]) < 0, (vol(cells[0]), vol(cells[1]))
assert all(vol(t) > 1e-3 for t in cells[2:])


def write_vtk():
    out = ["# vtk DataFile Version 3.0", "hexable degenerate tetrahedra (data/degenerate/make_slivers.py)", "ASCII",
           "DATASET UNSTRUCTURED_GRID", "POINTS %d double" % len(P)]
    out += ["%r %r %r" % p for p in P]
    out += ["CELLS %d %d" % (len(cells), 5 * len(cells))] + ["4 " + " ".join(map(str, t)) for t in cells]
    out += ["CELL_TYPES %d" % len(cells)] + ["10"] * len(cells)
    open("slivers.vtk", "w").write("\n".join(out) + "\n")


def write_medit():
    out = ["MeshVersionFormatted 2", "Dimension 3", "Vertices", str(len(P))]
    out += ["%r %r %r 0" % p for p in P]
    out += ["Tetrahedra", str(len(cells))] + [" ".join(str(v + 1) for v in t) + " 0" for t in cells]
    open("slivers.mesh", "w").write("\n".join(out + ["End"]) + "\n")


def write_ovm(name, reverse_one):
    edges, faces = [], []

    def halfedge(a, b):
        for e, (p, q) in enumerate(edges):
            if (p, q) == (a, b): return 2 * e
            if (p, q) == (b, a): return 2 * e + 1
        edges.append((a, b))
        return 2 * len(edges) - 2

    def halfface(cyc):
        for f, fc in enumerate(faces):
            if set(fc) == set(cyc):
                return 2 * f if same_cycle(cyc, fc) else 2 * f + 1
        for k in range(3): halfedge(cyc[k], cyc[(k + 1) % 3])
        faces.append(list(cyc))
        return 2 * len(faces) - 2

    polys = []
    for v in cells:
        # hexable's positive (v0 v1 v2 v3) has inward cycle (v0 v1 v2): the kernel's order.
        polys.append([halfface((v[i], v[j], v[k])) for i, j, k in ((0, 1, 2), (0, 2, 3), (0, 3, 1), (1, 3, 2))])
    if reverse_one:  # a boundary half-face of polyhedron 4 (no other polyhedron lists its face)
        k = next(k for k in (1, 2, 3) if sum(h // 2 == polys[4][k] // 2 for p in polys for h in p) == 1)
        polys[4][k] ^= 1
    out = ["OVM ASCII", "Vertices", str(len(P))] + ["%r %r %r" % p for p in P]
    out += ["Edges", str(len(edges))] + ["%d %d" % e for e in edges]
    out += ["Faces", str(len(faces))]
    for f in faces: out.append("3 " + " ".join(str(halfedge(f[k], f[(k + 1) % 3])) for k in range(3)))
    out += ["Polyhedra", str(len(polys))] + ["4 " + " ".join(map(str, h)) for h in polys]
    out += ['EProp int "edge_valance"'] + ["0"] * len(edges)
    for p in ("corner_vertices", "corner_dual_paths", "sector_vertices", "sector_angles",
              "tangent_continuity_vertices", "tangent_continuity_dual_paths"):
        kind = {"corner_dual_paths": "vector_vector_hfh", "tangent_continuity_dual_paths": "vector_vector_hfh",
                "sector_angles": "vector_double"}.get(p, "vector_vh")
        out += ['MProp %s "%s"' % (kind, p), "0"]
    open(name, "w").write("\n".join(out) + "\n\n")


write_vtk()
write_medit()
write_ovm("slivers.ovm", False)
write_ovm("slivers_inconsistent.ovm", True)
