// The symmetric Dirichlet energy of thesis eq. 7.1: gradient and Hessian against central finite
// differences at random non-inverted Jacobians, the projected Hessian positive definite, the
// barrier, and the non-inverting step bound against the determinant it bounds.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/param/jacobian_energy.h"
#include "core/util/random.h"

namespace hexable {
namespace {

Eigen::Matrix3d random_jacobian(Rng& rng) {
  for (;;) {
    Eigen::Matrix3d j;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) j(r, c) = rng.uniform(-1.5, 1.5) + (r == c);
    if (j.determinant() > 0.05) return j;
  }
}

TEST(JacobianEnergy, Derivatives_match_finite_differences) {
  Rng rng(11);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d j = random_jacobian(rng);
    Vec9 g;
    Mat9 h;
    symmetric_dirichlet_derivatives(j, g, h, false);
    const Vec9 x = flatten(j);
    const double eps = 1e-6 * std::max(1.0, x.norm());
    for (int k = 0; k < 9; ++k) {
      Vec9 xp = x, xm = x;
      xp[k] += eps, xm[k] -= eps;
      // Skip a direction whose finite-difference stencil would leave det > 0.
      if (unflatten(xm).determinant() <= 0 || unflatten(xp).determinant() <= 0) continue;
      const double fd = (symmetric_dirichlet(unflatten(xp)) - symmetric_dirichlet(unflatten(xm))) / (2 * eps);
      EXPECT_NEAR(g[k], fd, 1e-5 * std::max(1.0, std::abs(fd)));
      Vec9 gp, gm;
      Mat9 unused;
      symmetric_dirichlet_derivatives(unflatten(xp), gp, unused, false);
      symmetric_dirichlet_derivatives(unflatten(xm), gm, unused, false);
      const Vec9 col = (gp - gm) / (2 * eps);
      EXPECT_LT((h.col(k) - col).norm(), 1e-4 * std::max(1.0, col.norm()));
      ++checked;
    }
  }
  EXPECT_GE(checked, 1500);
}

TEST(JacobianEnergy, Projected_hessian_is_positive_definite_and_the_minimum_is_a_rotation) {
  Rng rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    Vec9 g;
    Mat9 h;
    symmetric_dirichlet_derivatives(random_jacobian(rng), g, h, true);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Mat9>(h).eigenvalues().minCoeff(), 2 - 1e-9);
  }
  // At a rotation S_D = 6 and the gradient vanishes.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Vec9 g;
  Mat9 h;
  symmetric_dirichlet_derivatives(r, g, h, false);
  EXPECT_NEAR(symmetric_dirichlet(r), 6, 1e-12);
  EXPECT_LT(g.norm(), 1e-12);
}

TEST(JacobianEnergy, Barrier_is_infinite_at_and_beyond_inversion) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  j(2, 2) = 0;
  EXPECT_TRUE(std::isinf(symmetric_dirichlet(j)));
  j(2, 2) = -1;
  EXPECT_TRUE(std::isinf(symmetric_dirichlet(j)));
}

TEST(JacobianEnergy, Step_bound_is_the_first_root_of_the_determinant) {
  Rng rng(13);
  int bounded = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Matrix3d j = random_jacobian(rng);
    Eigen::Matrix3d d;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) d(r, c) = rng.uniform(-2, 2);
    const double t = max_noninverting_step(j, d);
    // Sampled: det stays positive on [0, t) ...
    const double upto = std::isinf(t) ? 10.0 : t;
    for (int k = 0; k < 200; ++k) EXPECT_GT((j + (upto * k / 200.0) * d).determinant(), 0);
    // ... and vanishes at t.
    if (!std::isinf(t)) {
      ++bounded;
      EXPECT_NEAR((j + t * d).determinant(), 0, 1e-8 * (1 + std::pow(d.norm() * t + j.norm(), 3)));
    }
  }
  EXPECT_GE(bounded, 200);
}

}  // namespace
}  // namespace hexable
