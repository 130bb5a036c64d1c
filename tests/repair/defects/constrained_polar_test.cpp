// Constrained polar sectors (thesis 7.3.3, Fig. 7.11) on hand-made feature meshes: cut fields
// (cut_fixture.h) at the middle hexahedron of a 3 x 3 x 3 grid, with one edge at its centre
// tagged as a feature curve. Type
// 2: the -1/4 edge of a zipper pair leaves the centre along the same axis as the feature edge.
// Type 3: two -1/4 edges leaving the centre along the same axis, at a vertex on a feature curve.
// The repair removes a detected sector or reports why and leaves the field as it was.
#include <gtest/gtest.h>

#include "core/repair/defects/constrained_polar.h"
#include "core/repair/check/local_check.h"
#include "tests/repair/fixtures/cut_fixture.h"

namespace {

using namespace hexable;
using hexable::test::CutField;
using hexable::test::cut_field;
using hexable::test::vertex_at;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

void tag_edge(TetMesh& m, int e) {
  m.tags.edge[e] = 1;
}

// The zipper cut on the top face with the corner edge of index -1/4 and the feature curve along
// the edge to the top face centre.
CutField type2() {
  for (int q : {1, -1}) {
    CutField c = cut_field(3, {1, 1, 1}, 5, 0, q);
    TetMesh& m = c.split.mesh;
    if (edge_type(m, c.field, find_edge(m, c.centre, c.corner)).index4 != -1) continue;
    tag_edge(m, find_edge(m, c.centre, c.face_centre));
    return c;
  }
  throw Error("no cut with a -1/4 corner edge");
}

// Returns whether it repaired.
bool expect_repaired_or_explained(CutField& c) {
  const TetMesh& m = c.split.mesh;
  const std::size_t before = constrained_polar_sectors(m, c.field, c.centre).size();
  const int other_before = local_counts(m, c.field, {c.centre}, kTable).other();
  const std::vector<Oct> start = c.field.matching;
  const RepairOutcome o = repair_constrained_polar(m, c.field, c.centre, kTable);
  validate(m, c.field);
  if (o.repaired) {
    EXPECT_LT(constrained_polar_sectors(m, c.field, c.centre).size(), before);
    EXPECT_LE(local_counts(m, c.field, {c.centre}, kTable).other(), other_before);
  } else {
    EXPECT_FALSE(o.reason.empty());
    EXPECT_EQ(c.field.matching, start);
  }
  return o.repaired;
}

}  // namespace

TEST(ConstrainedPolar, DetectsAMinusQuarterEdgeAlongAFeatureEdgeAsType2) {
  CutField c = type2();
  const TetMesh& m = c.split.mesh;
  const std::vector<ConstrainedSector> s = constrained_polar_sectors(m, c.field, c.centre);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].type, 2);
  EXPECT_EQ(s[0].e0, find_edge(m, c.centre, c.corner));
  EXPECT_EQ(s[0].e1, find_edge(m, c.centre, c.face_centre));
  // Without the feature tag there is nothing constrained.
  CutField plain = cut_field(3, {1, 1, 1}, 5, 0, 1);
  EXPECT_TRUE(constrained_polar_sectors(plain.split.mesh, plain.field, plain.centre).empty());
  // Re-routing the -1/4 edge through a neighbouring triangle removes the sector.
  EXPECT_TRUE(expect_repaired_or_explained(c));
}

TEST(ConstrainedPolar, DetectsTwoParallelMinusQuarterEdgesAsType3) {
  // Two cuts from the centre to opposite corners of the top face: the top face centre edge gets
  // both turns; the sign is chosen so that the two corner edges are -1/4 and parallel.
  for (int q : {1, -1}) {
    CutField c = cut_field(3, {1, 1, 1}, 5, 0, q);
    hexable::test::add_cut(c, {1, 1, 1}, 5, 3, -q);
    TetMesh& m = c.split.mesh;
    const int a = vertex_at(m, {1, 1, 2}), b = vertex_at(m, {2, 2, 2});
    if (edge_type(m, c.field, find_edge(m, c.centre, a)).index4 != -1 ||
        edge_type(m, c.field, find_edge(m, c.centre, b)).index4 != -1)
      continue;
    tag_edge(m, find_edge(m, c.centre, vertex_at(m, {1.5, 1.5, 1})));
    const std::vector<ConstrainedSector> s = constrained_polar_sectors(m, c.field, c.centre);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].type, 3);
    EXPECT_TRUE(expect_repaired_or_explained(c));
    return;
  }
  FAIL() << "no sign gives two -1/4 corner edges";
}
