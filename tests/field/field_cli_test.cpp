// `hexable field` end to end: a hex-induced field file written here, read back by the CLI,
// gives the hex mesh's singular edges, arcs and nodes; missing frames are a clear error.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/field/field_io.h"
#include "tests/support/cli_run.h"
#include "tests/support/hexme_data.h"

using namespace hexable;

namespace {
using hexable::test::CliRun;
CliRun run(const std::string& args) { return hexable::test::run_hexable(args); }
std::string temp(const std::string& name) { return (hexable::test::scratch_dir() / name).string(); }
}  // namespace

TEST(FieldCli, HexInducedFileReproducesTheHexGraph) {
  const HexMesh h = hex_edge_fan(5, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string path = temp("fan5.vtk");
  std::ofstream(path) << write_field_vtk(s.mesh, field_from_frames(s.mesh, s.frames));
  const CliRun r = run("field " + path + " --json --graph-out " + temp("fan5_graph.vtk"));
  ASSERT_EQ(r.status, 0) << r.text();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["tetrahedra"], 10 * 24);
  EXPECT_EQ(j["interior_singular_edges"]["-1/4"], 2);
  EXPECT_EQ(j["boundary_singular_edges"]["1/4"], 5 * 2 + 2 * 10);
  EXPECT_EQ(j["compound_edges"], 0);
  EXPECT_EQ(j["arcs"], 16);
  EXPECT_EQ(j["nodes"]["valid"], 12);
  EXPECT_EQ(j["nodes"]["invalid"], 0);
  std::ifstream graph(temp("fan5_graph.vtk"));
  EXPECT_TRUE(graph.good());
}

TEST(FieldCli, RandomFieldOnHexMePrintsSeedAndKeys) {
  const std::string mesh = hexable::test::hexme_mesh("s01c_cube.vtk");
  const CliRun r = run("field " + mesh + " --random 5 --json");
  ASSERT_EQ(r.status, 0) << r.text();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seed"], 5);
  for (const char* k : {"tetrahedra", "edges", "interior_singular_edges", "boundary_singular_edges",
                        "compound_edges", "arcs", "nodes"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_GT(j["compound_edges"].get<int>(), 0);  // uniform random frames: many compound edges
  EXPECT_EQ(run("field " + mesh + " --random 5 --json").out, r.out);  // reproducible
}

TEST(FieldCli, MissingFramesAndOverwriteAreErrors) {
  const HexMesh h = structured_grid(1, 1, 1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string path = temp("plain.vtk");
  std::ofstream(path) << write_field_vtk(s.mesh, field_from_frames(s.mesh, s.frames));
  const CliRun self = run("field " + path + " --field-out " + path);
  EXPECT_NE(self.status, 0);
  const CliRun missing = run("field " + temp("does_not_exist.vtk"));
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.text().find("does_not_exist.vtk"), std::string::npos) << missing.text();
}

TEST(FieldCli, Hex2tetFieldMatchesHexmeshReport) {
  // The hand-made hex meshes of data/meshes (valence-3 and valence-5 interior edges), and a
  // pillowed grid twisted and jittered until closest() of the frames gets matchings wrong: the
  // file's exact matchings give the hex graph all the same.
  const std::string distorted = temp("h2t_twisted_pillow.vtk");
  std::remove(distorted.c_str());
  ASSERT_EQ(run("hexgen --kind pillow --size 4 --seed 1 --twist 0.6 --jitter 0.05 -o " + distorted).status, 0);
  for (const std::string& hex : {std::string(HEXABLE_DATA_DIR) + "/meshes/valence3_edge.vtk",
                                std::string(HEXABLE_DATA_DIR) + "/meshes/valence5_edge.ovm", distorted}) {
    SCOPED_TRACE(hex);
    const std::string tets = temp("h2t_" + std::filesystem::path(hex).filename().string() + ".vtk");
    std::remove(tets.c_str());
    ASSERT_EQ(run("hex2tet " + hex + " -o " + tets).status, 0);
    const CliRun field_run = run("field " + tets + " --json");
    ASSERT_EQ(field_run.status, 0) << field_run.text();
    const auto field = nlohmann::json::parse(field_run.out);
    const auto hexmesh = nlohmann::json::parse(run("hexmesh " + hex + " --json").out);
    int inner = 0, outer = 0;
    for (const auto& [val, n] : hexmesh["interior_edge_valence"].items())
      if (val != "4") inner += n.get<int>();
    for (const auto& [val, n] : hexmesh["boundary_edge_valence"].items())
      if (val != "2") outer += n.get<int>();
    int field_inner = 0, field_outer = 0;
    for (const auto& [k, n] : field["interior_singular_edges"].items()) field_inner += n.get<int>();
    for (const auto& [k, n] : field["boundary_singular_edges"].items()) field_outer += n.get<int>();
    EXPECT_GT(inner, 0);
    EXPECT_EQ(field_inner, inner);
    EXPECT_EQ(field_outer, outer);
    EXPECT_EQ(field["arcs"], hexmesh["singular_arcs"]["open"].get<int>() + hexmesh["singular_arcs"]["closed"].get<int>());
    EXPECT_EQ(field["nodes"]["valid"], hexmesh["singular_nodes"]);
    EXPECT_NE(run("hex2tet " + hex + " -o " + hex).status, 0);  // never overwrites its input
    // The distortion is real: the reader warns that the frames alone give other matchings.
    if (hex == distorted) {
      EXPECT_GT(field["frame_disagreements"].get<int>(), 0);
    }
  }
}
