#include "core/field/sh/smooth_solver.h"

#include <LBFGS.h>

#include <chrono>
#include <cmath>
#include <deque>

#include "core/field/sh/sh_frame.h"

namespace hexable::sh {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kParallel = 20000;  // vertices below which a parallel loop costs more than it saves
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Vertex neighbours along mesh edges, compressed.
struct Adjacency {
  std::vector<int> offset, items;
  explicit Adjacency(const TetMesh& m) : offset(m.num_vertices() + 1, 0) {
    for (const auto& e : m.edges) ++offset[e[0] + 1], ++offset[e[1] + 1];
    for (int v = 0; v < m.num_vertices(); ++v) offset[v + 1] += offset[v];
    items.resize(offset.back());
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (const auto& e : m.edges) items[fill[e[0]]++] = e[1], items[fill[e[1]]++] = e[0];
  }
  int degree(int v) const { return offset[v + 1] - offset[v]; }
};

// The exact parameterisation of each vertex (see the header): kind free, axis (with its circle)
// or fixed (corners and vertices of no tetrahedron).
struct Params {
  enum Kind : char { free, axis, fixed };
  std::vector<Kind> kind;
  std::vector<int> axis_id;  // per vertex: index into circles, or -1
  std::vector<AxisFrames> circles;
  std::vector<Coeffs> fixed_q;  // per vertex, for kind fixed
  std::vector<Quat> fixed_frame;

  Params(const TetMesh& m, const FeatureConstraints& c, const Adjacency& adj)
      : kind(m.num_vertices(), free), axis_id(m.num_vertices(), -1), fixed_q(m.num_vertices()),
        fixed_frame(m.num_vertices(), Quat{1, 0, 0, 0}) {
    for (int v = 0; v < m.num_vertices(); ++v) {
      const VertexConstraint& vc = c.vertex[v];
      if (adj.degree(v) == 0 || vc.kind == ConstraintKind::corner) {
        kind[v] = fixed;
        if (vc.kind == ConstraintKind::corner) fixed_frame[v] = vc.frame;
        fixed_q[v] = frame_coeffs(fixed_frame[v]);
      } else if (vc.kind != ConstraintKind::free) {
        kind[v] = axis;
        axis_id[v] = static_cast<int>(circles.size());
        circles.push_back(axis_frames(vc.axis));
      }
    }
  }
};

double edge_energy(const TetMesh& m, const std::vector<Coeffs>& q) {
  double e = 0;
  for (const auto& ed : m.edges) e += (q[ed[0]] - q[ed[1]]).squaredNorm();
  return e;
}

// Step 1: the relaxed least squares, matrix-free (A = G^T K G, K the edge Laplacian times I_9).
std::vector<Coeffs> least_squares(const TetMesh& m, const Adjacency& adj, const Params& p, const SmoothOptions& o,
                                  SmoothStats& st) {
  const int n = m.num_vertices();
  std::vector<int> off(n + 1, 0);
  for (int v = 0; v < n; ++v) off[v + 1] = off[v] + (p.kind[v] == Params::free ? 9 : p.kind[v] == Params::axis ? 2 : 0);
  const int dofs = off[n];
  auto expand = [&](const Eigen::VectorXd& x, bool with_fixed) {  // q = G x (+ fixed parts)
    std::vector<Coeffs> q(n);
#pragma omp parallel for schedule(static) if (n > kParallel)
    for (int v = 0; v < n; ++v) {
      if (p.kind[v] == Params::free) {
        q[v] = x.segment<9>(off[v]);
      } else if (p.kind[v] == Params::axis) {
        const AxisFrames& c = p.circles[p.axis_id[v]];
        q[v] = x(off[v]) * c.u + x(off[v] + 1) * c.w;
        if (with_fixed) q[v] += c.fixed;
      } else {
        q[v] = with_fixed ? p.fixed_q[v] : Coeffs::Zero();
      }
    }
    return q;
  };
  auto reduce = [&](const std::vector<Coeffs>& q) {  // G^T K q
    Eigen::VectorXd y(dofs);
#pragma omp parallel for schedule(static) if (n > kParallel)
    for (int v = 0; v < n; ++v) {
      if (p.kind[v] == Params::fixed) continue;
      Coeffs l = adj.degree(v) * q[v];
      for (int k = adj.offset[v]; k < adj.offset[v + 1]; ++k) l -= q[adj.items[k]];
      if (p.kind[v] == Params::free) {
        y.segment<9>(off[v]) = l;
      } else {
        const AxisFrames& c = p.circles[p.axis_id[v]];
        y(off[v]) = c.u.dot(l);
        y(off[v] + 1) = c.w.dot(l);
      }
    }
    return y;
  };
  std::vector<Coeffs> fixed_only(n);
  for (int v = 0; v < n; ++v)
    fixed_only[v] = p.kind[v] == Params::axis    ? p.circles[p.axis_id[v]].fixed
                    : p.kind[v] == Params::fixed ? p.fixed_q[v]
                                                 : Coeffs::Zero();
  const Eigen::VectorXd b = -reduce(fixed_only);
  Eigen::VectorXd inv_diag(dofs);
  for (int v = 0; v < n; ++v) {
    if (p.kind[v] == Params::free) inv_diag.segment<9>(off[v]).setConstant(1.0 / adj.degree(v));
    if (p.kind[v] == Params::axis) inv_diag.segment<2>(off[v]).setConstant(1.0 / (adj.degree(v) * 5.0 / 12));
  }
  // Preconditioned conjugate gradients from x = 0; dot products in order (deterministic).
  Eigen::VectorXd x = Eigen::VectorXd::Zero(dofs), r = b, z = inv_diag.cwiseProduct(r), d = z;
  double rz = r.dot(z);
  const double stop = o.cg_tolerance * b.norm();
  int it = 0;
  while (it < o.cg_max_iterations && r.norm() > stop) {
    const Eigen::VectorXd ad = reduce(expand(d, false));
    const double alpha = rz / d.dot(ad);
    x += alpha * d;
    r -= alpha * ad;
    z = inv_diag.cwiseProduct(r);
    const double rz2 = r.dot(z);
    d = z + (rz2 / rz) * d;
    rz = rz2;
    ++it;
  }
  st.cg_iterations = it;
  std::vector<Coeffs> q = expand(x, true);
  st.least_squares_energy = edge_energy(m, q);
  return q;
}

// Step 2: frames from the relaxed coefficients.
std::vector<Quat> project_all(const Adjacency& adj, const Params& p, const std::vector<Coeffs>& q) {
  const int n = static_cast<int>(q.size());
  std::vector<Quat> frame(n, Quat{1, 0, 0, 0});
  std::vector<char> done(n, 0);
  std::deque<int> queue;
  for (int v = 0; v < n; ++v) {
    if (p.kind[v] == Params::free) continue;
    if (p.kind[v] == Params::axis) {
      const AxisFrames& c = p.circles[p.axis_id[v]];
      frame[v] = axis_frame(c, nearest_axis_angle(c, q[v]));
    } else {
      frame[v] = p.fixed_frame[v];
    }
    done[v] = 1;
    queue.push_back(v);
  }
  auto visit = [&](int start) {
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      if (done[v] != 1) {
        // The nearest of up to four projected neighbours seeds the ascent.
        Quat seed = frame[start];
        double best = -2;
        for (int k = adj.offset[v], found = 0; k < adj.offset[v + 1] && found < 4; ++k)
          if (done[adj.items[k]] == 1) {
            ++found;
            const double d = q[v].dot(frame_coeffs(frame[adj.items[k]]));
            if (d > best) best = d, seed = frame[adj.items[k]];
          }
        frame[v] = q[v].norm() > 1e-12 ? project(q[v], std::span<const Quat>(&seed, 1)).frame : seed;
        done[v] = 1;
      }
      for (int k = adj.offset[v]; k < adj.offset[v + 1]; ++k) {
        const int u = adj.items[k];
        if (!done[u]) {
          done[u] = 2;  // queued; projected when popped, after the vertex that queued it
          queue.push_back(u);
        }
      }
    }
  };
  visit(0);
  for (int v = 0; v < n; ++v)
    if (!done[v]) {
      queue.push_back(v);
      visit(v);
    }
  return frame;
}

Eigen::Matrix3d skew(const Vec3& w) {
  Eigen::Matrix3d s;
  s << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  return s;
}

// The left Jacobian of exp on SO(3): exp(w + d) = exp(J(w) d) exp(w) to first order.
Eigen::Matrix3d left_jacobian(const Vec3& w) {
  const double t = norm(w), t2 = t * t;
  const double a = t < 1e-4 ? 0.5 - t2 / 24 : (1 - std::cos(t)) / t2;
  const double b = t < 1e-4 ? 1.0 / 6 - t2 / 120 : (t - std::sin(t)) / (t2 * t);
  const Eigen::Matrix3d s = skew(w);
  return Eigen::Matrix3d::Identity() + a * s + b * s * s;
}

Quat exp_times(const Vec3& w, const Quat& r) {
  const double t = norm(w);
  if (t == 0) return r;
  return quat_normalised(quat_mul(axis_angle_quat({w[0] / t, w[1] / t, w[2] / t}, t), r));
}

// Step 3: E and its gradient in the rotation parameters, keeping the best point seen.
class Refinement {
 public:
  Refinement(const TetMesh& m, const Adjacency& adj, const Params& p, std::vector<Quat> frames)
      : m_(m), adj_(adj), p_(p), base_(std::move(frames)), var_(m.num_vertices(), -1) {
    const int n = m.num_vertices();
    int k = 0;
    for (int v = 0; v < n; ++v) {
      if (p.kind[v] == Params::free) var_[v] = k, k += 3;
      if (p.kind[v] == Params::axis) var_[v] = k, k += 1;
    }
    x_ = Eigen::VectorXd::Zero(k);
    for (int v = 0; v < n; ++v)
      if (p.kind[v] == Params::axis) {
        const AxisFrames& c = p.circles[p.axis_id[v]];
        x_(var_[v]) = nearest_axis_angle(c, frame_coeffs(base_[v]));
      }
    q_.resize(n);
    jac_.resize(n);
  }

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    const int n = m_.num_vertices();
#pragma omp parallel for schedule(static) if (n > kParallel)
    for (int v = 0; v < n; ++v) {
      if (p_.kind[v] == Params::free) {
        const Vec3 w = {x(var_[v]), x(var_[v] + 1), x(var_[v] + 2)};
        q_[v] = frame_coeffs(exp_times(w, base_[v]));
        Eigen::Matrix<double, 9, 3> lq;
        for (int a = 0; a < 3; ++a) lq.col(a) = generator(a) * q_[v];
        jac_[v] = lq * left_jacobian(w);
      } else if (p_.kind[v] == Params::axis) {
        const AxisFrames& c = p_.circles[p_.axis_id[v]];
        const double t = x(var_[v]);
        q_[v] = c.fixed + std::cos(4 * t) * c.u + std::sin(4 * t) * c.w;
        jac_[v].col(0) = 4 * (std::cos(4 * t) * c.w - std::sin(4 * t) * c.u);
      } else {
        q_[v] = p_.fixed_q[v];
      }
    }
    grad.resize(x.size());
#pragma omp parallel for schedule(static) if (n > kParallel)
    for (int v = 0; v < n; ++v) {
      if (p_.kind[v] == Params::fixed) continue;
      Coeffs g = adj_.degree(v) * q_[v];
      for (int k = adj_.offset[v]; k < adj_.offset[v + 1]; ++k) g -= q_[adj_.items[k]];
      g *= 2;
      if (p_.kind[v] == Params::free)
        grad.segment<3>(var_[v]) = jac_[v].transpose() * g;
      else
        grad(var_[v]) = jac_[v].col(0).dot(g);
    }
    const double e = edge_energy(m_, q_);
    ++evaluations;
    if (e < best_energy) best_energy = e, best_x = x;
    return e;
  }

  // Frames at best_x; free vertices are rebased there (their parameters restart at 0).
  std::vector<Quat> frames_at_best() {
    std::vector<Quat> f(base_);
    for (int v = 0; v < m_.num_vertices(); ++v) {
      if (p_.kind[v] == Params::free) f[v] = exp_times({best_x(var_[v]), best_x(var_[v] + 1), best_x(var_[v] + 2)}, base_[v]);
      if (p_.kind[v] == Params::axis) f[v] = axis_frame(p_.circles[p_.axis_id[v]], best_x(var_[v]));
      if (p_.kind[v] == Params::fixed) f[v] = p_.fixed_frame[v];
    }
    return f;
  }
  void rebase() {
    base_ = frames_at_best();
    for (int v = 0; v < m_.num_vertices(); ++v)
      if (p_.kind[v] == Params::free) best_x.segment<3>(var_[v]).setZero();
    x_ = best_x;
  }
  Eigen::VectorXd& x() { return x_; }

  double best_energy = HUGE_VAL;
  Eigen::VectorXd best_x;
  int evaluations = 0;

 private:
  const TetMesh& m_;
  const Adjacency& adj_;
  const Params& p_;
  std::vector<Quat> base_;
  std::vector<int> var_;
  Eigen::VectorXd x_;
  std::vector<Coeffs> q_;
  std::vector<Eigen::Matrix<double, 9, 3>> jac_;
};

}  // namespace

double smoothness_energy(const TetMesh& m, const std::vector<Quat>& frames) {
  double e = 0;
  for (const auto& ed : m.edges) e += frame_distance2(frames[ed[0]], frames[ed[1]]);
  return e;
}

std::vector<Quat> smooth_vertex_frames(const TetMesh& m, const FeatureConstraints& c, const SmoothOptions& o,
                                       SmoothStats* stats) {
  SmoothStats st;
  const Adjacency adj(m);
  const Params p(m, c, adj);
  auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  auto t0 = Clock::now();
  const std::vector<Coeffs> relaxed = least_squares(m, adj, p, o, st);
  st.seconds_solve = since(t0);
  say("least squares: " + std::to_string(st.cg_iterations) + " CG iterations");
  t0 = Clock::now();
  std::vector<Quat> frames = project_all(adj, p, relaxed);
  st.seconds_project = since(t0);
  t0 = Clock::now();
  Refinement ref(m, adj, p, frames);
  Eigen::VectorXd scratch;
  st.energy_projected = ref(ref.x(), scratch);
  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = 1e-10;
  param.past = o.past;
  param.delta = o.delta;
  param.max_iterations = o.run_iterations;
  for (int run = 0; run < o.max_runs && ref.x().size() > 0; ++run) {
    const double before = ref.best_energy;
    LBFGSpp::LBFGSSolver<double> solver(param);
    double fx = 0;
    try {
      st.lbfgs_iterations += solver.minimize(ref, ref.x(), fx);
    } catch (const std::exception&) {
      // A failed line search ends the run; the best point evaluated is kept.
    }
    ++st.lbfgs_runs;
    ref.rebase();
    say("refinement run " + std::to_string(run + 1) + ": E = " + std::to_string(ref.best_energy));
    if (!(before - ref.best_energy > o.delta * before)) break;
  }
  frames = ref.frames_at_best();
  st.energy_refined = ref.best_energy;
  st.seconds_refine = since(t0);
  if (stats) *stats = st;
  return frames;
}

}  // namespace hexable::sh
