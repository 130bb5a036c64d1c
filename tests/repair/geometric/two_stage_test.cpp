// The geometric step of 7.4.2 in the driver (correction_driver.h, CorrectionOptions::align) and in
// `hexable repair --relocate/--improve/--two-stage`: the two-stage scheme of 7.4.3 runs no step
// (5) in its first stage, aligns after every round, keeps the mesh valid and uninverted, and the
// JSON report says what it did, read back against the written file.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/repair/correction_driver.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/geometric/tet_quality.h"
#include "tests/repair/fixtures/feature_cube.h"
#include "tests/support/cli_run.h"

namespace {

using namespace hexable;

CorrectionOptions two_stage_options() {
  CorrectionOptions o = method_options(RepairMethod::thesis);
  o.align.relocation_sweeps = 2;
  o.align.improvement_sweeps = 2;
  o.first_stage_rounds = 2;
  o.inner_aligns = 3;
  o.max_rounds = 4;
  return o;
}

std::string input_file() {
  const HexSplit s = test::feature_cube(2, 0.2);
  const std::string in = (test::scratch_dir() / "two_stage_in.vtk").string();
  std::ofstream(in) << write_field_vtk(s.mesh, field_from_frames(s.mesh, s.frames));
  return in;
}

TEST(TwoStage, FirstStageSkipsZipperNodesAndEveryRoundAligns) {
  for (std::uint64_t seed : {1, 2}) {
    HexSplit s = test::feature_cube(2, 0.2);
    TetMesh& m = s.mesh;
    OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    const CorrectionReport r = correct_field(m, f, SignatureTable{}, two_stage_options());
    validate_mesh_and_field(m, f);
    EXPECT_EQ(tet_quality(m).inverted, 0) << seed;
    EXPECT_GE(r.first_stage_rounds, 1) << seed;
    EXPECT_GE(r.align.calls, r.rounds) << seed;
    EXPECT_GT(r.align.relocation_moves + r.align.improvement_moves, 0) << seed;
    int aligned_rounds = 0;
    for (const StepRecord& x : r.steps) {
      if (x.step == RepairStep::zipper) {
        EXPECT_GT(x.round, r.first_stage_rounds) << seed;
      }
      aligned_rounds += x.step == RepairStep::align;
    }
    EXPECT_EQ(aligned_rounds, r.rounds) << seed;
    EXPECT_GT(r.align.quality_after.min_scaled_jacobian, 0) << seed;
  }
}

TEST(TwoStage, OneSeedOneResult) {
  TetMesh m[2];
  for (int k = 0; k < 2; ++k) {
    HexSplit s = test::feature_cube(2, 0.2);
    OctField f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), 7));
    correct_field(s.mesh, f, SignatureTable{}, two_stage_options());
    m[k] = std::move(s.mesh);
  }
  EXPECT_EQ(m[0].points, m[1].points);
  EXPECT_EQ(m[0].tets, m[1].tets);
}

TEST(TwoStage, RepairJsonReportsMovesEnergiesAndTheWrittenMeshQuality) {
  const std::string in = input_file();
  const std::string out_vtk = (test::scratch_dir() / "two_stage_out.vtk").string();
  std::remove(out_vtk.c_str());
  const auto r = test::run_hexable("repair " + in +
                                   " --random 5 --method thesis --relocate 2 --improve 2 --two-stage 2 --json -o " + out_vtk);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& g = j["geometric"];
  EXPECT_TRUE(g["enabled"].get<bool>());
  EXPECT_GE(g["calls"].get<int>(), 1);
  EXPECT_GT(g["relocation_moves"].get<int>(), 0);
  EXPECT_GT(g["improvement_moves"].get<int>(), 0);
  EXPECT_GE(g["first_stage_rounds_run"].get<int>(), 1);
  for (const char* k : {"alignment", "shrink", "curvature", "deformation", "repulsion"}) {
    EXPECT_TRUE(g["energy_before"].contains(k)) << k;
    EXPECT_TRUE(g["energy_after"].contains(k)) << k;
  }
  EXPECT_LE(g["distortion_after"].get<double>(), g["distortion_before"].get<double>());
  EXPECT_EQ(j["tet_quality"]["after"]["inverted"], 0);
  const TetQuality q = tet_quality(read_field(out_vtk).mesh);
  EXPECT_NEAR(q.min_scaled_jacobian, j["tet_quality"]["after"]["min_scaled_jacobian"].get<double>(), 1e-6);
  EXPECT_NEAR(q.mean_scaled_jacobian, j["tet_quality"]["after"]["mean_scaled_jacobian"].get<double>(), 1e-6);
  EXPECT_EQ(q.inverted, 0);
}

// `--method thesis` runs 7.4.2 in the two-stage scheme, unguarded, with splits and swaps; the
// JSON counts them and the tet mesh written has as many tetrahedra as reported.
TEST(TwoStage, ThesisMethodRunsTheGeometricStepWithMeshEdits) {
  const std::string in = input_file();
  const std::string out_vtk = (test::scratch_dir() / "two_stage_thesis.vtk").string();
  std::remove(out_vtk.c_str());
  int edits = 0;
  for (const std::string seed : {"5", "6", "7"}) {
    const auto r = test::run_hexable("repair " + in + " --random " + seed + " --method thesis --json --quiet -o " + out_vtk);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& g = j["geometric"];
    EXPECT_TRUE(g["enabled"].get<bool>());
    EXPECT_FALSE(g["graph_guard"].get<bool>());
    EXPECT_TRUE(g["mesh_edits"].get<bool>());
    EXPECT_EQ(g["first_stage_rounds"], 2);
    EXPECT_EQ(g["inner"], 6);
    EXPECT_GE(g["calls"].get<int>(), 1);
    edits += g["splits"].get<int>() + g["flips"].get<int>();
    const FieldFile written = read_field(out_vtk);
    EXPECT_EQ(written.mesh.num_tets(), j["tetrahedra_after"].get<int>());
    EXPECT_EQ(tet_quality(written.mesh).inverted, 0);
  }
  EXPECT_GT(edits, 0);
  const auto guarded = test::run_hexable("repair " + in + " --random 5 --method thesis --graph-guard --json --quiet");
  ASSERT_EQ(guarded.status, 0) << guarded.err;
  EXPECT_TRUE(nlohmann::json::parse(guarded.out)["geometric"]["graph_guard"].get<bool>());
}

TEST(TwoStage, RepairRefusesTwoStageWithoutAGeometricStep) {
  const auto r = test::run_hexable("repair " + input_file() +
                                   " --random 5 --two-stage 2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--two-stage needs"), std::string::npos) << r.err;
}

}  // namespace
