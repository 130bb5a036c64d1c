// The corner-class space of the seamless map (core/param/seamless/cut_space.h): its Jacobians
// satisfy the integrability rows of every glued face for any u; a field without singular
// edges is left with no cut; a singular edge keeps one; and no seamless map is lost: the
// Jacobians of a valid map found on the per-tetrahedron unknowns lie in the space.
#include <gtest/gtest.h>

#include <limits>

#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/projected_newton.h"
#include "core/param/seamless/cut_space.h"
#include "core/param/seamless/seamless_map.h"
#include "core/util/random.h"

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

}  // namespace
}  // namespace hexable
