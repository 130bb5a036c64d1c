// A tetrahedral mesh with the connectivity an octahedral field needs (thesis 4.2, 5.1): the
// half-faces of each tetrahedron with their opposites (the dual edges that carry matchings),
// the edges with the cyclic fan of tetrahedra around each (the dual cycle whose matching
// product is the edge type), and the boundary. Plain arrays indexed by int, in the style of
// ultimaille; build_tet_mesh() validates the input and derives everything, validate() checks
// the derived invariants (tests call it after every construction).
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/util/vec3.h"

namespace hexable {

// Element names used in every message: t12 (tetrahedron), e7 (edge), v5 (vertex), f9 (half-face).
inline std::string tet_name(int t) { return "t" + std::to_string(t); }
inline std::string edge_name(int e) { return "e" + std::to_string(e); }
inline std::string vert_name(int v) { return "v" + std::to_string(v); }
inline std::string half_face_name(int h) { return "f" + std::to_string(h); }

// Half-face h = 4*t + i is the face of tetrahedron t opposite its local vertex i, oriented
// outward for a positively oriented tetrahedron: kTetFace[i] lists its local vertices.
inline constexpr int kTetFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
// The six local edges of a tetrahedron.
inline constexpr int kTetEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

// Feature tags (HexMe CellEntityIds, thesis 6.2): the CAD entity a vertex, edge or boundary
// half-face belongs to; -1 where there is none.
struct FeatureTags {
  std::vector<int> vertex;     // feature points
  std::vector<int> edge;       // feature curves
  std::vector<int> half_face;  // feature surfaces (both half-faces of an interior face)
};

struct TetMesh {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;  // positively oriented after build_tet_mesh()

  // Derived connectivity.
  std::vector<int> opposite;               // per half-face: the opposite half-face or -1 (boundary)
  std::vector<std::array<int, 2>> edges;   // vertex pairs, edges[e][0] < edges[e][1]
  std::vector<std::array<int, 6>> tet_edges;  // per tetrahedron, in kTetEdge order
  // Fan of edge e: fan_tets[fan_offset[e] .. fan_offset[e+1]) lists the tetrahedra around e in
  // counter-clockwise order about edges[e][0] -> edges[e][1]; fan_exit[k] is the half-face of
  // fan_tets[k] through which the fan passes to the next tetrahedron (for a boundary edge the
  // first tetrahedron's entry and the last one's exit are boundary faces).
  std::vector<int> fan_offset;
  std::vector<int> fan_tets;
  std::vector<int> fan_exit;
  std::vector<char> edge_boundary;    // 1 for edges on the boundary surface
  std::vector<int> fan_entry_boundary;  // per boundary edge (else -1): the first tet's boundary half-face
  std::vector<char> vertex_boundary;
  // Tetrahedra around each vertex, in increasing order: vert_tets[vert_offset[v] .. vert_offset[v+1]).
  std::vector<int> vert_offset;
  std::vector<int> vert_tets;
  FeatureTags tags;

  int num_vertices() const { return static_cast<int>(points.size()); }
  int num_tets() const { return static_cast<int>(tets.size()); }
  int num_edges() const { return static_cast<int>(edges.size()); }
  int num_half_faces() const { return 4 * num_tets(); }
  int fan_size(int e) const { return fan_offset[e + 1] - fan_offset[e]; }
  int half_face_tet(int h) const { return h / 4; }
  std::array<int, 3> half_face_vertices(int h) const;  // outward orientation
  Vec3 half_face_normal(int h) const;                   // outward, unit length
};

// Iteration over the connectivity: plain inline views of the arrays above, nothing stored.
// Half-face i of tetrahedron t: the face opposite its local vertex i.
inline constexpr int half_face(int t, int i) { return 4 * t + i; }

// The star of vertex v: the tetrahedra containing it, in increasing order.
inline std::span<const int> vertex_tets(const TetMesh& m, int v) {
  return {m.vert_tets.data() + m.vert_offset[v], m.vert_tets.data() + m.vert_offset[v + 1]};
}

// The fan of edge e in the order of TetMesh::fan_tets: tets[k], and exits[k], the half-face of
// tets[k] through which the fan passes to tets[(k + 1) % size()].
struct EdgeFan {
  std::span<const int> tets;
  std::span<const int> exits;
  int size() const { return static_cast<int>(tets.size()); }
};
inline EdgeFan edge_fan(const TetMesh& m, int e) {
  const std::size_t off = m.fan_offset[e], n = m.fan_size(e);
  return {{m.fan_tets.data() + off, n}, {m.fan_exit.data() + off, n}};
}

// Builds the connectivity of `points` and `tets`. Errors (hexable::Error naming the element):
// vertex ids out of range, repeated vertices in a tetrahedron, duplicate tetrahedra,
// zero-volume tetrahedra, faces shared by more than two tetrahedra or twice with the same
// orientation, edges whose tetrahedra form more than one fan. Negatively oriented tetrahedra
// are reordered (two vertices swapped); a warning naming the first one and the count is
// appended to `warnings`. Unused vertices are allowed.
TetMesh build_tet_mesh(std::vector<Vec3> points, std::vector<std::array<int, 4>> tets,
                       std::vector<std::string>* warnings = nullptr);

// Checks the derived invariants (opposites are mutual and share the face with opposite
// orientation, fans are closed cycles of tetrahedra containing the edge, boundary flags agree,
// tag arrays are sized); throws hexable::Error naming the first violation.
void validate(const TetMesh& m);

// The edge with the given endpoints, or -1. Uses the vertex star, so it costs O(star).
int find_edge(const TetMesh& m, int a, int b);
// The boundary half-face with the given three vertices (any order), or -1.
int find_boundary_face(const TetMesh& m, int a, int b, int c);
// A half-face with the given three vertices (any order; the smaller id of a pair), or -1.
int find_face(const TetMesh& m, int a, int b, int c);

double tet_signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace hexable
