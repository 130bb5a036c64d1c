#include "core/field/edge_type.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace hexable {

namespace {

// The sum of twist angles, each 2 atan2(s, w) with w >= 0, with a single atan2: the product of
// the complex numbers w + i s, normalised, with the turns it makes around the origin counted
// (each factor turns it by at most pi/2, so a crossing of the negative real axis is a change of
// sign of the imaginary part while the real part is negative).
class TwistSum {
 public:
  void add(double w, double s) {
    if (w == 0 && s == 0) return;  // no twist defined: counted as 0, like atan2(0, 0)
    const double re = re_ * w - im_ * s, im = re_ * s + im_ * w;
    if (re < 0) {
      if (im_ >= 0 && im < 0) ++turns_;
      else if (im_ < 0 && im >= 0) --turns_;
    }
    const double inv = 1 / std::max(std::abs(re), std::abs(im));
    re_ = re * inv, im_ = im * inv;
  }
  double angle() const { return 2 * (std::atan2(im_, re_) + 2 * M_PI * turns_); }

 private:
  double re_ = 1, im_ = 0;
  int turns_ = 0;
};

// Twist about the unit vector u of the residual rotation W = q_j (q_i q(R_ji))^*, the turn of
// the frame of j relative to the matched frame of i, added to `sum`.
void add_twist(TwistSum& sum, const Quat& qi, const Quat& qj, Oct r_ji, const Vec3& u) {
  // Only the scalar part of W and its vector part along u matter.
  const Quat a = quat_mul(qi, r_ji.quaternion());
  double w = qj[0] * a[0] + qj[1] * a[1] + qj[2] * a[2] + qj[3] * a[3];
  const Vec3 v = {a[0] * qj[1] - qj[0] * a[1] - (qj[2] * a[3] - qj[3] * a[2]),
                  a[0] * qj[2] - qj[0] * a[2] - (qj[3] * a[1] - qj[1] * a[3]),
                  a[0] * qj[3] - qj[0] * a[3] - (qj[1] * a[2] - qj[2] * a[1])};
  double along = v[0] * u[0] + v[1] * u[1] + v[2] * u[2];
  if (w < 0) w = -w, along = -along;
  sum.add(w, along);
}

}  // namespace

double twist(const Quat& qi, const Quat& qj, Oct r_ji, const Vec3& u) {
  TwistSum s;
  add_twist(s, qi, qj, r_ji, u);
  return s.angle();
}

// Interior angle of tetrahedron t at its edge {a, b}.
double dihedral(const TetMesh& m, int t, int a, int b) {
  const Vec3 e = unit(sub(m.points[b], m.points[a]));
  Vec3 side[2];
  int n = 0;
  for (int v : m.tets[t])
    if (v != a && v != b) {
      Vec3 s = sub(m.points[v], m.points[a]);
      const double d = dot(s, e);
      for (int k = 0; k < 3; ++k) s[k] -= d * e[k];
      side[n++] = s;
    }
  const Vec3 c = cross(side[0], side[1]);
  return std::atan2(std::sqrt(dot(c, c)), dot(side[0], side[1]));
}

// The valence v >= min_valence with v == residue (mod 4) nearest to angle / (pi/2).
int nearest_valence(double angle, int residue, int min_valence) {
  const double x = angle / (M_PI / 2);
  int v = ((residue % 4) + 4) % 4;
  while (v < min_valence) v += 4;
  while (std::abs(v + 4 - x) < std::abs(v - x)) v += 4;
  return v;
}

namespace {

// The frame axis d of the chart with frame q, in world coordinates: a signed column of the
// rotation matrix of q (cheaper than rotating a vector into the chart).
Vec3 world_axis(const Quat& q, Dir d) {
  Vec3 c = rotate_axis(q, dir_axis(d));
  for (double& x : c) x *= dir_sign(d);
  return c;
}

EdgeType interior_type(const TetMesh& m, const OctField& f, int e) {
  EdgeType t;
  const int off = m.fan_offset[e], n = m.fan_size(e);
  t.axis_tet = m.fan_tets[off];
  t.holonomy = holonomy(m, f, e, 0);
  t.valence = 4;
  const bool identity = t.holonomy.is_identity();
  if (!identity && !t.holonomy.admissible()) {
    t.kind = EdgeKind::compound;
    t.valence = 0;
    return t;
  }
  const Vec3 ev = sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]]);
  // Accumulated angle about the edge: 2 pi minus the residual twists between fan neighbours.
  // An identity holonomy is a whole number of full turns: valence 4, or 8 and more when the
  // angle defect is a full turn or more (thesis 4.2, "To detect edge types of high valence").
  const Vec3 u = unit(ev);
  TwistSum twists;
  for (int k = 0; k < n; ++k) {
    const int x = m.fan_exit[off + k];
    const int i = m.fan_tets[off + k], j = m.fan_tets[off + (k + 1) % n];
    add_twist(twists, f.frames[i], f.frames[j], f.matching[m.opposite[x]], u);
  }
  const double angle = 2 * M_PI - twists.angle();
  if (identity) {
    t.valence = static_cast<std::int16_t>(nearest_valence(angle, 0, 4));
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
  double best = -1, aligned = 0;
  for (int k = 0; k < n; ++k) {
    const int tk = m.fan_tets[off + k];
    const double a = dot(ev, world_axis(f.frames[tk], d));
    if (std::abs(a) > best) best = std::abs(a), aligned = a, t.axis_tet = tk, t.axis = d;
    d = f.matching[m.fan_exit[off + k]].apply(d);
  }
  const int sign = aligned >= 0 ? 1 : -1;
  if (sign < 0) t.axis = make_dir(dir_axis(t.axis), -dir_sign(t.axis));
  // rot(axis, q) is a turn of sign*q quarters about a -> b, i.e. index4 == sign*q (mod 4).
  if (!identity) t.valence = static_cast<std::int16_t>(nearest_valence(angle, 4 - sign * q, 2));
  t.index4 = static_cast<std::int16_t>(4 - t.valence);
  return t;
}

EdgeType boundary_type(const TetMesh& m, const OctField& f, int e) {
  EdgeType t;
  t.boundary = true;
  const int off = m.fan_offset[e], n = m.fan_size(e);
  const int first = m.fan_tets[off], last = m.fan_tets[off + n - 1];
  t.axis_tet = last;
  t.holonomy = fan_transport(m, f, e, 0, n - 1);
  const int a = m.edges[e][0], b = m.edges[e][1];
  const Vec3 ev = sub(m.points[b], m.points[a]);
  const Dir n0 = closest_dir(rotate_inverse(f.frames[first], m.half_face_normal(m.fan_entry_boundary[e])));
  const Dir n1 = closest_dir(rotate_inverse(f.frames[last], m.half_face_normal(m.fan_exit[off + n - 1])));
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
  for (int k = 0; k < n; ++k) angle += dihedral(m, m.fan_tets[off + k], a, b);
  TwistSum twists;
  for (int k = 0; k + 1 < n; ++k) {
    const int x = m.fan_exit[off + k];
    add_twist(twists, f.frames[m.fan_tets[off + k]], f.frames[m.fan_tets[off + k + 1]],
              f.matching[m.opposite[x]], u);
  }
  angle -= twists.angle();
  // The normals of a boundary edge of valence v differ by a turn of (v - 2) quarters.
  t.valence = static_cast<std::int16_t>(nearest_valence(angle, 2 + quarter, 1));
  t.index4 = static_cast<std::int16_t>(2 - t.valence);
  if (t.index4 != 0) {
    t.kind = EdgeKind::admissible;
    t.axis = d;
  }
  return t;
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
  const int off = m.fan_offset[e], n = m.fan_size(e);
  for (int k = from; k < to; ++k) r = f.matching[m.fan_exit[off + k % n]] * r;
  return r;
}

Oct holonomy(const TetMesh& m, const OctField& f, int e, int start) {
  if (m.edge_boundary[e]) throw Error(edge_name(e) + ": holonomy of a boundary edge");
  const int n = m.fan_size(e);
  return fan_transport(m, f, e, start, start + n);
}

EdgeType edge_type(const TetMesh& m, const OctField& f, int e) {
  return m.edge_boundary[e] ? boundary_type(m, f, e) : interior_type(m, f, e);
}

std::vector<EdgeType> edge_types(const TetMesh& m, const OctField& f) {
  std::vector<EdgeType> types(m.num_edges());
#pragma omp parallel for schedule(static)
  for (int e = 0; e < m.num_edges(); ++e) types[e] = edge_type(m, f, e);
  return types;
}

}  // namespace hexable
