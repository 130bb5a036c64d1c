#include "core/field/edge_type.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/field/twist_lanes.h"
#include "core/util/error.h"
#include "core/util/wedge_angle.h"

// The loop over the edges (type_range, with the per-edge functions inlined) is also compiled for
// AVX2 and for x86-64-v4 (AVX-512) where the CPU has them, chosen at load time (GCC's function
// multi-versioning; elsewhere the one baseline build): the same operations, without fused
// multiply-adds (not in the AVX2 target; this file is compiled with -ffp-contract=off for the
// v4 one, core/CMakeLists.txt), so the same bits; the three-operand encoding spares register
// copies, and AVX-512's 32 vector registers spills.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define HEXABLE_AVX2_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define HEXABLE_AVX2_CLONES
#endif

// The lane helpers of twist_lanes.h are inlined here: no 32-byte vector crosses a call, so GCC's
// ABI note on them in the baseline build does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace hexable {

namespace {

using namespace twist_lanes;

// The product of the complex numbers w + i s of a fan's twists (each 2 atan2(s, w) with w >= 0),
// normalised after every factor (max-norm 1) so it never underflows, with the turns it makes
// around the origin counted: each factor turns it by at most pi/2, so a crossing of the negative
// real axis is a change of sign of the imaginary part while the real part is negative. Its angle
// is the sum of the twists with a single atan2: the reference that decides the valence (below).
class TwistSum {
 public:
  void add(double w, double s) {
    if (w == 0 && s == 0) return;  // no twist defined: counted as 0, like atan2(0, 0)
    const double re = re_ * w - im_ * s, im = re_ * s + im_ * w;
    const int left = re < 0;
    turns_ += (left & (im_ >= 0) & (im < 0)) - (left & (im_ < 0) & (im >= 0));
    const double inv = 1 / std::max(std::abs(re), std::abs(im));
    re_ = re * inv, im_ = im * inv;
  }
  double angle() const { return 2 * (std::atan2(im_, re_) + 2 * M_PI * turns_); }

 private:
  double re_ = 1, im_ = 0;
  int turns_ = 0;
};

// The twist about the unit vector u of the residual rotation W = q_j (q_i r)^*, r = q(R_ji), the
// turn of the frame of j relative to the matched frame of i, as the pair (w, s) of TwistSum
// (w >= 0). T is double or Lanes; quaternions are given component by component.
// Always inlined: out of line, the loop below passes its twelve lane vectors through the stack.
template <class T>
[[gnu::always_inline]] inline void twist_factor(const T* qi, const T* qj, const T* r, const Vec3& u, T& w, T& s) {
  // a = q_i r (quat_mul), then only the scalar part of W and its vector part along u matter.
  const T a[4] = {qi[0] * r[0] - qi[1] * r[1] - qi[2] * r[2] - qi[3] * r[3],
                  qi[0] * r[1] + qi[1] * r[0] + qi[2] * r[3] - qi[3] * r[2],
                  qi[0] * r[2] - qi[1] * r[3] + qi[2] * r[0] + qi[3] * r[1],
                  qi[0] * r[3] + qi[1] * r[2] - qi[2] * r[1] + qi[3] * r[0]};
  w = qj[0] * a[0] + qj[1] * a[1] + qj[2] * a[2] + qj[3] * a[3];
  const T v0 = a[0] * qj[1] - qj[0] * a[1] - (qj[2] * a[3] - qj[3] * a[2]);
  const T v1 = a[0] * qj[2] - qj[0] * a[2] - (qj[3] * a[1] - qj[1] * a[3]);
  const T v2 = a[0] * qj[3] - qj[0] * a[3] - (qj[1] * a[2] - qj[2] * a[1]);
  s = v0 * u[0] + v1 * u[1] + v2 * u[2];
  make_w_nonnegative(w, s);
}

// The group's per-element tables, read in the inner loops without a call per element.
struct GroupTables {
  std::array<Quat, Oct::order> quat;
  std::array<Quat, Oct::order> inverse_quat;  // quat of the inverse element
  std::array<std::array<Dir, 6>, Oct::order> action;
};
const GroupTables& group_tables() {
  static const GroupTables t = [] {
    GroupTables g;
    for (int id = 0; id < Oct::order; ++id) {
      const Oct r = Oct::from_id(id);
      g.quat[id] = r.quaternion();
      g.inverse_quat[id] = r.inverse().quaternion();
      for (int d = 0; d < 6; ++d) g.action[id][d] = r.apply(static_cast<Dir>(d));
    }
    return g;
  }();
  return t;
}

// The reference twist sum along the first `steps` steps of the fan of e (all of them for an
// interior edge, all but the closing one for a boundary edge).
double reference_twists(const TetMesh& m, const OctField& f, int e, const Vec3& u, int steps) {
  const GroupTables& g = group_tables();
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  TwistSum sum;
  for (int k = 0; k < steps; ++k) {
    const int i = fan.tets[k], j = fan.tets[(k + 1) % n];
    double w, s;
    twist_factor(f.frames[i].data(), f.frames[j].data(), g.quat[f.matching[m.opposite[fan.exits[k]]].id()].data(), u, w, s);
    sum.add(w, s);
  }
  return sum.angle();
}

}  // namespace

double twist(const Quat& qi, const Quat& qj, Oct r_ji, const Vec3& u) {
  double w, s;
  twist_factor(qi.data(), qj.data(), group_tables().quat[r_ji.id()].data(), u, w, s);
  TwistSum sum;
  sum.add(w, s);
  return sum.angle();
}

// Interior angle of tetrahedron t at its edge {a, b}.
double dihedral(const TetMesh& m, int t, int a, int b) {
  int o[2], n = 0;
  for (int v : m.tets[t])
    if (v != a && v != b) o[n++] = v;
  return wedge_angle(m.points[a], m.points[b], m.points[o[0]], m.points[o[1]]);
}

// The valence v >= min_valence with v == residue (mod 4) nearest to angle / (pi/2).
int nearest_valence(double angle, int residue, int min_valence) {
  const double x = angle / (M_PI / 2);
  int v = ((residue % 4) + 4) % 4;
  while (v < min_valence) v += 4;
  while (std::abs(v + 4 - x) < std::abs(v - x)) v += 4;
  return v;
}

// nearest_valence(angle, ...) is v0 + 4 k, v0 the first candidate and k the number of half-way
// points v0 + 2 + 4 j (j >= 0) below x = angle / (pi/2) (its comparisons cannot err farther than
// 1e-12 from them for |x| < 10^3, a fan of up to 256 steps). The margin in h is 4 m / pi in x; the
// rounding of x adds below 1e-12 (x is a product with the rounded 2 / pi: a few units of 2^-53
// relative, 1e-13 at |x| = 10^3). Inlined, without nearest_valence's loop and without divisions:
// this runs for every twisted edge.
namespace {
[[gnu::always_inline]] inline int valence_within_margin(double base, double half_sum, int residue, int min_valence) {
  constexpr double kInvTwoPi = 1 / (2 * M_PI), kTwoOverPi = 2 / M_PI;
  // Only |off_axis| against the margin matters; at a rounding tie of the turn count it is near pi.
  const double off_axis = half_sum - M_PI - 2 * M_PI * std::nearbyint((half_sum - M_PI) * kInvTwoPi);
  if (!(std::abs(off_axis) > kFastTwistMargin)) return -1;
  int v0 = ((residue % 4) + 4) % 4;
  while (v0 < min_valence) v0 += 4;
  constexpr double kMargin = 4 * kFastTwistMargin / M_PI + 1e-12;
  const double d = (base - 2 * half_sum) * kTwoOverPi - (v0 + 2);
  if (d < -kMargin) return v0;
  const double j = std::floor(d * 0.25), frac = d - 4 * j;
  return frac > kMargin && frac < 4 - kMargin ? v0 + 4 * (static_cast<int>(j) + 1) : -1;
}
}  // namespace

int margin_valence(double base, double half_sum, int residue, int min_valence) {
  return valence_within_margin(base, half_sum, residue, min_valence);
}

namespace {

// The sum of the half twists atan2(s, w) of the first `steps` steps of `fan`, with the factors
// (w, s) of reference_twists (the same bits), four steps at a time and without a product: the
// sum of the lanes' angles needs no count of turns. The matching back through exit k, R_ji on the
// opposite half-face, is read as the inverse of R_ij (the field's invariant, validate()), which
// spares a random read of TetMesh::opposite per step. `tiny`: a factor of max-norm below 2^-60
// (or (0, 0), which the reference skips), where the reference decides.
struct FastTwists {
  double half_angle = 0;
  bool tiny = false;
};

// Steps k .. k+3 of the fan (tets[n] read as tets[0]); past `steps` when `partial`, where the
// lanes repeat step k and count 0.
template <bool partial>
[[gnu::always_inline]] inline void twist_chunk(const OctField& f, const GroupTables& g, const int* tets,
                                               const int* exits, int n, int steps, int k, const Vec3& u, Lanes& sum,
                                               LaneMask& tiny) {
  const Quat *qi[4], *qj[4], *r[4];
  for (int l = 0; l < 4; ++l) {
    const int i = !partial || k + l < steps ? k + l : k;
    qi[l] = &f.frames[tets[i]];
    qj[l] = &f.frames[tets[(partial || l == 3) && i + 1 >= n ? 0 : i + 1]];
    r[l] = &g.inverse_quat[f.matching[exits[i]].id()];
  }
  Lanes qil[4], qjl[4], rl[4], w, s;
  transpose(qi, qil);
  transpose(qj, qjl);
  transpose(r, rl);
  twist_factor(qil, qjl, rl, u, w, s);
  const LaneMask small = (abs(w) < 0x1p-60) & (abs(s) < 0x1p-60);
  if (partial) {
    const LaneMask valid = LaneMask{0, 1, 2, 3} + k < steps;
    tiny |= valid & small;
    sum += select(valid, half_twist(w, s), Lanes{});
  } else {
    tiny |= small;
    sum += half_twist(w, s);
  }
}

[[gnu::always_inline]] inline FastTwists fast_twists(const OctField& f, const GroupTables& g, const EdgeFan& fan, int steps,
                                           const Vec3& u) {
  const int n = fan.size();
  Lanes sum{};
  LaneMask tiny{};
  int k = 0;
  for (; k + 4 <= steps; k += 4) twist_chunk<false>(f, g, fan.tets.data(), fan.exits.data(), n, steps, k, u, sum, tiny);
  if (k < steps) twist_chunk<true>(f, g, fan.tets.data(), fan.exits.data(), n, steps, k, u, sum, tiny);
  return {(sum[0] + sum[1]) + (sum[2] + sum[3]), (tiny[0] | tiny[1] | tiny[2] | tiny[3]) != 0};
}

// nearest_valence(base - the reference twist sum, ...), decided from the fast sum where that is
// safe. Both sums take the same factors. The reference's complex product in double precision (no
// fused operations) is within sqrt(5) u of the exact one in relative norm (u = 2^-53) per factor
// and its rescaling moves the angle by at most u more, so half its angle is within 3.5 u per step
// of the exact sum of the half twists, unless its product ends on the negative real axis (where
// an atan2 of -0 and of +0 differ by 2 pi; excluded by margin_valence). The fast sum is within
// kHalfTwistError (1.9e-8) per step plus n u (n pi/2) (the rounding of a sum of n terms of at
// most pi/2) of the exact sum, so for fans of up to 256 steps it differs from half the
// reference's angle by less than 256 * 1.9e-8 + 2e-11 < 4.9e-6, inside kFastTwistMargin (1e-5).
// nearest_valence is monotone in the angle, so when both ends of the margin give the same
// valence, the reference's angle gives it too. Else (a random field's angle within 2e-5 of a
// half-way point between valences, a few edges in 10^5) the reference decides.
[[gnu::always_inline]] inline int edge_valence(const TetMesh& m, const OctField& f, int e, const Vec3& u,
                                               double base, int steps, const FastTwists& fast, int residue,
                                               int min_valence) {
  if (!fast.tiny && steps <= 256) {
    const int v = valence_within_margin(base, fast.half_angle, residue, min_valence);
    if (v >= 0) return v;
  }
  return nearest_valence(base - reference_twists(m, f, e, u, steps), residue, min_valence);
}

[[gnu::always_inline]] inline EdgeType interior_type(const TetMesh& m, const OctField& f, const GroupTables& g, int e) {
  EdgeType t;
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  const int* tets = fan.tets.data();
  const int* exits = fan.exits.data();
  t.axis_tet = tets[0];
  // The edge and its direction first: the square root and divisions then run beside the
  // holonomy chain instead of after it (a compound edge does not use them).
  const Vec3 ev = sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]]);
  const Vec3 u = unit(ev);
  Oct h;  // holonomy(m, f, e), in a register: a product chain through t would go through memory
  for (int k = 0; k < n; ++k) h = f.matching[exits[k]] * h;
  t.holonomy = h;
  t.valence = 4;
  const bool identity = t.holonomy.is_identity();
  if (!identity && !t.holonomy.admissible()) {
    t.kind = EdgeKind::compound;
    t.valence = 0;
    return t;
  }
  // Accumulated angle about the edge: 2 pi minus the residual twists between fan neighbours.
  // An identity holonomy is a whole number of full turns: valence 4, or 8 and more when the
  // angle defect is a full turn or more (thesis 4.2, "To detect edge types of high valence").
  const FastTwists twists = fast_twists(f, g, fan, n, u);
  if (identity) {
    t.valence = static_cast<std::int16_t>(edge_valence(m, f, e, u, 2 * M_PI, n, twists, 0, 4));
    if (t.valence == 4) return t;
  }
  t.kind = EdgeKind::admissible;
  const int q = identity ? 0 : t.holonomy.quarter_turns();
  // The rotation axis is known in every fan chart (transported by the matchings), but whether
  // it points along a -> b, and so the sign of the index, is a question about the frame's
  // alignment with the edge, undecided for arcs that are not flow aligned (thesis 7.2.2, D2).
  // Decide it in the fan tetrahedron where the axis is best aligned with the edge, so the answer
  // is a property of the field and not of which tetrahedron happens to start the fan.
  // Every axis is invariant under an identity holonomy: vote for the one nearest to the edge in
  // the first chart.
  Dir d = identity ? closest_dir(rotate_inverse(f.frames[t.axis_tet], ev)) : make_dir(t.holonomy.frame_axis(), 1);
  // The component of ev along the frame axis d of tetrahedron tk: ev against a column of the
  // rotation matrix of its frame (cheaper than rotating ev into the chart), the sign of d applied
  // to the dot product (exact, so the same bits as a dot product with the signed column).
  // Without branches, which a random field's edges would mispredict (the axis changes from chart
  // to chart, and so would a switch on it): the components along all three axes are computed and
  // the one of d's axis taken by index; the first maximum wins, as with a strict comparison.
  double best = -1, best_c = 0;
  int best_tet = t.axis_tet;
  Dir best_dir = d;
  for (int k = 0; k < n; ++k) {
    const int tk = tets[k];
    const Quat& q = f.frames[tk];
    const double cs[3] = {dot(ev, rotate_axis(q, 0)), dot(ev, rotate_axis(q, 1)), dot(ev, rotate_axis(q, 2))};
    const double c = cs[dir_axis(d)], ac = std::abs(c);
    const bool better = ac > best;
    best = better ? ac : best;
    best_c = better ? c : best_c;
    best_tet = better ? tk : best_tet;
    best_dir = better ? d : best_dir;
    d = g.action[f.matching[exits[k]].id()][static_cast<int>(d)];
  }
  t.axis_tet = best_tet;
  t.axis = best_dir;
  const double aligned = dir_sign(best_dir) * best_c;  // the component along the direction
  const int sign = aligned >= 0 ? 1 : -1;
  if (sign < 0) t.axis = make_dir(dir_axis(t.axis), -dir_sign(t.axis));
  // rot(axis, q) is a turn of sign*q quarters about a -> b, i.e. index4 == sign*q (mod 4).
  if (!identity) t.valence = static_cast<std::int16_t>(edge_valence(m, f, e, u, 2 * M_PI, n, twists, 4 - sign * q, 2));
  t.index4 = static_cast<std::int16_t>(4 - t.valence);
  return t;
}

[[gnu::always_inline]] inline EdgeType boundary_type(const TetMesh& m, const OctField& f, const GroupTables& g, int e) {
  EdgeType t;
  t.boundary = true;
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  const int first = fan.tets[0], last = fan.tets[n - 1];
  t.axis_tet = last;
  t.holonomy = fan_transport(m, f, e, 0, n - 1);
  const int a = m.edges[e][0], b = m.edges[e][1];
  const Vec3 ev = sub(m.points[b], m.points[a]);
  const Dir n0 = closest_dir(rotate_inverse(f.frames[first], m.half_face_normal(m.fan_entry_boundary[e])));
  const Dir n1 = closest_dir(rotate_inverse(f.frames[last], m.half_face_normal(fan.exits[n - 1])));
  // The edge lies in the boundary, so its axis is the one nearest to it among those orthogonal
  // to the end normal axis.
  Vec3 chart_e = rotate_inverse(f.frames[last], ev);
  chart_e[dir_axis(n1)] = 0;
  const Dir d = closest_dir(chart_e);
  const Dir moved = t.holonomy.apply(n0);
  if (dir_axis(moved) == dir_axis(d)) {
    t.kind = EdgeKind::compound;  // a normal axis along the edge: not a boundary-aligned edge
    return t;
  }
  const int quarter = quarter_turns(moved, n1, d);  // from the transported normal to the end normal
  const Vec3 u = unit(ev);
  double angle = 0;
  for (int tk : fan.tets) angle += dihedral(m, tk, a, b);
  // The normals of a boundary edge of valence v differ by a turn of (v - 2) quarters.
  const FastTwists twists = fast_twists(f, g, fan, n - 1, u);
  t.valence = static_cast<std::int16_t>(edge_valence(m, f, e, u, angle, n - 1, twists, 2 + quarter, 1));
  t.index4 = static_cast<std::int16_t>(2 - t.valence);
  if (t.index4 != 0) {
    t.kind = EdgeKind::admissible;
    t.axis = d;
  }
  return t;
}

// The types of edges e0 .. e1-1 into out[0 ..]. The one multi-versioned function: the per-edge
// functions are inlined into it, so neither a clone's dispatch nor a call is paid per edge. The
// group's tables are passed in: the guard of their function-local static is not free per edge.
HEXABLE_AVX2_CLONES void type_range(const TetMesh& m, const OctField& f, const GroupTables& g, int e0, int e1,
                                    EdgeType* out) {
  for (int e = e0; e < e1; ++e) out[e - e0] = m.edge_boundary[e] ? boundary_type(m, f, g, e) : interior_type(m, f, g, e);
}

}  // namespace

const char* edge_kind_name(EdgeKind k) {
  switch (k) {
    case EdgeKind::regular: return "regular";
    case EdgeKind::admissible: return "admissible";
    case EdgeKind::compound: return "compound";
  }
  return "?";
}

Dir closest_dir(const Vec3& v) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(v[k]) > std::abs(v[axis])) axis = k;
  return make_dir(axis, v[axis] >= 0 ? 1 : -1);
}

int quarter_turns(Dir from, Dir to, Dir about) {
  if (from == to) return 0;
  if (dir_axis(from) == dir_axis(to)) return 2;
  return dot(cross(dir_vector(from), dir_vector(to)), dir_vector(about)) > 0 ? 1 : -1;
}

Vec3 dir_vector(Dir d) {
  Vec3 v = {0, 0, 0};
  v[dir_axis(d)] = dir_sign(d);
  return v;
}

Oct fan_transport(const TetMesh& m, const OctField& f, int e, int from, int to) {
  Oct r;
  const EdgeFan fan = edge_fan(m, e);
  for (int k = from; k < to; ++k) r = f.matching[fan.exits[k % fan.size()]] * r;
  return r;
}

Oct holonomy(const TetMesh& m, const OctField& f, int e, int start) {
  if (m.edge_boundary[e]) throw Error(edge_name(e) + ": holonomy of a boundary edge");
  const int n = m.fan_size(e);
  return fan_transport(m, f, e, start, start + n);
}

EdgeType edge_type(const TetMesh& m, const OctField& f, int e) {
  EdgeType t;
  type_range(m, f, group_tables(), e, e + 1, &t);
  return t;
}

void edge_types(const TetMesh& m, const OctField& f, std::vector<EdgeType>& types) {
  const int ne = m.num_edges();
  types.resize(ne);
  const GroupTables& g = group_tables();
  constexpr int kBlock = 1024;
#pragma omp parallel for schedule(static)
  for (int b = 0; b < (ne + kBlock - 1) / kBlock; ++b)
    type_range(m, f, g, b * kBlock, std::min(ne, (b + 1) * kBlock), types.data() + b * kBlock);
}

std::vector<EdgeType> edge_types(const TetMesh& m, const OctField& f) {
  std::vector<EdgeType> types;
  edge_types(m, f, types);
  return types;
}

}  // namespace hexable
