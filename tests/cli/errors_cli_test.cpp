// Errors that point the right way and messages that say what they mean: the other kind of mesh
// names the commands that read it, merge names --from-field and a graph JSON's missing mesh, and
// the summaries explain their counts. Each message is matched on the text a user reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "tests/cli/cli_inputs.h"

namespace {

namespace fs = std::filesystem;
using hexable::test::CliRun;
using hexable::test::run_hexable;
using namespace hexable::test;  // the inputs and work()

// `args` fails with status 1 and an error holding every one of `parts`.
void expect_error(const std::string& args, const std::vector<std::string>& parts) {
  SCOPED_TRACE(args);
  const CliRun r = run_hexable(args);
  EXPECT_EQ(r.status, 1) << r.text();
  EXPECT_TRUE(r.out.empty()) << r.out;
  for (const std::string& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << p << "\n" << r.err;
}

TEST(ErrorsCli, The_other_kind_of_mesh_names_the_commands_that_read_it) {
  for (const std::string& c : std::vector<std::string>{"hex2tet " + kTets + " -o " + work("t.vtk"), "hexmesh " + kTets,
                               "merge " + kTets + " --from-hex"})
    expect_error(c, {kTets + ": the mesh has no hexahedra; it is a tet mesh (120 tetrahedra)", "hexable field " + kTets,
                     "--from-field"});
  for (const std::string& c : std::vector<std::string>{"field " + kHex, "check " + kHex, "repair " + kHex + " --random 1",
                               "smooth " + kHex, "merge " + kHex + " --from-field"})
    expect_error(c, {kHex + " is a hex mesh (3 hexahedra)", "hexable hex2tet " + kHex + " -o tets.vtk",
                     "hexable hexmesh " + kHex});
  EXPECT_FALSE(fs::exists(work("t.vtk")));
}

TEST(ErrorsCli, Merge_names_from_field_and_the_mesh_a_graph_json_names) {
  expect_error("merge " + kField, {"give --from-field for a field file", "--from-hex for a hex mesh"});
  // A graph JSON moved away from its mesh.
  const std::string graph = work("g.json");
  ASSERT_EQ(run_hexable("merge " + kHex + " --from-hex --write-graph " + graph).status, 0);
  const fs::path moved = hexable::test::scratch_dir("moved") / "moved.json";
  fs::rename(graph, moved);
  expect_error("merge " + moved.string(),
               {moved.string() + " names its tet mesh \"g.vtk\" (its \"mesh\" key)", "keep the mesh beside the graph JSON"});
}

TEST(ErrorsCli, Repair_summary_explains_its_counts) {
  const CliRun r = run_hexable("repair " + kTets + " --aligned --quiet --rounds 1");
  ASSERT_EQ(r.status, 0) << r.text();
  const CliRun j = run_hexable("repair " + kTets + " --aligned --quiet --rounds 1 --json");
  ASSERT_EQ(j.status, 0) << j.text();
  const auto report = nlohmann::json::parse(j.out);
  EXPECT_EQ(report["input_tetrahedra"], 120);
  const int split = report["tetrahedra"], after = report["tetrahedra_after"];
  std::string expected = kTets + ": 120 tetrahedra";
  if (split != 120) expected += ", " + std::to_string(split) + " after the smooth field's splits";
  expected += ", " + std::to_string(after) + " after the repair, 1 round of steps (1)-(5), ";
  EXPECT_EQ(r.out.rfind(expected, 0), 0u) << r.out;
  EXPECT_EQ(r.out.find("rounds"), std::string::npos) << r.out;
}

// A hex-induced field on the single cube: no interior singular edge, its 12 edges of index 1/4.
TEST(ErrorsCli, Field_summary_says_none_for_an_empty_list) {
  const std::string field = work("cube.vtk");
  ASSERT_EQ(run_hexable("hex2tet " + kData + "/meshes/single_cube.mesh -o " + field).status, 0);
  const CliRun r = run_hexable("field " + field);
  ASSERT_EQ(r.status, 0) << r.text();
  EXPECT_NE(r.out.find("  interior_singular_edges: none\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("edges:\n"), std::string::npos) << r.out;  // no list left empty
  EXPECT_NE(r.out.find("  boundary_singular_edges: 1/4: 12\n"), std::string::npos) << r.out;  // the cube's edges
}

// A tet mesh with a repeated point: smooth warns of it once, and the field it writes does not
// carry it on to the commands that read the field.
TEST(ErrorsCli, Repeated_points_are_reported_once_along_the_pipeline) {
  hexable::io::VtkLegacy vtk = hexable::io::read_vtk_legacy(kTets);
  vtk.points.push_back(vtk.points[0]);
  const std::string mesh = work("repeated.vtk"), field = work("field.vtk");
  std::ofstream(mesh) << hexable::io::write_vtk_legacy(vtk);
  const CliRun s = run_hexable("smooth " + mesh + " -o " + field);
  ASSERT_EQ(s.status, 0) << s.text();
  EXPECT_NE(s.err.find("1 repeated points merged"), std::string::npos) << s.err;
  int readers = 0;
  for (const std::string& c : std::vector<std::string>{"check " + field, "field " + field, "repair " + field + " --quiet --rounds 1",
                               "merge " + field + " --from-field"}) {
    const CliRun r = run_hexable(c);
    EXPECT_EQ(r.status, 0) << c << "\n" << r.text();
    EXPECT_EQ(r.err.find("repeated points"), std::string::npos) << c << "\n" << r.err;
    ++readers;
  }
  EXPECT_EQ(readers, 4);
}

}  // namespace
