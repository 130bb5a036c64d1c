// The seamless map on a whole mesh (core/param/seamless/, thesis 7.5.1): hex-induced fields
// (meshable by construction: the hex mesh itself is a valid map) give a valid map whose edge
// angles are the hex mesh's valences; fields with a defect hexable knows to be non-meshable (a
// fundamental zipper node, compound edges) do not; the validity check catches a broken map;
// the early projection gives a valid map in fewer steps, a start within the tolerance is
// projected too; results do not depend on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/seamless/seamless_map.h"
#include "core/util/random.h"
#include "core/util/rotation.h"
#include "core/repair/edits/disk_twist.h"
#include "tests/repair/fixtures/cut_fixture.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace hexable {
namespace {

SeamlessMap map_of(const TetMesh& m, const OctField& f, const SeamlessMapOptions& o = {}) {
  return seamless_map(m, f, edge_types(m, f), o);
}

// The compound disk of compound_disk.h on the 3x3x3 split grid (its hexahedron [1, 2]^3 is the
// centre cell): the four edges of the disk boundary become compound.
struct SmallCompoundDisk {
  TetMesh m;
  OctField f;
};

SmallCompoundDisk small_compound_disk() {
  const HexMesh h = structured_grid(3, 3, 3);
  const HexSplit s = split_hexes(h.points, h.hexes);
  SmallCompoundDisk d{s.mesh, field_from_frames(s.mesh, s.frames)};
  const int c = test::vertex_at(d.m, {1.5, 1.5, 1.5}), fz = test::vertex_at(d.m, {1.5, 1.5, 2}),
            p = test::vertex_at(d.m, {2, 2, 2}), gx = test::vertex_at(d.m, {2, 1.5, 1.5});
  const std::vector<int> disk = {oriented_half_face(d.m, c, fz, p), oriented_half_face(d.m, c, p, gx)};
  const DiskSection sec = disk_section(d.m, d.f, disk, 0, Oct::from_id(12));
  EXPECT_TRUE(sec.failure.empty()) << sec.failure;
  apply_disk_section(d.m, d.f, sec);
  return d;
}

SeamlessMap expect_valid(const HexMesh& h, const std::string& what) {
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f{s.frames, s.matching};
  SeamlessMap r = map_of(s.mesh, f);
  EXPECT_TRUE(r.validity.valid) << what << ": " << r.validity.failure << " " << r.unmet;
  EXPECT_LT(r.optimisation.projected_residual, 1e-10) << what;
  return r;
}

TEST(SeamlessMap, Hex_induced_fields_give_valid_maps) {
  int optimised = 0, singular = 0, reduced = 0;
  auto add = [&](const HexMesh& h, const std::string& what) {
    const SeamlessMap r = expect_valid(h, what);
    optimised += r.optimisation.initial_residual > 1e-6;
    reduced += r.optimisation.reduced;
    singular += r.validity.singular_edges_compared;
  };
  add(structured_grid(2, 2, 2), "grid");
  add(jittered_grid(3, 2, 2, 0.2, 7), "jittered grid");
  for (int valence : {3, 5, 6}) add(hex_edge_fan(valence, 1), "edge fan " + std::to_string(valence));
  Rng rng(5);
  add(random_pillow(structured_grid(2, 2, 2), rng, 3), "pillowed grid");
  add(twisted(jittered_grid(2, 2, 2, 0.1, 2), 0.5), "twisted grid");
  EXPECT_GE(optimised, 4);   // maps that were not conforming at the start
  EXPECT_GE(reduced, 4);     // ... optimised on the corner classes of cut_space.h
  EXPECT_GE(singular, 100);
}

TEST(SeamlessMap, Feature_aligned_cube_gives_a_valid_map) {
  const HexSplit s = test::feature_cube(3, 0.15, 1);
  const SeamlessMap r = map_of(s.mesh, OctField{s.frames, s.matching});
  EXPECT_TRUE(r.validity.valid) << r.validity.failure;
  EXPECT_GT(r.system.curve_edges, 0);
  EXPECT_GT(r.optimisation.initial_residual, 1e-6);
}

TEST(SeamlessMap, Fundamental_zipper_node_gives_no_valid_map) {
  for (int q : {1, -1}) {
    const test::CutField c = test::cut_field(1, {0, 0, 0}, 4, 1, q);
    const SeamlessMap r = map_of(c.split.mesh, c.field);
    EXPECT_FALSE(r.validity.valid) << "q " << q;
    EXPECT_FALSE(r.validity.conforming && r.validity.topology_reproduced && r.validity.injective) << "q " << q;
  }
}

TEST(SeamlessMap, Compound_edges_give_no_valid_map) {
  const SmallCompoundDisk d = small_compound_disk();
  int field_compound = 0;
  for (const EdgeType& t : edge_types(d.m, d.f)) field_compound += t.kind == EdgeKind::compound;
  ASSERT_EQ(field_compound, 4);
  const SeamlessMap r = map_of(d.m, d.f);
  EXPECT_FALSE(r.validity.valid);
  int compound = 0;
  for (const IndexChange& c : r.validity.index_changes) compound += c.kind == EdgeKind::compound;
  // Either the map is not conforming, or it is and every compound edge reads as an index change.
  EXPECT_TRUE(!r.validity.conforming || compound >= 4) << r.validity.failure;
}

// A valid map, then broken three ways: a corner moved (conformity), a tetrahedron reflected
// (injectivity and the angles about its edges).
TEST(SeamlessMap, Validity_catches_a_broken_map) {
  const HexMesh h = jittered_grid(2, 2, 2, 0.1, 3);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f{s.frames, s.matching};
  const auto types = edge_types(s.mesh, f);
  SeamlessMap r = map_of(s.mesh, f);
  ASSERT_TRUE(r.validity.valid) << r.validity.failure;
  ParamMap moved = r.map;
  moved.u[5][0] += Eigen::Vector3d(1e-3, 0, 0);
  const MapValidity a = check_map(s.mesh, types, moved, face_transitions(s.mesh, f, moved));
  EXPECT_FALSE(a.conforming);
  EXPECT_FALSE(a.valid);
  ParamMap reflected = r.map;
  for (auto& u : reflected.u[7]) u[2] = -u[2];
  const MapValidity b = check_map(s.mesh, types, reflected, face_transitions(s.mesh, f, reflected));
  EXPECT_FALSE(b.injective);
  EXPECT_EQ(b.flipped_tets.front(), 7);
  EXPECT_FALSE(b.valid);
}

// The maps of a jittered pillowed grid (seed 7, as `hexable hexgen --kind pillow`) with the
// default options and with `changed`; both valid.
struct TwoMaps {
  SeamlessMap standard, changed;
};

TwoMaps two_maps(int n, int max_size, double jitter, const SeamlessMapOptions& changed) {
  Rng rng(7);
  const HexMesh h = jittered(random_pillow(structured_grid(n, n, n), rng, max_size), rng, jitter);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f{s.frames, s.matching};
  TwoMaps out{map_of(s.mesh, f), map_of(s.mesh, f, changed)};
  EXPECT_TRUE(out.standard.validity.valid) << out.standard.validity.failure;
  EXPECT_TRUE(out.changed.validity.valid) << out.changed.validity.failure;
  return out;
}

// The jittered pillowed grid of `hexable hexgen --kind pillow --size 3 --seed 7 --jitter 0.03`:
// the first least-squares fit on the corner classes inverts a tetrahedron. Refitting with the
// inverted ones weighted up starts on the classes; without refits the run first takes Newton
// steps on the per-tetrahedron Jacobians. Both reach a valid map.
TEST(SeamlessMap, A_reweighted_fit_starts_on_the_corner_classes) {
  SeamlessMapOptions plain;
  plain.optimisation.fit_reweightings = 0;
  const TwoMaps maps = two_maps(3, 9, 0.03, plain);
  const SeamlessMap &refit = maps.standard, &steps = maps.changed;
  EXPECT_GE(refit.optimisation.refits, 1);
  EXPECT_EQ(refit.optimisation.full_steps, 0);
  EXPECT_GE(steps.optimisation.full_steps, 1);  // the case the refits are for
  EXPECT_TRUE(refit.optimisation.reduced);
}

// The projection tried once the residual is below project_from (from the second stage on):
// a valid map in fewer Newton steps than the continuation to the tolerance, the smallest
// det J about the same. The infeasible zipper node stops before the last stage (out of reach).
TEST(SeamlessMap, An_early_projection_gives_a_valid_map_in_fewer_steps) {
  SeamlessMapOptions late_options;
  late_options.optimisation.project_from = 0;
  const TwoMaps maps = two_maps(4, 4, 0.02, late_options);
  const SeamlessMap &early = maps.standard, &late = maps.changed;
  ASSERT_GT(early.cut_faces, 0);
  EXPECT_TRUE(early.optimisation.early_projection);
  EXPECT_FALSE(late.optimisation.early_projection);
  EXPECT_LT(early.optimisation.newton_steps, late.optimisation.newton_steps);
  EXPECT_LT(early.optimisation.stages, late.optimisation.stages);
  EXPECT_GT(early.validity.min_det, 0.5 * late.validity.min_det);
  const test::CutField c = test::cut_field(1, {0, 0, 0}, 4, 1, 1);
  const SeamlessMap zipper = map_of(c.split.mesh, c.field);
  EXPECT_FALSE(zipper.validity.valid);
  EXPECT_TRUE(zipper.optimisation.stalled);
  EXPECT_LT(zipper.optimisation.stages, 5);
}

// Frames integrable within the continuation's tolerance (1e-7) but not to round-off: such a
// start is projected like the end of a continuation, so the map is conforming to round-off and
// not only to the tolerance (the shared HexMe s01c_cube's repaired field was such a start).
TEST(SeamlessMap, A_start_within_the_tolerance_is_projected) {
  const HexMesh h = structured_grid(3, 3, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  OctField f{s.frames, s.matching};
  Rng rng(11);
  for (Quat& q : f.frames) {
    const Quat r = random_unit_quaternion(rng);
    q = quat_mul(axis_angle_quat(unit({r[1], r[2], r[3]}), 2e-8), q);
  }
  const SeamlessMap r = map_of(s.mesh, f);
  ASSERT_GT(r.optimisation.initial_residual, 1e-8);
  ASSERT_LE(r.optimisation.initial_residual, 1e-7);
  EXPECT_EQ(r.optimisation.stages, 0);
  EXPECT_LT(r.optimisation.projected_residual, 1e-12);
  EXPECT_TRUE(r.validity.valid) << r.validity.failure;
  EXPECT_LT(r.validity.max_spread, 1e-12);
}

TEST(SeamlessMap, Results_do_not_depend_on_the_thread_count) {
  Rng rng(3);
  const HexMesh h = jittered(random_pillow(structured_grid(2, 2, 2), rng, 3), rng, 0.1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f{s.frames, s.matching};
  ASSERT_GT(cut_space(s.mesh, f).cut_faces, 0);  // singular edges: stages of Newton steps
  SeamlessMapOptions parallel;
  parallel.optimisation.parallel_min_tets = 0;  // the parallel loops even on this small mesh
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const SeamlessMap one = map_of(s.mesh, f, parallel);
  omp_set_num_threads(std::max(2, threads));
  const SeamlessMap two = map_of(s.mesh, f, parallel);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.optimisation.x, two.optimisation.x);
}

}  // namespace
}  // namespace hexable
