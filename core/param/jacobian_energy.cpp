#include "core/param/jacobian_energy.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace hexable {

Vec9 flatten(const Eigen::Matrix3d& j) {
  Vec9 x;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) x[3 * r + c] = j(r, c);
  return x;
}

Eigen::Matrix3d unflatten(const Vec9& x) {
  Eigen::Matrix3d j;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) j(r, c) = x[3 * r + c];
  return j;
}

double symmetric_dirichlet(const Eigen::Matrix3d& j) {
  const double det = j.determinant();
  if (!(det > 0)) return std::numeric_limits<double>::infinity();
  return j.squaredNorm() + j.inverse().squaredNorm();
}

// With K = J^-1: d|K|^2 = 2 tr(K^T dK) and dK = -K dJ K give the gradient G = -2 K^T K K^T;
// its derivative in direction D, with dK = -K D K, is
// dG = -2 (dK^T K K^T + K^T dK K^T + K^T K dK^T): one Hessian column per basis matrix D.
void symmetric_dirichlet_derivatives(const Eigen::Matrix3d& j, Vec9& gradient, Mat9& hessian, bool project) {
  const Eigen::Matrix3d k = j.inverse(), kt = k.transpose();
  gradient = flatten(2.0 * j - 2.0 * kt * k * kt);
  Mat9 hk;
  for (int col = 0; col < 9; ++col) {
    Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
    d(col / 3, col % 3) = 1;
    const Eigen::Matrix3d dk = -k * d * k, dkt = dk.transpose();
    hk.col(col) = flatten(-2.0 * (dkt * k * kt + kt * dk * kt + kt * k * dkt));
  }
  hk = 0.5 * (hk + hk.transpose());
  if (project) {
    const Eigen::SelfAdjointEigenSolver<Mat9> es(hk);
    hk = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
  }
  hessian = hk + 2.0 * Mat9::Identity();
}

double max_noninverting_step(const Eigen::Matrix3d& j, const Eigen::Matrix3d& d) {
  const Eigen::Matrix3d a = j.inverse() * d;
  const Eigen::EigenSolver<Eigen::Matrix3d> es(a, false);
  double t = std::numeric_limits<double>::infinity();
  const double scale = a.norm();
  for (int k = 0; k < 3; ++k) {
    const std::complex<double> l = es.eigenvalues()[k];
    // A conjugate pair never vanishes on the real line; one whose imaginary part is at
    // round-off level is treated as real (a shorter step, never a longer one).
    if (std::abs(l.imag()) > 1e-12 * scale) continue;
    if (l.real() < 0) t = std::min(t, -1.0 / l.real());
  }
  return t;
}

}  // namespace hexable
