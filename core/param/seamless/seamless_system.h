// The seamless map of a whole tet mesh as per-tetrahedron Jacobians (thesis 7.5.1): unknowns
// x = (J_0, ..., J_{n-1}), each J_i flattened row-major (jacobian_energy.h), mapping world
// vectors to the parametric coordinates of the chart of tetrahedron i, and the linear rows a
// conforming, aligned map satisfies:
// - integrability (eq. 7.2) on every interior face (i | j): J_j b = R_ij J_i b for b in an
//   orthonormal basis of the face plane, R_ij the matching of the half-face of i (oct_field.h,
//   v_j = R_ij v_i, the thesis's M_ij); 6 rows;
// - boundary and feature faces (5.1.1 C1): the face lies in a plane u_k = const of the chart of
//   its tetrahedron, k the frame axis nearest its normal: (J_i b)_k = 0; 2 rows (a feature face
//   from its lower half-face);
// - feature-curve edges (C2): the edge lies along the frame axis k nearest it in the first
//   tetrahedron of its fan: (J_i d)_a = 0 for the two axes a != k; 2 rows.
// The rows are the star rows of star_system.h written for every face and edge of the mesh: in a
// star every chart has its origin at the centre vertex, here the translations are left free and
// recovered by integration (map_integration.h). Rows are dimensionless (unit b and d).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "core/field/oct_field.h"
#include "core/param/star_system.h"

namespace hexable {

struct SeamlessSystem {
  int tets = 0;
  Eigen::SparseMatrix<double, Eigen::RowMajor> c;  // rows x 9 * tets
  std::vector<StarConstraintGroup> groups;         // element: a half-face, or an edge (curves)
  std::vector<double> weight;                      // volume / mean volume, per tetrahedron
  Eigen::VectorXd initial;                         // J_i = F_i^-1 = F_i^T
  int integrability_faces = 0, aligned_faces = 0, curve_edges = 0;
};

SeamlessSystem build_seamless_system(const TetMesh& m, const OctField& f);

// The matrix of a group element (a matching R_ij), for the rows and the integration.
Eigen::Matrix3d matching_matrix(Oct g);

// The chart axis of tetrahedron t nearest the world direction v (F_t^T v): the axis a boundary
// or feature face with normal v is aligned to, or a feature-curve edge along v runs along.
int chart_axis(const OctField& f, int t, const Vec3& v);

}  // namespace hexable
