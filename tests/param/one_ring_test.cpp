// The one-ring seamless-map test (core/param/one_ring.h, thesis 7.5.1/7.6.1): the matching
// convention of eq. 7.2 against hex-induced fields (whose exact matchings make the frames of a
// grid conforming in any gauge), every vertex of hex-induced fields passing (meshable by
// construction), known non-meshable vertices (a fundamental zipper node, compound edges)
// failing, and results independent of the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>

#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/field/node_type.h"
#include "core/param/one_ring.h"
#include "tests/repair/fixtures/compound_disk.h"
#include "tests/repair/fixtures/cut_fixture.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace hexable {
namespace {

std::vector<Oct> random_gauge(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Oct> g(n);
  for (Oct& x : g) x = Oct::from_id(static_cast<int>(rng.next() % 24));
  return g;
}

double initial_residual(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, int v) {
  const StarSystem s = build_star_system(m, f, types, v);
  return (s.c * s.initial).cwiseAbs().maxCoeff();
}

// On a split grid the frames F_i^T are a conforming map exactly, in any gauge, with the matchings
// as oct_field.h defines them (v_j = R_ij v_i); with R_ji in their place they are not.
TEST(OneRing, Matching_convention_makes_grid_frames_conforming_in_any_gauge) {
  const HexMesh h = structured_grid(2, 2, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f = change_gauge(s.mesh, OctField{s.frames, s.matching}, random_gauge(s.mesh.num_tets(), 3));
  OctField swapped = f;
  for (int hf = 0; hf < s.mesh.num_half_faces(); ++hf)
    if (s.mesh.opposite[hf] >= 0) swapped.matching[hf] = f.matching[s.mesh.opposite[hf]];
  const auto types = edge_types(s.mesh, f), swapped_types = edge_types(s.mesh, swapped);
  int nontrivial = 0;
  for (int v = 0; v < s.mesh.num_vertices(); ++v) {
    EXPECT_LT(initial_residual(s.mesh, f, types, v), 1e-12) << vert_name(v);
    nontrivial += initial_residual(s.mesh, swapped, swapped_types, v) > 0.5;
  }
  EXPECT_GE(nontrivial, s.mesh.num_vertices() / 2);
}

struct Tally {
  int passed = 0, exact = 0, solved = 0, boundary = 0, turns = 0;
};

Tally expect_all_pass(const TetMesh& m, const OctField& f, const std::string& what) {
  std::vector<int> all(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) all[v] = v;
  const auto types = edge_types(m, f);
  Tally t;
  for (const OneRingResult& r : one_ring_tests(m, f, types, all)) {
    if (m.vert_offset[r.vertex] == m.vert_offset[r.vertex + 1]) continue;  // unused vertex
    EXPECT_TRUE(r.passed) << what << ": " << vert_name(r.vertex) << " " << r.reason;
    t.passed += r.passed, t.exact += r.exact, t.solved += r.passed && r.newton_steps > 0, t.boundary += r.boundary;
    if (r.passed && !r.exact) {
      EXPECT_LT(r.projected_residual, 1e-10);
      EXPECT_GT(r.min_det, 0);
    }
    // The boundary's turn in the map is that of the hex vertex, which exact frames read too.
    if (r.passed && r.boundary) {
      EXPECT_NEAR(r.boundary_turn, frames_boundary_turn(m, f, types, r.vertex), 1e-6) << what << ": " << vert_name(r.vertex);
      ++t.turns;
    }
  }
  return t;
}

TEST(OneRing, Every_vertex_of_hex_induced_fields_passes) {
  Tally total;
  auto add = [&](const HexMesh& h, const std::string& what) {
    const HexSplit s = split_hexes(h.points, h.hexes);
    const Tally t = expect_all_pass(s.mesh, OctField{s.frames, s.matching}, what);
    total.passed += t.passed, total.exact += t.exact, total.solved += t.solved, total.boundary += t.boundary;
    total.turns += t.turns;
  };
  add(jittered_grid(3, 3, 2, 0.2, 7), "jittered grid");
  for (int valence : {3, 5, 6}) add(hex_edge_fan(valence, 2), "edge fan " + std::to_string(valence));
  // Grids, pillowed and twisted: cells far from cubes whose field valences are still those the
  // geometry can carry. (Tet splits of Delaunay meshes are not here: docs/meshability.md.)
  Rng rng(5);
  for (int k = 0; k < 2; ++k) add(random_pillow(structured_grid(3, 2, 2), rng, 4), "pillowed grid " + std::to_string(k));
  add(twisted(jittered_grid(2, 2, 3, 0.1, 2), 0.5), "twisted grid");
  std::printf("hex-induced: %d passed, %d exact, %d optimised, %d boundary\n", total.passed, total.exact, total.solved, total.boundary);
  EXPECT_GE(total.solved, 200);  // vertices where the map had to be optimised
  EXPECT_GE(total.exact, 50);
  EXPECT_GE(total.boundary, 200);
  EXPECT_GE(total.turns, 200);  // boundary turns of the map compared with the frames'
}

TEST(OneRing, Feature_aligned_hex_induced_cube_passes_with_curves_and_an_interior_surface) {
  const HexSplit s = test::feature_cube(3, 0.15, 1);
  const Tally t = expect_all_pass(s.mesh, OctField{s.frames, s.matching}, "feature cube");
  EXPECT_GE(t.solved, 40);
}

TEST(OneRing, Fundamental_zipper_node_fails) {
  // One hexahedron, the triangle (centre, face centre, corner) cut by a quarter turn: the two
  // singular edges at the hex centre are a zipper node (cut_fixture.h).
  for (int q : {1, -1}) {
    const test::CutField c = test::cut_field(1, {0, 0, 0}, 4, 1, q);
    const auto types = edge_types(c.split.mesh, c.field);
    const OneRingResult r = one_ring_test(c.split.mesh, c.field, types, c.centre);
    EXPECT_FALSE(r.passed) << "q " << q;
    EXPECT_NE(r.failure, OneRingFailure::compound_edge);
    EXPECT_FALSE(r.reason.empty());
    // Its residual stalls, so the continuation stops early, with fewer Newton steps than the
    // full continuation and the same verdict.
    EXPECT_TRUE(r.stalled) << r.reason;
    OneRingOptions full;
    full.stall_margin = 0;
    const OneRingResult without = one_ring_test(c.split.mesh, c.field, types, c.centre, full);
    EXPECT_FALSE(without.passed);
    EXPECT_FALSE(without.stalled);
    EXPECT_LT(r.newton_steps, without.newton_steps);
  }
}

TEST(OneRing, Vertices_on_compound_edges_fail) {
  const test::CompoundDisk d;
  const auto types = edge_types(d.m, d.f);
  for (int v : {d.fz, d.gx}) {
    const OneRingResult r = one_ring_test(d.m, d.f, types, v);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.failure, OneRingFailure::compound_edge) << r.reason;
  }
}

TEST(OneRing, Results_do_not_depend_on_the_thread_count) {
  const HexSplit s = test::feature_cube(2, 0.2, 1);
  const OctField f = OctField{s.frames, s.matching};
  const auto types = edge_types(s.mesh, f);
  std::vector<int> all(s.mesh.num_vertices());
  for (int v = 0; v < s.mesh.num_vertices(); ++v) all[v] = v;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = one_ring_tests(s.mesh, f, types, all);
  omp_set_num_threads(2);
  const auto two = one_ring_tests(s.mesh, f, types, all);
  omp_set_num_threads(threads);
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(one[k].passed, two[k].passed);
    EXPECT_EQ(one[k].residual, two[k].residual);
    EXPECT_EQ(one[k].min_det, two[k].min_det);
    EXPECT_EQ(one[k].newton_steps, two[k].newton_steps);
  }
}

}  // namespace
}  // namespace hexable
