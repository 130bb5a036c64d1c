#include "core/param/seamless/integrable_jacobians.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "core/param/jacobian_energy.h"
#include "core/param/seamless/spd_solver.h"

namespace hexable {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

Eigen::Matrix3d jac(const Eigen::VectorXd& x, int t) {
  return unflatten(x.segment<9>(9 * t));
}

// Per-tetrahedron terms are computed in parallel into arrays and summed in order, so results
// do not depend on the thread count.
double deformation(const SeamlessSystem& s, const Eigen::VectorXd& x, bool parallel) {
  std::vector<double> e(s.tets);
#pragma omp parallel for schedule(static) if (parallel)
  for (int t = 0; t < s.tets; ++t) e[t] = s.weight[t] * symmetric_dirichlet(jac(x, t));
  return std::accumulate(e.begin(), e.end(), 0.0);
}

double energy(const SeamlessSystem& s, const Eigen::VectorXd& x, double mu, bool parallel) {
  const double e = deformation(s, x, parallel);
  return std::isfinite(e) ? e + mu * (s.c * x).squaredNorm() : e;
}

double max_step(const SeamlessSystem& s, const Eigen::VectorXd& x, const Eigen::VectorXd& d, bool parallel) {
  std::vector<double> t(s.tets);
#pragma omp parallel for schedule(static) if (parallel)
  for (int i = 0; i < s.tets; ++i) t[i] = max_noninverting_step(jac(x, i), jac(d, i));
  return *std::min_element(t.begin(), t.end());
}

// The block diagonal of the projected deformation Hessians, and the gradient.
SpMat deformation_hessian(const SeamlessSystem& s, const Eigen::VectorXd& x, Eigen::VectorXd& g, bool parallel) {
  std::vector<Eigen::Triplet<double>> trip(81 * static_cast<std::size_t>(s.tets));
  g.resize(x.size());
#pragma omp parallel for schedule(static) if (parallel)
  for (int t = 0; t < s.tets; ++t) {
    Vec9 gt;
    Mat9 ht;
    symmetric_dirichlet_derivatives(jac(x, t), gt, ht, true);
    g.segment<9>(9 * t) = s.weight[t] * gt;
    for (int r = 0; r < 9; ++r)
      for (int c = 0; c < 9; ++c) trip[81 * t + 9 * r + c] = {9 * t + r, 9 * t + c, s.weight[t] * ht(r, c)};
  }
  SpMat h(x.size(), x.size());
  h.setFromTriplets(trip.begin(), trip.end());
  return h;
}

class Stage {
 public:
  Stage(const SeamlessSystem& s, const SpMat& ctc, SpdSolver& solver, bool parallel)
      : s_(s), ctc_(ctc), solver_(solver), parallel_(parallel) {}

  // Projected Newton at penalty mu; returns the steps taken.
  int run(Eigen::VectorXd& x, double mu, int max_steps) {
    int steps = 0;
    for (; steps < max_steps; ++steps) {
      Eigen::VectorXd g;
      SpMat h = deformation_hessian(s_, x, g, parallel_);
      g += 2 * mu * (ctc_ * x);
      h += (2 * mu) * ctc_;
      if (!solver_.factorize(h)) break;
      const Eigen::VectorXd d = -solver_.solve(g);
      const double decrement = -g.dot(d);
      if (!(decrement > 1e-14 * s_.tets)) break;
      double step = std::min(1.0, 0.8 * max_step(s_, x, d, parallel_));
      const double e0 = energy(s_, x, mu, parallel_);
      bool accepted = false;
      for (int k = 0; k < 40 && !accepted; ++k, step *= 0.5) {
        Eigen::VectorXd y = x + step * d;
        if (energy(s_, y, mu, parallel_) <= e0 - 1e-4 * step * decrement) {
          x = std::move(y);
          accepted = true;
        }
      }
      if (!accepted) break;
      if (decrement < 1e-9 * s_.tets) {  // converged for this mu: the next stage refines
        ++steps;
        break;
      }
    }
    return steps;
  }

 private:
  const SeamlessSystem& s_;
  const SpMat& ctc_;
  SpdSolver& solver_;
  bool parallel_;
};

double max_abs(const Eigen::VectorXd& r) {
  return r.size() ? r.cwiseAbs().maxCoeff() : 0;
}

int worst_group(const SeamlessSystem& s, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = s.c * x;
  int worst = -1;
  double best = -1;
  for (std::size_t k = 0; k < s.groups.size(); ++k) {
    const double n = r.segment(s.groups[k].first_row, s.groups[k].rows).norm();
    if (n > best) best = n, worst = static_cast<int>(k);
  }
  return worst;
}

}  // namespace

IntegrableResult optimise_jacobians(const SeamlessSystem& s, const IntegrableOptions& o,
                                    const IntegrableProgress& progress) {
  IntegrableResult r;
  r.x = s.initial;
  const SpMat ct = s.c.transpose();
  const SpMat ctc = ct * SpMat(s.c);
  SpMat pattern = ctc;
  SpMat id(ctc.rows(), ctc.cols());
  {
    std::vector<Eigen::Triplet<double>> trip;
    for (int t = 0; t < s.tets; ++t)
      for (int a = 0; a < 9; ++a)
        for (int b = 0; b < 9; ++b) trip.emplace_back(9 * t + a, 9 * t + b, a == b ? 1.0 : 0.0);
    id.setFromTriplets(trip.begin(), trip.end());
  }
  pattern += id;  // the block diagonal, full 9 x 9 blocks: the pattern of every Hessian
  SpdSolver solver;
  solver.analyze(pattern);
  r.initial_residual = r.residual = max_abs(s.c * r.x);
  Stage stage(s, ctc, solver, s.tets >= o.parallel_min_tets);
  std::vector<double> history;
  for (double mu = o.penalty_start; r.residual > o.tolerance && mu <= o.penalty_max; mu *= o.penalty_factor) {
    r.newton_steps += stage.run(r.x, mu, o.newton_per_stage);
    ++r.stages;
    r.residual = max_abs(s.c * r.x);
    history.push_back(r.residual);
    if (progress) progress(mu, r.newton_steps, r.residual);
    // A feasible penalty problem lowers the residual about mu-fold per stage once mu dominates
    // (the first stages may raise it); one that three stages from the fifth on (a thousandfold
    // mu) left above half has stalled: integrability is not met with det J > 0 (the zipper
    // node of docs/meshability.md), and further stages only cost.
    const std::size_t k = history.size();
    if (k >= 5 && history[k - 1] > o.stall_ratio * history[k - 4]) {
      r.stalled = true;
      break;
    }
  }
  r.converged = r.residual <= o.tolerance;
  if (!r.converged) {
    r.worst_group = worst_group(s, r.x);
    return r;
  }
  // The projection onto C x = 0, with the symbolic analysis above (eps I on the diagonal).
  SpMat p = ctc + 1e-12 * id;
  if (solver.factorize(p))
    for (int k = 0; k < 3; ++k) r.x -= solver.solve(ctc * r.x);
  r.projected_residual = max_abs(s.c * r.x);
  return r;
}

}  // namespace hexable
