// Detaching a touching arc or an arc with no partner at a boundary vertex (thesis 7.3.3, Fig.
// 7.10): on random
// fields after step (1), on a plain grid and on a cube with HexMe-style feature tags, every
// accepted detachment lowers the non-meshable vertex count, adds no non-meshable edge, keeps the
// field valid and leaves no singular edge at v that was regular; every refusal says why and
// leaves the field as it was. A floor on the detachments made says the property was exercised.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/correction_driver.h"
#include "core/repair/defect_categories.h"
#include "core/repair/defects/boundary_arc_detach.h"
#include "core/repair/edits/edge_collapse.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");

// A random field after step (1) alone: edge defects repaired, node defects left.
OctField after_step_one(TetMesh& m, std::uint64_t seed) {
  OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
  CorrectionOptions o = method_options(RepairMethod::thesis);
  o.max_rounds = 1;
  o.feature_polar = o.constrained_polar = o.zipper_nodes = false;
  o.decompose_candidates = 0;
  correct_field(m, f, kTable, o);
  return f;
}

struct Tally {
  int repaired = 0, refused = 0, arc_ends = 0, touching = 0;
};

void detach_at_boundary(const TetMesh& m, OctField& f, Tally& t) {
  Meshability now = check_meshability(m, f, kTable);
  const DefectCategories c = defect_categories(m, f, now);
  t.arc_ends += c.unmatched_arc_end;
  t.touching += c.touching_arc;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (now.vertex_ok[v] || !m.vertex_boundary[v]) continue;
    const OctField start = f;
    const RepairOutcome o = detach_boundary_arc(m, f, v, kTable);
    validate_mesh_and_field(m, f);
    const Meshability next = check_meshability(m, f, kTable);
    if (o.repaired) {
      ++t.repaired;
      EXPECT_LT(next.counts.non_meshable_vertices, now.counts.non_meshable_vertices) << vert_name(v);
      EXPECT_LE(next.counts.non_meshable_edges, now.counts.non_meshable_edges) << vert_name(v);
      EXPECT_FALSE(o.changed_edges.empty());
      // Only the disk's rim changed: every other edge keeps its type.
      for (int e = 0; e < m.num_edges(); ++e)
        if (std::find(o.changed_edges.begin(), o.changed_edges.end(), e) == o.changed_edges.end())
          EXPECT_EQ(next.graph.types[e].kind, now.graph.types[e].kind) << edge_name(e);
    } else {
      ++t.refused;
      EXPECT_FALSE(o.reason.empty());
      EXPECT_EQ(f.matching, start.matching) << "a refused detachment changed the field at " << vert_name(v);
    }
    now = next;
  }
}

}  // namespace

TEST(BoundaryArcDetach, EveryDetachmentLowersTheNonMeshableVertexCount) {
  Tally grid, cube;
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
  const HexSplit plain = split_hexes(h.points, h.hexes);
  const HexSplit tagged = test::feature_cube(2, 0.15);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    TetMesh m = plain.mesh;
    OctField f = after_step_one(m, seed);
    detach_at_boundary(m, f, grid);
    TetMesh c = tagged.mesh;
    OctField g = after_step_one(c, seed);
    detach_at_boundary(c, g, cube);
  }
  std::printf("boundary arc detachment: grid %d repaired, %d refused (%d arc ends, %d touching arcs before); "
              "feature cube %d repaired, %d refused (%d, %d)\n", grid.repaired, grid.refused, grid.arc_ends, grid.touching,
              cube.repaired, cube.refused, cube.arc_ends, cube.touching);
  RecordProperty("repaired_grid", grid.repaired);
  RecordProperty("repaired_cube", cube.repaired);
  EXPECT_GE(grid.repaired, 1);
  EXPECT_GE(cube.repaired, 1);
  EXPECT_GT(grid.refused + cube.refused, 0);
}

TEST(BoundaryArcDetach, RefusesAnInteriorVertex) {
  const HexMesh h = structured_grid(2, 2, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  OctField f = field_from_frames(s.mesh, s.frames);
  int interior = -1;
  for (int v = 0; v < s.mesh.num_vertices() && interior < 0; ++v)
    if (!s.mesh.vertex_boundary[v]) interior = v;
  ASSERT_GE(interior, 0);
  const RepairOutcome o = detach_boundary_arc(s.mesh, f, interior, kTable);
  EXPECT_FALSE(o.repaired);
  EXPECT_NE(o.reason.find("not a boundary vertex"), std::string::npos) << o.reason;
}
