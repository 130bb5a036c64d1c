// The geometric step of 7.4.2 (core/repair/geometric/) property-tested on jittered feature cubes
// (tests/repair/fixtures/feature_cube.h) with random fields: after mesh smoothing and after
// singular vertex relocation the mesh and field are valid (validate_mesh_and_field), no
// tetrahedron is inverted, the connectivity and every matching are the ones before, every edge
// keeps its type and the check its counts, feature points stay, curve vertices stay on their
// cube edge and side vertices on their side (exactly: the coordinate), and the energy descended
// did not rise. Thirty seeded cases each (a move is checked by the guard's local check, which
// makes a rapidcheck run of a hundred too slow for the suite). Floors: the operations moved
// vertices in most cases, and relocation found alignment and shrink terms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/field/edge_type.h"
#include "core/field/random_field.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/geometric/mesh_smoothing.h"
#include "core/repair/geometric/singularity_relocation.h"
#include "core/repair/geometric/tet_quality.h"
#include "core/util/random.h"
#include "tests/repair/fixtures/cut_fixture.h"
#include "tests/repair/geometric/geometric_cases.h"

namespace {

using namespace hexable;

constexpr int kSide = test::kGeometricSide;
constexpr int kCases = 30;
using Case = test::GeometricCase;
Case draw_case(Rng& rng) { return test::draw_geometric_case(rng); }
bool same_type(const EdgeType& x, const EdgeType& y) { return test::same_edge_type(x, y); }

// What a move may not change, checked against the mesh and field before it.
void assert_kept(const TetMesh& before, const TetMesh& after, const OctField& f, const SignatureTable& table,
                 const MeshabilityCounts& counts_before) {
  validate_mesh_and_field(after, f);
  ASSERT_TRUE(after.tets == before.tets);
  ASSERT_TRUE(tet_quality(after).inverted == 0);
  const std::vector<EdgeType> t0 = edge_types(before, f), t1 = edge_types(after, f);
  for (int e = 0; e < after.num_edges(); ++e) ASSERT_TRUE(same_type(t0[e], t1[e]));
  ASSERT_TRUE(check_meshability(after, f, table).counts == counts_before);
  for (int v = 0; v < after.num_vertices(); ++v) {
    const Vec3 &p = before.points[v], &x = after.points[v];
    int sides = 0;
    for (int a = 0; a < 3; ++a)
      if (p[a] == 0 || p[a] == kSide) {
        ++sides;
        ASSERT_TRUE(x[a] == p[a]);  // the side's coordinate is kept exactly
      }
    if (is_feature_point(after, v)) {
      ASSERT_TRUE(x == p);
    }
    if (sides == 3) {
      ASSERT_TRUE(x == p);
    }
  }
}

TEST(GeometricImprovement, SmoothingKeepsMeshFieldFeaturesAndNeverInverts) {
  Rng rng(20261225);
  int moved = 0;
  for (int i = 0; i < kCases; ++i) {
    Case c = draw_case(rng);
    TetMesh& m = c.s.mesh;
    const TetMesh before = m;
    const SignatureTable table;
    const MeshabilityCounts counts = check_meshability(m, c.f, table).counts;
    const std::vector<char> region = singular_region(m, edge_types(m, c.f), i % 2 ? -1 : 2);
    const SmoothingReport r = smooth_tet_mesh(m, c.f, table, region, 2);
    assert_kept(before, m, c.f, table, counts);
    ASSERT_TRUE(r.energy_after <= r.energy_before);
    if (r.moves > 0) {
      ASSERT_TRUE(r.energy_after < r.energy_before);
    }
    moved += r.moves > 0;
  }
  EXPECT_GE(moved, 20);
}

TEST(GeometricImprovement, RelocationLowersItsEnergyAndKeepsMeshFieldFeatures) {
  Rng rng(20261226);
  int moved = 0, aligned = 0, shrunk = 0;
  for (int i = 0; i < kCases; ++i) {
    Case c = draw_case(rng);
    TetMesh& m = c.s.mesh;
    const TetMesh before = m;
    const SignatureTable table;
    const Meshability now = check_meshability(m, c.f, table);
    const RelocationReport r = relocate_singular_vertices(m, c.f, table, now, 3);
    assert_kept(before, m, c.f, table, now.counts);
    ASSERT_TRUE(std::isfinite(r.total_before()));
    ASSERT_TRUE(r.total_after() <= r.total_before());
    if (r.moves > 0) {
      ASSERT_TRUE(r.total_after() < r.total_before());
    }
    for (int v = 0; v < m.num_vertices(); ++v)
      if (m.points[v] != before.points[v]) {
        bool singular = false;
        for (int e = 0; e < m.num_edges(); ++e)
          singular = singular || (now.graph.types[e].kind != EdgeKind::regular && (m.edges[e][0] == v || m.edges[e][1] == v));
        ASSERT_TRUE(singular) << vert_name(v);  // only singular vertices move
      }
    moved += r.moves > 0;
    aligned += r.align_edges > 0;
    shrunk += r.shrink_edges > 0;
  }
  EXPECT_GE(moved, 20);
  EXPECT_GE(aligned, 20);
  EXPECT_GE(shrunk, 10);
}

// A zipper node at a hex centre (tests/repair/fixtures/cut_fixture.h): the arc to the face
// centre runs along its rotation axis (the face normal), the one to the corner does not. With
// E_a alone (and the barrier E_d) the centre, the one singular vertex that may move (the face
// centre keeps its side, the corner is fixed), moves and the alignment energy falls; with every
// term the shrink of the zipper node's edges pulls it towards them.
TEST(GeometricImprovement, RelocationAlignsTheArcsOfAZipperNode) {
  test::CutField c = test::cut_field(1, {0, 0, 0}, 4, 1, 1);
  TetMesh& m = c.split.mesh;
  const Meshability now = check_meshability(m, c.field, SignatureTable{});
  RelocationWeights only_alignment;
  only_alignment.shrink = only_alignment.curvature = 0;
  const Vec3 start = m.points[c.centre];
  const RelocationReport r = relocate_singular_vertices(m, c.field, SignatureTable{}, now, 20, only_alignment);
  EXPECT_GE(r.singular_vertices, 3);
  EXPECT_EQ(r.align_edges, 2);
  EXPECT_GT(r.moves, 0);
  EXPECT_LT(r.energy_after[0], 0.5 * r.energy_before[0]);
  EXPECT_NE(m.points[c.centre], start);
  EXPECT_EQ(m.points[c.face_centre][2], 0.0);  // on its side z = 0
  EXPECT_EQ(tet_quality(m).inverted, 0);

  test::CutField d = test::cut_field(1, {0, 0, 0}, 4, 1, 1);
  const RelocationReport all = relocate_singular_vertices(d.split.mesh, d.field, SignatureTable{}, now, 20);
  EXPECT_EQ(all.shrink_edges, 2);  // both edges at the zipper node
  EXPECT_LT(all.energy_after[1], all.energy_before[1]);
  validate_mesh_and_field(d.split.mesh, d.field);
}

}  // namespace
