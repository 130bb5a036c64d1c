// Properties of the frames for fixed matchings (core/field/frames/): recomputing them for a
// field's own matchings is idempotent (the matchings leave no gauge freedom but the global sign
// of each quaternion), invariant under a rotation of the mesh (the frames rotate with it), and
// the report finds what it must: a full turn of the frames around a regular edge.
#include <gtest/gtest.h>

#include <cmath>

#include "core/field/frames/field_frames.h"
#include "core/field/frames/frame_report.h"
#include "core/field/frames/signed_lifts.h"
#include "core/field/random_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

using namespace hexable;

namespace {

// The rotation angle (radians) between two frames, sign-free.
double frame_angle(const Quat& a, const Quat& b) { return 2 * std::acos(std::min(1.0, std::abs(quat_dot(a, b)))); }

struct Case {
  TetMesh mesh;
  OctField field;
};

// A hex-induced field in a random gauge with frames perturbed by up to 30 degrees.
Case perturbed_hex_field(const HexMesh& cells, std::uint64_t seed) {
  PerturbedHexField p = hexable::perturbed_hex_field(cells, 30 * M_PI / 180, seed);
  return {std::move(p.mesh), std::move(p.field)};
}

}  // namespace

// The largest angle between the recomputed frames of the mesh turned by `rot` and the recomputed
// frames of the mesh, turned.
double rotated_difference(const Case& c, const OctField& recomputed, const Quat& rot) {
  TetMesh turned = c.mesh;
  for (Vec3& p : turned.points) p = rotate(rot, p);
  OctField tf = c.field;
  for (Quat& q : tf.frames) q = quat_mul(rot, q);
  recompute_frames(turned, tf);
  double worst = 0;
  for (int t = 0; t < c.mesh.num_tets(); ++t)
    worst = std::max(worst, frame_angle(tf.frames[t], quat_mul(rot, recomputed.frames[t])));
  return worst;
}

TEST(FixedMatchingFrames, Recomputing_is_idempotent_and_rotation_invariant) {
  int cases = 0, singular_fields = 0, rotations = 0;
  for (int valence : {3, 5, 4, 6})
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      SCOPED_TRACE("valence " + std::to_string(valence) + ", seed " + std::to_string(seed));
      Case c = perturbed_hex_field(hex_edge_fan(valence, valence == 3 ? 1 : 2), seed);
      OctField f = c.field;
      recompute_frames(c.mesh, f);
      const FrameAgreement a = frame_agreement(c.mesh, f);
      EXPECT_TRUE(a.disagreeing_faces.empty());
      EXPECT_TRUE(a.full_twist_edges.empty());
      // Idempotent up to gauge: the frames for the recomputed field's own matchings are the same
      // rotations (a quaternion's sign is the double cover's gauge, frame_angle ignores it).
      OctField again = f;
      recompute_frames(c.mesh, again);
      EXPECT_EQ(again.matching, f.matching);
      double worst = 0;
      for (int t = 0; t < c.mesh.num_tets(); ++t) worst = std::max(worst, frame_angle(again.frames[t], f.frames[t]));
      EXPECT_LT(worst, 1e-3);
      // Invariant under a rotation of the mesh: all 24 of the octahedral group on the smallest
      // fan, a random rotation on the others.
      Rng rng(seed + 100 * valence);
      std::vector<Quat> rots;
      if (valence == 3 && seed == 1)
        for (int id = 0; id < Oct::order; ++id) rots.push_back(Oct::from_id(id).quaternion());
      else
        rots.push_back(quat_normalised({rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}));
      for (const Quat& rot : rots) {
        EXPECT_LT(rotated_difference(c, f, rot), 1e-3);
        ++rotations;
      }
      ++cases;
      singular_fields += valence != 4;
    }
  EXPECT_EQ(cases, 8);
  EXPECT_GE(singular_fields, 6);
  EXPECT_GE(rotations, 24 + 7);
}

TEST(FrameReport, Finds_a_full_turn_around_a_regular_edge) {
  // A wheel of 12 tetrahedra about the edge (0,0,0)-(0,0,1) with frames turning once about z,
  // 30 degrees per fan step: closest() derives the identity on every face, so the edge is regular
  // by holonomy, but the frames' lifts multiply to -1 around it. (Its boundary normals turn once
  // too, so no aligned frames can untwist it: a full turn the geometry forces.)
  std::vector<Vec3> pts = {{0, 0, 0}, {0, 0, 1}};
  std::vector<std::array<int, 4>> tets;
  const int n = 12;
  for (int i = 0; i < n; ++i) pts.push_back({std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.5});
  for (int i = 0; i < n; ++i) tets.push_back({0, 1, 2 + i, 2 + (i + 1) % n});
  const TetMesh m = build_tet_mesh(pts, tets);
  std::vector<Quat> frames(n);
  for (int t = 0; t < n; ++t) frames[t] = axis_angle_quat({0, 0, 1}, 2 * M_PI * (t + 0.5) / n);
  const OctField f = field_from_frames(m, frames);
  for (const Oct& r : f.matching) EXPECT_TRUE(r.is_identity());
  const FrameAgreement a = frame_agreement(m, f);
  EXPECT_TRUE(a.disagreeing_faces.empty());
  ASSERT_EQ(a.full_twist_edges.size(), 1u);
  const auto& ed = m.edges[a.full_twist_edges[0]];
  EXPECT_EQ(std::min(ed[0], ed[1]), 0);
  EXPECT_EQ(std::max(ed[0], ed[1]), 1);
  // Constant frames have no twist.
  const OctField g = field_from_frames(m, std::vector<Quat>(n, kQuatIdentity));
  EXPECT_TRUE(frame_agreement(m, g).full_twist_edges.empty());
}

// The local variant (steps 4-5 on a patch, as step 7 runs them): frames realizing their
// matchings are turned by 40 degrees on a patch (one tetrahedron and its face neighbours), so
// faces there disagree; re-solving a patch of two rings around it realizes every matching again
// and moves no frame outside it.
TEST(FixedMatchingFrames, A_patch_resolve_realizes_the_matchings_again) {
  int cases = 0, disturbed = 0;
  for (int valence : {3, 5})
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      SCOPED_TRACE("valence " + std::to_string(valence) + ", seed " + std::to_string(seed));
      Case c = perturbed_hex_field(hex_edge_fan(valence, 2), seed);
      OctField f = c.field;
      recompute_frames(c.mesh, f);
      ASSERT_TRUE(frame_agreement(c.mesh, f).disagreeing_faces.empty());
      const FieldFrameInputs in = field_frame_constraints(c.mesh, f);
      Rng rng(seed + 10 * valence);
      const int centre = static_cast<int>(rng.below(c.mesh.num_tets()));
      std::vector<int> patch = {centre};
      for (int i = 0; i < 4; ++i)
        if (c.mesh.opposite[4 * centre + i] >= 0) patch.push_back(c.mesh.opposite[4 * centre + i] / 4);
      OctField turned = f;
      const Quat rot = axis_angle_quat(unit({rng.uniform(-1, 1), rng.uniform(-1, 1), 1}), 40 * M_PI / 180);
      for (int t : patch) turned.frames[t] = quat_mul(rot, turned.frames[t]);
      const int before = static_cast<int>(frame_agreement(c.mesh, turned).disagreeing_faces.size());
      disturbed += before > 0;
      std::vector<Quat> q = turned.frames;
      const int after = refit_frame_patch(c.mesh, f.matching, in.constraints, signed_lifts(c.mesh, f.matching, in.constraints),
                                          q, {centre}, PatchOptions{});
      EXPECT_EQ(after, 0);
      OctField refit = turned;
      refit.frames = q;
      EXPECT_TRUE(frame_agreement(c.mesh, refit).disagreeing_faces.empty());
      // Outside two face rings of the centre nothing moved.
      std::vector<char> near(c.mesh.num_tets(), 0);
      std::vector<int> ring = {centre};
      near[centre] = 1;
      for (int r = 0; r < 2; ++r) {
        std::vector<int> next;
        for (int t : ring)
          for (int i = 0; i < 4; ++i) {
            const int o = c.mesh.opposite[4 * t + i];
            if (o >= 0 && !near[o / 4]) near[o / 4] = 1, next.push_back(o / 4);
          }
        ring = next;
      }
      for (int t = 0; t < c.mesh.num_tets(); ++t)
        if (!near[t]) {
          EXPECT_EQ(q[t], turned.frames[t]) << "t" << t;
        }
      ++cases;
    }
  EXPECT_EQ(cases, 12);
  EXPECT_GE(disturbed, 3);  // cases where the turn made faces disagree (a 50 degree turn is not recovered: see docs/fields.md)
}
