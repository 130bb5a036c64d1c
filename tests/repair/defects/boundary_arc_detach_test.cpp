// Detaching a touching arc or an arc with no partner at a boundary vertex (thesis 7.3.3, Fig.
// 7.10): on random
// fields after step (1), on a plain grid and on a cube with HexMe-style feature tags, every
// accepted detachment lowers the non-meshable vertex count, adds no non-meshable edge, keeps the
// field valid and leaves no singular edge at v that was regular; every refusal says why and
// leaves the field as it was. A floor on the detachments made says the property was exercised.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/field/random_field.h"
#include "core/field/sh/aligned_field.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/correction_driver.h"
#include "core/repair/defect_categories.h"
#include "core/repair/defects/boundary_arc_detach.h"
#include "core/repair/edits/edge_collapse.h"
#include "tests/repair/fixtures/single_step_options.h"
#include "tests/repair/fixtures/feature_cube.h"
#include "tests/support/hexme_data.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");

OctField after_step_one(TetMesh& m, std::uint64_t seed) { return test::random_field_after_step_one(m, seed, kTable); }

struct Seen {
  int repaired = 0, refused = 0, arc_ends = 0, touching = 0;
};

void detach_at_boundary(const TetMesh& m, OctField& f, Seen& t) {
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
      for (int e = 0; e < m.num_edges(); ++e) {
        if (std::find(o.changed_edges.begin(), o.changed_edges.end(), e) == o.changed_edges.end()) {
          EXPECT_EQ(next.graph.types[e].kind, now.graph.types[e].kind) << edge_name(e);
        }
      }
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
  Seen grid, cube;
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
  const HexSplit plain = split_hexes(h.points, h.hexes);
  const HexSplit tagged = test::feature_cube(2, 0.15);
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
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
  EXPECT_GE(grid.repaired, 4);  // measured 7 and 6 on these seeds
  EXPECT_GE(cube.repaired, 4);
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

// The touching arcs of a HexMe model: on n14c_octahedron (data/hexme/) the feature-aligned field
// after steps (1)-(5) keeps a touching arc at a feature-curve vertex unless this operation runs.
TEST(BoundaryArcDetach, StepThreeMovesTouchingArcsOffAHexMeModel) {
  const sh::AlignedField a = sh::aligned_field(read_tet_mesh(test::hexme_mesh("n14c_octahedron.vtk")).mesh);
  CorrectionReport with, without;
  DefectCategories left_with, left_without;
  for (bool on : {true, false}) {
    TetMesh m = a.mesh;
    OctField f = a.field;
    CorrectionOptions o = method_options(RepairMethod::thesis);
    o.boundary_arcs = on;
    (on ? with : without) = correct_field(m, f, kTable, o);
    validate_mesh_and_field(m, f);
    (on ? left_with : left_without) = defect_categories(m, f, check_meshability(m, f, kTable));
  }
  std::printf("n14c thesis: %d boundary arcs moved; non-meshable vertices %d with, %d without; touching arcs %d, %d\n",
              with.operations[RepairOp::boundary_arc], with.after.non_meshable_vertices,
              without.after.non_meshable_vertices, left_with.touching_arc, left_without.touching_arc);
  EXPECT_GE(with.operations[RepairOp::boundary_arc], 1);
  EXPECT_EQ(without.operations[RepairOp::boundary_arc], 0);
  EXPECT_LT(with.after.non_meshable_vertices, without.after.non_meshable_vertices);  // measured 24 and 26
  EXPECT_LT(left_with.touching_arc, left_without.touching_arc);                      // measured 0 and 1
  EXPECT_EQ(left_with.total(), with.after.non_meshable_vertices);
}
