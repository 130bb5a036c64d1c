// The star-local meshability check agrees with the global one; the cone-bounded dual-path search
// finds the continuation of a straight arc; arc and zipper detachment at nodes (thesis 7.3.3)
// only ever lower the non-meshable vertex count (arcs) or the non-zipper ones (zipper nodes),
// and refusals leave the field as it was: arcs on random fields after step (1), where
// detachments apply (a floor on them is asserted), zipper nodes on random fields.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/check/local_check.h"
#include "core/repair/edits/arc_zip.h"
#include "core/repair/correction_driver.h"
#include "core/repair/defects/dual_path_search.h"
#include "core/repair/defects/node_decomposition.h"
#include "tests/repair/fixtures/single_step_options.h"
#include "tests/repair/fixtures/strip_fixture.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

HexSplit grid() {
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
  return split_hexes(h.points, h.hexes);
}

OctField after_step_one(TetMesh& m, std::uint64_t seed) { return test::random_field_after_step_one(m, seed, kTable); }

// Each accepted detachment lowers the non-meshable vertex count and adds no non-meshable edge;
// each refused one says why and leaves the field as it was. Returns the detachments made.
int detach_everywhere(const TetMesh& m, OctField& f, int& refused) {
  int repaired = 0;
  Meshability now = check_meshability(m, f, kTable);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (now.vertex_ok[v]) continue;
    const OctField start = f;
    const RepairOutcome o = detach_singular_arc(m, f, v, kTable);
    validate(m, f);
    const Meshability next = check_meshability(m, f, kTable);
    if (o.repaired) {
      ++repaired;
      EXPECT_LT(next.counts.non_meshable_vertices, now.counts.non_meshable_vertices) << vert_name(v);
      EXPECT_LE(next.counts.non_meshable_edges, now.counts.non_meshable_edges) << vert_name(v);
    } else {
      ++refused;
      EXPECT_FALSE(o.reason.empty());
      EXPECT_EQ(f.matching, start.matching) << "a refused detachment changed the field at " << vert_name(v);
    }
    now = next;
  }
  return repaired;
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
    TetMesh m = s.mesh;  // step (1) edits the mesh
    OctField f = after_step_one(m, seed);
    repaired += detach_everywhere(m, f, refused);
  }
  // Two at these seeds: the floor says the property was exercised, not only the refusals.
  EXPECT_GE(repaired, 2) << refused << " refused";
  EXPECT_GT(refused, 0);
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
  std::printf("zipper detachment: %d repaired\n", repaired);
  EXPECT_GE(repaired, 3);  // measured 3 on these seeds
}
