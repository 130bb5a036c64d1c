#!/usr/bin/env python3
"""Writes kuhn_cube.ovm: the unit cube as six tetrahedra around its diagonal 0-7, as a libSCOF
input in the published convention (docs/formats.md, "libSCOF"), built the way OpenVolumeMesh's
tetrahedral kernel adds a cell (v0 v1 v2 v3): half-faces (v0 v1 v2), (v0 v2 v3), (v0 v3 v1),
(v1 v3 v2), each an existing face's half-face 2f (same cycle) or 2f+1 (reversed), or a new face.
The twelve cube edges have hex valence 1 on the boundary: edge_valance 1 - 2 = -1. Each corner
has three 90-degree sectors, counter-clockwise about the outward normal of their face.
Independent of hexable's writer, so that the reader is tested against the convention itself."""
import itertools, sys

P = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]  # vertex x + 2y + 4z
def sub(a, b): return tuple(p - q for p, q in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def dot(a, b): return sum(p * q for p, q in zip(a, b))

cells = []
for perm in itertools.permutations((1, 2, 4)):
    t = [0, perm[0], perm[0] + perm[1], 7]
    a, b, c, d = (P[i] for i in t)
    if dot(cross(sub(b, a), sub(c, a)), sub(d, a)) < 0: t[1], t[2] = t[2], t[1]
    cells.append(t)

edges, faces, polys = [], [], []
def halfedge(a, b):
    for e, (p, q) in enumerate(edges):
        if (p, q) == (a, b): return 2 * e
        if (p, q) == (b, a): return 2 * e + 1
    edges.append((a, b)); return 2 * len(edges) - 2
def halfface(cyc):
    for f, fc in enumerate(faces):
        if set(fc) == set(cyc):
            rot = fc[fc.index(cyc[0]):] + fc[:fc.index(cyc[0])]
            return 2 * f if rot == list(cyc) else 2 * f + 1
    for k in range(3): halfedge(cyc[k], cyc[(k + 1) % 3])
    faces.append(list(cyc)); return 2 * len(faces) - 2
for v in cells:
    polys.append([halfface((v[i], v[j], v[k])) for i, j, k in ((0, 1, 2), (0, 2, 3), (0, 3, 1), (1, 3, 2))])

def cube_edge(a, b): return sum(p != q for p, q in zip(P[a], P[b])) == 1
out = ["OVM ASCII", "Vertices", str(len(P))] + ["%d %d %d" % p for p in P]
out += ["Edges", str(len(edges))] + ["%d %d" % e for e in edges]
out += ["Faces", str(len(faces))]
for f in faces: out.append("3 " + " ".join(str(halfedge(f[k], f[(k + 1) % 3])) for k in range(3)))
out += ["Polyhedra", str(len(polys))] + ["4 " + " ".join(map(str, h)) for h in polys]
out += ['EProp int "edge_valance"'] + [("-1" if cube_edge(a, b) else "0") for a, b in edges]
sectors = []
for c in range(8):
    nbrs = [c ^ bit for bit in (1, 2, 4)]
    for x0, x1 in itertools.combinations(nbrs, 2):
        d0, d1 = sub(P[x0], P[c]), sub(P[x1], P[c])
        # The outward normal of the face holding both edges: away from the cube centre.
        axis = [k for k in range(3) if d0[k] == 0 and d1[k] == 0][0]
        n = [0, 0, 0]; n[axis] = 1 if P[c][axis] == 1 else -1
        if dot(cross(d0, d1), n) < 0: x0, x1 = x1, x0
        sectors += [c, x0, x1]
out += ['MProp vector_vh "corner_vertices"', "0", 'MProp vector_vector_hfh "corner_dual_paths"', "0"]
out += ['MProp vector_vh "sector_vertices"', str(len(sectors))] + list(map(str, sectors))
out += ['MProp vector_double "sector_angles"', str(len(sectors) // 3)] + ["90"] * (len(sectors) // 3)
out += ['MProp vector_vh "tangent_continuity_vertices"', "0", 'MProp vector_vector_hfh "tangent_continuity_dual_paths"', "0"]
sys.stdout.write("\n".join(out) + "\n\n")
