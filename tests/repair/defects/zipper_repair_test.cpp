// Zipper node repairs S1-S3 (thesis 7.2.3, 7.3.3) and the selection of step (5) (7.4.1) on cut
// fields (cut_fixture.h): each repair removes the zipper node it targets, or reports why and
// leaves the field as it was; matchings stay consistent (R_ji = R_ij^-1) after every operation.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cstdio>
#include <string>

#include "core/repair/check/meshability.h"
#include "core/repair/defects/zipper_polar.h"
#include "core/repair/defects/zipper_selection.h"
#include "core/repair/defects/zipper_unzip.h"
#include "core/repair/defects/zipper_zip.h"
#include "tests/repair/fixtures/cut_fixture.h"

namespace {

using namespace hexable;
using hexable::test::CutField;
using hexable::test::cut_field;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

bool is_zipper(const Meshability& r, int v) {
  for (const FieldNode& n : r.graph.nodes)
    if (n.vertex == v) return n.cls == NodeClass::zipper;
  return false;
}

}  // namespace

// The grid size n (1 or 2) and the cut's place are drawn uniformly (gen::element and a
// resized gen::inRange do not scale with rapidcheck's size), the gauge over all 24 elements;
// floors per grid size on the cases (a third) and on the zips done (a quarter).
TEST(ZipperZip, Zipping_a_zipper_node_makes_both_arcs_regular_or_restores_the_field) {
  std::array<int, 3> cases{}, zipped{};
  const bool ok = rc::check("zipping a zipper node makes both arcs regular or restores the field", [&] {
    const int n = *rc::gen::element(1, 2);
    const auto place = [n] { return *rc::gen::resize(100, rc::gen::inRange(0, n)); };
    const std::array<int, 3> hex = {place(), place(), place()};
    const int face = *rc::gen::element(0, 1, 2, 3, 4, 5), corner = *rc::gen::element(0, 1, 2, 3);
    const int q = *rc::gen::element(-1, 1);
    const int tets = 24 * n * n * n;
    std::vector<Oct> gauge;
    for (int id : *rc::gen::container<std::vector<int>>(tets, rc::gen::resize(100, rc::gen::inRange(0, 24))))
      gauge.push_back(Oct::from_id(id));
    CutField c = cut_field(n, hex, face, corner, q, gauge);
    const TetMesh& m = c.split.mesh;
    const Meshability before = check_meshability(m, c.field, kTable);
    RC_ASSERT(is_zipper(before, c.centre));
    const std::vector<std::vector<int>> arcs = arcs_from(before.graph, c.centre);
    const std::vector<Oct> start = c.field.matching;
    const RepairOutcome o = zip_zipper_node(m, c.field, before.graph, c.centre);
    validate(m, c.field);
    RC_TAG(n, o.repaired);
    ++cases[n];
    if (!o.repaired) {
      RC_ASSERT(!o.reason.empty());
      RC_ASSERT(c.field.matching == start);
      return;
    }
    for (const std::vector<int>& arc : arcs)
      for (std::size_t i = 0; i + 1 < arc.size(); ++i)
        RC_ASSERT(edge_type(m, c.field, find_edge(m, arc[i], arc[i + 1])).kind == EdgeKind::regular);
    const Meshability after = check_meshability(m, c.field, kTable);
    RC_ASSERT(after.counts.zipper_nodes < before.counts.zipper_nodes);
    RC_ASSERT(after.counts.non_meshable_edges <= before.counts.non_meshable_edges);
    ++zipped[n];
  });
  EXPECT_TRUE(ok);
  const int all = cases[1] + cases[2];
  std::printf("zipper zip: n=1 %d cases %d zipped, n=2 %d cases %d zipped\n", cases[1], zipped[1], cases[2], zipped[2]);
  for (int n : {1, 2}) {
    EXPECT_GE(3 * cases[n], all) << "n = " << n;
    EXPECT_GE(4 * zipped[n], cases[n]) << "n = " << n;
  }
}

TEST(ZipperUnzip, UnzipsTheStreamlineBelowAZipperNodeToTheBoundary) {
  for (int face : {0, 3, 5}) {
    CutField c = cut_field(1, {0, 0, 0}, face, 1, 1);
    const TetMesh& m = c.split.mesh;
    const Meshability before = check_meshability(m, c.field, kTable);
    ASSERT_TRUE(is_zipper(before, c.centre));
    const RepairOutcome o = unzip_zipper_node(m, c.field, before.graph, c.centre, kTable);
    validate(m, c.field);
    ASSERT_TRUE(o.repaired) << "face " << face << ": " << o.reason;
    const Meshability after = check_meshability(m, c.field, kTable);
    EXPECT_FALSE(is_zipper(after, c.centre)) << "face " << face;
    EXPECT_LT(after.counts.non_meshable_vertices, before.counts.non_meshable_vertices) << "face " << face;
    EXPECT_LE(after.counts.non_meshable_edges, before.counts.non_meshable_edges) << "face " << face;
  }
}

TEST(ZipperUnzip, ReportsWhyAVertexThatIsNotAFundamentalZipperNodeIsRefused) {
  CutField c = cut_field(1, {0, 0, 0}, 5, 0, 1);
  const Meshability r = check_meshability(c.split.mesh, c.field, kTable);
  const std::vector<Oct> start = c.field.matching;
  const RepairOutcome o = unzip_zipper_node(c.split.mesh, c.field, r.graph, c.face_centre, kTable);
  EXPECT_FALSE(o.repaired);
  EXPECT_NE(o.reason.find("interior arcs end here"), std::string::npos) << o.reason;
  EXPECT_EQ(c.field.matching, start);
}

// Every face, corner and sign of the cut on the 2x2x2 grid: the sector opened (the centre
// meshable, no defect added) or a reason with the field as it was; a floor on the openings.
TEST(ZipperPolar, OpensTheSectorOfAZipperNodeOrSaysWhy) {
  int cases = 0, opened = 0;
  for (int face = 0; face < 6; ++face)
    for (int corner = 0; corner < 4; ++corner)
      for (int q : {-1, 1}) {
        CutField c = cut_field(2, {0, 0, 0}, face, corner, q);
        const TetMesh& m = c.split.mesh;
        const Meshability before = check_meshability(m, c.field, kTable);
        ASSERT_TRUE(is_zipper(before, c.centre));
        const std::vector<Oct> start = c.field.matching;
        const RepairOutcome o = open_zipper_sector(m, c.field, c.centre, kTable);
        validate(m, c.field);
        const Meshability after = check_meshability(m, c.field, kTable);
        const std::string where = "face " + std::to_string(face) + ", corner " + std::to_string(corner) + ", q " + std::to_string(q);
        ++cases;
        if (o.repaired) {
          ++opened;
          EXPECT_TRUE(after.vertex_ok[c.centre]) << where;
          EXPECT_LE(after.counts.non_meshable_edges, before.counts.non_meshable_edges) << where;
          EXPECT_LE(after.counts.non_meshable_vertices - after.counts.zipper_nodes,
                    before.counts.non_meshable_vertices - before.counts.zipper_nodes) << where;
        } else {
          EXPECT_FALSE(o.reason.empty()) << where;
          EXPECT_EQ(c.field.matching, start) << where;
        }
      }
  std::printf("zipper polar: %d of %d cut fields opened\n", opened, cases);
  EXPECT_GE(opened, 40);  // measured: all 48
}

TEST(ZipperSelection, AnOddChainGivesItsLastNodeAndLongSegmentsTheirNode) {
  const CutField c = cut_field(1, {0, 0, 0}, 5, 0, 1);
  const Meshability r = check_meshability(c.split.mesh, c.field, kTable);
  // One zipper node whose two arcs (one edge each) end on the boundary: a chain with one node.
  const ZipperSelection s = select_zipper_nodes(r.graph);
  ASSERT_EQ(s.selected.size(), 1u);
  EXPECT_EQ(s.selected[0], c.centre);
  EXPECT_TRUE(s.rest.empty());
  // Arcs shorter than the long-segment threshold do not matter for an odd chain.
  EXPECT_EQ(select_zipper_nodes(r.graph, 100).selected, s.selected);
}
