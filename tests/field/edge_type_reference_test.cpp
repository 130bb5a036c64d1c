// The edge types of edge_types() against a straightforward reading of docs/fields.md, "Edge
// types", written here independently of core/field/edge_type.cpp (thesis 4.2): the holonomy as
// the product of the matchings, the angle as 2 pi (or the dihedral angles) minus the sum of the
// fan steps' twists, each 2 atan2(s, w) on its own (the code multiplies complex numbers, and
// decides from a fast sum of series where that is safe), the valence by trying the candidates. Random
// fields of the three kinds of random_field.h and hex-induced fields, on hex splits and on tet
// grids with their boundaries, with floors on the edge classes exercised.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/field/edge_type.h"
#include "core/field/random_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/tet_grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

namespace hexable {
namespace {

// The axis direction nearest to v (the first of equal components).
Dir nearest_axis(const Vec3& v) {
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(v[k]) > std::abs(v[best])) best = k;
  return make_dir(best, v[best] < 0 ? -1 : 1);
}

// 2 atan2(s, w) for the residual rotation W = q_j (q_i q(R_ji))^*, s its vector part along u,
// with w >= 0 (W and -W are the same rotation); 0 where W has no part in that plane.
double step_twist(const Quat& qi, const Quat& qj, Oct r_ji, const Vec3& u) {
  const Quat w = quat_mul(qj, quat_conj(quat_mul(qi, r_ji.quaternion())));
  double c = w[0], s = w[1] * u[0] + w[2] * u[1] + w[3] * u[2];
  if (c < 0) c = -c, s = -s;
  return c == 0 && s == 0 ? 0 : 2 * std::atan2(s, c);
}

// The valence v >= lowest with v == residue (mod 4) nearest to angle / (pi/2), the smaller at a tie.
int valence_by_search(double angle, int residue, int lowest) {
  const double x = angle / (M_PI / 2);
  int best = -1;
  for (int v = lowest; v <= std::max(lowest, static_cast<int>(x)) + 8; ++v)
    if (((v - residue) % 4 + 4) % 4 == 0 && (best < 0 || std::abs(v - x) < std::abs(best - x))) best = v;
  return best;
}

// Interior angle of tetrahedron t at its edge a-b, from the projections of its other two
// vertices onto the plane orthogonal to the edge.
double tet_angle(const TetMesh& m, int t, int a, int b) {
  const Vec3 e = unit(sub(m.points[b], m.points[a]));
  Vec3 side[2];
  int n = 0;
  for (int v : m.tets[t]) {
    if (v == a || v == b) continue;
    const Vec3 d = sub(m.points[v], m.points[a]);
    const double along = dot(d, e);
    side[n++] = {d[0] - along * e[0], d[1] - along * e[1], d[2] - along * e[2]};
  }
  return std::acos(std::clamp(dot(side[0], side[1]) / (norm(side[0]) * norm(side[1])), -1.0, 1.0));
}

// Frame axis d of tetrahedron t against the edge vector: the alignment the sign rule reads.
double alignment(const OctField& f, int t, Dir d, const Vec3& ev) {
  return dir_sign(d) * dot(ev, rotate_axis(f.frames[t], dir_axis(d)));
}

EdgeType reference_type(const TetMesh& m, const OctField& f, int e) {
  const int off = m.fan_offset[e], n = m.fan_size(e);
  const int a = m.edges[e][0], b = m.edges[e][1];
  const Vec3 ev = sub(m.points[b], m.points[a]), u = unit(ev);
  const bool bd = m.edge_boundary[e];
  const int steps = bd ? n - 1 : n;
  EdgeType t;
  t.boundary = bd;
  t.axis_tet = m.fan_tets[off + (bd ? n - 1 : 0)];
  for (int k = 0; k < steps; ++k) t.holonomy = f.matching[m.fan_exit[off + k]] * t.holonomy;
  double angle = 0;
  if (bd)
    for (int k = 0; k < n; ++k) angle += tet_angle(m, m.fan_tets[off + k], a, b);
  else
    angle = 2 * M_PI;
  for (int k = 0; k < steps; ++k)
    angle -= step_twist(f.frames[m.fan_tets[off + k]], f.frames[m.fan_tets[off + (k + 1) % n]],
                        f.matching[m.opposite[m.fan_exit[off + k]]], u);
  if (bd) {
    const int first = m.fan_tets[off], last = m.fan_tets[off + n - 1];
    const Dir n0 = nearest_axis(rotate_inverse(f.frames[first], m.half_face_normal(m.fan_entry_boundary[e])));
    const Dir n1 = nearest_axis(rotate_inverse(f.frames[last], m.half_face_normal(m.fan_exit[off + n - 1])));
    Vec3 along = rotate_inverse(f.frames[last], ev);
    along[dir_axis(n1)] = 0;
    const Dir d = nearest_axis(along), moved = t.holonomy.apply(n0);
    t.valence = 0;
    if (dir_axis(moved) == dir_axis(d)) {
      t.kind = EdgeKind::compound;
      return t;
    }
    int r = 0;  // quarter turns about d from the transported normal to the last one
    while (Oct::rot(dir_axis(d), dir_sign(d) * r).apply(moved) != n1) ++r;
    t.valence = static_cast<std::int16_t>(valence_by_search(angle, 2 + r, 1));
    t.index4 = static_cast<std::int16_t>(2 - t.valence);
    if (t.index4 != 0) t.kind = EdgeKind::admissible, t.axis = d;
    return t;
  }
  if (!t.holonomy.admissible()) {
    t.kind = EdgeKind::compound;
    t.valence = 0;
    return t;
  }
  const bool identity = t.holonomy.is_identity();
  t.valence = 4;
  if (identity && valence_by_search(angle, 0, 4) == 4) return t;
  // The axis transported around the fan, read in the first tetrahedron where it is best aligned.
  Dir d = identity ? nearest_axis(rotate_inverse(f.frames[m.fan_tets[off]], ev)) : make_dir(t.holonomy.frame_axis(), 1);
  double best = -1, aligned = 0;
  for (int k = 0; k < n; ++k) {
    const int tk = m.fan_tets[off + k];
    const double x = alignment(f, tk, d, ev);
    if (std::abs(x) > best) best = std::abs(x), aligned = x, t.axis_tet = tk, t.axis = d;
    d = f.matching[m.fan_exit[off + k]].apply(d);
  }
  const int sign = aligned < 0 ? -1 : 1;
  if (sign < 0) t.axis = make_dir(dir_axis(t.axis), -dir_sign(t.axis));
  t.kind = EdgeKind::admissible;
  t.valence = static_cast<std::int16_t>(identity ? valence_by_search(angle, 0, 4)
                                                 : valence_by_search(angle, 4 - sign * t.holonomy.quarter_turns(), 2));
  t.index4 = static_cast<std::int16_t>(4 - t.valence);
  return t;
}

// Frames that turn `turns` times about the z axis as one goes once around it counter-clockwise
// (the centre edge of hex_edge_fan), with identity matchings: the holonomy about the centre edge
// is the identity and its angle 2 pi (1 - turns), so valence 4 - 4 turns where that is at least 4.
// The fan's product of complex numbers winds |turns| / 2 times around the origin.
OctField winding_field(const TetMesh& m, int turns) {
  OctField f{std::vector<Quat>(m.num_tets()), std::vector<Oct>(m.num_half_faces())};
  for (int t = 0; t < m.num_tets(); ++t) {
    const Vec3 c = tet_centroid(m, t);
    f.frames[t] = axis_angle_quat({0, 0, 1}, turns * std::atan2(c[1], c[0]));
  }
  return f;
}

// Counts of the edge classes compared.
struct Classes {
  int regular = 0, admissible = 0, compound = 0, high_valence = 0, boundary = 0, boundary_singular = 0;
};

// The edges whose type differs from the reference's (the first one printed), with the classes counted.
int mismatches(const TetMesh& m, const OctField& f, Classes& c) {
  const std::vector<EdgeType> types = edge_types(m, f);
  int bad = 0;
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeType r = reference_type(m, f, e), &t = types[e];
    const bool same = t.kind == r.kind && t.boundary == r.boundary && t.holonomy == r.holonomy &&
                      t.valence == r.valence && t.index4 == r.index4 && t.axis == r.axis && t.axis_tet == r.axis_tet;
    if (!same && bad++ == 0)
      std::printf("%s: kind %s/%s valence %d/%d index4 %d/%d holonomy %s/%s axis %s/%s axis_tet %d/%d\n",
                  edge_name(e).c_str(), edge_kind_name(t.kind), edge_kind_name(r.kind), t.valence, r.valence,
                  t.index4, r.index4, t.holonomy.name().c_str(), r.holonomy.name().c_str(), dir_name(t.axis),
                  dir_name(r.axis), t.axis_tet, r.axis_tet);
    if (r.boundary) {
      ++c.boundary;
      c.boundary_singular += r.kind != EdgeKind::regular;
    } else {
      c.regular += r.kind == EdgeKind::regular;
      c.admissible += r.kind == EdgeKind::admissible;
      c.compound += r.kind == EdgeKind::compound;
      c.high_valence += r.holonomy.is_identity() && r.valence >= 8;
    }
  }
  return bad;
}

TEST(EdgeTypeReference, Edge_types_agree_with_an_independent_reading_of_the_rules) {
  Classes c;
  int cases = 0;
  const bool ok = rc::check("edge types agree with the reference", [&] {
    Rng rng(*rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    ++cases;
    const int shape = rng.below(3);
    if (shape == 2) {  // a tet grid: no hex structure, boundary edges of every kind
      const TetMesh m = tet_grid(2 + rng.below(4), 2 + rng.below(4), 2 + rng.below(3));
      const bool smooth = rng.below(2) == 1;
      const OctField f = field_from_frames(m, smooth ? smooth_random_frames(m, rng.fork()) : uniform_random_frames(m.num_tets(), rng.fork()));
      RC_ASSERT(mismatches(m, f, c) == 0);
      return;
    }
    const HexMesh h = shape == 0 ? hex_edge_fan(3 + rng.below(5), 1 + rng.below(2))
                                 : jittered_grid(1 + rng.below(3), 1 + rng.below(3), 1 + rng.below(2), 0.2, rng.fork());
    const HexSplit s = split_hexes(h.points, h.hexes);
    OctField f{s.frames, s.matching};  // hex-induced, exact matchings
    switch (rng.below(shape == 0 ? 5 : 4)) {  // winding frames about the centre edge of a fan
      case 0: break;
      case 1: f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), rng.fork())); break;
      case 2: f = field_from_frames(s.mesh, smooth_random_frames(s.mesh, rng.fork())); break;
      case 3: f = field_from_frames(s.mesh, perturbed_frames(s.frames, 0.3, rng.fork())); break;
      default: f = winding_field(s.mesh, rng.below(7) - 3); break;
    }
    RC_ASSERT(mismatches(s.mesh, f, c) == 0);
  });
  EXPECT_TRUE(ok);
  // And once for certain: the centre edge of a valence-7 fan with frames winding once clockwise.
  const HexMesh h = hex_edge_fan(7, 1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f = winding_field(s.mesh, -1);
  const EdgeType centre = edge_type(s.mesh, f, find_edge(s.mesh, 0, 15));
  EXPECT_TRUE(centre.holonomy.is_identity());
  EXPECT_EQ(centre.valence, 8);
  EXPECT_EQ(centre.index4, -4);
  EXPECT_EQ(mismatches(s.mesh, f, c), 0);
  std::printf("%d fields: interior regular %d, admissible %d (identity holonomy, valence >= 8: %d), compound %d; "
              "boundary %d, %d of them singular\n",
              cases, c.regular, c.admissible, c.high_valence, c.compound, c.boundary, c.boundary_singular);
  EXPECT_GE(c.regular, 20 * cases);
  EXPECT_GE(c.admissible, 5 * cases);
  EXPECT_GE(c.compound, 2 * cases);
  EXPECT_GE(c.high_valence, 1);
  EXPECT_GE(c.boundary, 20 * cases);
  EXPECT_GE(c.boundary_singular, 5 * cases);
}

}  // namespace
}  // namespace hexable
