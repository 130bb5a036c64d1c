#include "core/param/one_ring.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_orientation.h"
#include "core/param/jacobian_energy.h"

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
  const int begin = m.vert_offset[v], end = m.vert_offset[v + 1];
  std::vector<Oct> g(end - begin);
  std::vector<char> set(end - begin, 0);
  auto index = [&](int t) {
    return static_cast<int>(std::lower_bound(m.vert_tets.begin() + begin, m.vert_tets.begin() + end, t) -
                            (m.vert_tets.begin() + begin));
  };
  // Faces through v of tetrahedron t: those opposite its other vertices.
  std::vector<int> queue = {0};
  set[0] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q], t = m.vert_tets[begin + i];
    for (int k = 0; k < 4; ++k) {
      if (m.tets[t][k] == v) continue;
      const int h = half_face(t, k), o = m.opposite[h];
      if (on_feature_surface(m, h)) return false;
      const int j = index(m.half_face_tet(o));
      const Oct gj = f.matching[h] * g[i];
      if (!set[j]) {
        set[j] = 1, g[j] = gj;
        queue.push_back(j);
      } else if (g[j] != gj) {
        return false;
      }
    }
    for (int k = 0; k < 6; ++k) {
      const int e = m.tet_edges[t][k];
      if (m.edges[e][0] != v && m.edges[e][1] != v) continue;
      if (on_feature_curve(m, e) || types[e].kind != EdgeKind::regular || types[e].valence != 4) return false;
    }
  }
  return static_cast<int>(queue.size()) == end - begin;
}

double energy(const StarSystem& s, const Eigen::VectorXd& x, double mu) {
  double e = 0;
  for (std::size_t i = 0; i < s.tets.size(); ++i) e += s.weight[i] * symmetric_dirichlet(jacobian(x, static_cast<int>(i)));
  if (!std::isfinite(e)) return e;
  return e + mu * (s.c * x).squaredNorm();
}

// One stage of the continuation at penalty mu: projected Newton with a non-inverting line
// search. Returns the number of Newton steps taken.
int newton_stage(const StarSystem& s, const SpMat& ctc, Eigen::VectorXd& x, double mu, const OneRingOptions& o) {
  const int n = static_cast<int>(s.tets.size());
  Eigen::SimplicialLDLT<SpMat> ldlt;
  int steps = 0;
  for (; steps < o.newton_per_stage; ++steps) {
    Eigen::VectorXd g = 2 * mu * (ctc * x);
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(81 * n);
    for (int i = 0; i < n; ++i) {
      Vec9 gi;
      Mat9 hi;
      symmetric_dirichlet_derivatives(jacobian(x, i), gi, hi, true);
      g.segment<9>(9 * i) += s.weight[i] * gi;
      for (int r = 0; r < 9; ++r)
        for (int c = 0; c < 9; ++c) t.emplace_back(9 * i + r, 9 * i + c, s.weight[i] * hi(r, c));
    }
    SpMat h(9 * n, 9 * n);
    h.setFromTriplets(t.begin(), t.end());
    h += (2 * mu) * ctc;
    ldlt.compute(h);
    if (ldlt.info() != Eigen::Success) break;
    const Eigen::VectorXd d = -ldlt.solve(g);
    const double decrement = -g.dot(d);
    if (!(decrement > 1e-14)) break;
    double step = 1;
    for (int i = 0; i < n; ++i)
      step = std::min(step, 0.8 * max_noninverting_step(jacobian(x, i), unflatten(d.segment<9>(9 * i))));
    const double e0 = energy(s, x, mu);
    bool accepted = false;
    for (int k = 0; k < 40 && !accepted; ++k, step *= 0.5) {
      const Eigen::VectorXd y = x + step * d;
      if (energy(s, y, mu) <= e0 - 1e-4 * step * decrement) {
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
  Eigen::VectorXd x = s.initial;
  const SpMat ctc = SpMat(s.c.transpose()) * SpMat(s.c);
  r.residual = s.c.rows() ? (s.c * x).cwiseAbs().maxCoeff() : 0;
  for (double mu = o.penalty_start; r.residual > o.tolerance && mu <= o.penalty_max; mu *= o.penalty_factor) {
    r.newton_steps += newton_stage(s, ctc, x, mu, o);
    r.residual = (s.c * x).cwiseAbs().maxCoeff();
  }
  if (r.residual > o.tolerance) {
    describe_unmet(m, s, x, r);
    return r;
  }
  project(s, x);
  r.projected_residual = s.c.rows() ? (s.c * x).cwiseAbs().maxCoeff() : 0;
  r.min_det = std::numeric_limits<double>::infinity();
  int worst = -1;
  for (std::size_t i = 0; i < s.tets.size(); ++i) {
    const double d = jacobian(x, static_cast<int>(i)).determinant();
    if (d < r.min_det) r.min_det = d, worst = static_cast<int>(i);
  }
  if (!(r.min_det > o.min_det)) {
    r.failure = OneRingFailure::inverted;
    r.reason = "the conforming map inverts " + tet_name(s.tets[worst]) + ": det J = " + fmt(r.min_det);
    return r;
  }
  for (const StarSide& side : s.sides) {
    const double u = (jacobian(x, side.tet) * s.offset[side.tet].col(side.slot))[side.axis];
    if (!(side.sign * u < 0)) {
      r.failure = OneRingFailure::wrong_side;
      r.reason = "aligned face " + half_face_name(side.half_face) + ": its tetrahedron maps to the outer side of its plane";
      return r;
    }
  }
  for (std::size_t k = 0; k < s.edges.size(); ++k) {
    const double angle = image_edge_angle(s, x, static_cast<int>(k));
    const double want = s.edges[k].valence * std::numbers::pi / 2;
    if (std::abs(angle - want) > o.angle_tolerance) {
      r.failure = OneRingFailure::edge_angle;
      r.reason = "edge " + edge_name(s.edges[k].edge) + ": image angle " + fmt(angle / (std::numbers::pi / 2)) +
                 " x pi/2, field valence " + std::to_string(s.edges[k].valence);
      return r;
    }
  }
  r.passed = true;
  return r;
}

std::vector<OneRingResult> one_ring_tests(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types,
                                          const std::vector<int>& vertices, const OneRingOptions& o) {
  std::vector<OneRingResult> out(vertices.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::size_t k = 0; k < vertices.size(); ++k) out[k] = one_ring_test(m, f, types, vertices[k], o);
  return out;
}

}  // namespace hexable
