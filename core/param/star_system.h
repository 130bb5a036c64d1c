// The one-ring (star) of a vertex v as the charts of a seamless map (thesis 7.5.1 restricted to
// the star, 7.6.1): one Jacobian J_i per tetrahedron of the star, mapping world vectors to the
// parametric coordinates of its chart, and the linear constraints a conforming, aligned map
// satisfies. Since every tetrahedron of the star contains v, v is put at the parametric origin
// of every chart and the map of tetrahedron i is u_i(x) = J_i (x - p_v); the transitions are then
// the matchings alone (no translations), and conformity across an interior face f = (v, a, b)
// of the star, whose points are v plus the span of the face, is eq. 7.2:
//   J_j b = R_ij J_i b   for b in an orthonormal basis of the plane of f,
// with R_ij the matching of the half-face of i (oct_field.h: v_j = R_ij v_i, the thesis's M_ij).
// Alignment (thesis 5.1.1 C1, C2): a boundary face or feature face through v lies in the plane
// u_k = 0 of the chart of one of its tetrahedra, k the frame axis nearest its normal there; a
// feature-curve edge {v, a} lies on the frame axis nearest it. Every constraint row is
// dimensionless (unit basis vectors, J of unit scale at the start J_i = F_i^-1 = F_i^T).
#pragma once
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <vector>

#include "core/field/edge_type.h"

namespace hexable {

enum class StarConstraint : std::uint8_t { integrability, boundary_face, feature_face, feature_curve };
const char* star_constraint_name(StarConstraint c);

// Rows [first_row, first_row + rows) of the constraint matrix, from one face or edge.
struct StarConstraintGroup {
  StarConstraint kind = StarConstraint::integrability;
  int element = -1;  // half-face (faces) or edge (feature curves) of the mesh
  int first_row = 0, rows = 0;
};

// An edge {v, a} of the star with the tetrahedra of its fan (star-local indices, in fan order)
// and the parametric angle the field gives it: valence * pi/2 (edge_type.h).
struct StarEdge {
  int edge = -1, other = -1;
  bool boundary = false;
  EdgeKind kind = EdgeKind::regular;
  int valence = 0;
  std::vector<int> fan;
};

// The side of an aligned face its tetrahedron lies on: the outward normal is the frame
// direction `sign` * e_axis, so the vertex opposite the face must map to sign * u_axis < 0.
// Alignment rows put the face in the plane u_axis = 0 but cannot tell the two sides apart.
struct StarSide {
  int tet = -1, slot = -1, axis = 0, sign = 1, half_face = -1;
};

struct StarSystem {
  int vertex = -1;
  bool boundary = false;
  std::vector<int> tets;                            // mesh ids, increasing
  std::vector<Eigen::Matrix<double, 3, 4>> offset;  // per tetrahedron: p_k - p_v, its vertices in order
  std::vector<std::array<int, 4>> tet_vertices;    // per tetrahedron, its mesh vertices
  std::vector<int> vertex_slot;                     // per tetrahedron: the local slot (0..3) of v
  std::vector<double> weight;                       // volume / star volume
  Eigen::SparseMatrix<double, Eigen::RowMajor> c;   // constraints x 9 * tets.size()
  std::vector<StarConstraintGroup> groups;
  std::vector<StarEdge> edges;
  std::vector<StarSide> sides;                      // per aligned face, from its own tetrahedron
  Eigen::VectorXd initial;                          // J_i = F_i^T, flattened row-major per tetrahedron
  // The smoothness term E_S of 7.5.1 as the quadratic form x^T L x: over the star's interior
  // faces, |J_j - R_ij J_i|_F^2 (the matched Jacobians' jump, the discrete |grad J|^2), divided
  // by the number of faces so that it is of unit scale like the other terms.
  Eigen::SparseMatrix<double> smoothness;
};

// The matrix of a group element, and the star-local index of mesh tetrahedron t (in s.tets).
Eigen::Matrix3d oct_matrix(Oct g);
int star_local_index(const StarSystem& s, int t);

// `types` are edge_types(m, f) of the whole mesh.
StarSystem build_star_system(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, int v);

// The angle of the image of the star's edge `k` under the map with Jacobians x: the sum over
// its fan of the dihedral angles of the image tetrahedra at the image edge (each in (0, pi)
// when det J_i > 0).
double image_edge_angle(const StarSystem& s, const Eigen::VectorXd& x, int k);

}  // namespace hexable
