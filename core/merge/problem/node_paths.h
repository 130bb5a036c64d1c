// Dual paths for node constraints (thesis 5.1.1 C4): trees of the vertex star through faces at
// the vertex (paths that stay in the one-ring, as eqs. 5.3-5.4 require), and walks across the
// boundary sectors around a boundary vertex (the dual surface paths D_s of eq. 5.5, each surface
// step the interior fan of a boundary edge), and the sector constraint (eq. 5.9) built on such a
// walk, as libSCOF stores it and the mesh splits rebuild it.
#pragma once
#include <vector>

#include "core/merge/problem/merge_problem.h"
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

// The frame axis along edge centre-far in the coordinates of 5.1.2 (+u from edges[e][0] to
// edges[e][1]); hexable::Error if the two vertices share no edge.
Dir outgoing(const TetMesh& m, int centre, int far);

// The sector constraint (eq. 5.9) from boundary edge centre-x0 counter-clockwise to centre-x1
// with an angle of `quarters` quarter turns: its elements and dual path (sector_walk) follow
// from these alone, as libSCOF stores them.
NodeConstraint sector_constraint(const TetMesh& m, int centre, int x0, int x1, int quarters);

}  // namespace hexable
