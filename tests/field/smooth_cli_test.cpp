// `hexable smooth` end to end: the report, the same field bytes on a second run, the written
// field read back by `hexable field`, `--aligned` in `repair`, and bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"
#include "tests/support/hexme_data.h"

namespace {
using hexable::test::CliRun;
CliRun run(const std::string& args) { return hexable::test::run_hexable(args); }
std::string temp(const std::string& name) { return (hexable::test::scratch_dir() / name).string(); }
std::string prism() { return hexable::test::hexme_mesh("s02c_prism.vtk"); }
}  // namespace

TEST(SmoothCli, Report_field_bytes_and_read_back) {
  const CliRun first = run("smooth " + prism() + " -o " + temp("one.vtk") + " --json --quiet");
  ASSERT_EQ(first.status, 0) << first.text();
  const auto j = nlohmann::json::parse(first.out);
  EXPECT_EQ(j["tetrahedra"], 225);
  EXPECT_GT(j["splits"].get<int>(), 0);
  EXPECT_EQ(j["unresolved_tets"], 0);
  EXPECT_LT(j["alignment"]["surface"]["max_deg"].get<double>(), 1e-6);
  EXPECT_LE(j["energy"]["after_refinement"].get<double>(), j["energy"]["before_refinement"].get<double>());
  EXPECT_EQ(j["singular_edge_count"].get<std::size_t>(), j["singular_edges"].size());
  EXPECT_EQ(j["constrained_vertices"]["corner"], 6);
  const CliRun second = run("smooth " + prism() + " -o " + temp("two.vtk") + " --quiet");
  ASSERT_EQ(second.status, 0) << second.text();
  EXPECT_EQ(hexable::test::slurp(temp("one.vtk")), hexable::test::slurp(temp("two.vtk")));
  const CliRun back = run("field " + temp("one.vtk") + " --json");
  ASSERT_EQ(back.status, 0) << back.text();
  EXPECT_EQ(nlohmann::json::parse(back.out)["tetrahedra"], j["tetrahedra_after_splits"]);
  EXPECT_EQ(nlohmann::json::parse(back.out)["compound_edges"], j["compound_edges"]);
}

TEST(SmoothCli, Repair_aligned_and_bad_input) {
  const CliRun r = run("repair " + prism() + " --aligned --json --quiet");
  ASSERT_EQ(r.status, 0) << r.text();
  EXPECT_EQ(nlohmann::json::parse(r.out)["frames"], "aligned");
  const CliRun both = run("repair " + prism() + " --aligned --random 3");
  EXPECT_NE(both.status, 0);
  const std::string bad = temp("bad.vtk");
  std::ofstream(bad) << "# vtk DataFile Version 2.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                        "0 0 0\n1 0 0\n0 1 0\nnan 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
  const CliRun nan = run("smooth " + bad + " --quiet");
  EXPECT_EQ(nan.status, 1);
  EXPECT_NE(nan.err.find("bad.vtk: point v3 (counting from 0) has a coordinate that is not finite"), std::string::npos) << nan.text();
}
