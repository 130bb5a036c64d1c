#include "core/param/seamless/spd_solver.h"

#include <Eigen/CholmodSupport>
#include <string>

#include "core/util/error.h"

namespace hexable {

struct SpdSolver::Impl {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
};

namespace {

// CHOLMOD reports out of memory in its status; anything it would print goes to stdout, where it
// would corrupt a --json report, so its printing is off and the status becomes an error.
void check_memory(cholmod_common& c, Eigen::Index n) {
  if (c.status == CHOLMOD_OUT_OF_MEMORY)
    throw Error("CHOLMOD: out of memory factoring " + std::to_string(n) + " unknowns");
}

}  // namespace

SpdSolver::SpdSolver() : impl_(std::make_unique<Impl>()) { impl_->llt.cholmod().print = 0; }
SpdSolver::~SpdSolver() = default;

void SpdSolver::analyze(const Eigen::SparseMatrix<double>& pattern) {
  impl_->llt.analyzePattern(pattern);
  check_memory(impl_->llt.cholmod(), pattern.rows());
}

bool SpdSolver::factorize(const Eigen::SparseMatrix<double>& a) {
  impl_->llt.factorize(a);
  check_memory(impl_->llt.cholmod(), a.rows());
  return impl_->llt.info() == Eigen::Success;
}

Eigen::VectorXd SpdSolver::solve(const Eigen::VectorXd& b) const {
  return impl_->llt.solve(b);
}

}  // namespace hexable
