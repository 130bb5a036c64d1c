// The corner-class space of the seamless map (core/param/seamless/cut_space.h): its Jacobians
// satisfy the integrability rows of every glued face for any u; a field without singular
// edges is left with no cut; a singular edge keeps one; and no seamless map is lost: the
// Jacobians of a valid map found on the per-tetrahedron unknowns lie in the space; and the
// alignment of boundary, feature faces and feature curves holds for any u (hard, not penalised).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/feature_tags.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/jacobian_energy.h"
#include "core/param/projected_newton.h"
#include "core/param/seamless/cut_space.h"
#include "core/param/seamless/seamless_map.h"
#include "core/util/random.h"
#include "core/util/rotation_eigen.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace hexable {
namespace {

HexSplit split(const HexMesh& h) {
  return split_hexes(h.points, h.hexes);
}

TEST(CutSpace, Glued_faces_are_integrable_for_any_u) {
  Rng rng(11);
  const HexSplit s = split(random_pillow(structured_grid(2, 2, 2), rng, 3));
  const OctField f{s.frames, s.matching};
  const CutSpace cs = cut_space(s.mesh, f);
  const SeamlessSystem sys = build_seamless_system(s.mesh, f);
  ASSERT_GT(cs.classes, 0);
  Eigen::VectorXd u(cs.basis.cols());
  for (int k = 0; k < u.size(); ++k) u[k] = rng.uniform(-1, 1);
  const Eigen::VectorXd r = sys.c * (cs.basis * u);
  int glued = 0, cut = 0;
  for (const StarConstraintGroup& g : sys.groups) {
    if (g.kind != StarConstraint::integrability) continue;
    const double res = r.segment(g.first_row, g.rows).cwiseAbs().maxCoeff();
    if (cs.cut[g.element]) {
      ++cut;
    } else {
      ++glued;
      EXPECT_LT(res, 1e-9 * std::max(1.0, u.cwiseAbs().maxCoeff() * 100)) << half_face_name(g.element);
    }
  }
  EXPECT_EQ(cut, cs.cut_faces);
  EXPECT_GT(glued, 10 * std::max(cut, 1));
  EXPECT_LT(cs.basis.cols(), 9 * s.mesh.num_tets() / 4);  // far fewer unknowns than 9 per tetrahedron
}

TEST(CutSpace, No_singular_edge_no_cut) {
  for (const HexMesh& h : {structured_grid(3, 2, 2), jittered_grid(2, 2, 2, 0.2, 3)}) {
    const HexSplit s = split(h);
    const CutSpace cs = cut_space(s.mesh, OctField{s.frames, s.matching});
    EXPECT_EQ(cs.cut_faces, 0);
    EXPECT_EQ(cs.classes, s.mesh.num_vertices());
  }
  for (int valence : {3, 5}) {
    const HexSplit s = split(hex_edge_fan(valence, 1));
    EXPECT_GT(cut_space(s.mesh, OctField{s.frames, s.matching}).cut_faces, 0) << valence;
  }
}

TEST(CutSpace, A_valid_map_found_per_tetrahedron_lies_in_the_space) {
  int compared = 0;
  for (int valence : {3, 5}) {
    const HexSplit s = split(hex_edge_fan(valence, 1));
    const OctField f{s.frames, s.matching};
    SeamlessMapOptions o;
    o.optimisation.reduce_min_det = std::numeric_limits<double>::infinity();  // never move to the classes
    const SeamlessMap r = seamless_map(s.mesh, f, edge_types(s.mesh, f), o);
    ASSERT_TRUE(r.validity.valid) << valence << ": " << r.validity.failure;
    ASSERT_FALSE(r.optimisation.reduced);
    const CutSpace cs = cut_space(s.mesh, f);
    ProjectedNewton pn(cs.basis, r.system.c, r.system.weight, false, cs.pinned);
    const Eigen::VectorXd x = r.optimisation.x;
    const Eigen::VectorXd back = pn.jacobians(pn.fit(x));
    EXPECT_LT((back - x).cwiseAbs().maxCoeff(), 1e-6 * x.cwiseAbs().maxCoeff()) << valence;
    ++compared;
  }
  EXPECT_EQ(compared, 2);
}

// The chart coordinate k of J_t w, J_t read from x (column 9 t + 3 r + c is J_t(r, c)).
double chart_component(const Eigen::VectorXd& x, int t, int k, const Vec3& w) {
  return x[9 * t + 3 * k] * w[0] + x[9 * t + 3 * k + 1] * w[1] + x[9 * t + 3 * k + 2] * w[2];
}

// The chart axis of tetrahedron t nearest the world direction v, computed here from the frame.
int nearest_axis(const OctField& f, int t, const Vec3& v) {
  const Eigen::Vector3d c = to_eigen(quat_to_matrix(f.frames[t])).transpose() * to_eigen(v);
  int best = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(c[a]) > std::abs(c[best])) best = a;
  return best;
}

TEST(CutSpace, Boundary_feature_faces_and_curves_are_aligned_for_any_u) {
  Rng rng(3);
  int boundary = 0, feature = 0, curves = 0;
  auto check = [&](const HexSplit& s, const std::string& what) {
    const OctField f{s.frames, s.matching};
    const TetMesh& m = s.mesh;
    const CutSpace cs = cut_space(m, f);
    ASSERT_GT(cs.basis.cols(), 0) << what;
    EXPECT_TRUE(cs.flat_tets.empty()) << what;  // hex-induced: the hex mesh is a valid map
    Eigen::VectorXd u(cs.basis.cols());
    for (int k = 0; k < u.size(); ++k) u[k] = rng.uniform(-1, 1);
    const Eigen::VectorXd x = cs.basis * u;
    const double tol = 1e-12 * x.cwiseAbs().maxCoeff();
    for (int h = 0; h < m.num_half_faces(); ++h) {
      const int o = m.opposite[h], t = m.half_face_tet(h);
      if (o >= 0 && (o < h || !on_feature_surface(m, h))) continue;
      const int a = nearest_axis(f, t, m.half_face_normal(h));
      const auto v = m.half_face_vertices(h);
      for (int k : {1, 2})
        EXPECT_LT(std::abs(chart_component(x, t, a, sub(m.points[v[k]], m.points[v[0]]))), tol)
            << what << " " << half_face_name(h);
      ++(o < 0 ? boundary : feature);
    }
    for (int e = 0; e < static_cast<int>(m.edges.size()); ++e) {
      if (!on_feature_curve(m, e)) continue;
      const int t = edge_fan(m, e).tets.front();
      const Vec3 d = sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]]);
      const int k = nearest_axis(f, t, d);
      for (int c = 0; c < 3; ++c) {
        if (c != k) {
          EXPECT_LT(std::abs(chart_component(x, t, c, d)), tol) << what << " edge " << e;
        }
      }
      ++curves;
    }
  };
  check(test::feature_cube(3, 0.15), "jittered feature cube");
  check(test::feature_cube(3, 0, 1), "feature cube with an interior feature surface");
  check(split(random_pillow(structured_grid(2, 2, 2), rng, 3)), "pillowed grid");
  check(split(hex_edge_fan(5, 1)), "edge fan 5");
  EXPECT_GE(boundary, 300);
  EXPECT_GE(feature, 15);
  EXPECT_GE(curves, 30);
}

// A sliver on the plane z = 0 whose top face is nearest z too: both faces merge the z
// coordinate of all four corners, so det J = 0 for every u, and the map stops before any
// Newton step as not valid.
TEST(CutSpace, A_tetrahedron_whose_aligned_faces_share_one_coordinate_is_forced_flat) {
  const TetMesh m = build_tet_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.2}}, {{0, 1, 2, 3}});
  const OctField f{{kQuatIdentity}, std::vector<Oct>(4, Oct::identity())};
  const CutSpace cs = cut_space(m, f);
  ASSERT_EQ(cs.flat_tets, std::vector<int>{0});
  Rng rng(5);
  Eigen::VectorXd u(cs.basis.cols());
  for (int k = 0; k < u.size(); ++k) u[k] = rng.uniform(-1, 1);
  const Eigen::VectorXd x = cs.basis * u;
  EXPECT_LT(std::abs(unflatten(x.segment<9>(0)).determinant()), 1e-12 * std::pow(x.norm(), 3));
  const SeamlessMap r = seamless_map(m, f, edge_types(m, f));
  EXPECT_FALSE(r.validity.valid);
  EXPECT_EQ(r.optimisation.newton_steps, 0);
  EXPECT_NE(r.unmet.find("forces t0 flat"), std::string::npos) << r.unmet;
}

TEST(CutSpace, The_map_of_a_feature_cube_is_aligned_at_round_off) {
  const HexSplit s = test::feature_cube(3, 0.15, 1);
  const SeamlessMap r = seamless_map(s.mesh, OctField{s.frames, s.matching},
                                     edge_types(s.mesh, OctField{s.frames, s.matching}));
  ASSERT_TRUE(r.validity.valid) << r.validity.failure;
  ASSERT_TRUE(r.optimisation.reduced);
  EXPECT_LT(r.validity.max_misalignment, 2e-15);  // 0 here; 9e-15 when the alignment is penalised
}

}  // namespace
}  // namespace hexable
