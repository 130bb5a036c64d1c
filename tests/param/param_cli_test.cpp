// `hexable param FIELD -o map.vtk --json` (docs/formats.md, "Seamless map" and its report):
// the seamless map of a hex-induced field is valid, and the written map file has per-corner
// `u` (three components, one point per corner) whose tetrahedra are all positive; a field with a zipper node gives "valid": false with exit 0, and the continuation's options bound its stages and steps; a file that is not
// a field exits 1, a bad option 2, and an output that is the input is refused before any work.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <csignal>
#include <fstream>
#include <tuple>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/hex_to_tet.h"
#include "tests/repair/fixtures/cut_fixture.h"
#include "tests/support/cli_run.h"

using namespace hexable;

namespace {

std::string fan_field(int valence) {
  const HexMesh h = hex_edge_fan(valence);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string path = (test::scratch_dir() / ("fan" + std::to_string(valence) + ".vtk")).string();
  std::ofstream(path) << write_field_vtk(s.mesh, OctField{s.frames, s.matching});
  return path;
}

}  // namespace

TEST(ParamCli, HexInducedFieldGivesAValidMapFile) {
  const std::string field = fan_field(5), map = (test::scratch_dir() / "map.vtk").string();
  const nlohmann::json j = test::run_hexable_json("param " + field + " -o " + map);
  EXPECT_EQ(j["format"], "hexable-param");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["file"], field);
  EXPECT_TRUE(j["valid"]) << j.dump();
  EXPECT_TRUE(j["injective"] && j["conforming"] && j["aligned"] && j["topology_reproduced"]);
  EXPECT_EQ(j["flipped_tets"], 0);
  EXPECT_TRUE(j["index_changes"].empty());
  EXPECT_GT(j["singular_edges_compared"].get<int>(), 0);
  EXPECT_GT(j["min_det"].get<double>(), 0);
  EXPECT_LT(j["projected_residual"].get<double>(), 1e-10);
  EXPECT_EQ(j["translations"]["tree_faces"].get<int>(), j["tetrahedra"].get<int>() - 1);
  const io::VtkLegacy v = io::read_vtk_legacy(map);
  ASSERT_EQ(v.num_cells(), j["tetrahedra"].get<int>());
  ASSERT_EQ(static_cast<int>(v.points.size()), 4 * v.num_cells());
  const io::VtkArray* u = v.find_point_data("u");
  const io::VtkArray* vertex = v.find_point_data("vertex");
  ASSERT_TRUE(u && vertex);
  ASSERT_EQ(u->components, 3);
  auto at = [&](int p) { return Eigen::Vector3d(u->values[3 * p], u->values[3 * p + 1], u->values[3 * p + 2]); };
  int positive = 0;
  for (int c = 0; c < v.num_cells(); ++c) {
    const auto ids = v.cell(c);
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = at(ids[k + 1]) - at(ids[0]);
    positive += e.determinant() > 0;
  }
  EXPECT_EQ(positive, v.num_cells());
  // The edge fan's frames are one chart per hexahedron up to matchings: the map's parameter
  // extent is the fan's (unit hexahedra), so the image of the whole mesh has a diameter near it.
  double extent = 0;
  for (int p = 0; p < static_cast<int>(v.points.size()); ++p) extent = std::max(extent, at(p).norm());
  EXPECT_GT(extent, 0.5);
}

TEST(ParamCli, ZipperNodeGivesAnInvalidMapWithExitZero) {
  const test::CutField c = test::cut_field(1, {0, 0, 0}, 4, 1, 1);
  const std::string field = (test::scratch_dir() / "zipper.vtk").string();
  std::ofstream(field) << write_field_vtk(c.split.mesh, c.field);
  const nlohmann::json j = test::run_hexable_json("param " + field + " --quiet");
  EXPECT_FALSE(j["valid"]);
  EXPECT_FALSE(j["integrable"] && j["conforming"] && j["injective"] && j["topology_reproduced"]);
  EXPECT_FALSE(j["failure"].get<std::string>().empty());
}

// The continuation's options: without the out-of-reach stop (--reach-margin 0) the infeasible
// zipper node runs every stage up to --penalty-max (1e3, 1e5, 1e7), each of at most
// --newton-per-stage Newton steps; by default it stops before its last stage.
TEST(ParamCli, SolverOptionsBoundTheContinuation) {
  const test::CutField c = test::cut_field(1, {0, 0, 0}, 4, 1, 1);
  const std::string field = (test::scratch_dir() / "zipper_options.vtk").string();
  std::ofstream(field) << write_field_vtk(c.split.mesh, c.field);
  const nlohmann::json standard = test::run_hexable_json("param " + field + " --quiet --penalty-max 1e7");
  EXPECT_LT(standard["stages"].get<int>(), 3);
  const nlohmann::json j =
      test::run_hexable_json("param " + field + " --quiet --reach-margin 0 --penalty-max 1e7 --newton-per-stage 3");
  EXPECT_EQ(j["stages"], 3);
  EXPECT_GT(j["iterations"].get<int>(), 3);
  EXPECT_LE(j["iterations"].get<int>(), 9);
  EXPECT_FALSE(j["valid"]);
  EXPECT_EQ(test::run_hexable("param " + field + " --newton-per-stage 0").status, 2);
  EXPECT_EQ(test::run_hexable("param " + field + " --reach-margin -1").status, 2);
}

// --refine: the shared HexMe s06c_dodecahedron after `repair --method full` (data/fields) has no
// valid map on its 1,343 tetrahedra (the continuation stalls) and a valid one on the refined mesh
// of the same field; the written map is the refined mesh's, every tetrahedron positive. Past
// --refine-max-tets no refinement is made.
TEST(ParamCli, RefinementGivesAValidMapWhereTheCoarseMeshHasNone) {
  const std::string field = HEXABLE_DATA_DIR "/fields/s06c_dodecahedron_repaired.vtk";
  const std::string map = (test::scratch_dir() / "s06c_map.vtk").string();
  const nlohmann::json j = test::run_hexable_json("param " + field + " --refine 1 --quiet -o " + map);
  ASSERT_EQ(j["attempts"].size(), 2u) << j.dump();
  EXPECT_FALSE(j["attempts"][0]["valid"]);
  EXPECT_EQ(j["attempts"][0]["tetrahedra"], j["input_tetrahedra"]);
  EXPECT_TRUE(j["valid"]) << j["failure"];
  EXPECT_TRUE(j["attempts"][1]["valid"]);
  EXPECT_EQ(j["refinements"], 1);
  EXPECT_EQ(j["tetrahedra"].get<int>(), 8 * j["input_tetrahedra"].get<int>());
  EXPECT_TRUE(j["index_changes"].empty());
  const io::VtkLegacy v = io::read_vtk_legacy(map);
  ASSERT_EQ(v.num_cells(), j["tetrahedra"].get<int>());
  const io::VtkArray* u = v.find_point_data("u");
  ASSERT_TRUE(u);
  int positive = 0;
  for (int c = 0; c < v.num_cells(); ++c) {
    const auto ids = v.cell(c);
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k)
      for (int x = 0; x < 3; ++x) e(x, k) = u->values[3 * ids[k + 1] + x] - u->values[3 * ids[0] + x];
    positive += e.determinant() > 0;
  }
  EXPECT_EQ(positive, v.num_cells());
  const test::CutField z = test::cut_field(1, {0, 0, 0}, 4, 1, 1);
  const std::string zipper = (test::scratch_dir() / "zipper_refine.vtk").string();
  std::ofstream(zipper) << write_field_vtk(z.split.mesh, z.field);
  const nlohmann::json capped = test::run_hexable_json("param " + zipper + " --quiet --refine 2 --refine-max-tets 100");
  EXPECT_FALSE(capped["valid"]);
  EXPECT_EQ(capped["refinements"], 0);
  EXPECT_EQ(capped["attempts"].size(), 1u);
  // Without --quiet, the progress says when and why the refined attempt starts.
  const auto refined = test::run_hexable("param " + zipper + " --json --refine 1");
  ASSERT_EQ(refined.status, 0) << refined.err;
  const nlohmann::json r = nlohmann::json::parse(refined.out);
  ASSERT_EQ(r["attempts"].size(), 2u);
  const std::string announced = "the map on " + std::to_string(r["input_tetrahedra"].get<int>()) +
                                " tetrahedra is not valid (" + r["attempts"][0]["failure"].get<std::string>() +
                                "); again on the refinement, " + std::to_string(r["attempts"][1]["tetrahedra"].get<int>()) +
                                " tetrahedra";
  EXPECT_NE(refined.err.find(announced), std::string::npos) << refined.err;
}

// The workflow's CPU-time limit (SIGXCPU) while a refined attempt runs: the attempt is listed
// as not computed and the map before it stands (exit 0, the report of the mesh as given); during
// the first attempt the signal ends the process as it would without param's handler.
TEST(ParamCli, TheCpuLimitDuringARefinedAttemptKeepsTheMapBeforeIt) {
  const std::string field = HEXABLE_DATA_DIR "/fields/s06c_dodecahedron_repaired.vtk";
  const std::filesystem::path dir = test::scratch_dir();
  const std::string map = (dir / "map.vtk").string();
  // Starts param, waits until stderr shows `mark`, sends SIGXCPU, writes the exit status.
  const auto signalled = [&](const std::string& mark, const std::string& tag) {
    const std::string out = (dir / (tag + ".out")).string(), err = (dir / (tag + ".err")).string(),
                      status = (dir / (tag + ".status")).string();
    const std::string script = std::string(HEXABLE_BINARY) + " param " + field + " --refine 1 --json -o " + map +
                               " >" + out + " 2>" + err + " </dev/null & pid=$!; for i in $(seq 1200); do grep -q '" +
                               mark + "' " + err + " && break; sleep 0.05; done; kill -XCPU $pid; wait $pid; echo $? >" +
                               status;
    const std::string file = (dir / (tag + ".sh")).string();
    std::ofstream(file) << script << "\n";
    EXPECT_EQ(std::system(("bash " + file + " 2>/dev/null").c_str()), 0);  // bash reports the killed job
    return std::tuple{test::slurp(out), test::slurp(err), std::stoi(test::slurp(status))};
  };
  const auto [out, err, status] = signalled("again on the refinement", "refined");
  ASSERT_EQ(status, 0) << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  ASSERT_EQ(j["attempts"].size(), 2u) << j.dump();
  EXPECT_FALSE(j["attempts"][0]["valid"]);
  EXPECT_EQ(j["attempts"][1]["failure"], "not computed: stopped by the CPU time limit (SIGXCPU)");
  EXPECT_EQ(j["refinements"], 0);
  EXPECT_EQ(j["tetrahedra"], j["input_tetrahedra"]);
  EXPECT_FALSE(j["valid"]);
  EXPECT_EQ(io::read_vtk_legacy(map).num_cells(), j["input_tetrahedra"].get<int>());
  const auto [out1, err1, status1] = signalled("Newton steps", "first");
  EXPECT_EQ(status1, 128 + SIGXCPU) << err1;
  EXPECT_TRUE(out1.empty()) << out1;
}

TEST(ParamCli, BadInputAndUsage) {
  const std::string field = fan_field(3);
  const std::string junk = (test::scratch_dir() / "junk.vtk").string();
  std::ofstream(junk) << "not a vtk file\n";
  EXPECT_EQ(test::run_hexable("param " + junk).status, 1);
  EXPECT_EQ(test::run_hexable("param " + field + " --no-such-option").status, 2);
  const auto same = test::run_hexable("param " + field + " -o " + field);
  EXPECT_NE(same.status, 0);
  EXPECT_NE(same.err.find(field), std::string::npos) << same.err;
}
