// `hexable hexmesh` end to end: the JSON keys later checks parse, the summary, the graph
// output, and clear errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/vtk_legacy.h"
#include "tests/support/cli_run.h"
#include "tests/support/hexme_data.h"

namespace {

using hexable::test::CliRun;

CliRun run(const std::string& args) { return hexable::test::run_hexable("hexmesh " + args); }

std::string mesh(const std::string& name) { return std::string(HEXABLE_DATA_DIR) + "/meshes/" + name; }

TEST(HexmeshCli, JsonHasTheIssueKeys) {
  const auto r = run(mesh("valence3_edge.vtk") + " --json");
  ASSERT_EQ(r.status, 0) << r.text();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 14);
  EXPECT_EQ(j["hexahedra"], 3);
  EXPECT_EQ(j["faces"], 15);
  EXPECT_EQ(j["edges"], 25);
  EXPECT_EQ(j["boundary_faces"], 12);
  EXPECT_EQ(j["interior_edge_valence"], nlohmann::json({{"3", 1}}));
  EXPECT_EQ(j["boundary_edge_valence"], nlohmann::json({{"1", 15}, {"2", 9}}));
  EXPECT_EQ(j["nonmanifold_vertices"], 0);
  EXPECT_EQ(j["singular_nodes"], 8);
  EXPECT_EQ(j["singular_arcs"], nlohmann::json({{"open", 10}, {"closed", 0}}));
  int typed = 0;
  for (const auto& [id, n] : j["vertex_types"].items()) typed += n.get<int>();
  EXPECT_EQ(typed, 14);
  EXPECT_EQ(j["vertex_types"]["outside"], 0);
  EXPECT_EQ(j["hopf_poincare"], nlohmann::json({{"total", "0"}, {"node_terms", "5/2"}, {"arc_terms", "-5/2"}}));
  EXPECT_EQ(j["quad_hopf_poincare"],
            nlohmann::json::parse(R"([{"component": 0, "sum": "2", "euler_characteristic": 2}])"));
}

TEST(HexmeshCli, SummaryListsNonManifoldVertices) {
  const auto r = run(mesh("pinched_vertex.vtk"));
  ASSERT_EQ(r.status, 0) << r.text();
  EXPECT_NE(r.text().find("1 non-manifold vertices (link neither sphere nor disc, or glued across no common quad): v6"),
            std::string::npos)
      << r.text();
  EXPECT_NE(r.text().find("total -1/2 (does not vanish)"), std::string::npos) << r.text();
  EXPECT_NE(r.text().find("need not vanish"), std::string::npos) << r.text();
  EXPECT_NE(r.text().find("outside the tables 1"), std::string::npos) << r.text();
}

TEST(HexmeshCli, GraphOutIsReadableVtkAndNeverOverwritesTheInput) {
  const auto dir = hexable::test::scratch_dir();
  std::filesystem::create_directories(dir);
  const auto graph = (dir / "graph.vtk").string();
  std::filesystem::remove(graph);
  ASSERT_EQ(run(mesh("valence5_edge.ovm") + " --graph-out " + graph).status, 0);
  const auto g = hexable::io::read_vtk_legacy(graph);
  // The graph layout (docs/formats.md): 16 arcs as poly-lines (the inner edge, 5 vertical tip
  // edges, the decagon between its nodes), then 12 nodes as vertex cells.
  int arcs = 0, nodes = 0, edges = 0, negative = 0;
  ASSERT_NE(g.find_cell_data("index"), nullptr);
  for (int c = 0; c < g.num_cells(); ++c) {
    arcs += g.cell_types[c] == 4;
    nodes += g.cell_types[c] == 1;
    if (g.cell_types[c] == 4) edges += static_cast<int>(g.cell(c).size()) - 1;
    negative += g.find_cell_data("index")->values[c] == -0.25;
  }
  EXPECT_EQ(arcs, 16);
  EXPECT_EQ(nodes, 12);
  EXPECT_EQ(edges, 1 + 5 + 20);  // the inner edge, 5 vertical tip edges, 20 decagon edges
  EXPECT_EQ(negative, 1);
  const auto input = mesh("single_cube.mesh");
  EXPECT_NE(run(input + " --graph-out " + input).status, 0);
  std::ifstream still(input);
  std::string first;
  std::getline(still, first);
  EXPECT_EQ(first, "MeshVersionFormatted 2");
}

TEST(HexmeshCli, GeneratedMeshesSatisfyEq23) {
  const auto dir = hexable::test::scratch_dir();
  std::filesystem::create_directories(dir);
  for (const std::string kind : {"grid", "pillow", "tet-split", "random"}) {
    const auto file = (dir / (kind + ".ovm")).string();
    std::filesystem::remove(file);
    const auto gen = hexable::test::run_hexable("hexgen --kind " + kind + " --size 6 --seed 11 -o " + file);
    ASSERT_EQ(gen.status, 0) << gen.text();
    const auto r = run(file + " --json");
    ASSERT_EQ(r.status, 0) << kind << ": " << r.text();
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["hopf_poincare"]["total"], "0") << kind;
    EXPECT_EQ(j["nonmanifold_vertices"], 0) << kind;
    for (const auto& c : j["quad_hopf_poincare"]) EXPECT_EQ(c["sum"], std::to_string(c["euler_characteristic"].get<int>())) << kind;
  }
}

TEST(HexmeshCli, ErrorsAreClear) {
  auto r = run("/nonexistent/x.mesh");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.text().find("/nonexistent/x.mesh: cannot open file"), std::string::npos) << r.text();
  r = run(mesh("valence3_edge.vtk") + "x");
  EXPECT_NE(r.text().find("unknown hex mesh format"), std::string::npos) << r.text();
  r = run(hexable::test::hexme_mesh("n01c_cross_cyls_sr.vtk"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.text().find("skipped 3411 cells that are not hexahedra"), std::string::npos) << r.text();
  EXPECT_NE(r.text().find("the mesh has no hexahedra"), std::string::npos) << r.text();
}

}  // namespace
