#include "core/param/projected_newton.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/param/jacobian_energy.h"

namespace hexable {

namespace {

Eigen::Matrix3d jac(const Eigen::VectorXd& x, int t) {
  return unflatten(x.segment<9>(9 * t));
}

double max_abs(const Eigen::VectorXd& r) {
  return r.size() ? r.cwiseAbs().maxCoeff() : 0;
}

}  // namespace

ProjectedNewton::ProjectedNewton(const RowMat& basis, const RowMat& c, std::vector<double> weight, bool parallel,
                                 const std::vector<int>& pinned)
    : basis_(basis), weight_(std::move(weight)), parallel_(parallel) {
  cn_ = c * basis_;
  ctc_ = SpMat(cn_.transpose()) * SpMat(cn_);
  const int n = static_cast<int>(weight_.size());
  cols_.resize(n);
  local_.resize(n);
  for (int t = 0; t < n; ++t) {
    std::vector<int>& cols = cols_[t];
    for (int r = 9 * t; r < 9 * t + 9; ++r)
      for (RowMat::InnerIterator it(basis_, r); it; ++it) cols.push_back(static_cast<int>(it.col()));
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    local_[t] = Local::Zero(9, static_cast<int>(cols.size()));
    for (int r = 9 * t; r < 9 * t + 9; ++r)
      for (RowMat::InnerIterator it(basis_, r); it; ++it)
        local_[t](r - 9 * t, static_cast<int>(std::lower_bound(cols.begin(), cols.end(), it.col()) - cols.begin())) +=
            it.value();
  }
  offset_.assign(n + 1, 0);
  for (int t = 0; t < n; ++t) offset_[t + 1] = offset_[t] + cols_[t].size() * cols_[t].size();
  // The pattern of every matrix factored: the local blocks (full) plus C^T C and the diagonal.
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(offset_[n] + ctc_.nonZeros() + dims());
  for (int t = 0; t < n; ++t)
    for (int b : cols_[t])
      for (int a : cols_[t]) trip.emplace_back(a, b, 0.0);
  for (int k = 0; k < ctc_.outerSize(); ++k)
    for (SpMat::InnerIterator it(ctc_, k); it; ++it) trip.emplace_back(static_cast<int>(it.row()), k, 0.0);
  for (int c = 0; c < dims(); ++c) trip.emplace_back(c, c, 0.0);
  pattern_.resize(dims(), dims());
  pattern_.setFromTriplets(trip.begin(), trip.end());
  pattern_.makeCompressed();
  auto slot = [&](int r, int c) {
    const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[c];
    const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[c + 1];
    return static_cast<int>(std::lower_bound(begin, end, r) - pattern_.innerIndexPtr());
  };
  slot_.resize(offset_[n]);
  for (int t = 0; t < n; ++t) {
    std::size_t i = offset_[t];
    for (int b : cols_[t])
      for (int a : cols_[t]) slot_[i++] = slot(a, b);
  }
  for (int k = 0; k < ctc_.outerSize(); ++k)
    for (SpMat::InnerIterator it(ctc_, k); it; ++it) ctc_slot_.push_back(slot(static_cast<int>(it.row()), k));
  for (int c : pinned) pin_slot_.push_back(slot(c, c));
  solver_.analyze(pattern_);
}

ProjectedNewton::SpMat& ProjectedNewton::local_sum(const std::vector<Eigen::Matrix<double, 9, 9>>& blocks) {
  const int n = static_cast<int>(weight_.size());
  products_.resize(offset_[n]);
#pragma omp parallel for schedule(static) if (parallel_)
  for (int t = 0; t < n; ++t) {
    const int k = static_cast<int>(cols_[t].size());
    Eigen::Map<Eigen::MatrixXd>(products_.data() + offset_[t], k, k) =
        local_[t].transpose() * (weight_[t] * blocks[t]) * local_[t];
  }
  if (assembled_.nonZeros() != pattern_.nonZeros()) assembled_ = pattern_;
  double* v = assembled_.valuePtr();
  std::fill(v, v + assembled_.nonZeros(), 0.0);
  for (std::size_t i = 0; i < products_.size(); ++i) v[slot_[i]] += products_[i];
  return assembled_;
}

void ProjectedNewton::add_ctc(SpMat& a, double s) const {
  double* v = a.valuePtr();
  const double* c = ctc_.valuePtr();
  for (std::size_t i = 0; i < ctc_slot_.size(); ++i) v[ctc_slot_[i]] += s * c[i];
}

void ProjectedNewton::add_pins(SpMat& a) const {
  if (pin_slot_.empty()) return;
  const double mean = a.diagonal().mean();
  for (int i : pin_slot_) a.valuePtr()[i] += mean;
}

double ProjectedNewton::residual(const Eigen::VectorXd& z) const {
  return max_abs(cn_ * z);
}

double ProjectedNewton::energy(const Eigen::VectorXd& z, double mu) const {
  const Eigen::VectorXd x = basis_ * z;
  const int n = static_cast<int>(weight_.size());
  std::vector<double> e(n);
#pragma omp parallel for schedule(static) if (parallel_)
  for (int t = 0; t < n; ++t) e[t] = weight_[t] * symmetric_dirichlet(jac(x, t));
  const double d = std::accumulate(e.begin(), e.end(), 0.0);
  return std::isfinite(d) ? d + mu * (cn_ * z).squaredNorm() : d;
}

std::vector<double> ProjectedNewton::dets(const Eigen::VectorXd& z) const {
  const Eigen::VectorXd x = basis_ * z;
  const int n = static_cast<int>(weight_.size());
  std::vector<double> out(n);
#pragma omp parallel for schedule(static) if (parallel_)
  for (int t = 0; t < n; ++t) out[t] = jac(x, t).determinant();
  return out;
}

double ProjectedNewton::min_det(const Eigen::VectorXd& z) const {
  const std::vector<double> d = dets(z);
  return d.empty() ? std::numeric_limits<double>::infinity() : *std::min_element(d.begin(), d.end());
}

int ProjectedNewton::stage(Eigen::VectorXd& z, double mu, int max_steps,
                           const std::function<bool(const Eigen::VectorXd&)>& stop) {
  const int n = static_cast<int>(weight_.size());
  std::vector<Eigen::Matrix<double, 9, 9>> blocks(n);
  Eigen::VectorXd gx(9 * n);
  int steps = 0;
  for (; steps < max_steps; ++steps) {
    const Eigen::VectorXd x = basis_ * z;
#pragma omp parallel for schedule(static) if (parallel_)
    for (int t = 0; t < n; ++t) {
      Vec9 gt;
      symmetric_dirichlet_derivatives(jac(x, t), gt, blocks[t], true);
      gx.segment<9>(9 * t) = weight_[t] * gt;
    }
    const Eigen::VectorXd g = basis_.transpose() * gx + 2 * mu * (ctc_ * z);
    SpMat& h = local_sum(blocks);
    add_ctc(h, 2 * mu);
    add_pins(h);
    Eigen::VectorXd d;
    if (!direction(h, g, d)) break;
    const double decrement = -g.dot(d);
    if (!(decrement > 1e-14 * n)) break;
    const Eigen::VectorXd dx = basis_ * d;
    std::vector<double> limit(n);
#pragma omp parallel for schedule(static) if (parallel_)
    for (int t = 0; t < n; ++t) limit[t] = max_noninverting_step(jac(x, t), jac(dx, t));
    double step = std::min(1.0, 0.8 * *std::min_element(limit.begin(), limit.end()));
    const double e0 = energy(z, mu);
    bool accepted = false;
    for (int k = 0; k < 40 && !accepted; ++k, step *= 0.5) {
      Eigen::VectorXd y = z + step * d;
      if (energy(y, mu) <= e0 - 1e-4 * step * decrement) {
        z = std::move(y);
        accepted = true;
      }
    }
    if (!accepted) break;
    if (decrement < 1e-9 * n || (stop && stop(z))) {  // converged for this mu, or asked to stop
      ++steps;
      break;
    }
  }
  return steps;
}

bool ProjectedNewton::direction(const SpMat& h, const Eigen::VectorXd& g, Eigen::VectorXd& d) {
  if (preconditioner_) {
    if (conjugate_gradients(h, g, d, [&](const Eigen::VectorXd& r) { return solver_.solve(r); }, 25, 1e-16)) return true;
  } else if (dims() >= kLargeSpace) {
    // No factor yet of a large space (the per-tetrahedron unknowns of a big mesh, whose
    // factorisation costs minutes): Jacobi-preconditioned gradients first, to 1e-6 of |g|.
    const Eigen::VectorXd inv = h.diagonal().cwiseInverse();
    if (conjugate_gradients(h, g, d, [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(inv.cwiseProduct(r)); },
                            1000, 1e-12))
      return true;
  }
  preconditioner_ = solver_.factorize(h);
  ++factorizations_;
  if (!preconditioner_) return false;
  d = -solver_.solve(g);
  return true;
}

// d = -h^-1 g by preconditioned conjugate gradients from d = 0 (every iterate is then a
// descent direction); false when `iterations` do not bring |r|^2 below `tolerance` |g|^2.
bool ProjectedNewton::conjugate_gradients(const SpMat& h, const Eigen::VectorXd& g, Eigen::VectorXd& d,
                                          const Preconditioner& m, int iterations, double tolerance) {
  d = Eigen::VectorXd::Zero(g.size());
  Eigen::VectorXd r = -g, z = m(r), p = z;
  double rz = r.dot(z);
  const double stop = tolerance * g.squaredNorm();
  for (int k = 0; k < iterations; ++k) {
    ++cg_iterations_;
    const Eigen::VectorXd hp = h * p;
    const double php = p.dot(hp);
    if (!(php > 0)) return false;
    const double a = rz / php;
    d += a * p;
    r -= a * hp;
    if (r.squaredNorm() <= stop) return true;
    z = m(r);
    const double rz1 = r.dot(z);
    p = z + (rz1 / rz) * p;
    rz = rz1;
  }
  return false;
}

Eigen::VectorXd ProjectedNewton::fit(const Eigen::VectorXd& x, const std::vector<double>& boost) {
  const int n = static_cast<int>(weight_.size());
  std::vector<Eigen::Matrix<double, 9, 9>> eye(n, Eigen::Matrix<double, 9, 9>::Identity());
  if (!boost.empty())
    for (int t = 0; t < n; ++t) eye[t] *= boost[t];
  SpMat& a = local_sum(eye);
  add_pins(a);
  preconditioner_ = false;
  Eigen::VectorXd wx(x.size());
  for (int t = 0; t < n; ++t) wx.segment<9>(9 * t) = weight_[t] * (boost.empty() ? 1.0 : boost[t]) * x.segment<9>(9 * t);
  if (!solver_.factorize(a)) return Eigen::VectorXd::Zero(dims());
  return solver_.solve(basis_.transpose() * wx);
}

void ProjectedNewton::project(Eigen::VectorXd& z) {
  const int n = static_cast<int>(weight_.size());
  std::vector<Eigen::Matrix<double, 9, 9>> eye(n, Eigen::Matrix<double, 9, 9>::Identity());
  const double kappa = 1e10;
  SpMat& p = local_sum(eye);
  add_pins(p);
  add_ctc(p, kappa);
  preconditioner_ = false;
  if (solver_.factorize(p))
    for (int k = 0; k < 3; ++k) z -= solver_.solve(kappa * (ctc_ * z));
}

}  // namespace hexable
