// `--method` (correction_driver.h, method_options): each method runs the steps it names and no
// other, read from the operation counts and the step records; the baselines of thesis 7.6.1
// remove compound edges by their one operation.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/field/field_io.h"
#include "core/repair/correction_driver.h"
#include "core/repair/edits/edge_collapse.h"
#include "tests/repair/fixtures/compound_disk.h"
#include "tests/support/cli_run.h"

namespace {

using namespace hexable;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

// The operations with a nonzero count.
std::vector<RepairOp> done(const CorrectionReport& r) {
  std::vector<RepairOp> out;
  for (std::size_t i = 0; i < r.operations.size(); ++i)
    if (r.operations.n[i]) out.push_back(r.operations.key(i));
  return out;
}

std::vector<RepairStep> steps(const CorrectionReport& r) {
  std::vector<RepairStep> out;
  for (const StepRecord& s : r.steps) out.push_back(s.step);
  return out;
}

CorrectionReport run(test::CompoundDisk& z, RepairMethod method) {
  const CorrectionReport r = correct_field(z.m, z.f, kTable, method_options(method));
  validate_mesh_and_field(z.m, z.f);
  EXPECT_EQ(r.after, check_meshability(z.m, z.f, kTable).counts);
  return r;
}

}  // namespace

TEST(RepairMethod, Llx12OnlyCollapsesCompoundEdges) {
  test::CompoundDisk z;
  const CorrectionReport r = run(z, RepairMethod::llx12);
  EXPECT_EQ(r.before.compound_edges, 4);
  EXPECT_EQ(done(r), std::vector<RepairOp>{RepairOp::collapse});
  EXPECT_LT(r.after.compound_edges, r.before.compound_edges);
  for (RepairStep s : steps(r)) EXPECT_EQ(s, RepairStep::edges);
}

TEST(RepairMethod, Jhw14OnlySplitsCompoundEdges) {
  test::CompoundDisk z;
  const int tets = z.m.num_tets();
  const CorrectionReport r = run(z, RepairMethod::jhw14);
  EXPECT_EQ(done(r), std::vector<RepairOp>{RepairOp::split});
  EXPECT_EQ(r.after.compound_edges, 0);
  EXPECT_EQ(z.m.num_tets(), tets);  // a compound split twists a triangle; it does not edit the mesh
  for (RepairStep s : steps(r)) EXPECT_EQ(s, RepairStep::edges);
}

TEST(RepairMethod, ThesisRunsStepsOneToFiveWithTheGeometricStepAndFullAddsStepZero) {
  const HexMesh h = jittered_grid(2, 2, 2, 0.15, 4);
  const HexSplit s = split_hexes(h.points, h.hexes);
  for (RepairMethod method : {RepairMethod::thesis, RepairMethod::full}) {
    TetMesh m = s.mesh;
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), 3));
    const CorrectionReport r = correct_field(m, f, kTable, method_options(method));
    ASSERT_FALSE(r.steps.empty());
    const bool full = method == RepairMethod::full;
    EXPECT_EQ(r.steps.front().step == RepairStep::tighten, full) << repair_method_name(method);
    EXPECT_EQ(r.operations[RepairOp::tighten] > 0, full) << repair_method_name(method);
    std::vector<RepairStep> first;
    for (const StepRecord& x : r.steps)
      if (x.round == 1) first.push_back(x.step);
    // thesis: Algorithm 6 first (no step (5)), each round followed by 7.4.2 (AlignSingularGraphToFrameField).
    const RepairStep last = full ? RepairStep::zipper : RepairStep::align;
    EXPECT_EQ(first, (std::vector<RepairStep>{RepairStep::edges, RepairStep::feature_polar, RepairStep::decompose,
                                               RepairStep::constrained_polar, last}));
    if (!full) {
      EXPECT_GT(r.align.calls, 0);
    }
  }
}

// The CLI: `method` in the JSON, `thesis` the same run as `--no-tighten`, unknown names refused.
TEST(RepairMethod, CliReportsTheMethodAndThesisEqualsNoTighten) {
  const HexMesh h = structured_grid(2, 2, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string in = (test::scratch_dir() / "method_grid.vtk").string();
  std::ofstream(in) << write_field_vtk(s.mesh, field_from_frames(s.mesh, s.frames));
  auto json = [&](const std::string& flags) {
    const auto r = test::run_hexable("repair " + in + " --random 3 --json --quiet " + flags);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto thesis = json("--method thesis"), no_tighten = json("--no-tighten"), llx = json("--method llx12"),
             jhw = json("--method jhw14"), full = json("");
  EXPECT_EQ(full["method"], "full");
  EXPECT_EQ(thesis["method"], "thesis");
  EXPECT_EQ(no_tighten["method"], "thesis");
  EXPECT_EQ(thesis["after"], no_tighten["after"]);
  EXPECT_EQ(thesis["operations"], no_tighten["operations"]);
  EXPECT_EQ(llx["method"], "llx12");
  EXPECT_EQ(jhw["method"], "jhw14");
  for (const auto& [k, v] : llx["operations"].items()) {
    if (k != "collapse") {
      EXPECT_EQ(v, 0) << k;
    }
  }
  for (const auto& [k, v] : jhw["operations"].items()) {
    if (k != "split") {
      EXPECT_EQ(v, 0) << k;
    }
  }
  EXPECT_GT(jhw["operations"]["split"].get<int>(), 0);
  EXPECT_NE(test::run_hexable("repair " + in + " --random 3 --method bogus").status, 0);
}
