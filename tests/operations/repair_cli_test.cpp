// `hexable repair` end to end: a random field on a split hex grid, the JSON keys, the
// repaired file (frames + matchings) written and readable, and inputs never overwritten.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/mesh/hex_fixtures.h"
#include "core/mesh/hex_to_tet.h"
#include "core/mesh/tet_mesh_io.h"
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
  const HexCells h = hex_grid(2, 2, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const std::string path = temp("grid.vtk");
  std::ofstream(path) << write_field_vtk(s.mesh, s.frames);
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
  const TetMeshFile back = read_tet_mesh(out_vtk);
  EXPECT_EQ(back.mesh.num_tets(), 8 * 24);
  EXPECT_EQ(back.frames.size(), 8u * 24u);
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
