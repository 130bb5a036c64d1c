// Projected Newton for the penalised integrable-Jacobian problem of thesis 7.5.1 on a linear
// space of Jacobians x = N z (N: 9 n x m, each row of tetrahedron t touching only the columns
// of t): minimise
//   E(z) = sum_t w_t S_D(J_t(x)) + mu |C x|^2,
// S_D the symmetric Dirichlet energy with barrier (jacobian_energy.h, eq. 7.1), C the
// integrability and alignment rows. Per tetrahedron the Hessian of S_D is projected onto the
// PSD cone and pulled back by the 9 x k block N_t; the step is first cut to 0.8 of the longest
// one that inverts no tetrahedron, then backtracked (Armijo), so no iterate passes through
// det J = 0 (7.5.1, "Implementation Details"). N = I is the per-tetrahedron problem; N the
// corner-class basis of cut_space.h leaves only the cut faces' rows to the penalty. One
// symbolic analysis (CHOLMOD, spd_solver.h) serves every Hessian, the least-squares fit of z to
// given Jacobians and the projection onto C x = 0: all have the pattern of the local blocks plus
// (C N)^T (C N).
#pragma once
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

#include "core/param/seamless/spd_solver.h"

namespace hexable {

class ProjectedNewton {
 public:
  using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  // `parallel`: the per-tetrahedron loops run under OpenMP (results the same either way).
  // `pinned`: columns along which no Jacobian changes but one (a translation of u, fixed
  // by the mean diagonal added on them: Newton steps and the fit then leave them about put).
  ProjectedNewton(const RowMat& basis, const RowMat& c, std::vector<double> weight, bool parallel,
                  const std::vector<int>& pinned = {});

  int dims() const { return static_cast<int>(basis_.cols()); }
  Eigen::VectorXd jacobians(const Eigen::VectorXd& z) const { return basis_ * z; }
  // max |C x| at x = N z.
  double residual(const Eigen::VectorXd& z) const;
  // Newton steps at penalty mu (at most max_steps, and none after `stop` returned true; it is
  // asked after every step); returns the steps taken.
  int stage(Eigen::VectorXd& z, double mu, int max_steps, const std::function<bool(const Eigen::VectorXd&)>& stop = {});
  // argmin_z sum_t b_t w_t |J_t(N z) - J_t(x)|^2 (with the pins), b_t = boost[t] (1 if empty).
  Eigen::VectorXd fit(const Eigen::VectorXd& x, const std::vector<double>& boost = {});
  // The projection onto C N z = 0 in the metric of the Jacobians: three times
  // z -= (M + k (C N)^T (C N))^-1 k (C N)^T (C N) z, M = sum_t w_t N_t^T N_t, k = 1e10; each
  // pass divides the residual by about 1 + k lambda (lambda the row scale, about 1).
  void project(Eigen::VectorXd& z);
  // det J_t(N z) per tetrahedron, and their minimum.
  std::vector<double> dets(const Eigen::VectorXd& z) const;
  double min_det(const Eigen::VectorXd& z) const;
  int factorizations() const { return factorizations_; }
  int cg_iterations() const { return cg_iterations_; }

 private:
  using SpMat = Eigen::SparseMatrix<double>;
  using Local = Eigen::Matrix<double, 9, Eigen::Dynamic>;
  // Sum over tetrahedra of N_t^T (w_t m_t(t)) N_t, where m_t is 9 x 9, on the pattern of every
  // matrix factored (explicit zeros kept): the local products in parallel, then added into the
  // values in tetrahedron order (the same sums for any thread count). Returns one matrix
  // reused by every call (no allocation per Newton step).
  SpMat& local_sum(const std::vector<Eigen::Matrix<double, 9, 9>>& blocks);
  // `a` (on the pattern) += s (C N)^T (C N).
  void add_ctc(SpMat& a, double s) const;
  double energy(const Eigen::VectorXd& x, double mu) const;
  void add_pins(SpMat& a) const;
  // The Newton direction d = -h^-1 g: conjugate gradients preconditioned with the last
  // factorisation of a Hessian while they converge in 25 iterations (to 1e-8 of |g|), else h
  // factored anew; before the first factor of a space of kLargeSpace unknowns or more,
  // Jacobi-preconditioned gradients are tried first.
  static constexpr int kLargeSpace = 100000;
  using Preconditioner = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
  bool direction(const SpMat& h, const Eigen::VectorXd& g, Eigen::VectorXd& d);
  bool conjugate_gradients(const SpMat& h, const Eigen::VectorXd& g, Eigen::VectorXd& d, const Preconditioner& m,
                           int iterations, double tolerance);

  RowMat basis_;
  RowMat cn_;       // C N
  SpMat ctc_;       // (C N)^T (C N)
  std::vector<double> weight_;
  std::vector<std::vector<int>> cols_;  // per tetrahedron, the columns of N it touches
  std::vector<Local> local_;            // per tetrahedron, N restricted to them
  SpMat pattern_;                       // the local blocks, C^T C and the diagonal (values 0)
  std::vector<std::size_t> offset_;     // per tetrahedron, where its k x k block starts in slot_
  std::vector<int> slot_;               // the value index in pattern_ of each local entry
  std::vector<int> ctc_slot_;           // the value index in pattern_ of each entry of ctc_
  std::vector<int> pin_slot_;           // the value index in pattern_ of each pinned diagonal
  std::vector<double> products_;        // the local k x k products of local_sum
  SpMat assembled_;                     // what local_sum returns
  bool parallel_;
  SpdSolver solver_;
  bool preconditioner_ = false;  // solver_ holds the factor of an earlier Hessian
  int factorizations_ = 0, cg_iterations_ = 0;
};

}  // namespace hexable
