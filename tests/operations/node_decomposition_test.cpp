// The star-local meshability check agrees with the global one, and arc detachment at nodes
// (thesis 7.3.3) only ever lowers the non-meshable vertex count, on random fields.
#include <gtest/gtest.h>

#include "core/field/random_field.h"
#include "core/mesh/hex_fixtures.h"
#include "core/mesh/hex_to_tet.h"
#include "core/operations/local_check.h"
#include "core/operations/node_decomposition.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_interior_signatures(HEXABLE_DATA_DIR "/vertex_types/interior.json");

HexSplit grid() {
  const HexCells h = hex_grid(2, 2, 2, 0.15, 4);
  return split_hexes(h.points, h.hexes);
}

}  // namespace

TEST(LocalCheck, AgreesWithTheWholeMeshOnEveryVertexOfARandomField) {
  const HexSplit s = grid();
  for (std::uint64_t seed : {1u, 2u}) {
    const OctField f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), seed));
    const Meshability whole = check_meshability(s.mesh, f, kTable);
    for (int v = 0; v < s.mesh.num_vertices(); ++v)
      EXPECT_EQ(local_non_meshable_vertices(s.mesh, f, {v}, kTable), whole.vertex_ok[v] ? 0 : 1)
          << vert_name(v) << " seed " << seed;
  }
}

TEST(NodeDecomposition, EveryDetachmentLowersTheNonMeshableVertexCount) {
  const HexSplit s = grid();
  int repaired = 0, refused = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    OctField f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), seed));
    Meshability now = check_meshability(s.mesh, f, kTable);
    for (int v = 0; v < s.mesh.num_vertices(); ++v) {
      if (now.vertex_ok[v]) continue;
      const RepairOutcome o = detach_singular_arc(s.mesh, f, v, kTable);
      validate(s.mesh, f);
      const Meshability next = check_meshability(s.mesh, f, kTable);
      if (o.repaired) {
        ++repaired;
        EXPECT_LT(next.counts.non_meshable_vertices, now.counts.non_meshable_vertices) << vert_name(v) << " seed " << seed;
        EXPECT_LE(next.counts.non_meshable_edges, now.counts.non_meshable_edges) << vert_name(v) << " seed " << seed;
      } else {
        ++refused;
        EXPECT_FALSE(o.reason.empty());
        EXPECT_EQ(next.counts, now.counts) << "a refused detachment changed the field at " << vert_name(v);
      }
      now = next;
    }
  }
  EXPECT_GT(repaired + refused, 0);
  RecordProperty("repaired", repaired);
}
