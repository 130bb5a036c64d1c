#include "core/field/frames/fixed_matching_frames.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <LBFGS.h>
#include <algorithm>
#include <cmath>
#include <deque>

#include "core/field/frame_smoothing.h"
#include "core/field/frames/forced_disagreements.h"
#include "core/field/frames/signed_lifts.h"
#include "core/field/oct_field.h"

namespace hexable {

namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

// How far inside its Voronoi cell (in |<d, g>| - |d_0|) step 5 pushes each face's deviation.
constexpr double kMatchingMargin = 0.02;

// 4x4 matrix of q -> a * q (left) or q -> q * a (right).
Mat4 mult_matrix(const Quat& a, bool left) {
  Mat4 m{};
  for (int c = 0; c < 4; ++c) {
    Quat e{0, 0, 0, 0};
    e[c] = 1;
    const Quat r = left ? quat_mul(a, e) : quat_mul(e, a);
    for (int k = 0; k < 4; ++k) m[k][c] = r[k];
  }
  return m;
}

// The relaxation of 5.14 (step 3), from the start frames `init`.
std::vector<Quat> relaxed_frames(const TetMesh& m, const FrameConstraints& c, const std::vector<Quat>& lifts,
                                 const std::vector<Quat>& init, const FixedFrameOptions& o, int& cg_iter) {
  const int n = m.num_tets();
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(n) * 80);
  auto block = [&](int bi, int bj, const Mat4& a, double s) {
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k)
        if (a[r][k] != 0) trip.emplace_back(4 * bi + r, 4 * bj + k, s * a[r][k]);
  };
  Mat4 id{};
  for (int k = 0; k < 4; ++k) id[k][k] = 1;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int op = m.opposite[h];
    if (op < h) continue;
    const Mat4 pm = mult_matrix(quat_conj(lifts[h]), false);  // q_i -> q_i L^*
    Mat4 pt;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) pt[r][k] = pm[k][r];
    block(h / 4, h / 4, id, 1);
    block(op / 4, op / 4, id, 1);
    block(op / 4, h / 4, pm, -1);
    block(h / 4, op / 4, pt, -1);
  }
  for (int t = 0; t < n; ++t)
    for (const AxisConstraint& a : c.tets[t].span()) {
      // q a - d q for unit q is F a - d (as pure quaternions, times q).
      Quat ax{0, 0, 0, 0};
      ax[1 + a.axis] = 1;
      const Mat4 r = mult_matrix(ax, false), l = mult_matrix({0, a.direction[0], a.direction[1], a.direction[2]}, true);
      Mat4 ata{};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          for (int k = 0; k < 4; ++k) ata[i][j] += (r[k][i] - l[k][i]) * (r[k][j] - l[k][j]);
      block(t, t, ata, o.alignment_weight);
    }
  for (int t = 0; t < n; ++t) block(t, t, id, 1e-9);
  using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  SpMat k(4 * n, 4 * n);
  k.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd x(4 * n);
  for (int t = 0; t < n; ++t)
    for (int j = 0; j < 4; ++j) x[4 * t + j] = init[t][j];
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(1e-4);
  cg.setMaxIterations(o.cg_iterations);
  cg.compute(k);
  for (int it = 0; it < o.eigen_iterations; ++it) {
    Eigen::VectorXd y = cg.solveWithGuess(x, x);
    cg_iter += static_cast<int>(cg.iterations());
    x = y * (std::sqrt(static_cast<double>(n)) / y.norm());
  }
  std::vector<Quat> q(n);
  for (int t = 0; t < n; ++t)
    q[t] = project_rotation({x[4 * t], x[4 * t + 1], x[4 * t + 2], x[4 * t + 3]}, c.tets[t].span());
  return q;
}

// Step 4: the energy over per-tetrahedron coordinates x_t in the span of B_t (orthonormal
// columns), q_t = B_t x_t / |x_t|, for the free tetrahedra (`free_tets`; the others keep their
// frames), over the interior faces `faces` (lower half-faces; weights per face).
class Refinement {
 public:
  Refinement(const TetMesh& m, const FrameConstraints& c, const std::vector<Quat>& lifts, const std::vector<Quat>& q,
             const std::vector<int>& free_tets, std::vector<int> faces)
      : m_(m), lifts_(lifts), faces_(std::move(faces)), weight_(faces_.size(), 1.0), penalised_(faces_.size(), 1), q_(q) {
    offset_.push_back(0);
    for (int t : free_tets) {
      const TetAlignment& a = c.tets[t];
      if (a.count == 2) continue;  // fixed up to the sign, which the start chose
      std::vector<Quat> b;
      if (a.count == 0) {
        for (int k = 0; k < 4; ++k) {
          Quat e{0, 0, 0, 0};
          e[k] = 1;
          b.push_back(e);
        }
      } else {
        // q0 (cos + sin e_k), q0 taking e_k onto d: eq. 5.15.
        Vec3 ek{0, 0, 0};
        ek[a.axes[0].axis] = 1;
        const Quat q0 = shortest_arc(ek, a.axes[0].direction);
        Quat pe{0, 0, 0, 0};
        pe[1 + a.axes[0].axis] = 1;
        b = {q0, quat_mul(q0, pe)};
      }
      tets_.push_back(t);
      offset_.push_back(offset_.back() + static_cast<int>(b.size()));
      basis_.push_back(std::move(b));
    }
    x_.resize(offset_.back());
    set(q);
  }
  Eigen::VectorXd& x() { return x_; }
  const std::vector<int>& faces() const { return faces_; }

  void set(const std::vector<Quat>& q) {
    for (std::size_t i = 0; i < tets_.size(); ++i)
      for (int k = offset_[i]; k < offset_[i + 1]; ++k) x_[k] = quat_dot(basis_[i][k - offset_[i]], q[tets_[i]]);
  }
  // All frames, the free ones from x.
  const std::vector<Quat>& frames(const Eigen::VectorXd& x) {
    for (std::size_t i = 0; i < tets_.size(); ++i) {
      Quat y{0, 0, 0, 0};
      for (int k = offset_[i]; k < offset_[i + 1]; ++k)
        for (int j = 0; j < 4; ++j) y[j] += x[k] * basis_[i][k - offset_[i]][j];
      q_[tets_[i]] = quat_normalised(y);
    }
    return q_;
  }
  // The penalty weight of the matching constraint (step 5); 0: the energy (5.14) alone.
  void set_penalty(double w) { penalty_ = w; }
  // The penalty only on the faces of `penalised` (ascending; unforced_faces): faces no aligned
  // frames can realize (forced_disagreements.h) are left out, since pushing them toward their
  // cells only pulls their neighbours out of theirs.
  void penalise_only(const std::vector<int>& penalised) {
    for (std::size_t fi = 0; fi < faces_.size(); ++fi)
      penalised_[fi] = std::binary_search(penalised.begin(), penalised.end(), faces_[fi]);
  }
  std::vector<int> penalised_faces() const {
    std::vector<int> out;
    for (std::size_t fi = 0; fi < faces_.size(); ++fi)
      if (penalised_[fi]) out.push_back(faces_[fi]);
    return out;
  }

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
    const std::vector<Quat>& q = frames(x);
    for (int t : tets_) g_[t] = Quat{0, 0, 0, 0};
    double e = 0;
    for (std::size_t fi = 0; fi < faces_.size(); ++fi) {
      const int h = faces_[fi], i = h / 4, j = m_.opposite[h] / 4;
      const Quat p = quat_mul(q[i], quat_conj(lifts_[h]));
      Quat r;
      for (int k = 0; k < 4; ++k) r[k] = p[k] - q[j][k];
      const double w = weight_[fi];
      e += w * quat_dot(r, r);
      const Quat gi = quat_mul(r, lifts_[h]);
      Quat& a = g_[i];
      Quat& b = g_[j];
      for (int k = 0; k < 4; ++k) {
        a[k] += 2 * w * gi[k];
        b[k] -= 2 * w * r[k];
      }
      if (penalty_ > 0 && penalised_[fi]) e += matching_penalty(q[j], lifts_[h], p, a, b);
    }
    grad.setZero(x.size());
    for (std::size_t ti = 0; ti < tets_.size(); ++ti) {
      const int t = tets_[ti];
      double norm2 = 0;
      for (int k = offset_[ti]; k < offset_[ti + 1]; ++k) norm2 += x[k] * x[k];
      const double inv = 1 / std::sqrt(norm2), gq = quat_dot(g_[t], q[t]);
      Quat tg;  // (I - q q^T) g / |x|
      for (int k = 0; k < 4; ++k) tg[k] = (g_[t][k] - gq * q[t][k]) * inv;
      for (int k = offset_[ti]; k < offset_[ti + 1]; ++k) grad[k] = quat_dot(basis_[ti][k - offset_[ti]], tg);
    }
    return e;
  }

 private:
  const TetMesh& m_;
  const std::vector<Quat>& lifts_;
  std::vector<int> faces_;
  std::vector<double> weight_;
  std::vector<char> penalised_;  // per face: in the matching penalty
  std::vector<int> tets_, offset_;
  std::vector<std::vector<Quat>> basis_;
  std::vector<Quat> q_;
  std::vector<Quat> g_ = std::vector<Quat>(q_.size());  // gradient per tetrahedron (free ones set)
  Eigen::VectorXd x_;
  double penalty_ = 0;

  // penalty * sum over the 23 other group elements g of max(0, |<d, g>| - |d_0| + margin)^2,
  // d = q_j^* q_i L^* the face's deviation from its matching: zero exactly when closest() of the
  // frames' relative rotation is the matching with the margin to spare (closest is right
  // invariant, so closest(F_j^T F_i) = R_ij iff closest(R(d)) = identity). Adds its gradient
  // with respect to q_i (q_j g_d L) and q_j (p g_d^*, p = q_i L^*) to gi, gj.
  double matching_penalty(const Quat& qj, const Quat& lift, const Quat& p, Quat& gi, Quat& gj) const {
    const Quat d = quat_mul(quat_conj(qj), p);
    const double s0 = d[0] < 0 ? -1 : 1;
    double e = 0;
    Quat gd{0, 0, 0, 0};
    for (int id = 1; id < Oct::order; ++id) {
      const Quat& el = Oct::from_id(id).quaternion();
      const double dg = quat_dot(d, el), sg = dg < 0 ? -1 : 1;
      const double v = sg * dg - s0 * d[0] + kMatchingMargin;
      if (v <= 0) continue;
      e += penalty_ * v * v;
      for (int k = 0; k < 4; ++k) gd[k] += 2 * penalty_ * v * sg * el[k];
      gd[0] -= 2 * penalty_ * v * s0;
    }
    if (e == 0) return 0;
    const Quat a = quat_mul(quat_mul(qj, gd), lift), b = quat_mul(p, quat_conj(gd));
    for (int k = 0; k < 4; ++k) {
      gi[k] += a[k];
      gj[k] += b[k];
    }
    return e;
  }
};

int disagreeing_faces(const std::vector<int>& faces, const TetMesh& m, const std::vector<Oct>& matching,
                      const std::vector<Quat>& q) {
  int n = 0;
  for (int h : faces) n += derived_matching(q[h / 4], q[m.opposite[h] / 4]) != matching[h];
  return n;
}

std::vector<int> interior_faces(const TetMesh& m) {
  std::vector<int> out;
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] > h) out.push_back(h);
  return out;
}

// The faces of `faces` that frames meeting the alignments can realize (not forced_face).
std::vector<int> unforced_faces(const std::vector<int>& faces, const TetMesh& m, const std::vector<Oct>& matching,
                                const FrameConstraints& c) {
  std::vector<int> out;
  for (int h : faces)
    if (!forced_face(m, matching, c, h)) out.push_back(h);
  return out;
}

int refine(Refinement& r, int iterations) {
  if (r.x().size() == 0) return 0;
  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = 1e-8;
  param.past = 10;
  param.delta = 1e-7;
  param.max_iterations = iterations;
  LBFGSpp::LBFGSSolver<double> solver(param);
  double fx = 0;
  Eigen::VectorXd x = r.x();
  int it = 0;
  try {
    it = solver.minimize(r, x, fx);
  } catch (const std::exception&) {
    // A failed line search ends the run where it stands (x is the last accepted point).
  }
  r.set(r.frames(x));  // back to unit coordinates
  return it;
}

// Step 5: L-BFGS runs with the matching penalty, its weight x10 per run, while faces of the
// refinement disagree; returns the iterations.
int penalty_continuation(Refinement& r, const TetMesh& m, const std::vector<Oct>& matching, double start, int rounds,
                         int iterations, int& rounds_run) {
  int it = 0;
  double w = start;
  for (int round = 0; round < rounds; ++round, w *= 10) {
    if (disagreeing_faces(r.penalised_faces(), m, matching, r.frames(r.x())) == 0) break;
    r.set_penalty(w);
    ++rounds_run;
    it += refine(r, iterations);
  }
  return it;
}

}  // namespace

std::vector<Quat> averaged_frames(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                                  int iterations, const std::vector<Quat>& lifts) {
  std::vector<Quat> q(m.num_tets(), kQuatIdentity);
  const FrameProjection project = [&c](int t, const Quat& x) { return project_rotation(x, c.tets[t].span()); };
  std::vector<char> seen(m.num_tets(), 0);
  for (int s = 0; s < m.num_tets(); ++s) {
    if (seen[s]) continue;
    seen[s] = 1;
    q[s] = project(s, q[s]);
    std::deque<int> bfs{s};
    while (!bfs.empty()) {
      const int t = bfs.front();
      bfs.pop_front();
      for (int i = 0; i < 4; ++i) {
        const int h = 4 * t + i, o = m.opposite[h];
        if (o < 0 || seen[o / 4]) continue;
        seen[o / 4] = 1;
        q[o / 4] = project(o / 4, quat_mul(q[t], quat_conj(lifts.empty() ? matching[h].quaternion() : lifts[h])));
        bfs.push_back(o / 4);
      }
    }
  }
  locally_aligned_smooth_field(m, matching, q, iterations, project, lifts);
  return q;
}

namespace {

// Steps 2-5 with the given lifts; the matching penalty on the faces of `unforced`.
std::vector<Quat> solve(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                        const std::vector<Quat>& lifts, const std::vector<int>& unforced, const FixedFrameOptions& o,
                        FixedFrameStats& st) {
  const std::vector<Quat> init = averaged_frames(m, matching, c, o.smoothing_iterations, lifts);
  std::vector<Quat> q = relaxed_frames(m, c, lifts, init, o, st.cg_iterations);
  st.relaxed_energy = lifted_energy(m, lifts, q);
  // The relaxation is not converged (a few inverse iterations) and lets |q_i| vary; sweeps of
  // Algorithm 5 on unit frames with the lifts descend the same energy cheaply from there, and
  // L-BFGS, which alone stalls far above it, finishes (measured: tests/field/frames/).
  locally_aligned_smooth_field(
      m, matching, q, o.refine_sweeps, [&c](int t, const Quat& x) { return project_rotation(x, c.tets[t].span()); },
      lifts);
  if (!o.refine) return q;
  std::vector<int> all(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) all[t] = t;
  Refinement r(m, c, lifts, q, all, interior_faces(m));
  r.penalise_only(unforced);
  st.lbfgs_iterations += refine(r, o.lbfgs_iterations);
  st.lbfgs_iterations += penalty_continuation(r, m, matching, o.penalty_start, o.penalty_rounds, o.lbfgs_iterations,
                                              st.penalty_rounds);
  return r.frames(r.x());
}

}  // namespace

std::vector<Quat> frames_for_fixed_matchings(const TetMesh& m, const std::vector<Oct>& matching,
                                             const FrameConstraints& c, const FixedFrameOptions& o,
                                             FixedFrameStats* stats) {
  FixedFrameStats st;
  const std::vector<Quat> lifts = signed_lifts(m, matching, c);
  // Forced faces disagree for any frames meeting the alignments: they are not penalised and
  // decide nothing below.
  const std::vector<int> unforced = unforced_faces(interior_faces(m), m, matching, c);
  std::vector<Quat> q = solve(m, matching, c, lifts, unforced, o, st);
  int missed = disagreeing_faces(unforced, m, matching, q);
  if (missed > 0 && o.retry) {
    // A relaxation stopped after a few inverse iterations can start the refinement in a basin
    // where the frames turn the wrong way around a singular edge (measured: a valence-3 fan in
    // tests/field/frames/); the converged eigenvector does not. Kept if it disagrees less.
    FixedFrameOptions converged = o;
    converged.eigen_iterations = o.retry_eigen_iterations;
    converged.cg_iterations = o.retry_cg_iterations;
    FixedFrameStats second;
    std::vector<Quat> p = solve(m, matching, c, lifts, unforced, converged, second);
    const int missed2 = disagreeing_faces(unforced, m, matching, p);
    second.retried = true;
    if (missed2 < missed || (missed2 == missed && lifted_energy(m, lifts, p) < lifted_energy(m, lifts, q))) {
      q = std::move(p);
      missed = missed2;
      second.cg_iterations += st.cg_iterations;
      second.lbfgs_iterations += st.lbfgs_iterations;
      st = second;
    } else {
      st.retried = true;
    }
  }
  if (missed > 0 && o.local_fixup) {  // step 7
    st.unrealized = realize_matchings_locally(m, matching, c, lifts, q);
    st.fixed_locally = missed - static_cast<int>(st.unrealized.size());
  }
  st.energy = lifted_energy(m, lifts, q);
  st.max_alignment_deg = max_alignment_error_deg(c, q);
  if (stats) *stats = st;
  return q;
}

double lifted_energy(const TetMesh& m, const std::vector<Quat>& lifts, const std::vector<Quat>& q) {
  double e = 0;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h) continue;
    e += 2 - 2 * quat_dot(quat_mul(q[h / 4], quat_conj(lifts[h])), q[o / 4]);
  }
  return e;
}

double max_alignment_error_deg(const FrameConstraints& c, const std::vector<Quat>& q) {
  double worst = 0;
  for (std::size_t t = 0; t < c.tets.size(); ++t)
    for (const AxisConstraint& a : c.tets[t].span()) {
      const Vec3 f = rotate_axis(q[t], a.axis);
      const double s = norm(cross(f, a.direction)), co = dot(f, a.direction);
      worst = std::max(worst, std::atan2(s, co) * 180 / M_PI);
    }
  return worst;
}


namespace {

// The tetrahedra within `rings` face rings of `seeds`, ascending.
std::vector<int> face_rings(const TetMesh& m, const std::vector<int>& seeds, int rings) {
  std::vector<char> in(m.num_tets(), 0);
  std::vector<int> front;
  for (int t : seeds)
    if (!in[t]) in[t] = 1, front.push_back(t);
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int t : front)
      for (int i = 0; i < 4; ++i) {
        const int o = m.opposite[4 * t + i];
        if (o >= 0 && !in[o / 4]) in[o / 4] = 1, next.push_back(o / 4);
      }
    front = std::move(next);
  }
  std::vector<int> out;
  for (int t = 0; t < m.num_tets(); ++t)
    if (in[t]) out.push_back(t);
  return out;
}

// Quaternion signs of the tetrahedra `tets` (the double cover's gauge) set along the lifts: each
// reached from a neighbour i across face h takes the sign making q_i L_h^* nearest to it. The
// energy (5.14) compares q_i L^* with q_j, so frames signed otherwise (a repair's, a field
// file's) start at a distance no descent crosses. From the tetrahedra outside `tets` next to
// them, or from the first of each component when none is.
void sign_to_lifts(const TetMesh& m, const std::vector<Quat>& lifts, const std::vector<int>& tets, std::vector<Quat>& q) {
  std::vector<char> todo(m.num_tets(), 0);
  for (int t : tets) todo[t] = 1;
  std::deque<int> bfs;
  for (int t : tets)
    for (int i = 0; i < 4; ++i) {
      const int o = m.opposite[4 * t + i];
      if (o >= 0 && !todo[o / 4]) bfs.push_back(o / 4);
    }
  auto grow = [&] {
    while (!bfs.empty()) {
      const int t = bfs.front();
      bfs.pop_front();
      for (int i = 0; i < 4; ++i) {
        const int h = 4 * t + i, o = m.opposite[h];
        if (o < 0 || !todo[o / 4]) continue;
        todo[o / 4] = 0;
        if (quat_dot(quat_mul(q[t], quat_conj(lifts[h])), q[o / 4]) < 0) q[o / 4] = quat_scale(q[o / 4], -1);
        bfs.push_back(o / 4);
      }
    }
  };
  grow();
  for (int t : tets)
    if (todo[t]) todo[t] = 0, bfs.push_back(t), grow();
}

}  // namespace

int refit_frame_patch(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                      const std::vector<Quat>& lifts, std::vector<Quat>& frames, const std::vector<int>& seeds,
                      const PatchOptions& o) {
  const std::vector<int> tets = face_rings(m, seeds, o.rings);
  std::vector<char> in(m.num_tets(), 0);
  for (int t : tets) in[t] = 1;
  std::vector<int> faces;
  for (int t : tets)
    for (int i = 0; i < 4; ++i) {
      const int h = 4 * t + i, op = m.opposite[h];
      if (op < 0) continue;
      if (op > h || !in[op / 4]) faces.push_back(std::min(h, op));  // each interior face once
    }
  std::sort(faces.begin(), faces.end());
  const std::vector<int> unforced = unforced_faces(faces, m, matching, c);
  const int before = disagreeing_faces(unforced, m, matching, frames);
  if (before == 0) return 0;
  std::vector<Quat> start = frames;
  for (int t : tets) start[t] = project_rotation(start[t], c.tets[t].span());
  sign_to_lifts(m, lifts, tets, start);
  Refinement r(m, c, lifts, start, tets, faces);
  r.penalise_only(unforced);
  int rounds = 0;
  refine(r, o.lbfgs_iterations);
  penalty_continuation(r, m, matching, o.penalty_start, o.penalty_rounds, o.lbfgs_iterations, rounds);
  const std::vector<Quat>& q = r.frames(r.x());
  const int after = disagreeing_faces(unforced, m, matching, q);
  if (after >= before) return before;  // kept only when it realizes more of the patch's matchings
  for (int t : tets) frames[t] = q[t];
  return after;
}

std::vector<int> realize_matchings_locally(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                                           const std::vector<Quat>& lifts, std::vector<Quat>& frames) {
  const std::vector<int> all = unforced_faces(interior_faces(m), m, matching, c);
  auto left = [&] {
    std::vector<int> out;
    for (int h : all)
      if (derived_matching(frames[h / 4], frames[m.opposite[h] / 4]) != matching[h]) out.push_back(h);
    return out;
  };
  std::vector<int> bad = left();
  for (int rings : {1, 2, 3, 5}) {
    if (bad.empty()) break;
    // One patch per disagreeing face, in face order, so that patches far apart do not share an
    // L-BFGS run (whose line search one hard face would then end for all).
    for (int h : bad) {
      if (derived_matching(frames[h / 4], frames[m.opposite[h] / 4]) == matching[h]) continue;
      PatchOptions po;
      po.rings = rings;
      refit_frame_patch(m, matching, c, lifts, frames, {h / 4, m.opposite[h] / 4}, po);
    }
    bad = left();
  }
  return bad;
}

}  // namespace hexable
