// The star-local meshability check agrees with the global one; the cone-bounded dual-path search
// finds the continuation of a straight arc; arc and zipper detachment at nodes (thesis 7.3.3)
// only ever lower the non-meshable vertex count (arcs) or the non-zipper ones (zipper nodes),
// and refusals leave the field as it was: arcs on a field built so that a detachment applies
// (two crossing arcs, one detachment asserted) and on random fields, zipper nodes on random ones.
#include <gtest/gtest.h>

#include "core/field/random_field.h"
#include "core/mesh/hex_fixtures.h"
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
  const HexCells h = hex_grid(2, 2, 2, 0.15, 4);
  return split_hexes(h.points, h.hexes);
}

// Two straight arcs of index 1/4 about the y axis crossing at v = (2, 2, 2) in the plane y == 2:
// the strips x <= 2 and z <= 2 of that plane unzipped (the quadrant x, z <= 2 twice), so the
// lines x == 2 and z == 2 are arcs of the same monodromy and v is a node with four arc edges.
struct CrossingArcs {
  hexable::test::StripGrid along_z{1, 0, 2}, along_x{1, 2, 2};
  const TetMesh& m = along_z.mesh();
  OctField f = field_from_frames(m, along_z.split.frames);
  int v = -1;
  CrossingArcs() {
    const std::vector<int> z = along_z.line(2), x = along_x.line(2);
    EXPECT_TRUE(unzip_arc(m, f, along_z.strip(0, 2), z[z.size() / 2], 1).ok);
    EXPECT_TRUE(unzip_arc(m, f, along_x.strip(0, 2), x[x.size() / 2], 1).ok);
    for (int w = 0; w < m.num_vertices(); ++w)
      if (m.points[w] == Vec3{2, 2, 2}) v = w;
  }
};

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
  CrossingArcs c;
  ASSERT_GE(c.v, 0);
  const Meshability before = check_meshability(c.m, c.f, kTable);
  ASSERT_FALSE(before.vertex_ok[c.v]) << "the crossing is meshable: the test exercises nothing";
  int refused = 0;
  const int repaired = detach_everywhere(c.m, c.f, refused);
  EXPECT_EQ(repaired, 1);  // one arc moved off the crossing
  EXPECT_TRUE(check_meshability(c.m, c.f, kTable).vertex_ok[c.v]);
  // Random fields: mostly refusals (every disk holds another singular edge), checked as well.
  const HexSplit s = grid();
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    OctField f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), seed));
    detach_everywhere(s.mesh, f, refused);
  }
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
}
