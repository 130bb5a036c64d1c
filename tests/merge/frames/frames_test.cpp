// Frames for fixed matchings (thesis 5.1.4): the double-cover signs of the quaternion lifts and
// the eigen relaxation on hex-induced inputs up to valence 7 (index -3/4).
#include <gtest/gtest.h>

#include <cmath>

#include "core/merge/inputs/from_hex.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/generate/edge_fan.h"

namespace hexable {
namespace {

HexMesh edge_fan(int valence, int layers) {
  const HexMesh c = hex_edge_fan(valence, layers);
  return {c.points, c.hexes};
}

// Every interior edge's lifted holonomy is rot(u, 2 pi S) = (cos pi S, sin pi S u), u = +x, and
// the two half-faces of a face carry conjugate lifts.
TEST(MergeFrames, Lifted_holonomies_are_the_prescribed_rotations) {
  for (int valence = 3; valence <= 7; ++valence) {
    const HexMergeInput in = merge_problem_from_hex(edge_fan(valence, 3));
    const MergeResult r = determine_matchings(in.problem);
    ASSERT_EQ(r.status, MergeStatus::feasible);
    const std::vector<Quat> lifts = signed_lifts(in.problem, r.matching);
    const TetMesh& m = in.problem.mesh;
    for (int h = 0; h < m.num_half_faces(); ++h)
      if (m.opposite[h] >= 0) {
        const Quat a = lifts[h], b = quat_conj(lifts[m.opposite[h]]);
        for (int k = 0; k < 4; ++k) ASSERT_NEAR(a[k], b[k], 1e-12) << half_face_name(h);
      }
    int singular = 0;
    for (int e = 0; e < m.num_edges(); ++e) {
      if (m.edge_boundary[e]) continue;
      Quat prod{1, 0, 0, 0};
      for (int h : edge_fan(m, e).exits) prod = quat_mul(lifts[h], prod);
      const double half = M_PI / 8 * in.problem.index4[e];
      const Quat want{std::cos(half * 2), std::sin(half * 2), 0, 0};
      singular += in.problem.index4[e] != 0;
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(prod[k], want[k], 1e-9) << "valence " << valence << ", " << edge_name(e) << " index4 "
                                            << in.problem.index4[e] << ", component " << k;
    }
    EXPECT_EQ(singular, valence == 4 ? 0 : 3) << "valence " << valence;
  }
}

TEST(MergeFrames, Eigen_frames_have_the_prescribed_valence_up_to_7) {
  for (int valence = 3; valence <= 7; ++valence)
    for (int layers : {1, 2}) {
      const HexMergeInput in = merge_problem_from_hex(edge_fan(valence, layers));
      const MergeRun r = run_merge(in.problem);
      ASSERT_EQ(r.matchings.status, MergeStatus::feasible);
      EXPECT_TRUE(r.violations.empty());
      EXPECT_TRUE(r.graph.matches) << "valence " << valence << ", " << layers << " layers: " << r.graph.num_mismatches
                                   << " mismatches, first "
                                   << first_mismatch(r.problem, r.graph);
    }
}

// Algorithm 5 with nearest signs (FrameMethod::averaging) is exact for valences 3-5.
TEST(MergeFrames, Averaged_frames_have_the_prescribed_valence_3_to_5) {
  for (int valence = 3; valence <= 5; ++valence) {
    const MergeRun r = run_merge(merge_problem_from_hex(edge_fan(valence, 2)).problem, {}, FrameMethod::averaging);
    ASSERT_EQ(r.matchings.status, MergeStatus::feasible);
    EXPECT_TRUE(r.graph.matches) << "valence " << valence << ": "
                                 << first_mismatch(r.problem, r.graph);
  }
}

}  // namespace
}  // namespace hexable
