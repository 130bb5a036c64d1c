// Dual paths for node constraints (thesis 5.1.1 C4): trees of the vertex star through faces at
// the vertex (paths that stay in the one-ring, as eqs. 5.3-5.4 require), and walks across the
// boundary sectors around a boundary vertex (the dual surface paths D_s of eq. 5.5, each surface
// step the interior fan of a boundary edge).
#pragma once
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

// The reverse of a dual path (opposite half-faces in reverse order).
std::vector<int> reverse_path(const TetMesh& m, const std::vector<int>& path);

// A tree of the tetrahedra around vertex v, through interior faces containing v, with the
// fewest changes of aligned group (group[t] = -1 for tetrahedra without aligned axis): each
// path then crosses as few charts as possible, ideally only from its own tube into the root's.
struct StarTree {
  int root = -1;
  std::vector<int> tets;        // star tetrahedra in search order
  std::vector<int> parent;      // per entry of tets: its half-face towards its parent, -1 at the root
  std::vector<int> parent_tet;  // per entry of tets: the parent tetrahedron
  std::vector<int> path_to_root(int tet) const;
};
StarTree star_tree(const TetMesh& m, int v, int root, const std::vector<int>& group = {});

// The interior faces at vertex v (a half-face each, out of the tetrahedron reached first), breadth
// first through faces at v from the tetrahedra of the singular edges at v (index4[e] != 0): the
// order in which chart merging joins the star of v to its tube (docs/merging.md, "Stars of
// singular vertices"). Empty where no singular edge has v as an end.
std::vector<int> singular_star_faces(const TetMesh& m, const std::vector<int>& index4, int v);

// The boundary triangles around boundary vertex c, counter-clockwise about the outward normal:
// boundary half-face, and the next (p) and following (q) vertex after c.
struct RingTriangle {
  int half_face, p, q;
};
std::vector<RingTriangle> boundary_ring(const TetMesh& m, int c);

// The sector from boundary edge (c, x0) counter-clockwise to (c, x1): t0 is the tetrahedron of
// the boundary triangle right after x0, t1 that of the triangle right before x1, path the dual
// path between them.
struct SectorWalk {
  int t0 = -1, t1 = -1;
  std::vector<int> path;
};
SectorWalk sector_walk(const TetMesh& m, int c, int x0, int x1);

}  // namespace hexable
