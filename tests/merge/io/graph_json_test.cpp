// The graph JSON input of `hexable merge` (core/merge/io/graph_json.h, typed_nodes.h): graphs
// written from random hex meshes read back to constraints that the hex mesh's own matchings
// satisfy (so the derivation from the vertex types agrees with the hexahedra), merge to a
// verified field with the edge types of `--from-hex`, and bad entries give located errors.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/merge/inputs/from_hex.h"
#include "core/merge/io/graph_json.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/mesh/hex_singularity_graph.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"
#include "core/util/random.h"
#include "tests/support/cli_run.h"

namespace {

using namespace hexable;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

const VertexTypeTable& table() {
  static const VertexTypeTable t = VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

struct Case {
  HexMesh hex;
  std::string name;
};

// Jittered grids (boundary corners and creases) and fans around an interior edge (interior arcs
// meeting the boundary): the inputs the solver finishes on (proofs/merge_from_hex.cpp).
Case small_case(std::uint64_t seed) {
  Rng r(seed);
  if (r.below(2) == 0) {
    const int nx = 1 + r.below(3), ny = 1 + r.below(3), nz = 1 + r.below(3);
    const HexMesh c = jittered_grid(nx, ny, nz, 0.2, r.fork());
    return {{c.points, c.hexes}, "seed " + std::to_string(seed) + ": jittered grid"};
  }
  const int valence = 3 + r.below(3), layers = 1 + r.below(3);
  const HexMesh c = hex_edge_fan(valence, layers);
  return {{c.points, c.hexes}, "seed " + std::to_string(seed) + ": fan of valence " + std::to_string(valence)};
}

// Writes the graph of `in` (and its mesh) to the test's scratch folder; returns the JSON path.
std::string write_graph(const HexMergeInput& in, const HexMesh& hex, const std::string& stem) {
  const auto dir = test::scratch_dir();
  const std::string mesh = stem + ".vtk", json = (dir / (stem + ".json")).string();
  write_text(dir / mesh, write_tet_mesh_vtk(in.problem.mesh));
  write_text(json, write_graph_json(in.problem, hex_graph_nodes(hex, table()), mesh));
  return json;
}

// Derived constraints must hold for the matchings of the hex mesh itself (its IGM, thesis 4.3).
void expect_reference_satisfies(const Case& c) {
  const HexMergeInput in = merge_problem_from_hex(c.hex);
  const GraphInput g = read_graph_json(write_graph(in, c.hex, "g"), table());
  ASSERT_EQ(g.splits, 0) << c.name;
  ASSERT_EQ(g.problem.mesh.num_tets(), in.problem.mesh.num_tets()) << c.name;
  EXPECT_EQ(g.problem.index4, in.problem.index4) << c.name;
  const std::vector<Violation> bad = check_matchings(g.problem, in.reference);
  EXPECT_TRUE(bad.empty()) << c.name << ": " << bad.size() << " derived constraints fail on the hex matchings, "
                           << first_violation(g.problem, bad);
}

TEST(GraphJson, Derived_node_constraints_hold_for_the_hex_matchings) {
  Rng rng(20261214);
  for (int s = 0; s < 16; ++s) expect_reference_satisfies(small_case(rng.fork()));
}

// A 5x5x5 grid with a random box of cells away from the boundary pillowed: interior nodes at
// the box corners (and boundary-free arcs along its edges), with non-degenerate geometry.
TEST(GraphJson, Derived_node_constraints_hold_on_pillowed_boxes) {
  Rng rng(7);
  int interior_nodes = 0;
  for (int s = 0; s < 6; ++s) {
    const std::uint64_t seed = rng.fork();
    Rng r(seed);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = 1 + r.below(2), hi[a] = lo[a] + 1 + r.below(4 - lo[a]);
    const HexMesh grid = structured_grid(5, 5, 5);
    std::vector<int> box;
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int j = lo[1]; j < hi[1]; ++j)
        for (int i = lo[0]; i < hi[0]; ++i) box.push_back(i + 5 * (j + 5 * k));
    const HexMesh hex = pillow(grid, box);
    for (const GraphNode& n : hex_graph_nodes(hex, table())) interior_nodes += n.type[0] == 'I';
    expect_reference_satisfies({hex, "seed " + std::to_string(seed) + ": pillowed box of " +
                                         std::to_string(box.size()) + " cells in a 5x5x5 grid"});
  }
  EXPECT_GE(interior_nodes, 6 * 8);
}

// Per edge: the conjugacy class of the fan product, which a change of gauge keeps.
std::vector<int> holonomy_classes(const MergeProblem& p, const std::vector<Oct>& matching) {
  const TetMesh& m = p.mesh;
  std::vector<int> out;
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeFan fan = edge_fan(m, e);
    Oct r;
    for (int k = 0; k < (m.edge_boundary[e] ? fan.size() - 1 : fan.size()); ++k) r = matching[fan.exits[k]] * r;
    out.push_back(static_cast<int>(r.cls()));
  }
  return out;
}

TEST(GraphJson, Merging_a_written_graph_matches_merging_from_hex) {
  Rng rng(99);
  for (int s = 0; s < 6; ++s) {
    const Case c = small_case(rng.fork());
    const HexMergeInput in = merge_problem_from_hex(c.hex);
    const GraphInput g = read_graph_json(write_graph(in, c.hex, "m"), table());
    const MergeRun a = run_merge(in.problem), b = run_merge(g.problem);
    ASSERT_EQ(b.matchings.status, MergeStatus::feasible) << c.name << ": " << first_violation(b.problem, b.matchings.unmet);
    EXPECT_TRUE(b.violations.empty()) << c.name << ": " << first_violation(b.problem, b.violations);
    EXPECT_TRUE(b.graph.matches) << c.name << ": " << b.graph.num_mismatches << " mismatches";
    ASSERT_EQ(a.matchings.status, MergeStatus::feasible) << c.name;
    EXPECT_EQ(holonomy_classes(g.problem, b.matchings.matching), holonomy_classes(in.problem, a.matchings.matching))
        << c.name;
  }
}

// A 2x2x2 grid split into tetrahedra, with arcs through its centre v13 along +-x and +-y.
std::string centre_graph(const std::string& index, const std::string& type, int num_edges) {
  const HexMesh c = structured_grid(2, 2, 2);
  const HexMergeInput in = merge_problem_from_hex({c.points, c.hexes});
  const auto dir = test::scratch_dir();
  write_text(dir / "grid.vtk", write_tet_mesh_vtk(in.problem.mesh));
  const int far[4] = {14, 12, 16, 10};
  nlohmann::json edges = nlohmann::json::array();
  for (int i = 0; i < num_edges; ++i) edges.push_back({{"v", {13, far[i]}}, {"index", index}});
  const nlohmann::json doc = {{"format", "hexable-graph"}, {"version", 1}, {"mesh", "grid.vtk"},
                              {"edges", edges}, {"nodes", {{{"v", 13}, {"type", type}}}}};
  const std::string path = (dir / "centre.json").string();
  write_text(path, doc.dump());
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_graph_json(path, table());
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(GraphJson, A_wrong_type_id_is_a_located_error) {
  const std::string e = error_of(centre_graph("1/4", "I99", 2));
  EXPECT_NE(e.find("centre.json: nodes[0]: unknown vertex type \"I99\""), std::string::npos) << e;
}

TEST(GraphJson, An_index_contradicting_the_type_is_a_located_error) {
  const std::string e = error_of(centre_graph("-1/4", "I02", 2));
  EXPECT_NE(e.find("centre.json: nodes[0]: v13 (type I02): its singular edges are interior -1/4 x2, the type's are "
                   "interior 1/4 x2"),
            std::string::npos)
      << e;
}

TEST(GraphJson, Edges_that_cannot_take_the_types_arrangement_are_a_located_error) {
  // I01 needs four edges in tetrahedral position; these four lie in one plane.
  const std::string e = error_of(centre_graph("1/4", "I01", 4));
  EXPECT_NE(e.find("centre.json: nodes[0]: v13 (type I01): no assignment"), std::string::npos) << e;
}

TEST(GraphJson, Bad_edges_name_the_entry) {
  const std::string path = centre_graph("1/4", "I02", 2);
  auto doc = nlohmann::json::parse(test::slurp(path));
  doc["edges"][1]["v"] = {13, 0};
  write_text(path, doc.dump());
  const std::string e = error_of(path);
  EXPECT_NE(e.find("centre.json: edges[1]: v13-v0 is not an edge of grid.vtk"), std::string::npos) << e;
  doc["edges"][1] = {{"v", {13, 12}}, {"index", "1/3"}};
  write_text(path, doc.dump());
  EXPECT_NE(error_of(path).find("edges[1]: index \"1/3\" is not a quarter-integer"), std::string::npos);
}

// One pillowed cell: eight I01 and eight I06 nodes inside. The matchings found from the graph
// file satisfy the constraints --from-hex reads off the hexahedra (a solution of that system
// too, so the same field up to gauge); --from-hex itself exceeds 20000 branches here.
TEST(GraphJson, Matchings_of_a_pillowed_cell_satisfy_the_from_hex_constraints) {
  const HexMesh grid = structured_grid(3, 3, 3);
  const HexMesh hex = pillow(grid, {1 + 3 * (1 + 3 * 1)});
  const HexMergeInput in = merge_problem_from_hex(hex);
  const GraphInput g = read_graph_json(write_graph(in, hex, "pc"), table());
  const MergeRun b = run_merge(g.problem);
  ASSERT_EQ(b.matchings.status, MergeStatus::feasible) << first_violation(b.problem, b.matchings.unmet);
  EXPECT_TRUE(b.violations.empty()) << first_violation(b.problem, b.violations);
  const std::vector<Violation> bad = check_matchings(in.problem, b.matchings.matching);
  EXPECT_TRUE(bad.empty()) << bad.size() << " from-hex constraints fail, " << first_violation(in.problem, bad);
}

// Any tet mesh carrying the graph will do: the Kuhn split of a grid (6 tetrahedra per cube, on
// the cube vertices only) has tetrahedra with two boundary faces, so the reader splits it (5.1),
// and the corners and sectors come from the geometry of this mesh, not of a 24-split.
TEST(GraphJson, A_coarse_tet_mesh_of_a_grid_is_split_and_merges_to_its_graph) {
  const int n = 2;
  const HexMesh hex = structured_grid(n, n, n);
  auto id = [&](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  std::vector<std::array<int, 4>> tets;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& pm : perms) {
          int c[3] = {i, j, k};
          std::array<int, 4> t{id(i, j, k), 0, 0, 0};
          for (int s = 0; s < 3; ++s) ++c[pm[s]], t[s + 1] = id(c[0], c[1], c[2]);
          tets.push_back(t);
        }
  const TetMesh m = build_tet_mesh(hex.points, tets);
  const HexTopology topo = build_topology(hex);
  nlohmann::json edges = nlohmann::json::array(), nodes = nlohmann::json::array();
  for (int e = 0; e < topo.num_edges(); ++e)
    if (edge_index4(topo, e) != 0)
      edges.push_back({{"v", {topo.edge_vertices[e][0], topo.edge_vertices[e][1]}}, {"index", "1/4"}});
  for (const GraphNode& x : hex_graph_nodes(hex, table())) nodes.push_back({{"v", x.vertex}, {"type", x.type}});
  EXPECT_EQ(nodes.size(), 8u);
  const auto dir = test::scratch_dir();
  write_text(dir / "kuhn.vtk", write_tet_mesh_vtk(m));
  const nlohmann::json doc = {{"format", "hexable-graph"}, {"version", 1}, {"mesh", "kuhn.vtk"},
                              {"edges", edges}, {"nodes", nodes}};
  write_text(dir / "kuhn.json", doc.dump());
  const GraphInput g = read_graph_json((dir / "kuhn.json").string(), table());
  EXPECT_GT(g.splits, 0);
  const MergeRun r = run_merge(g.problem);
  ASSERT_EQ(r.matchings.status, MergeStatus::feasible) << first_violation(r.problem, r.matchings.unmet);
  EXPECT_TRUE(r.violations.empty()) << first_violation(r.problem, r.violations);
  EXPECT_TRUE(r.graph.matches) << r.graph.num_mismatches << " mismatches";
  EXPECT_GE(r.graph.singular_edges, static_cast<int>(edges.size()));  // split arcs have more edges
}

TEST(GraphJsonCli, Write_graph_then_merge_it) {
  const auto dir = test::scratch_dir();
  const HexMesh c = hex_edge_fan(5, 2);
  const std::string hex = (dir / "fan.vtk").string(), json = (dir / "fan_graph.json").string();
  write_text(hex, hex_mesh_file_text({c.points, c.hexes}, hex));
  const test::CliRun a = test::run_hexable("merge " + hex + " --from-hex --json --write-graph " + json);
  ASSERT_EQ(a.status, 0) << a.text();
  const test::CliRun b = test::run_hexable("merge " + json + " --json");
  ASSERT_EQ(b.status, 0) << b.text();
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_TRUE(jb["feasible"].get<bool>()) << b.out;
  EXPECT_TRUE(jb["graph_matches"].get<bool>()) << b.out;
  EXPECT_EQ(jb["constraints_violated"].get<int>(), 0);
  EXPECT_EQ(jb["singular_edges"], ja["singular_edges"]);
  EXPECT_EQ(jb["tetrahedra"], ja["tetrahedra"]);
  const test::CliRun bad = test::run_hexable("merge " + (dir / "missing.json").string());
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.err.find("missing.json"), std::string::npos) << bad.text();
}

}  // namespace
