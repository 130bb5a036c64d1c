// `hexable repair` end to end: a random field on a split hex grid, the JSON keys, the
// repaired file (frames + matchings) written and readable, and inputs never overwritten.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/field/field_io.h"
#include "tests/repair/fixtures/feature_cube.h"
#include "tests/support/cli_run.h"

namespace {

using namespace hexable;

std::string temp(const std::string& name) { return (hexable::test::scratch_dir() / name).string(); }

// Runs hexable with `args`; returns the exit status, with stdout and stderr.
int hexable_run(const std::string& args, std::string& out, std::string& err) {
  const auto r = hexable::test::run_hexable(args);
  out = r.out;
  err = r.err;
  return r.status;
}

std::string grid_file() {
  const HexMesh h = structured_grid(2, 2, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string path = temp("grid.vtk");
  std::ofstream(path) << write_field_vtk(s.mesh, field_from_frames(s.mesh, s.frames));
  return path;
}

}  // namespace

TEST(RepairCli, JsonHasTheCountsBeforeAndAfterAndTheOperations) {
  const std::string in = grid_file(), out_vtk = temp("repaired.vtk");
  std::remove(out_vtk.c_str());
  std::string out, err;
  ASSERT_EQ(hexable_run("repair " + in + " --random 3 --json -o " + out_vtk, out, err), 0) << err;
  const auto j = nlohmann::json::parse(out);
  for (const char* side : {"before", "after"})
    for (const char* k : {"non_meshable_edges", "non_meshable_vertices", "zipper_nodes", "compound_edges"})
      EXPECT_TRUE(j[side].contains(k)) << side << "." << k;
  EXPECT_TRUE(j["operations"].contains("zip"));
  EXPECT_TRUE(j["operations"].contains("unzip"));
  EXPECT_TRUE(j["operations"].contains("split"));
  EXPECT_TRUE(j.contains("seconds"));
  EXPECT_EQ(j["seed"], 3);
  EXPECT_LE(j["after"]["non_meshable_edges"], j["before"]["non_meshable_edges"]);
  EXPECT_NE(err.find("seed 3"), std::string::npos) << err;  // progress on stderr
  const FieldFile back = read_field(out_vtk);
  EXPECT_EQ(j["tetrahedra"], 8 * 24);
  EXPECT_EQ(back.mesh.num_tets(), j["tetrahedra_after"].get<int>());  // step (1) may edit the mesh
  EXPECT_EQ(back.frames.size(), static_cast<std::size_t>(back.mesh.num_tets()));
}

TEST(RepairCli, WritesTheEditedMeshWithItsFeatureCells) {
  // The feature cube with a curve turning by 45 degrees on its bottom side (a feature-feature
  // polar sector, whose repair splits the mesh), written with feature cells and CellEntityIds.
  HexSplit s = hexable::test::feature_cube(2);
  TetMesh& m = s.mesh;
  const int v = hexable::test::vertex_at(m, {1, 1, 0});
  m.tags.edge[find_edge(m, v, hexable::test::vertex_at(m, {2, 1, 0}))] = 50;
  m.tags.edge[find_edge(m, v, hexable::test::vertex_at(m, {1.5, 1.5, 0}))] = 51;
  io::VtkLegacy vtk;
  vtk.points.assign(m.points.begin(), m.points.end());
  io::VtkArray frame{"frame", 4, {}}, ids{"CellEntityIds", 1, {}};
  auto cell = [&](int type, std::span<const int> c, int tag) {
    vtk.add_cell(type, c);
    frame.values.insert(frame.values.end(), {std::cos(M_PI / 36), 0, 0, std::sin(M_PI / 36)});
    ids.values.push_back(tag);
  };
  for (const auto& t : m.tets) cell(10, t, 0);
  int faces = 0, curves = 0, points = 0;
  for (int x = 0; x < m.num_vertices(); ++x)
    if (m.tags.vertex[x] >= 0) cell(1, std::array<int, 1>{x}, m.tags.vertex[x]), ++points;
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) cell(3, m.edges[e], m.tags.edge[e]), ++curves;
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.tags.half_face[h] >= 0) cell(5, m.half_face_vertices(h), m.tags.half_face[h]), ++faces;
  vtk.cell_data = {frame, ids};
  const std::string in = temp("vee.vtk"), out_vtk = temp("vee_repaired.vtk");
  std::remove(out_vtk.c_str());
  std::ofstream(in) << io::write_vtk_legacy(vtk);
  std::string out, err;
  ASSERT_EQ(hexable_run("repair " + in + " --rounds 1 --decompose-candidates 0 --json -o " + out_vtk, out, err), 0) << err;
  const auto j = nlohmann::json::parse(out);
  EXPECT_GE(j["operations"]["feature_polar"].get<int>(), 1);
  const FieldFile back = read_field(out_vtk);
  EXPECT_EQ(back.mesh.num_tets(), j["tetrahedra_after"].get<int>());
  EXPECT_GT(back.mesh.num_tets(), m.num_tets());  // the split of the one-triangle sector
  int back_faces = 0, back_curves = 0, back_points = 0;
  for (int h = 0; h < back.mesh.num_half_faces(); ++h) back_faces += back.mesh.tags.half_face[h] >= 0;
  for (int e = 0; e < back.mesh.num_edges(); ++e) back_curves += back.mesh.tags.edge[e] >= 0;
  for (int x = 0; x < back.mesh.num_vertices(); ++x) back_points += back.mesh.tags.vertex[x] >= 0;
  EXPECT_EQ(back_points, points);
  EXPECT_GE(back_curves, curves);  // a split curve edge gives two
  EXPECT_GT(back_faces, faces);    // the split boundary triangles give two each
}

TEST(RepairCli, RefusesToOverwriteItsInputAndNeedsFrames) {
  const std::string in = grid_file();
  std::string out, err;
  EXPECT_NE(hexable_run("repair " + in + " --random 1 -o " + in, out, err), 0);
  EXPECT_NE(err.find("error"), std::string::npos) << err;
  const std::string bare = temp("bare.mesh");
  std::ofstream(bare) << "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                         "Tetrahedra\n1\n1 2 3 4 0\nEnd\n";
  EXPECT_NE(hexable_run("repair " + bare, out, err), 0);
  EXPECT_NE(err.find("no 'frame'"), std::string::npos) << err;
}

// Step (5)'s options reach the driver: selecting only the zipper nodes of 7.4.1 never repairs
// more of them than treating all, and S3 runs only when asked.
TEST(RepairCli, ZipperOptionsReachStepFive) {
  const std::string in = grid_file();
  auto run = [&](const std::string& flags) {
    std::string out, err;
    EXPECT_EQ(hexable_run("repair " + in + " --random 5 --json --quiet " + flags, out, err), 0) << err;
    return nlohmann::json::parse(out)["operations"];
  };
  const auto all = run(""), selected = run("--selected-zippers-only");
  run("--polar-sector-repair");
  EXPECT_LE(selected["zip"].get<int>() + selected["unzip"].get<int>(), all["zip"].get<int>() + all["unzip"].get<int>());
  EXPECT_EQ(all["polar_sector"], 0);  // S3 is off by default
}

TEST(RepairCli, StepZeroIsOnByDefaultAndReported) {
  const std::string in = grid_file();
  auto run = [&](const std::string& flags) {
    std::string out, err;
    EXPECT_EQ(hexable_run("repair " + in + " --random 3 --json --quiet " + flags, out, err), 0) << err;
    return nlohmann::json::parse(out);
  };
  const auto on = run("--anneal-seed 4"), off = run("--no-tighten");
  EXPECT_EQ(on["tightening"]["enabled"], true);
  EXPECT_EQ(on["tightening"]["seed"], 4);
  EXPECT_GT(on["operations"]["tighten"].get<int>(), 0);
  EXPECT_LT(on["tightening"]["potential_after"].get<long>(), on["tightening"]["potential_before"].get<long>());
  EXPECT_EQ(off["tightening"]["enabled"], false);
  EXPECT_EQ(off["operations"]["tighten"], 0);
  EXPECT_EQ(on["before"], off["before"]);
  EXPECT_LE(on["after"]["non_meshable_vertices"].get<int>(), off["after"]["non_meshable_vertices"].get<int>());
}

// The report's `after` is the check of the file written (the frames recomputed for the final
// matchings, core/repair/reframed_repair.h): `hexable check` of the -o file says the same, for
// random fields where the first recomputation of the frames reads defects the repair's own
// frames do not, and the rounds from recomputed frames clear them on some.
TEST(RepairCli, ReportIsTheCheckOfTheWrittenFile) {
  const std::string in = grid_file();
  int reread = 0, cleared = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    const std::string out_vtk = temp("reframed" + std::to_string(seed) + ".vtk");
    std::remove(out_vtk.c_str());
    std::string out, err;
    ASSERT_EQ(hexable_run("repair " + in + " --random " + std::to_string(seed) + " --json --quiet -o " + out_vtk, out, err), 0) << err;
    const auto j = nlohmann::json::parse(out);
    ASSERT_EQ(hexable_run("check " + out_vtk + " --json", out, err), 0) << err;
    const auto c = nlohmann::json::parse(out);
    for (const char* k : {"non_meshable_edges", "non_meshable_vertices", "zipper_nodes", "compound_edges", "polar_wedges",
                          "feature_polar_sectors"})
      EXPECT_EQ(j["after"][k], c["counts"][k]) << "seed " << seed << ": " << k;
    EXPECT_EQ(j["frames_after"]["disagreeing_written"], c["frame_disagreements"]) << "seed " << seed;
    const auto& rounds = j["frames_after"]["rounds"];
    ASSERT_GE(rounds.size(), 1u);
    const auto& first = rounds[0];
    const int first_defects = first["non_meshable_edges"].get<int>() + first["non_meshable_vertices"].get<int>();
    const int written = c["counts"]["non_meshable_edges"].get<int>() + c["counts"]["non_meshable_vertices"].get<int>();
    EXPECT_LE(written, first_defects) << "seed " << seed << ": the best round is kept";
    reread += first_defects > 0 && rounds.size() > 1;
    cleared += first_defects > 0 && written == 0;
  }
  EXPECT_GE(reread, 3) << "fields whose recomputed frames read defects and were repaired again";
  EXPECT_GE(cleared, 2) << "of those, fields the rounds made locally meshable by the file's check";
}
