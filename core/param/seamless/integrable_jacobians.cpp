#include "core/param/seamless/integrable_jacobians.h"

#include <cmath>
#include <memory>
#include <vector>

#include "core/param/projected_newton.h"

namespace hexable {

namespace {

using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;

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

// The two spaces of the continuation: the corner classes of cut_space.h once a least-squares
// fit of them to the current Jacobians inverts no tetrahedron, the per-tetrahedron Jacobians
// (N = I) until then.
class Continuation {
 public:
  Continuation(const SeamlessSystem& s, const CutSpace& cut, const IntegrableOptions& o, IntegrableResult& r,
               const IntegrableProgress& progress)
      : s_(s), o_(o), r_(r), progress_(progress), parallel_(s.tets >= o.parallel_min_tets) {
    if (cut.basis.cols() > 0) reduced_ = std::make_unique<ProjectedNewton>(cut.basis, s.c, s.weight, parallel_, cut.pinned);
  }

  // Moves to the corner classes when their fit to x is locally injective. A fit that inverts
  // tetrahedra is refitted with their weights raised tenfold, up to `fit_reweightings` times:
  // any injective point of the classes is a start, and refits cost one factorisation of the
  // classes' space each, far less than Newton steps on the 9 n per-tetrahedron unknowns.
  bool try_reduce(const Eigen::VectorXd& x, int reweightings = 0) {
    if (!reduced_ || in_reduced_) return in_reduced_;
    Eigen::VectorXd z = reduced_->fit(x);
    std::vector<double> boost;
    for (int k = 0; k < reweightings && !(reduced_->min_det(z) > o_.reduce_min_det); ++k) {
      const std::vector<double> det = reduced_->dets(z);
      boost.resize(det.size(), 1.0);
      for (std::size_t t = 0; t < det.size(); ++t)
        if (!(det[t] > o_.reduce_min_det)) boost[t] *= 10;
      z = reduced_->fit(x, boost);
      ++r_.refits;
    }
    if (!(reduced_->min_det(z) > o_.reduce_min_det)) return false;
    z_ = std::move(z);
    in_reduced_ = true;
    r_.reduced = true;
    r_.unknowns = reduced_->dims();
    r_.x = reduced_->jacobians(z_);
    return true;
  }

  void stage(double mu) {
    if (in_reduced_) {
      const int f0 = reduced_->factorizations(), c0 = reduced_->cg_iterations();
      // A stage ends once the residual is within the tolerance: the projection takes it from
      // there (further steps would only lower the distortion energy).
      int taken = 0;
      r_.newton_steps += reduced_->stage(z_, mu, o_.newton_per_stage, [&](const Eigen::VectorXd& z) {
        const double residual = reduced_->residual(z);
        if (progress_) progress_(mu, r_.newton_steps + ++taken, residual, false);
        return residual <= o_.tolerance;
      });
      r_.factorizations += reduced_->factorizations() - f0;
      r_.cg_iterations += reduced_->cg_iterations() - c0;
      r_.x = reduced_->jacobians(z_);
      return;
    }
    if (!full_) {
      RowMat id(9 * s_.tets, 9 * s_.tets);
      id.setIdentity();
      full_ = std::make_unique<ProjectedNewton>(id, s_.c, s_.weight, parallel_);
      r_.unknowns = 9 * s_.tets;
    }
    // The fit is tried after every step: the corner classes' steps cost far less.
    Eigen::VectorXd x = r_.x;
    const int f0 = full_->factorizations(), c0 = full_->cg_iterations();
    const int steps = full_->stage(x, mu, o_.newton_per_stage, [&](const Eigen::VectorXd& y) { return try_reduce(y); });
    r_.newton_steps += steps;
    r_.full_steps += steps;
    r_.factorizations += full_->factorizations() - f0;
    r_.cg_iterations += full_->cg_iterations() - c0;
    if (in_reduced_)
      full_.reset();  // not inside its own stage (try_reduce runs there)
    else
      r_.x = std::move(x);
  }

  // The projection of project() tried before the residual reaches the tolerance: kept when it
  // leaves the rows at the tolerance and the smallest det J at least half what it was (J moves
  // by about the residual, so a near-integrable injective map stays injective).
  bool try_project() {
    if (!in_reduced_) return false;
    Eigen::VectorXd z = z_;
    reduced_->project(z);
    if (!(reduced_->residual(z) <= o_.tolerance) || !(reduced_->min_det(z) >= 0.5 * reduced_->min_det(z_))) return false;
    z_ = std::move(z);
    r_.x = reduced_->jacobians(z_);
    return true;
  }

  void project() {
    if (in_reduced_) {
      reduced_->project(z_);
      r_.x = reduced_->jacobians(z_);
    } else if (full_) {
      full_->project(r_.x);
    }
  }

 private:
  const SeamlessSystem& s_;
  const IntegrableOptions& o_;
  IntegrableResult& r_;
  const IntegrableProgress& progress_;
  bool parallel_;
  std::unique_ptr<ProjectedNewton> reduced_, full_;
  bool in_reduced_ = false;
  Eigen::VectorXd z_;
};

}  // namespace

IntegrableResult optimise_jacobians(const SeamlessSystem& s, const CutSpace& cut, const IntegrableOptions& o,
                                    const IntegrableProgress& progress) {
  IntegrableResult r;
  r.x = s.initial;
  r.unknowns = 9 * s.tets;
  r.initial_residual = r.residual = max_abs(s.c * r.x);
  const bool integrable = r.residual <= o.tolerance;
  if (!integrable) r.flat_tets = cut.flat_tets;
  if (!r.flat_tets.empty()) {
    r.worst_group = worst_group(s, r.x);
    return r;
  }
  Continuation run(s, cut, o, r, progress);
  run.try_reduce(r.x, o.fit_reweightings);
  // A start already within the tolerance (frames integrable to 1e-7 but not to round-off) is
  // projected like the end of a continuation: the map's conformity test (map_validity.h) asks
  // for the residual at round-off, not at the tolerance.
  if (integrable) {
    r.converged = true;
    run.project();
    r.projected_residual = max_abs(s.c * r.x);
    return r;
  }
  std::vector<double> history;
  for (double mu = o.penalty_start; r.residual > o.tolerance && mu <= o.penalty_max; mu *= o.penalty_factor) {
    run.stage(mu);
    ++r.stages;
    r.residual = max_abs(s.c * r.x);
    history.push_back(r.residual);
    if (progress) progress(mu, r.newton_steps, r.residual, true);
    const std::size_t k = history.size();
    // Near integrable: the projection may already give an injective map (the stages left would
    // only lower the residual toward the tolerance).
    if (k >= 2 && r.residual > o.tolerance && r.residual <= o.project_from && run.try_project()) {
      r.converged = r.early_projection = true;
      r.projected_residual = max_abs(s.c * r.x);
      return r;
    }
    // A feasible penalty problem lowers the residual about as much as mu grows once mu dominates
    // (the first stages may raise it); one that three stages from the fifth on left above half
    // has stalled: integrability is not met with det J > 0 (the zipper
    // node of docs/meshability.md), and further stages only cost.
    if (k >= 5 && history[k - 1] > o.stall_ratio * history[k - 4]) {
      r.stalled = true;
      break;
    }
    // Out of reach: at that rate (the residual divided by the factor of mu per stage) the
    // stages left cannot bring it to the tolerance, even with reach_margin to spare; the first
    // stage, whose residual still falls from that of F^-1, is not judged.
    int left = 0;
    for (double m = mu * o.penalty_factor; m <= o.penalty_max; m *= o.penalty_factor) ++left;
    if (k >= 2 && o.reach_margin > 0 && r.residual > o.reach_margin * o.tolerance * std::pow(o.penalty_factor, left)) {
      r.stalled = true;
      break;
    }
  }
  r.converged = r.residual <= o.tolerance;
  if (!r.converged) {
    r.worst_group = worst_group(s, r.x);
    return r;
  }
  run.project();
  r.projected_residual = max_abs(s.c * r.x);
  return r;
}

}  // namespace hexable
