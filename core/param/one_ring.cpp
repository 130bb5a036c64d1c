#include "core/param/one_ring.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "core/field/star_charts.h"
#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_orientation.h"
#include "core/param/alignment_space.h"
#include "core/param/jacobian_energy.h"
#include "core/param/star_start.h"

namespace hexable {

const char* one_ring_failure_name(OneRingFailure f) {
  switch (f) {
    case OneRingFailure::none: return "none";
    case OneRingFailure::compound_edge: return "compound_edge";
    case OneRingFailure::integrability: return "integrability";
    case OneRingFailure::alignment: return "alignment";
    case OneRingFailure::inverted: return "inverted";
    case OneRingFailure::wrong_side: return "wrong_side";
    case OneRingFailure::edge_angle: return "edge_angle";
    case OneRingFailure::degenerate_tet: return "degenerate_tet";
  }
  return "?";
}

const char* one_ring_start_name(OneRingStart s) {
  switch (s) {
    case OneRingStart::frames: return "frames";
    case OneRingStart::conforming: return "conforming";
    case OneRingStart::charts: return "charts";
  }
  return "?";
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

Eigen::Matrix3d jacobian(const Eigen::VectorXd& x, int i) {
  return unflatten(x.segment<9>(9 * i));
}

// The exact shortcut of one_ring.h: an interior vertex off every feature, trivial monodromy on
// its star (exact group arithmetic), every edge of field valence 4.
bool trivial_star(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, int v) {
  if (m.vertex_boundary[v] || is_feature_point(m, v)) return false;
  const auto regular_edges_at_v = [&](int t) {
    for (int e : m.tet_edges[t])
      if ((m.edges[e][0] == v || m.edges[e][1] == v) &&
          (on_feature_curve(m, e) || types[e].kind != EdgeKind::regular || types[e].valence != 4))
        return false;
    return true;
  };
  if (!regular_edges_at_v(vertex_tets(m, v)[0])) return false;
  // Charts by the walk of star_charts.h: every face through v off the features, and every path
  // to a tetrahedron giving it the same chart.
  thread_local StarCharts s;
  const bool walked = walk_star(m, f, v, s, [&](int h, int to, Oct r, bool first) {
    if (on_feature_surface(m, h)) return false;
    return first ? regular_edges_at_v(s.tets[to]) : s.transport[to] == r;
  });
  return walked && s.queue.size() == s.tets.size();
}

double energy(const StarSystem& s, const Eigen::VectorXd& x, double mu, double ws = 0) {
  double e = ws > 0 ? ws * x.dot(s.smoothness * x) : 0;
  for (std::size_t i = 0; i < s.tets.size(); ++i) e += s.weight[i] * symmetric_dirichlet(jacobian(x, static_cast<int>(i)));
  if (!std::isfinite(e)) return e;
  return e + mu * (s.c * x).squaredNorm();
}

// The continuation's linear algebra in the coordinates z of the hard-alignment space
// (x = x_start + N z, N block diagonal per tetrahedron: alignment_space.h). N^T C^T C N and
// N^T L N are formed once per start, and the Hessian's pattern (the per-tetrahedron blocks plus
// those two) is the same at every Newton step, so its symbolic analysis is done once per start
// and each step only assembles the blocks and factors.
class StarNewton {
 public:
  StarNewton(const StarSystem& s, const SpMat& basis) : s_(s), basis_(basis), basis_t_(basis.transpose()) {
    const SpMat ctc = SpMat(s.c.transpose()) * SpMat(s.c);
    ctc_ = SpMat(basis_t_ * ctc * basis_);
    smooth_ = SpMat(basis_t_ * s.smoothness * basis_);
    const int n = static_cast<int>(s.tets.size());
    blocks_.assign(n, {0, 0});
    // Block diagonal: the columns of tetrahedron i are contiguous, each nonzero in its 9 rows only.
    for (int c = static_cast<int>(basis_.cols()) - 1; c >= 0; --c)
      for (SpMat::InnerIterator it(basis_, c); it; ++it) {
        auto& [first, count] = blocks_[it.row() / 9];
        first = c, ++count;
        break;
      }
    for (int i = 0; i < n; ++i) local_.emplace_back(basis_.block(9 * i, blocks_[i].first, 9, blocks_[i].second));
  }

  // One stage at penalty mu and smoothness weight ws: projected Newton with a non-inverting
  // line search. Returns the number of Newton steps taken.
  int stage(Eigen::VectorXd& x, double mu, double ws, const OneRingOptions& o) {
    const int n = static_cast<int>(s_.tets.size());
    const SpMat fixed = (2 * mu) * ctc_ + (2 * ws) * smooth_;
    int steps = 0;
    for (; steps < o.newton_per_stage; ++steps) {
      Eigen::VectorXd g = basis_t_ * (2 * mu * (s_.c.transpose() * (s_.c * x)) + 2 * ws * (s_.smoothness * x));
      std::vector<Eigen::Triplet<double>> t;
      t.reserve(81 * n);
      for (int i = 0; i < n; ++i) {
        const auto [c0, k] = blocks_[i];
        if (k == 0) continue;
        Vec9 gi;
        Mat9 hi;
        symmetric_dirichlet_derivatives(jacobian(x, i), gi, hi, true);
        const Eigen::MatrixXd& b = local_[i];
        g.segment(c0, k) += s_.weight[i] * (b.transpose() * gi);
        const Eigen::MatrixXd hr = s_.weight[i] * (b.transpose() * hi * b);
        for (int r = 0; r < k; ++r)
          for (int c = 0; c < k; ++c) t.emplace_back(c0 + r, c0 + c, hr(r, c));
      }
      SpMat h(basis_.cols(), basis_.cols());
      h.setFromTriplets(t.begin(), t.end());
      h += fixed;
      if (!analyzed_) ldlt_.analyzePattern(h), analyzed_ = true;
      ldlt_.factorize(h);
      if (ldlt_.info() != Eigen::Success) break;
      const Eigen::VectorXd z = ldlt_.solve(g);
      const Eigen::VectorXd d = -(basis_ * z);
      const double decrement = g.dot(z);
      if (!(decrement > 1e-14)) break;
      double step = 1;
      for (int i = 0; i < n; ++i)
        step = std::min(step, 0.8 * max_noninverting_step(jacobian(x, i), unflatten(d.segment<9>(9 * i))));
      const double e0 = energy(s_, x, mu, ws);
      bool accepted = false;
      for (int k = 0; k < 40 && !accepted; ++k, step *= 0.5) {
        const Eigen::VectorXd y = x + step * d;
        if (energy(s_, y, mu, ws) <= e0 - 1e-4 * step * decrement) {
          x = y;
          accepted = true;
        }
      }
      if (!accepted) break;
      if (decrement < 1e-12) {
        ++steps;
        break;
      }
    }
    return steps;
  }

 private:
  const StarSystem& s_;
  const SpMat& basis_;
  SpMat basis_t_, ctc_, smooth_;
  std::vector<std::pair<int, int>> blocks_;  // per tetrahedron: first column of N, column count
  std::vector<Eigen::MatrixXd> local_;       // per tetrahedron: its 9 x k block of N
  Eigen::SimplicialLDLT<SpMat> ldlt_;
  bool analyzed_ = false;
};

// The least-squares correction onto C x = 0.
void project(const StarSystem& s, Eigen::VectorXd& x) {
  SpMat cct = s.c * s.c.transpose();
  SpMat eps(cct.rows(), cct.cols());
  eps.setIdentity();
  cct += 1e-12 * eps;
  Eigen::SimplicialLDLT<SpMat> ldlt(cct);
  if (ldlt.info() != Eigen::Success) return;
  for (int k = 0; k < 3; ++k) x -= s.c.transpose() * ldlt.solve(s.c * x);
}

// The constraint group with the largest residual, as the failure to report.
void describe_unmet(const TetMesh& m, const StarSystem& s, const Eigen::VectorXd& x, OneRingResult& r) {
  const Eigen::VectorXd res = s.c * x;
  int worst = 0;
  double best = -1;
  for (std::size_t k = 0; k < s.groups.size(); ++k) {
    const double n = res.segment(s.groups[k].first_row, s.groups[k].rows).norm();
    if (n > best) best = n, worst = static_cast<int>(k);
  }
  const StarConstraintGroup& g = s.groups[worst];
  if (g.kind == StarConstraint::integrability) {
    r.failure = OneRingFailure::integrability;
    r.reason = "integrability (eq. 7.2) across " + half_face_name(g.element) + " (" +
               tet_name(m.half_face_tet(g.element)) + " | " + tet_name(m.half_face_tet(m.opposite[g.element])) +
               ") not met: residual " + fmt(best);
  } else {
    r.failure = OneRingFailure::alignment;
    r.reason = std::string(star_constraint_name(g.kind)) + " alignment of " +
               (g.kind == StarConstraint::feature_curve ? edge_name(g.element) : half_face_name(g.element)) +
               " not met: residual " + fmt(best);
  }
}

// The smallest det J_i and its tetrahedron.
std::pair<double, int> min_det(const StarSystem& s, const Eigen::VectorXd& x) {
  std::pair<double, int> out{std::numeric_limits<double>::infinity(), -1};
  for (std::size_t i = 0; i < s.tets.size(); ++i) {
    const double d = jacobian(x, static_cast<int>(i)).determinant();
    if (d < out.first) out = {d, static_cast<int>(i)};
  }
  return out;
}

// The boundary's turn about v in the map x: the image angles at v of the boundary faces, in
// quarter turns.
double image_boundary_turn(const TetMesh& m, const StarSystem& s, const Eigen::VectorXd& x) {
  double turn = 0;
  for (const StarSide& side : s.sides) {
    if (m.opposite[side.half_face] >= 0) continue;  // a feature face, not the boundary
    const int i = side.tet;
    Eigen::Vector3d u[2];
    for (int k = 0, n = 0; k < 4; ++k)
      if (k != side.slot && k != s.vertex_slot[i]) u[n++] = jacobian(x, i) * s.offset[i].col(k);
    turn += std::atan2(u[0].cross(u[1]).norm(), u[0].dot(u[1]));
  }
  return turn / (std::numbers::pi / 2);
}

// The verdict on the map x once the continuation has met the tolerance: projected onto C x = 0,
// injective, every aligned face on its inner side, every edge angle the field's.
void verdict(const TetMesh& m, const StarSystem& s, Eigen::VectorXd x, const OneRingOptions& o, OneRingResult& r) {
  project(s, x);
  r.projected_residual = s.c.rows() ? (s.c * x).cwiseAbs().maxCoeff() : 0;
  const auto [det, worst] = min_det(s, x);
  r.min_det = det;
  if (!(r.min_det > o.min_det)) {
    r.failure = OneRingFailure::inverted;
    r.reason = "the conforming map inverts " + tet_name(s.tets[worst]) + ": det J = " + fmt(r.min_det);
    return;
  }
  for (const StarSide& side : s.sides) {
    const double u = (jacobian(x, side.tet) * s.offset[side.tet].col(side.slot))[side.axis];
    if (!(side.sign * u < 0)) {
      r.failure = OneRingFailure::wrong_side;
      r.reason = "aligned face " + half_face_name(side.half_face) + ": its tetrahedron maps to the outer side of its plane";
      return;
    }
  }
  for (std::size_t k = 0; k < s.edges.size(); ++k) {
    const double angle = image_edge_angle(s, x, static_cast<int>(k));
    const double want = s.edges[k].valence * std::numbers::pi / 2;
    if (std::abs(angle - want) > o.angle_tolerance) {
      r.failure = OneRingFailure::edge_angle;
      r.reason = "edge " + edge_name(s.edges[k].edge) + ": image angle " + fmt(angle / (std::numbers::pi / 2)) +
                 " x pi/2, field valence " + std::to_string(s.edges[k].valence);
      return;
    }
  }
  r.failure = OneRingFailure::none;
  r.passed = true;
  if (r.boundary) r.boundary_turn = image_boundary_turn(m, s, x);
}

// Whether the continuation cannot reach the tolerance by penalty_max even at the best rate of
// its last two stages: a penalty solution converging to a conforming map has residual about
// lambda / mu (lambda the multipliers), falling by the penalty factor per stage; a stalled one
// (no conforming injective map near the path) falls by a factor below 2 per stage.
bool stalled(const std::vector<double>& history, double mu, const OneRingOptions& o) {
  const std::size_t k = history.size();
  if (o.stall_margin <= 0 || k < 3) return false;
  const double rate = std::min(history[k - 1] / history[k - 2], history[k - 2] / history[k - 3]);
  double predicted = history[k - 1];
  for (double next = mu * o.penalty_factor; next <= o.penalty_max; next *= o.penalty_factor) predicted *= rate;
  return predicted > o.stall_margin * o.tolerance;
}

// The continuation from the start x (det J_i > 0), then the verdict.
void optimise(const TetMesh& m, const StarSystem& s, Eigen::VectorXd x, const OneRingOptions& o, OneRingResult& r) {
  const AlignmentSpace space = hard_alignment(s, x, o.min_det);
  StarNewton newton(s, space.basis);
  r.residual = s.c.rows() ? (s.c * x).cwiseAbs().maxCoeff() : 0;
  double ws = o.smoothness_start;
  std::vector<double> history;  // the residual after each stage
  for (double mu = o.penalty_start; r.residual > o.tolerance && mu <= o.penalty_max; mu *= o.penalty_factor) {
    r.newton_steps += newton.stage(x, mu, ws, o);
    ws *= o.smoothness_factor;
    r.residual = (s.c * x).cwiseAbs().maxCoeff();
    history.push_back(r.residual);
    if (stalled(history, mu, o)) {
      r.stalled = true;
      break;
    }
  }
  if (r.residual > o.tolerance) {
    describe_unmet(m, s, x, r);
    const double last_mu = o.penalty_start * std::pow(o.penalty_factor, static_cast<double>(history.size() - 1));
    if (r.stalled) r.reason += " (stalled: stopped at penalty " + fmt(last_mu) + ")";
    return;
  }
  verdict(m, s, x, o, r);
}

}  // namespace

OneRingResult one_ring_test(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, int v,
                            const OneRingOptions& o) {
  OneRingResult r;
  r.vertex = v;
  r.boundary = m.vertex_boundary[v] != 0;
  if (o.exact_shortcut && trivial_star(m, f, types, v)) {
    r.passed = r.exact = true;
    r.min_det = 1;
    return r;
  }
  for (int t : vertex_tets(m, v))
    if (is_degenerate_tet(m.points, m.tets[t])) {
      r.failure = OneRingFailure::degenerate_tet;
      r.reason = tet_name(t) + " has zero or negative volume: the per-tetrahedron Jacobian of eq. 7.1 is not defined on it";
      return r;
    }
  const StarSystem s = build_star_system(m, f, types, v);
  for (const StarEdge& e : s.edges)
    if (e.kind == EdgeKind::compound) {
      r.failure = OneRingFailure::compound_edge;
      r.reason = "compound edge " + edge_name(e.edge) + " (holonomy " + types[e.edge].holonomy.name() +
                 "): no frame axis is fixed by it, so its image lies on no hex edge";
      return r;
    }
  OneRingResult out = r;  // the first failure, with the Newton steps of every start tried
  int steps = 0;
  bool tried = false;
  for (const OneRingStart start : o.starts) {
    Eigen::VectorXd x = start == OneRingStart::charts ? chart_start(m, f, s) : s.initial;
    if (start == OneRingStart::conforming) {
      project(s, x);
      if (!(min_det(s, x).first > o.min_det)) continue;  // not a start of the barrier method
    }
    OneRingResult attempt = r;
    attempt.start = start;
    optimise(m, s, x, o, attempt);
    steps += attempt.newton_steps;
    if (attempt.passed) {
      attempt.newton_steps = steps;
      return attempt;
    }
    if (!tried) out = attempt, tried = true;
  }
  out.newton_steps = steps;
  return out;
}

std::vector<OneRingResult> one_ring_tests(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types,
                                          const std::vector<int>& vertices, const OneRingOptions& o) {
  std::vector<OneRingResult> out(vertices.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::size_t k = 0; k < vertices.size(); ++k) out[k] = one_ring_test(m, f, types, vertices[k], o);
  return out;
}

}  // namespace hexable
