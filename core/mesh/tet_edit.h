// Mesh-changing edge operations on a tet mesh with its feature tags (thesis 7.3.2, 7.4.1 step 1:
// edge splits [JHW+14] and edge collapses [LLX+12]; 5.1 "Splitting the input mesh" for chart
// merging). The mesh is rebuilt with build_tet_mesh(), and every new tetrahedron and half-face
// records where it comes from, so that a field can be carried across (core/repair/edits/
// edge_collapse.h). Vertex ids stay valid: splits append vertices, a collapsed vertex is left
// unused (compact_unused_vertices() drops such vertices when the ids no longer matter).
//
// Edge split of {a, b} at its midpoint m: every tetrahedron of the fan is cut by the plane
// through m and its opposite edge {c, d}; the half keeping a stays in the slot (b -> m), the half
// keeping b is appended (a -> m). Replacing one vertex by a point of the segment keeps the
// orientation, so a split is always possible. Tags: {a, m} and {m, b} inherit the edge's curve
// tag, halves of faces their surface tag; the new inner faces {m, c, d}, the edges {m, c} and m
// itself are untagged.
//
// Edge collapse of e = {a, b}, merging `remove` = a into the kept end b (which keeps its position;
// the tetrahedra of the fan of e disappear, the faces {a, c, d} and {b, c, d} of each of them are
// merged, and so are the edges {a, c} and {b, c}). Refused, with the reason, unless
//  - the link condition holds: Lk(a) ∩ Lk(b) = Lk(ab), with the boundary coned to a virtual
//    vertex (Dey et al.), which keeps the mesh a manifold (with boundary);
//  - every remaining tetrahedron of the star of a is positively oriented with b in place of a;
//  - features are respected: a is not a feature point, a boundary vertex is never collapsed into
//    the interior (e must then be a boundary edge), a vertex on a feature curve only along that
//    curve (e on it, a neither an end nor a junction of curves), a vertex on feature surfaces
//    only within all of them (a face of each in the fan of e);
//  - merged elements agree: both merged faces interior with the same surface tag, and at most
//    one of two merged edges on a feature curve (the merged edge takes its tag).
#pragma once
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

// The raw split on a tetrahedron list, shared with core/merge/inputs/mesh_split.cpp: each tetrahedron
// containing a and b keeps its slot with b replaced by `mid` and gets a twin appended with a
// replaced by `mid`. `twin_of` (if given) gets, per twin, the slot it was cut from.
void split_tets_at_edge(std::vector<std::array<int, 4>>& tets, int a, int b, int mid,
                        std::vector<int>* twin_of = nullptr);

// Where a half-face of an edited mesh comes from. Its matching is
// R = R[through] * R[half_face] (through = -1: R[half_face]); half_face = -1: a new inner face
// of a split tetrahedron (identity).
struct FaceSource {
  int half_face = -1;  // the old half-face of the old tetrahedron (same local index)
  int through = -1;    // collapse: leaving the deleted tetrahedron on the far side of a merged face
};

struct TetEdit {
  TetMesh mesh;                         // rebuilt, with tags
  std::vector<int> tet_source;          // per new tetrahedron: the old one it lies in
  std::vector<FaceSource> face_source;  // per new half-face
  std::vector<int> new_vertices;        // split: the midpoint of each edge, in order
};

// Splits the given edges (distinct ids of m) at their midpoints, one after the other.
TetEdit split_edges(const TetMesh& m, const std::vector<int>& edges);

struct Collapse {
  int edge = -1;
  int remove = -1;  // the end vertex merged into the other one
};

// Why the collapse is not allowed (the conditions above), or empty.
std::string collapse_refusal(const TetMesh& m, const Collapse& c);
// The vertices of the tetrahedra a collapse changes or deletes (the stars of both ends): collapses
// whose regions are disjoint do not interact, and may be applied together.
std::vector<int> collapse_region(const TetMesh& m, const Collapse& c);
// Applies collapses, each allowed on m and with pairwise disjoint regions (hexable::Error
// otherwise, naming the edge).
TetEdit collapse_edges(const TetMesh& m, const std::vector<Collapse>& collapses);

// 3-2 flip of an interior edge e = {a, b} with three tetrahedra {a, b, c_k, c_k+1} (thesis 7.4.2,
// "Edge swapping"): they are replaced by {c_0, c_1, c_2, a} and {c_0, c_1, c_2, b}, which fill the
// same polyhedron. Refused (empty) unless e is interior, untagged, its three faces untagged, and
// both new tetrahedra positively oriented (volume above 1e-12 l^3, l their longest edge). The
// outer faces keep their half-face, tags and provenance; the new face {c_0, c_1, c_2} is inner
// and untagged; a new tetrahedron's tet_source is the old one nearest its centroid.
std::string flip_refusal(const TetMesh& m, int e);
// The two tetrahedra of the 3-2 flip of e (an interior edge with three tetrahedra), ordered so
// that the first is positive when the flip is allowed (flip_refusal empty).
std::array<std::array<int, 4>, 2> flip_3_2_tets(const TetMesh& m, int e);
// Flips the given edges, each allowed on m and with pairwise disjoint fans (hexable::Error
// otherwise, naming the edge). The removed tetrahedra's slots are refilled in order.
TetEdit flip_edges_3_2(const TetMesh& m, const std::vector<int>& edges);

// Red refinement (Bey's regular refinement; the thesis refines the final tet mesh before the
// parametrization, 7.4.3): every edge split at its midpoint, vertex num_vertices() + e of the new
// mesh (old vertices keep their ids), every tetrahedron cut into the four at its corners and the
// four around the shortest diagonal of the inner octahedron, all oriented as the old one (by the
// combinatorics, so a degenerate old tetrahedron gives degenerate children). Tags: the halves of
// a curve edge keep its tag, the quarters of a tagged half-face its tag; the midpoints and the
// inner faces and edges are untagged. face_source: the old half-face a new one lies in (-1
// inside an old tetrahedron).
TetEdit refine_tets(const TetMesh& m);

// The edges at v, sorted (from its star).
std::vector<int> vertex_edges(const TetMesh& m, int v);

// Drops vertices no tetrahedron uses and renumbers the others in order (tags kept); returns the
// old -> new map (-1 for a dropped vertex).
std::vector<int> compact_unused_vertices(TetMesh& m);

}  // namespace hexable
