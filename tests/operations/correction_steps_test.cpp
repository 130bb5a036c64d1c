// The correction driver runs steps (1)-(5) of thesis 7.4.1 in that order (progress lines), and
// steps (3)-(5) remove what they target on cut fields: a zipper node is repaired in step (5), and
// on random fields the final counts are those of a fresh check with a consistent field.
#include <gtest/gtest.h>

#include "core/field/random_field.h"
#include "core/operations/correction_driver.h"
#include "tests/operations/cut_fixture.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_interior_signatures(HEXABLE_DATA_DIR "/vertex_types/interior.json");

std::size_t position(const std::vector<std::string>& lines, const std::string& what) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find(what) != std::string::npos) return i;
  return lines.size();
}

}  // namespace

TEST(CorrectionSteps, RunsTheStepsInTheThesisOrderAndRepairsAZipperNode) {
  hexable::test::CutField c = hexable::test::cut_field(1, {0, 0, 0}, 5, 0, 1);
  std::vector<std::string> lines;
  CorrectionOptions o;
  o.tighten = false;  // the thesis's steps alone
  o.progress = [&](const std::string& s) { lines.push_back(s); };
  const CorrectionReport r = correct_field(c.split.mesh, c.field, kTable, o);
  validate(c.split.mesh, c.field);
  EXPECT_EQ(r.before.zipper_nodes, 1);
  EXPECT_EQ(r.after.zipper_nodes, 0);
  EXPECT_EQ(r.operations.at("unzip") + r.operations.at("zip"), 1);
  const std::size_t s1 = position(lines, "step (1)"), s3 = position(lines, "step (3)"), s4 = position(lines, "step (4)"),
                    s5 = position(lines, "step (5)");
  ASSERT_LT(s5, lines.size());
  EXPECT_LT(s1, s3);
  EXPECT_LT(s3, s4);
  EXPECT_LT(s4, s5);
}

TEST(CorrectionSteps, RandomFieldsEndConsistentWithCountsOfAFreshCheck) {
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
  const HexSplit s = split_hexes(h.points, h.hexes);
  for (std::uint64_t seed : {3u, 8u}) {
    TetMesh m = s.mesh;  // step (1) edits the mesh
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    const CorrectionReport r = correct_field(m, f, kTable);
    validate(m);
    validate(m, f);
    EXPECT_EQ(r.after, check_meshability(m, f, kTable).counts) << "seed " << seed;
    EXPECT_LE(r.after.non_meshable_edges, r.before.non_meshable_edges) << "seed " << seed;
    EXPECT_LT(r.after.non_meshable_vertices, r.before.non_meshable_vertices) << "seed " << seed;
  }
}
