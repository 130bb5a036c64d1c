// The per-tetrahedron deformation energy of the seamless map (thesis 7.5.1, eq. 7.1): the
// symmetric Dirichlet energy S_D(J) = |J|_F^2 + |J^-1|_F^2 of a Jacobian J, infinite at
// det J <= 0 (the barrier), with its gradient and Hessian in closed form (checked against
// finite differences in tests/param/), and the longest step J + s D that stays non-inverted
// (the line search of 7.5.1, "Implementation Details"). J is flattened row-major:
// x[3 r + c] = J(r, c).
#pragma once
#include <Eigen/Core>

namespace hexable {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

Vec9 flatten(const Eigen::Matrix3d& j);
Eigen::Matrix3d unflatten(const Vec9& x);

// S_D(J), +infinity when det J <= 0.
double symmetric_dirichlet(const Eigen::Matrix3d& j);

// Gradient and Hessian (both with respect to the flattened J) at det J > 0. With `project`,
// the Hessian of |J^-1|^2 is projected onto the positive semi-definite matrices (its negative
// eigenvalues set to 0) before 2 I (the Hessian of |J|^2) is added, so the result is positive
// definite and gives a descent direction (projected Newton).
void symmetric_dirichlet_derivatives(const Eigen::Matrix3d& j, Vec9& gradient, Mat9& hessian, bool project);

// The largest t such that det(J + s D) > 0 for every s in [0, t) (infinity when no s > 0
// inverts): det(J + s D) = det J prod_k (1 + s lambda_k) over the eigenvalues lambda_k of
// J^-1 D, so the first root is -1 / lambda for the most negative real eigenvalue. Requires
// det J > 0.
double max_noninverting_step(const Eigen::Matrix3d& j, const Eigen::Matrix3d& d);

}  // namespace hexable
