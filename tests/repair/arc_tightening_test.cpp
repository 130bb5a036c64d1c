// Arc tightening (core/repair/arc_tightening.h), the greedy and annealed disk twists of step
// (0): on random fields the potential never rises and the cached potential equals a fresh one,
// the field stays consistent (R_ji = R_ij^-1) and the feature and boundary faces keep their
// matchings; a small singular loop made by one twist is removed; a seed gives one result; the
// extra rounds with few defects left finish a ball that six rounds leave short.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cstdio>

#include "core/cgal/domain_mesh.h"
#include "core/field/frame_smoothing.h"
#include "core/field/random_field.h"
#include "core/repair/arc_tightening.h"
#include "core/repair/edits/disk_twist.h"
#include "core/repair/check/meshability.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

const HexSplit& split_cube() {
  static const HexSplit s = test::feature_cube(2, 0.15, 1);
  return s;
}

const TetMesh& cube() { return split_cube().mesh; }

}  // namespace

// Greedy only (where the potential must not rise) or with annealing, drawn by gen::element
// (gen::inRange(0, 60) scales with rapidcheck's size and gave 0 sweeps in about 8 cases of
// 100); on every case the non-meshable edges and vertices (check_meshability) do not rise.
// Floors over the run: greedy runs in a third of the cases, and in most of them the potential
// fell; in nine cases of ten the non-meshable count fell (the uniform random field has defects to remove).
TEST(ArcTightening, Tightening_never_raises_the_potential_and_keeps_features) {
  int cases = 0, greedy_cases = 0, greedy_lowered = 0, fewer_defects = 0;
  std::array<int, 3> per_kind{};
  const bool ok = rc::check("tightening never raises the potential and keeps features", [&] {
    const TetMesh& m = cube();
    const auto seed = *rc::gen::resize(100, rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    // Perturbed hex-induced frames have few defects (a tightening that made new ones would show
    // there), smooth and uniform random ones many.
    const int kind = *rc::gen::element(0, 1, 2);
    RC_TAG(kind);
    OctField f = field_from_frames(m, kind == 0   ? perturbed_frames(split_cube().frames, 0.5, seed)
                                      : kind == 1 ? smooth_random_frames(m, seed)
                                                  : uniform_random_frames(m.num_tets(), seed));
    const OctField start = f;
    TighteningOptions o;
    const bool greedy = *rc::gen::element(false, true);
    o.anneal_sweeps = greedy ? 0 : *rc::gen::resize(100, rc::gen::inRange(1, 60));
    o.anneal_rounds = *rc::gen::element(0, 1, 2);
    o.two_triangle_disks = *rc::gen::element(false, true);
    o.seed = seed;
    RC_TAG(greedy ? "greedy" : "annealed");
    const TighteningReport r = tighten_arcs(m, f, kTable, o);
    validate(m, f);
    RC_ASSERT(r.potential_before == tightening_potential(m, start, kTable, o));
    RC_ASSERT(r.potential_after == tightening_potential(m, f, kTable, o));
    if (greedy) RC_ASSERT(r.potential_after <= r.potential_before);
    for (int h = 0; h < m.num_half_faces(); ++h)
      if (m.opposite[h] < 0 || m.tags.half_face[h] >= 0) RC_ASSERT(f.matching[h] == start.matching[h]);
    // Feature-curve edges lie on no twisted triangle, so their types are those of the start.
    for (int e = 0; e < m.num_edges(); ++e)
      if (m.tags.edge[e] >= 0) RC_ASSERT(edge_type(m, f, e).holonomy == edge_type(m, start, e).holonomy);
    const MeshabilityCounts c0 = check_meshability(m, start, kTable).counts, c1 = check_meshability(m, f, kTable).counts;
    const int defects_before = c0.non_meshable_edges + c0.non_meshable_vertices;
    const int defects_after = c1.non_meshable_edges + c1.non_meshable_vertices;
    RC_ASSERT(defects_after <= defects_before);
    fewer_defects += defects_after < defects_before;
    ++per_kind[kind];
    ++cases;
    greedy_cases += greedy;
    greedy_lowered += greedy && r.potential_after < r.potential_before;
  });
  EXPECT_TRUE(ok);
  std::printf("tightening: %d cases, %d greedy, %d of them lowered the potential; %d with fewer non-meshable elements\n",
              cases, greedy_cases, greedy_lowered, fewer_defects);
  EXPECT_GE(3 * greedy_cases, cases);
  EXPECT_GE(2 * greedy_lowered, greedy_cases);
  std::printf("tightening: %d perturbed hex-induced, %d smooth, %d uniform random fields\n", per_kind[0], per_kind[1], per_kind[2]);
  EXPECT_GE(2 * fewer_defects, cases);
  for (int k = 0; k < 3; ++k) EXPECT_GE(per_kind[k], 20) << "field kind " << k;
}

TEST(ArcTightening, Greedy_descent_removes_a_singular_loop_of_one_triangle) {
  const HexSplit s = test::feature_cube(2);
  TetMesh m = s.mesh;
  m.tags = {};
  m.tags.vertex.assign(m.num_vertices(), -1);
  m.tags.edge.assign(m.num_edges(), -1);
  m.tags.half_face.assign(m.num_half_faces(), -1);
  OctField f = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
  // Twist one interior triangle off the boundary: its three edges become a singular loop.
  int h = -1;
  for (int x = 0; x < m.num_half_faces() && h < 0; ++x) {
    if (m.opposite[x] < 0) continue;
    bool inside = true;
    for (int e : half_face_edges(m, x)) inside = inside && !m.edge_boundary[e];
    if (inside) h = x;
  }
  ASSERT_GE(h, 0);
  const long untwisted = tightening_potential(m, f, kTable);  // the cube's edges are boundary arcs
  set_matching(m, f, h, f.matching[h] * Oct::rot(0, 1).inverse());
  int singular = 0;
  for (int e : half_face_edges(m, h)) singular += edge_type(m, f, e).kind != EdgeKind::regular;
  ASSERT_EQ(singular, 3);
  const TighteningReport rep = tighten_arcs(m, f, kTable);
  EXPECT_GT(rep.potential_before, untwisted);
  EXPECT_EQ(rep.potential_after, untwisted);
  for (int e : half_face_edges(m, h)) EXPECT_EQ(edge_type(m, f, e).kind, EdgeKind::regular) << edge_name(e);
}

TEST(ArcTightening, A_seed_gives_one_result) {
  const TetMesh& m = cube();
  TighteningOptions o;
  o.anneal_sweeps = 300;
  o.seed = 7;
  OctField a = field_from_frames(m, uniform_random_frames(m.num_tets(), 3)), b = a;
  tighten_arcs(m, a, kTable, o);
  tighten_arcs(m, b, kTable, o);
  EXPECT_EQ(a.matching, b.matching);
}

// The extra annealing rounds with few defects left (arc_tightening.h, docs/repair.md "Fresh
// seeds"): on the h = 0.30 ball with uniform random field seed 1709557394 and annealing seed
// 1709557393 the six regular rounds leave 2 non-meshable vertices (the ends of a boundary arc,
// a class no boundary type has) though round 6 still removed 6 defects; a seventh round
// removes them. Checked from the field's own meshability, both with and without the extra rounds.
TEST(ArcTightening, Extra_rounds_with_few_defects_left_finish_the_annealing) {
  DomainMeshOptions dm;
  dm.cell_size = 0.3;
  dm.seed = 1;
  const TetSoup soup = mesh_simple_domain(SimpleDomain::ball, dm);
  const TetMesh m = build_tet_mesh(soup.points, soup.tets);
  const OctField start = field_from_frames(m, uniform_random_frames(m.num_tets(), 1709557394));
  TighteningOptions o;
  o.seed = 1709557393;
  OctField with = start, without = start;
  const TighteningReport a = tighten_arcs(m, with, kTable, o);
  o.anneal_extra_rounds = 0;
  const TighteningReport b = tighten_arcs(m, without, kTable, o);
  validate(m, with);
  const MeshabilityCounts ca = check_meshability(m, with, kTable).counts, cb = check_meshability(m, without, kTable).counts;
  EXPECT_EQ(b.anneals, 6);
  EXPECT_GT(cb.non_meshable_vertices, 0);  // measured 2
  EXPECT_GT(a.anneals, 6);                 // measured 7
  EXPECT_EQ(ca.non_meshable_edges, 0);
  EXPECT_EQ(ca.non_meshable_vertices, 0);
}

// With the frames following the twists (follow_sweeps): the cached potential equals a fresh one
// of the field returned (the re-reading at moved frames is complete), the frames stay on their
// boundary and feature alignment, and the returned frames disagree with fewer matchings
// than the fixed frames of the same run without it (floor: most seeds).
TEST(ArcTightening, Frames_following_the_twists_are_read_where_they_move) {
  const TetMesh& m = cube();
  int cases = 0, fewer = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const OctField start = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    TighteningOptions o;
    o.anneal_sweeps = 20;
    o.anneal_rounds = 1;
    o.seed = seed;
    OctField fixed = start;
    tighten_arcs(m, fixed, kTable, o);
    o.follow_sweeps = 4;
    OctField f = start;
    const TighteningReport r = tighten_arcs(m, f, kTable, o);
    validate(m, f);
    EXPECT_EQ(r.potential_after, tightening_potential(m, f, kTable, o));
    // Boundary and feature faces keep their matchings, so the frames there stay aligned.
    for (int t = 0; t < m.num_tets(); ++t)
      EXPECT_LT(std::abs(std::abs(quat_dot(project_to_constrained_faces(m, t, f.frames[t]), f.frames[t])) - 1), 1e-9);
    fewer += frame_disagreements(m, f) < frame_disagreements(m, fixed);
    ++cases;
  }
  EXPECT_EQ(cases, 6);
  EXPECT_GE(fewer, 4);
}
