// Every command checks the files it will write right after parsing (tools/outputs.h): a missing
// folder, a folder that is a file, an output that is an input or another output, an unnamed file
// that exists are refused before any work (no progress line, no report, nothing written), and
// written files are announced on stderr. The refusals are asserted by what did not happen: the
// progress and report lines every command prints once it works, and the files left in the folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_inputs.h"

namespace {

namespace fs = std::filesystem;
using hexable::test::CliRun;
using hexable::test::run_hexable;
using namespace hexable::test;  // the inputs and work()

// The names of the files in `dir` and below it.
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(e.path().string());
  return names;
}

// `args` must fail with status 1 and `reason`, before working: no line a working run prints first
// (`progress`), no report on stdout, and nothing new in the scratch folder.
void expect_refused(const std::string& args, const std::string& reason, const std::string& progress) {
  SCOPED_TRACE(args);
  const fs::path dir = hexable::test::scratch_dir("work");
  const auto before = files_in(dir);
  const CliRun r = run_hexable(args);
  EXPECT_EQ(r.status, 1) << r.text();
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.text();
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find(progress), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), before);
}

TEST(OutputsCli, Every_command_refuses_a_missing_folder_before_working) {
  const std::string missing = work("nodir") + "/";
  const std::string why = "the folder " + work("nodir") + " does not exist";
  int cases = 0;
  for (const auto& [args, progress] : std::vector<std::pair<std::string, std::string>>{
           {"repair " + kTets + " --random 1 -o " + missing + "out.vtk", "hexable repair:"},
           {"smooth " + kTets + " -o " + missing + "out.vtk", "hexable smooth:"},
           {"field " + kTets + " --random 1 --graph-out " + missing + "g.vtk", "warning"},
           {"field " + kTets + " --random 1 --field-out " + missing + "f.vtk", "warning"},
           {"merge " + kHex + " --from-hex --json -o " + missing + "m.vtk", "warning"},
           {"merge " + kHex + " --from-hex --write-graph " + missing + "g.json", "warning"},
           {"merge " + kHex + " --from-hex --write-libscof " + missing + "g.ovm", "warning"},
           {"mesh ball --cell-size 0.5 -o " + missing + "b.vtk", "hexable mesh:"},
           {"hexgen --kind grid --size 2 -o " + missing + "h.vtk", "hexable hexgen:"},
           {"hex2tet " + kHex + " -o " + missing + "t.vtk", "warning"},
           {"hex2tet " + kHex + " -o " + work("t.vtk") + " --qtn " + missing + "t.qtn", "warning"},
           {"hexmesh " + kHex + " --graph-out " + missing + "g.vtk", "warning"},
           {"hexmesh " + kHex + " --cells-out " + missing + "c.vtk", "warning"},
           {"frames " + kField + " -o " + missing + "f.vtk", "warning"},
           {"param " + kField + " -o " + missing + "map.vtk", "hexable: param:"},
           {"repair " + kTets + " --random 1 --qtn-out " + missing + "r.qtn", "hexable repair:"},
           {"verify --claim group_closure --json " + missing + "r.json", "claim"}}) {
    expect_refused(args, why, progress);
    ++cases;
  }
  EXPECT_EQ(cases, 17);  // enumerate creates its folder: refused under a file, below
}

TEST(OutputsCli, A_folder_that_is_a_file_is_refused) {
  const std::string file = work("plain.txt");
  std::ofstream(file) << "not a folder\n";
  expect_refused("hexgen --kind grid --size 2 -o " + file + "/h.vtk", file + " is not a folder", "hexable hexgen:");
  expect_refused("enumerate --out " + file + "/tables", file + " is not a folder", "interior types");
  expect_refused("hexgen --kind grid --size 2 -o " + hexable::test::scratch_dir("work").string(), "it is a folder",
                 "hexable hexgen:");
}

TEST(OutputsCli, An_output_that_is_an_input_or_another_output_is_refused) {
  const std::string field = work("field.vtk");
  fs::copy_file(kField, field);
  const std::string bytes = hexable::test::slurp(field);
  // The same file under another spelling, and before the repair's long work.
  const std::string other = (fs::path(field).parent_path() / "." / "field.vtk").string();
  expect_refused("repair " + field + " -o " + other, "it is the input " + field, "hexable repair:");
  expect_refused("smooth " + field + " -o " + field, "it is the input", "hexable smooth:");
  expect_refused("field " + field + " --field-out " + field, "it is the input", "warning");
  EXPECT_EQ(hexable::test::slurp(field), bytes);
  expect_refused("hex2tet " + kHex + " -o " + work("a.vtk") + " --qtn " + work("a.vtk"), "it is also the output of -o",
                 "warning");
  expect_refused("merge " + kHex + " --from-hex -o " + work("g.vtk") + " --write-graph " + work("g.json"),
                 "it is also the output of -o", "warning");
}

// The tet mesh beside `--write-graph g.json` is g.vtk, which the user did not name.
TEST(OutputsCli, An_unnamed_file_is_replaced_only_with_force) {
  const std::string graph = work("g.json"), mesh = work("g.vtk");
  std::ofstream(mesh) << "precious\n";
  expect_refused("merge " + kHex + " --from-hex --write-graph " + graph, "give --force", "warning");
  EXPECT_EQ(hexable::test::slurp(mesh), "precious\n");
  const CliRun r = run_hexable("merge " + kHex + " --from-hex --write-graph " + graph + " --force");
  ASSERT_EQ(r.status, 0) << r.text();
  EXPECT_NE(r.err.find("wrote " + mesh), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wrote " + graph), std::string::npos) << r.err;
  EXPECT_NE(hexable::test::slurp(mesh).find("UNSTRUCTURED_GRID"), std::string::npos);
  const CliRun back = run_hexable("merge " + graph + " --json");
  ASSERT_EQ(back.status, 0) << back.text();
  EXPECT_TRUE(nlohmann::json::parse(back.out)["feasible"].get<bool>());
}

TEST(OutputsCli, Written_files_are_announced_and_write_errors_say_why) {
  const std::string tets = work("t.vtk"), qtn = work("t.qtn");
  const CliRun r = run_hexable("hex2tet " + kHex + " -o " + tets + " --qtn " + qtn);
  ASSERT_EQ(r.status, 0) << r.text();
  EXPECT_NE(r.err.find("hexable: wrote " + tets + "\n"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hexable: wrote " + qtn + "\n"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(tets) && fs::exists(qtn));
  // /dev/full takes the open and refuses the bytes: the error names the system's reason.
  const CliRun full = run_hexable("mesh ball --cell-size 0.5 -o /dev/full");
  EXPECT_EQ(full.status, 1) << full.text();
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  EXPECT_EQ(full.err.find("wrote"), std::string::npos) << full.err;
}

// A hex-induced field on a jittered pillowed grid: its merge succeeds, but one corner node's
// geometry shows no corner, so its graph JSON (an optional output) cannot be written.
TEST(OutputsCli, An_optional_output_that_cannot_be_made_is_a_warning_and_a_failed_write_prints_no_report) {
  const std::string hex = work("h.vtk"), field = work("f.vtk"), merged = work("m.vtk"), graph = work("g.json");
  ASSERT_EQ(run_hexable("hexgen --kind pillow --size 3 --seed 2 --jitter 0.3 -o " + hex).status, 0);
  ASSERT_EQ(run_hexable("hex2tet " + hex + " -o " + field).status, 0);
  const CliRun r = run_hexable("merge " + field + " --from-field --write-graph " + graph + " -o " + merged + " --json");
  ASSERT_EQ(r.status, 0) << r.text();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["feasible"].get<bool>());
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_NE(j["warnings"].back().get<std::string>().find("--write-graph: not written"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("--write-graph: not written"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("wrote " + merged), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(graph));
  EXPECT_FALSE(fs::exists(work("g.vtk")));
  const CliRun back = run_hexable("check " + merged + " --json");
  ASSERT_EQ(back.status, 0) << back.text();
  EXPECT_EQ(nlohmann::json::parse(back.out)["tetrahedra"], j["tetrahedra"]);
  // The same merge with its field written to a full device fails, and prints no report.
  const CliRun full = run_hexable("merge " + field + " --from-field -o /dev/full --json");
  EXPECT_EQ(full.status, 1) << full.text();
  EXPECT_TRUE(full.out.empty()) << full.out;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
}

}  // namespace
