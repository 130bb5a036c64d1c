// The alignment rows of a star (star_system.h: boundary, feature-face and feature-curve rows,
// each on one tetrahedron) as hard constraints where they are feasible at the start (thesis
// 7.5.1, "Implementation Details": "all constraints feasible at the start" are kept exactly, only
// integrability goes to the penalty). Per tetrahedron the start J_i is projected onto its
// alignment rows A_i J_i = 0 (least squares); if det J_i stays above `min_det` the rows are kept
// exactly from then on: Newton steps move in the null space of A_i. With an aligned face held in
// its plane u_k = 0, its tetrahedron cannot cross to the other side without passing det J = 0,
// which the line search forbids, so the side of every hard-aligned face is kept too; the penalty
// alone lets a boundary face swing by a half turn about the edge onto the same plane from the
// wrong side (a boundary edge of 3 sectors mapped to 1). Tetrahedra whose projection inverts
// keep their alignment rows in the penalty.
#pragma once
#include <Eigen/SparseCore>

#include "core/param/star_system.h"

namespace hexable {

struct AlignmentSpace {
  Eigen::SparseMatrix<double> basis;  // 9n x k, block diagonal: x = x_start + basis * z
  int hard_tets = 0;                  // tetrahedra whose alignment rows are hard
  int soft_tets = 0;                  // tetrahedra with alignment rows left to the penalty
};

// Projects x (the start) per tetrahedron as above and returns the basis of the moves that keep
// the hard rows.
AlignmentSpace hard_alignment(const StarSystem& s, Eigen::VectorXd& x, double min_det);

}  // namespace hexable
