// The star-local meshability check agrees with the global one; the cone-bounded dual-path search
// finds the continuation of a straight arc; arc and zipper detachment at nodes (thesis 7.3.3)
// only ever lower the non-meshable vertex count (arcs) or the non-zipper ones (zipper nodes), on
// random fields, and refusals leave the field as it was.
#include <gtest/gtest.h>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/operations/local_check.h"
#include "core/operations/arc_zip.h"
#include "core/operations/dual_path_search.h"
#include "core/operations/node_decomposition.h"
#include "tests/operations/strip_fixture.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_interior_signatures(HEXABLE_DATA_DIR "/vertex_types/interior.json");

HexSplit grid() {
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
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
      const OctField start = f;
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
        EXPECT_EQ(f.matching, start.matching) << "a refused detachment changed the field at " << vert_name(v);
      }
      now = next;
    }
  }
  EXPECT_GT(repaired + refused, 0);
  RecordProperty("repaired", repaired);
}

TEST(DualPathSearch, FindsTheContinuationOfAStraightArcThroughAVertex) {
  // An arc of index 1/4 along the line x == 2 of the plane y == 2 (unzipped out of the boundary
  // across the strip x <= 2): at each inner vertex its two edges continue each other.
  const hexable::test::StripGrid g(1, 0, 2);
  const TetMesh& m = g.mesh();
  OctField f = field_from_frames(m, g.split.frames);
  const std::vector<int> line = g.line(2);
  ASSERT_TRUE(unzip_arc(m, f, g.strip(0, 2), line[line.size() / 2], 1).ok);
  int checked = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const int e0 = line[i], e1 = line[i + 1];
    const int v = m.edges[e0][0] == m.edges[e1][0] || m.edges[e0][0] == m.edges[e1][1] ? m.edges[e0][0] : m.edges[e0][1];
    const std::vector<PartnerPath> p = find_partners(m, f, v, e0, PartnerKind::continuation);
    ASSERT_EQ(p.size(), 1u) << vert_name(v);
    EXPECT_EQ(p[0].partner, e1) << vert_name(v);
    EXPECT_FALSE(p[0].disks.empty()) << vert_name(v);
    EXPECT_TRUE(find_partners(m, f, v, e0, PartnerKind::zipper).empty()) << vert_name(v);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(NodeDecomposition, ZipperDetachmentOnlyTradesOtherDefectsForZipperNodes) {
  const HexSplit s = grid();
  int repaired = 0;
  for (std::uint64_t seed = 4; seed <= 6; ++seed) {
    OctField f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), seed));
    Meshability now = check_meshability(s.mesh, f, kTable);
    for (int v = 0; v < s.mesh.num_vertices(); ++v) {
      if (now.vertex_ok[v]) continue;
      const OctField start = f;
      const RepairOutcome o = detach_zipper_node(s.mesh, f, v, kTable);
      validate(s.mesh, f);
      const Meshability next = check_meshability(s.mesh, f, kTable);
      if (o.repaired) {
        ++repaired;
        EXPECT_LT(next.counts.non_meshable_vertices - next.counts.zipper_nodes,
                  now.counts.non_meshable_vertices - now.counts.zipper_nodes) << vert_name(v) << " seed " << seed;
        EXPECT_LE(next.counts.non_meshable_vertices, now.counts.non_meshable_vertices) << vert_name(v);
        EXPECT_LE(next.counts.non_meshable_edges, now.counts.non_meshable_edges) << vert_name(v);
      } else {
        EXPECT_FALSE(o.reason.empty());
        EXPECT_EQ(f.matching, start.matching) << vert_name(v);
      }
      now = next;
    }
  }
  RecordProperty("repaired", repaired);
}
