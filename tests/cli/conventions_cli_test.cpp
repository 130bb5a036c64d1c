// One set of conventions over every command (docs/formats.md, "Conventions of every command"):
// each JSON report opens with `format` and `version` and names its input `file`; choices are
// listed plainly; one spelling per option with the older ones kept; negative seeds refused;
// exit status 0 answer, 1 bad input, 2 usage.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_inputs.h"

namespace {

using hexable::test::CliRun;
using hexable::test::run_hexable;
using namespace hexable::test;  // the inputs and work()

TEST(ConventionsCli, Every_json_report_has_format_version_and_file) {
  struct Case {
    std::string command, args, input;
  };
  const std::string claims = work("claims.json");
  const std::string hex_field = work("conventions_hex_field.vtk");  // hex-induced: its seamless map exists
  ASSERT_EQ(run_hexable("hex2tet " + kHex + " -o " + hex_field).status, 0);
  const std::vector<Case> cases = {{"group", "group --json", ""},
                                   {"hexmesh", "hexmesh " + kHex + " --json", kHex},
                                   {"field", "field " + kTets + " --random 1 --json", kTets},
                                   {"check", "check " + kField + " --json", kField},
                                   {"frames", "frames " + kField + " --json", kField},
                                   {"param", "param " + hex_field + " --json", hex_field},
                                   {"merge", "merge " + kHex + " --from-hex --json", kHex},
                                   {"repair", "repair " + kTets + " --random 1 --quiet --json", kTets},
                                   {"smooth", "smooth " + kTets + " --quiet --json", kTets},
                                   {"verify", "verify --claim group_closure --json " + claims, ""}};
  int checked = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const CliRun r = run_hexable(c.args);
    ASSERT_EQ(r.status, 0) << r.text();
    const auto j = nlohmann::json::parse(c.command == "verify" ? hexable::test::slurp(claims) : r.out);
    EXPECT_EQ(j["format"], "hexable-" + c.command);
    EXPECT_EQ(j["version"], 1);
    if (!c.input.empty()) {
      EXPECT_EQ(j["file"], c.input);
    }
    EXPECT_FALSE(j.contains("input"));
    ++checked;
  }
  EXPECT_EQ(checked, 10);
}

TEST(ConventionsCli, Method_choices_are_listed_plainly_in_help_and_error) {
  const CliRun help = run_hexable("repair --help");
  ASSERT_EQ(help.status, 0) << help.text();
  EXPECT_NE(help.out.find("One of full, thesis, llx12, jhw14"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("->"), std::string::npos) << help.out;
  const CliRun bad = run_hexable("repair " + kTets + " --random 1 --method bogus");
  EXPECT_EQ(bad.status, 2) << bad.text();
  EXPECT_NE(bad.err.find("'bogus' is not one of full, thesis, llx12, jhw14"), std::string::npos) << bad.err;
  const CliRun kind = run_hexable("hexgen --kind cube -o " + work("h.vtk"));
  EXPECT_EQ(kind.status, 2) << kind.text();
  EXPECT_NE(kind.err.find("'cube' is not one of grid, pillow, tet-split, random"), std::string::npos) << kind.err;
}

TEST(ConventionsCli, One_spelling_each_with_the_older_ones_kept) {
  for (const std::string& flag : std::vector<std::string>{"-o", "--output", "--out"}) {
    const std::string out = work("t" + flag + ".vtk");
    const CliRun r = run_hexable("hex2tet " + kHex + " " + flag + " " + out);
    EXPECT_EQ(r.status, 0) << flag << r.text();
    EXPECT_NE(hexable::test::slurp(out).find("matching"), std::string::npos) << flag;
  }
  // The tables by folder or by interior.json, under either spelling: the same node types.
  const std::string tables = kData + "/vertex_types";
  std::vector<nlohmann::json> reports;
  for (const std::string& opt : std::vector<std::string>{"--vertex-types " + tables, "--vertex-types " + tables + "/interior.json",
                                 "--types " + tables}) {
    const CliRun r = run_hexable("check " + kField + " --json " + opt);
    ASSERT_EQ(r.status, 0) << opt << r.text();
    reports.push_back(nlohmann::json::parse(r.out)["counts"]);
    const CliRun h = run_hexable("hexmesh " + kHex + " --json " + opt);
    ASSERT_EQ(h.status, 0) << opt << h.text();
    EXPECT_FALSE(nlohmann::json::parse(h.out)["vertex_types"].empty()) << opt;
  }
  EXPECT_EQ(reports[0], reports[1]);
  EXPECT_EQ(reports[0], reports[2]);
  EXPECT_FALSE(reports[0]["hopf_poincare"].is_null());  // typed nodes: the tables were read
}

TEST(ConventionsCli, Negative_seeds_are_usage_errors) {
  int refused = 0;
  for (const std::string& args : std::vector<std::string>{"field " + kTets + " --random -1", "field " + kTets + " --smooth-random -2",
                                  "repair " + kTets + " --random -1", "repair " + kTets + " --random 1 --anneal-seed -1",
                                  "hexgen --seed -3 -o " + work("h.vtk"), "hex2tet " + kHex + " --perturb 0.1 --seed -1 -o " + work("t.vtk"),
                                  "mesh ball --seed -1 -o " + work("b.vtk"), "merge " + kHex + " --from-hex --renumber -1",
                                  "verify --claim group_closure --seed -1"}) {
    SCOPED_TRACE(args);
    const CliRun r = run_hexable(args);
    EXPECT_EQ(r.status, 2) << r.text();
    EXPECT_NE(r.err.find("a seed must be a non-negative integer"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("18446744073709551615"), std::string::npos) << r.out;
    ++refused;
  }
  EXPECT_EQ(refused, 9);
}

TEST(ConventionsCli, Exit_status_is_0_answer_1_bad_input_2_usage) {
  const CliRun help = run_hexable("--help");
  EXPECT_EQ(help.status, 0) << help.text();
  EXPECT_NE(help.out.find("Exit status: 0 an answer"), std::string::npos) << help.out;
  EXPECT_EQ(run_hexable("group").status, 0);
  for (const std::string& usage : std::vector<std::string>{"", "nosuchcommand", "group --nosuchoption", "hexmesh", "repair " + kTets + " --rounds x",
                                   "smooth " + kTets + " --crease-angle 95",
                                   "check " + kField + " --vertex-types " + work("no_tables")}) {
    const CliRun r = run_hexable(usage);
    EXPECT_EQ(r.status, 2) << usage << "\n" << r.text();
  }
  for (const std::string& bad : std::vector<std::string>{"hexmesh " + work("missing.vtk"), "check " + work("missing.vtk"),
                                 "verify --claim nosuchclaim", "repair " + kTets + " --rounds 0"}) {
    const CliRun r = run_hexable(bad);
    EXPECT_EQ(r.status, 1) << bad << "\n" << r.text();
    EXPECT_NE(r.err.find("hexable: error: "), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // A merge that is INFEASIBLE or fails its precheck is an answer: tested in merge_cli_test.cpp.
}

}  // namespace
