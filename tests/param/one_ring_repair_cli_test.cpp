// `hexable repair --one-ring` (docs/meshability.md): the one-ring test as the repair's final
// vertex test, both verdicts in the report. The report is read back from its file; its one-ring
// object is the one `check --one-ring` gives for the file the repair wrote (but the wall time),
// its verdict counts add up to the vertices tested and agree with the table verdict of `after`.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_run.h"

using namespace hexable;

namespace {

nlohmann::json run_json(const std::string& args, const std::string& name) {
  const auto r = test::run_hexable(args);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.text();
  const std::string out = (test::scratch_dir() / name).string();
  std::ofstream(out) << r.out;
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(OneRingRepairCli, BothVerdictsInTheReportAndTheSameAsCheckOfTheWrittenFile) {
  const std::string dir = test::scratch_dir().string();
  const auto mesh = test::run_hexable("mesh ball --cell-size 0.4 --seed 1 -o " + dir + "/ball.vtk");
  ASSERT_EQ(mesh.status, 0) << mesh.text();
  nlohmann::json rep = run_json("repair " + dir + "/ball.vtk --random 1 --one-ring --vertices nodes --max-hexahedra 10 "
                                "--json --quiet -o " + dir + "/rep.vtk", "repair.json");
  ASSERT_TRUE(rep.contains("one_ring"));
  nlohmann::json& o = rep["one_ring"];
  EXPECT_EQ(o["vertices"], "nodes");
  EXPECT_GE(o["tested"].get<int>(), 10);  // the repaired field's nodes
  const auto& v = o["verdicts"];
  EXPECT_EQ(v["both_meshable"].get<int>() + v["table_only"].get<int>() + v["one_ring_only"].get<int>() +
                v["neither"].get<int>(),
            o["tested"].get<int>());
  EXPECT_EQ(v["one_ring_only"].get<int>() + v["both_meshable"].get<int>(), o["passed"].get<int>());
  // The table verdict at the tested vertices is the report's `after`: no vertex left non-meshable
  // means none of the tested ones.
  if (rep["after"]["non_meshable_vertices"] == 0) EXPECT_EQ(v["neither"].get<int>() + v["one_ring_only"].get<int>(), 0);
  nlohmann::json chk =
      run_json("check " + dir + "/rep.vtk --one-ring --vertices nodes --max-hexahedra 10 --json", "check.json");
  o.erase("seconds");
  chk["one_ring"].erase("seconds");
  EXPECT_EQ(o, chk["one_ring"]);
  // The nodes of the written field against the larger table: the same from repair and check, one
  // entry per node of the graph the report counts, every tested node with its one-ring verdict.
  ASSERT_TRUE(rep.contains("node_tables"));
  for (nlohmann::json* t : {&rep["node_tables"], &chk["node_tables"]}) t->erase("seconds");
  EXPECT_EQ(rep["node_tables"], chk["node_tables"]);
  const nlohmann::json& t = rep["node_tables"];
  EXPECT_EQ(t["types"]["boundary"], 1021);  // H = 10, docs/vertex_types.md
  EXPECT_GE(t["nodes"].size(), 10u);
  int ring = 0;
  for (const auto& [k, v] : t["one_ring"].items()) ring += v["passed"].get<int>() + v["failed"].get<int>();
  EXPECT_EQ(ring, o["tested"].get<int>());  // --vertices nodes: every tested vertex is a node
  const auto without = run_json("repair " + dir + "/ball.vtk --random 1 --json --quiet", "plain.json");
  EXPECT_FALSE(without.contains("one_ring"));
}
