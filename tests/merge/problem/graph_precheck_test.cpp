// The up-front checks of a prescribed graph (core/merge/problem/graph_precheck.h): hex-induced graphs
// pass with eq. 2.3 = 0, hand-broken ones are reported at the vertex that breaks them, and
// `hexable merge` answers a broken libSCOF input before solving.
#include "core/merge/problem/graph_precheck.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/merge/inputs/from_hex.h"
#include "core/merge/io/libscof.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/generate/edge_fan.h"
#include "tests/support/cli_run.h"

namespace hexable {
namespace {

const VertexTypeTable& table() {
  static const VertexTypeTable t = VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

MergeProblem fan(int valence, int layers) {
  const HexMesh c = hex_edge_fan(valence, layers);
  return merge_problem_from_hex({c.points, c.hexes}).problem;
}

std::string describe(const PrecheckResult& r) {
  std::string s;
  for (const PrecheckIssue& i : r.failures) s += i.check + " at " + i.where + ": " + i.detail + "; ";
  return s;
}

// The vertex shared by two interior singular edges (the middle of a two-layer fan's arc) and
// the upper of those edges.
std::pair<int, int> arc_middle(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  std::vector<int> arc;
  for (int e = 0; e < m.num_edges(); ++e)
    if (p.index4[e] != 0 && !m.edge_boundary[e]) arc.push_back(e);
  for (int a : m.edges[arc[0]])
    if (a == m.edges[arc[1]][0] || a == m.edges[arc[1]][1]) return {a, arc[1]};
  return {-1, -1};
}

TEST(GraphPrecheck, Hex_induced_graphs_pass_with_eq_2_3_zero) {
  std::vector<std::pair<std::string, MergeProblem>> cases;
  for (int valence = 3; valence <= 5; ++valence) cases.push_back({"fan " + std::to_string(valence), fan(valence, 2)});
  cases.push_back({"grid 2x2x1", merge_problem_from_hex(structured_grid(2, 2, 1)).problem});
  const std::vector<int> block = {21, 22, 25, 26, 37, 38, 41, 42};
  for (int cells : {1, 8})
    cases.push_back({"pillow " + std::to_string(cells),
                     merge_problem_from_hex(
                         pillow(structured_grid(4, 4, 4), std::vector<int>(block.begin(), block.begin() + cells)))
                         .problem});
  for (const auto& [name, p] : cases) {
    const PrecheckResult r = precheck_graph(p, table());
    EXPECT_TRUE(r.ok()) << name << ": " << describe(r);
    EXPECT_TRUE(r.unchecked.empty()) << name;
    EXPECT_TRUE(r.eq_2_3.is_zero()) << name << ": " << r.eq_2_3.str();
    EXPECT_GT(r.nodes, 0) << name;
  }
}

TEST(GraphPrecheck, Valence_beyond_the_tables_is_unchecked_not_failed) {
  const PrecheckResult r = precheck_graph(fan(6, 1), table());
  EXPECT_TRUE(r.ok()) << describe(r);
  ASSERT_FALSE(r.unchecked.empty());
  EXPECT_NE(r.unchecked[0].detail.find("-1/2 interior"), std::string::npos) << r.unchecked[0].detail;
}

TEST(GraphPrecheck, Index_change_inside_an_arc_is_located) {
  MergeProblem p = fan(5, 2);
  const auto [v, upper] = arc_middle(p);
  ASSERT_GE(v, 0);
  p.index4[upper] = 1;  // -1/4 below, 1/4 above the middle vertex
  const PrecheckResult r = precheck_graph(p, table());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.failures[0].check, "tangent continuity");
  EXPECT_EQ(r.failures[0].where.rfind(vert_name(v) + " ", 0), 0u) << r.failures[0].where;
  // Eq. 2.3 is blind to this one: the halves -1/8 and 1/8 at the middle vertex cancel.
  EXPECT_TRUE(r.eq_2_3.is_zero()) << r.eq_2_3.str();
  p.index4[upper] = -2;  // -1/4 below, -1/2 above: 3/8 left at the middle vertex
  const PrecheckResult s = precheck_graph(p, table());
  EXPECT_EQ(s.eq_2_3.str(), "3/8");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.failures.back().check, "eq. 2.3");
  EXPECT_NE(s.failures.back().detail.find(vert_name(v) + " 3/8"), std::string::npos) << s.failures.back().detail;
}

TEST(GraphPrecheck, Impossible_node_is_located) {
  MergeProblem p = fan(5, 2);
  const int v = arc_middle(p).first;
  const TetMesh& m = p.mesh;
  int extra = -1;  // a regular interior edge at the middle vertex
  for (int e = 0; e < m.num_edges() && extra < 0; ++e)
    if (p.index4[e] == 0 && !m.edge_boundary[e] && (m.edges[e][0] == v || m.edges[e][1] == v)) extra = e;
  ASSERT_GE(extra, 0);
  p.index4[extra] = 1;  // {-1/4, -1/4, 1/4}: sum (6 - valence) = 5, odd: no sphere triangulation
  const PrecheckResult r = precheck_graph(p, table());
  ASSERT_FALSE(r.ok());
  bool found = false;
  for (const PrecheckIssue& i : r.failures)
    found = found || (i.check == "node type" && i.where.rfind(vert_name(v) + " ", 0) == 0);
  EXPECT_TRUE(found) << describe(r);
}

TEST(GraphPrecheck, Interior_arc_through_a_boundary_vertex_is_located) {
  MergeProblem p = merge_problem_from_hex(structured_grid(2, 2, 1)).problem;
  const TetMesh& m = p.mesh;
  int v = -1;  // the middle of the bottom face
  for (int x = 0; x < m.num_vertices(); ++x)
    if (m.points[x] == Vec3{1, 1, 0}) v = x;
  ASSERT_GE(v, 0);
  ASSERT_TRUE(m.vertex_boundary[v]);
  int marked = 0;
  for (int e = 0; e < m.num_edges() && marked < 2; ++e) {
    const int a = m.edges[e][0], b = m.edges[e][1];
    if ((a == v || b == v) && !m.vertex_boundary[a == v ? b : a]) {
      p.index4[e] = 1;
      ++marked;
    }
  }
  ASSERT_EQ(marked, 2);
  const PrecheckResult r = precheck_graph(p, table());
  bool found = false;
  for (const PrecheckIssue& i : r.failures)
    found = found || (i.check == "boundary" && i.where.rfind(vert_name(v) + " ", 0) == 0);
  EXPECT_TRUE(found) << describe(r);
}

TEST(GraphPrecheck, Cli_answers_a_broken_graph_before_solving) {
  MergeProblem p = fan(5, 2);
  const auto [v, upper] = arc_middle(p);
  p.index4[upper] = 1;
  const std::string file = (test::scratch_dir() / "broken.ovm").string();
  {
    FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    const std::string text = write_libscof(p);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  const test::CliRun a = test::run_hexable("merge " + file + " --json");
  ASSERT_EQ(a.status, 0) << a.text();
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_EQ(j["status"], "precheck");
  ASSERT_FALSE(j["precheck"].empty());
  EXPECT_EQ(j["precheck"][0]["check"], "tangent continuity");
  EXPECT_NE(j["precheck"][0]["where"].get<std::string>().find(vert_name(v)), std::string::npos) << a.out;
  EXPECT_FALSE(j.contains("branches"));  // not solved
}

}  // namespace
}  // namespace hexable
