// The sparse symmetric positive definite solves of the seamless map (integrable_jacobians.h):
// CHOLMOD's supernodal Cholesky factorisation (libsuitesparse-dev) with one symbolic analysis
// reused for every matrix of the same pattern. Supernodal because the Hessians of a whole
// mesh (9 unknowns per tetrahedron, 9 x 9 blocks between face neighbours) factor into dense
// fronts that BLAS handles far faster than Eigen's simplicial LDL^T (docs/performance.md).
#pragma once
#include <Eigen/SparseCore>
#include <memory>

namespace hexable {

class SpdSolver {
 public:
  SpdSolver();
  ~SpdSolver();
  SpdSolver(const SpdSolver&) = delete;
  SpdSolver& operator=(const SpdSolver&) = delete;
  // Both throw hexable::Error when CHOLMOD runs out of memory.
  void analyze(const Eigen::SparseMatrix<double>& pattern);
  // False when the matrix is not (numerically) positive definite.
  bool factorize(const Eigen::SparseMatrix<double>& a);
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexable
