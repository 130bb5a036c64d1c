#include "core/merge/frames/frames.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <cmath>
#include <deque>

#include "core/field/oct_field.h"
#include "core/field/frame_smoothing.h"

namespace hexable {

namespace {

// The world direction of a tetrahedron's singular edge (its +u) and boundary normal (its +v).
Vec3 edge_direction(const MergeProblem& p, int t) {
  const auto& e = p.mesh.edges[p.tet_edge[t]];
  const Vec3 &a = p.mesh.points[e[0]], &b = p.mesh.points[e[1]];
  return unit({b[0] - a[0], b[1] - a[1], b[2] - a[2]});
}

// 4x4 matrix of q -> a * q (left) or q -> q * a (right), by columns of the basis.
using Mat4 = std::array<std::array<double, 4>, 4>;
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

// Alignment rows: q * a - d * q for each aligned axis of t.
std::vector<Mat4> alignment_rows(const MergeProblem& p, int t) {
  std::vector<Mat4> rows;
  auto add = [&](Dir axis, const Vec3& d) {
    Quat a{0, 0, 0, 0};
    a[1 + dir_axis(axis)] = dir_sign(axis);
    const Mat4 r = mult_matrix(a, false), l = mult_matrix({0, d[0], d[1], d[2]}, true);
    Mat4 m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = r[i][j] - l[i][j];
    rows.push_back(m);
  };
  if (p.tet_edge[t] >= 0) add(kEdgeAxis, edge_direction(p, t));
  if (p.tet_boundary[t] >= 0) add(kNormalAxis, p.mesh.half_face_normal(p.tet_boundary[t]));
  return rows;
}

}  // namespace

Quat project_alignment(const MergeProblem& p, int t, const Quat& q) {
  // The aligned axes are positive (+u, +v: merge_problem.h).
  AxisConstraint c[2];
  int n = 0;
  if (p.tet_edge[t] >= 0) c[n++] = {dir_axis(kEdgeAxis), edge_direction(p, t)};
  if (p.tet_boundary[t] >= 0) c[n++] = {dir_axis(kNormalAxis), p.mesh.half_face_normal(p.tet_boundary[t])};
  return project_rotation(q, std::span(c, n));
}

std::vector<Quat> signed_lifts(const MergeProblem& p, const std::vector<Oct>& matching) {
  const TetMesh& m = p.mesh;
  std::vector<int> sign(m.num_half_faces(), 0);
  auto set = [&](int h, int s) {
    sign[h] = s;
    if (m.opposite[h] >= 0) sign[m.opposite[h]] = s;
  };
  // Spanning forest: positive lifts.
  std::vector<char> seen(m.num_tets(), 0);
  for (int s = 0; s < m.num_tets(); ++s) {
    if (seen[s]) continue;
    std::deque<int> q{s};
    seen[s] = 1;
    while (!q.empty()) {
      const int t = q.front();
      q.pop_front();
      for (int i = 0; i < 4; ++i) {
        const int o = m.opposite[half_face(t, i)];
        if (o < 0 || seen[o / 4]) continue;
        seen[o / 4] = 1;
        set(half_face(t, i), 1);
        q.push_back(o / 4);
      }
    }
  }
  // One sign per interior face, on the lift of its lower half-face; the other half-face gets the
  // conjugate. (The table lift of R^-1 is -conj(q(R)) for half turns, so signing both half-faces'
  // own table lifts alike would break the pairing q_ji = q_ij^*.)
  auto lift = [&](int h, int s) {
    const int o = m.opposite[h];
    const Quat& r = matching[std::min(h, o)].quaternion();
    const Quat l = s < 0 ? quat_scale(r, -1) : r;
    return h < o ? l : quat_conj(l);
  };
  // Zippering of the signs around interior edges (5.1.4): the last open sign of a fan makes its
  // lifted holonomy (cos pi S, sin pi S u); signs left open by global cycles are set positive.
  // Boundary edges have open fans and no constraint (signing them as closed fans would impose
  // holonomies that do not exist and break the interior ones).
  std::deque<int> work;
  auto push_face_edges = [&](int h) {  // the three edges of half-face h (not at vertex h % 4)
    for (int k = 0; k < 6; ++k)
      if (kTetEdge[k][0] != h % 4 && kTetEdge[k][1] != h % 4) work.push_back(m.tet_edges[h / 4][k]);
  };
  for (int e = 0; e < m.num_edges(); ++e)
    if (!m.edge_boundary[e]) work.push_back(e);
  int next_free = 0;
  for (;;) {
    while (!work.empty()) {
      const int e = work.front();
      work.pop_front();
      if (m.edge_boundary[e]) continue;  // open fans: no holonomy to sign
      const EdgeFan fan = edge_fan(m, e);
      const int n = fan.size();
      int open = -1, count = 0;
      for (int k = 0; k < n; ++k)
        if (sign[fan.exits[k]] == 0) {
          open = k;
          ++count;
        }
      if (count != 1) continue;
      Quat prod{1, 0, 0, 0};
      for (int k = 0; k < n; ++k) {
        const int h = fan.exits[k];
        prod = quat_mul(lift(h, k == open ? 1 : sign[h]), prod);
      }
      const double ang = M_PI / 4 * p.index4[e];
      const Quat target{std::cos(ang), std::sin(ang), 0, 0};
      const int h = fan.exits[open];
      set(h, quat_dot(prod, target) >= 0 ? 1 : -1);
      push_face_edges(h);
    }
    while (next_free < m.num_half_faces() && (sign[next_free] != 0 || m.opposite[next_free] < 0)) ++next_free;
    if (next_free >= m.num_half_faces()) break;
    set(next_free, 1);
    push_face_edges(next_free);
  }
  std::vector<Quat> lifts(m.num_half_faces(), Quat{1, 0, 0, 0});
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] >= 0) lifts[h] = lift(h, sign[h]);
  return lifts;
}

std::vector<Quat> smooth_frames(const MergeProblem& p, const std::vector<Oct>& matching, int iterations,
                                const std::vector<Quat>& lifts) {
  const TetMesh& m = p.mesh;
  std::vector<Quat> q(m.num_tets(), Quat{1, 0, 0, 0});
  // Initial frames: transported along a spanning forest (q_j = q_i Q_ij^-1), projected.
  std::vector<char> seen(m.num_tets(), 0);
  for (int s = 0; s < m.num_tets(); ++s) {
    if (seen[s]) continue;
    seen[s] = 1;
    q[s] = project_alignment(p, s, q[s]);
    std::deque<int> bfs{s};
    while (!bfs.empty()) {
      const int t = bfs.front();
      bfs.pop_front();
      for (int i = 0; i < 4; ++i) {
        const int h = half_face(t, i), o = m.opposite[h];
        if (o < 0 || seen[o / 4]) continue;
        seen[o / 4] = 1;
        q[o / 4] =
            project_alignment(p, o / 4, quat_mul(q[t], quat_conj(lifts.empty() ? matching[h].quaternion() : lifts[h])));
        bfs.push_back(o / 4);
      }
    }
  }
  locally_aligned_smooth_field(
      m, matching, q, iterations, [&p](int t, const Quat& x) { return project_alignment(p, t, x); }, lifts);
  return q;
}

std::vector<Quat> eigen_frames(const MergeProblem& p, const std::vector<Oct>& matching, const FrameOptions& o,
                               FrameStats* stats) {
  const TetMesh& m = p.mesh;
  const int n = m.num_tets();
  const std::vector<Quat> lifts = signed_lifts(p, matching);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<std::size_t>(n) * 80);
  auto block = [&](int bi, int bj, const Mat4& a, double s) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        if (a[r][c] != 0) trip.emplace_back(4 * bi + r, 4 * bj + c, s * a[r][c]);
  };
  Mat4 id{};
  for (int k = 0; k < 4; ++k) id[k][k] = 1;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h) continue;
    // |P q_i - q_j|^2 with P = right multiplication by conj(Q_h).
    const Mat4 pm = mult_matrix(quat_conj(lifts[h]), false);
    Mat4 pt;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pt[r][c] = pm[c][r];
    block(h / 4, h / 4, id, 1);
    block(o / 4, o / 4, id, 1);
    block(o / 4, h / 4, pm, -1);
    block(h / 4, o / 4, pt, -1);
  }
  for (int t = 0; t < n; ++t)
    for (const Mat4& a : alignment_rows(p, t)) {
      Mat4 ata{};
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          for (int k = 0; k < 4; ++k) ata[r][c] += a[k][r] * a[k][c];
      block(t, t, ata, o.alignment_weight);
    }
  for (int t = 0; t < n; ++t) block(t, t, id, 1e-9);
  // Row-major: Eigen then runs the product in CG's iterations on all OpenMP threads, each row
  // on one thread (the same sums for any thread count).
  using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
  SpMat k(4 * n, 4 * n);
  k.setFromTriplets(trip.begin(), trip.end());
  // Inverse iteration from the averaged field (its signs already follow the lifts).
  const std::vector<Quat> init = smooth_frames(p, matching, o.smoothing_iterations, lifts);
  Eigen::VectorXd x(4 * n);
  for (int t = 0; t < n; ++t)
    for (int c = 0; c < 4; ++c) x[4 * t + c] = init[t][c];
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(1e-4);
  cg.setMaxIterations(o.cg_iterations);
  cg.compute(k);
  int cg_iter = 0;
  for (int it = 0; it < o.eigen_iterations; ++it) {
    Eigen::VectorXd y = cg.solveWithGuess(x, x);
    cg_iter += static_cast<int>(cg.iterations());
    x = y * (std::sqrt(static_cast<double>(n)) / y.norm());
  }
  std::vector<Quat> q(n);
  for (int t = 0; t < n; ++t) q[t] = project_alignment(p, t, {x[4 * t], x[4 * t + 1], x[4 * t + 2], x[4 * t + 3]});
  // The relaxation lets |q_i| vary (small near nodes, where the normalised frames then twist):
  // sweeps of Algorithm 5 on unit frames from there lower the energy (5.14) of the unit field.
  locally_aligned_smooth_field(
      m, matching, q, o.refine_sweeps, [&p](int t, const Quat& y) { return project_alignment(p, t, y); }, lifts);
  if (stats) {
    stats->cg_iterations = cg_iter;
    stats->energy = dirichlet_energy(p, matching, q);
    stats->max_alignment_deg = max_alignment_error_deg(p, q);
  }
  return q;
}

double dirichlet_energy(const MergeProblem& p, const std::vector<Oct>& matching, const std::vector<Quat>& q) {
  double e = 0;
  for (int h = 0; h < p.mesh.num_half_faces(); ++h) {
    const int o = p.mesh.opposite[h];
    if (o < h) continue;
    const Quat x = quat_mul(q[h / 4], quat_conj(matching[h].quaternion()));
    const double d = std::abs(quat_dot(x, q[o / 4]));
    e += 2 - 2 * std::min(1.0, d);
  }
  return e;
}

double max_alignment_error_deg(const MergeProblem& p, const std::vector<Quat>& q) {
  double worst = 0;
  auto check = [&](int t, Dir axis, const Vec3& d) {
    Vec3 a{0, 0, 0};
    a[dir_axis(axis)] = 1;
    const double c = dot(rotate(q[t], a), d);
    worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI);
  };
  for (int t = 0; t < p.mesh.num_tets(); ++t) {
    if (p.tet_edge[t] >= 0) check(t, kEdgeAxis, edge_direction(p, t));
    if (p.tet_boundary[t] >= 0) check(t, kNormalAxis, p.mesh.half_face_normal(p.tet_boundary[t]));
  }
  return worst;
}

}  // namespace hexable
