// The correction driver runs steps (1)-(5) of thesis 7.4.1 in that order (its step records), and
// steps (3)-(5) remove what they target on cut fields: a zipper node is repaired in step (5), and
// on random fields the final counts are those of a fresh check with a consistent field.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/repair/correction_driver.h"
#include "tests/repair/fixtures/cut_fixture.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

// The steps of round 1 in the order run.
std::vector<RepairStep> round_one(const CorrectionReport& r) {
  std::vector<RepairStep> out;
  for (const StepRecord& s : r.steps)
    if (s.round == 1) out.push_back(s.step);
  return out;
}

}  // namespace

TEST(CorrectionSteps, RunsTheStepsInTheThesisOrderAndRepairsAZipperNode) {
  hexable::test::CutField c = hexable::test::cut_field(1, {0, 0, 0}, 5, 0, 1);
  CorrectionOptions o;
  o.tighten = false;  // the thesis's steps alone
  // With the boundary arc detachment of step (3) (boundary_arc_detach.h) the zipper node is gone
  // before step (5): an arc of the cut is moved off the boundary vertex where it ends.
  {
    hexable::test::CutField d = c;
    const CorrectionReport r = correct_field(d.split.mesh, d.field, kTable, o);
    validate(d.split.mesh, d.field);
    EXPECT_GE(r.operations[RepairOp::boundary_arc], 1);
    EXPECT_EQ(r.after.zipper_nodes, 0);
  }
  o.boundary_arcs = false;  // step (5) on its own
  const CorrectionReport r = correct_field(c.split.mesh, c.field, kTable, o);
  validate(c.split.mesh, c.field);
  EXPECT_EQ(r.before.zipper_nodes, 1);
  EXPECT_EQ(r.after.zipper_nodes, 0);
  EXPECT_EQ(r.operations[RepairOp::unzip] + r.operations[RepairOp::zip], 1);
  EXPECT_EQ(round_one(r), (std::vector<RepairStep>{RepairStep::edges, RepairStep::feature_polar, RepairStep::decompose,
                                                    RepairStep::constrained_polar, RepairStep::zipper}));
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps.front().round, 1);  // no step (0)
  // The zipper node goes in step (5) of round 1, and its record says so.
  const auto five = std::find_if(r.steps.begin(), r.steps.end(),
                                 [](const StepRecord& s) { return s.step == RepairStep::zipper; });
  ASSERT_NE(five, r.steps.end());
  EXPECT_EQ(five->repaired, 1);
  EXPECT_EQ(five->after.zipper_nodes, 0);
  EXPECT_EQ(r.steps.back().after, r.after);
}

TEST(CorrectionSteps, StepZeroRunsFirstAndItsRecordCountsTheTwists) {
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
  const HexSplit s = split_hexes(h.points, h.hexes);
  TetMesh m = s.mesh;
  OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), 3));
  const CorrectionReport r = correct_field(m, f, kTable);
  ASSERT_GE(r.steps.size(), 6u);
  EXPECT_EQ(r.steps.front().step, RepairStep::tighten);
  EXPECT_EQ(r.steps.front().round, 0);
  int twists = 0;
  for (const StepRecord& x : r.steps)
    if (x.step == RepairStep::tighten || x.step == RepairStep::tighten_again) twists += x.repaired;
  EXPECT_GT(twists, 0);
  EXPECT_EQ(twists, r.operations[RepairOp::tighten]);
  EXPECT_EQ(round_one(r).front(), RepairStep::edges);
  EXPECT_EQ(r.steps.back().after, r.after);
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
