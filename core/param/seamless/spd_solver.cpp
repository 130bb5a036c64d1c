#include "core/param/seamless/spd_solver.h"

#include <Eigen/CholmodSupport>

namespace hexable {

struct SpdSolver::Impl {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
};

SpdSolver::SpdSolver() : impl_(std::make_unique<Impl>()) {}
SpdSolver::~SpdSolver() = default;

void SpdSolver::analyze(const Eigen::SparseMatrix<double>& pattern) {
  impl_->llt.analyzePattern(pattern);
}

bool SpdSolver::factorize(const Eigen::SparseMatrix<double>& a) {
  impl_->llt.factorize(a);
  return impl_->llt.info() == Eigen::Success;
}

Eigen::VectorXd SpdSolver::solve(const Eigen::VectorXd& b) const {
  return impl_->llt.solve(b);
}

}  // namespace hexable
