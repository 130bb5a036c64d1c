// Chart merging on inputs that need the mesh splits of thesis 5.1: a cube of six tetrahedra
// (Kuhn split: every tetrahedron has two boundary faces and three of the cube's edges) with the
// cube's twelve edges as boundary arcs of index 1/4 and three quarter-turn sectors per corner,
// through split_problem() and through `hexable merge` on the libSCOF file of that graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/merge/io/libscof.h"
#include "core/merge/merge_pipeline.h"
#include "core/merge/inputs/mesh_split.h"
#include "core/merge/problem/node_paths.h"
#include "core/util/error.h"
#include "tests/support/cli_run.h"

namespace hexable {
namespace {

// The graph of a hex cube on the six-tetrahedra cube; sectors carry only centre, far ends and
// angle (what libSCOF stores), their paths are found when the file is read.
MergeProblem kuhn_cube() {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
  std::vector<std::array<int, 4>> tets;
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& pm : perm) {
    const int a = 1 << pm[0], b = a | (1 << pm[1]);
    tets.push_back({0, a, b, 7});
  }
  MergeProblem p;
  p.mesh = build_tet_mesh(pts, tets);
  p.index4.assign(p.mesh.num_edges(), 0);
  auto cube_edge = [](int a, int b) {
    const int x = a ^ b;
    return x == 1 || x == 2 || x == 4;
  };
  for (int e = 0; e < p.mesh.num_edges(); ++e)
    if (cube_edge(p.mesh.edges[e][0], p.mesh.edges[e][1])) p.index4[e] = 1;
  for (int c = 0; c < 8; ++c) {
    std::vector<int> far;
    for (const RingTriangle& r : boundary_ring(p.mesh, c))
      if (cube_edge(c, r.p)) far.push_back(r.p);
    for (std::size_t i = 0; i < far.size(); ++i) {
      NodeConstraint s;
      s.kind = NodeKind::sector;
      s.centre = c;
      s.far = {far[i], far[(i + 1) % far.size()]};
      s.sector_quarters = 1;
      p.nodes.push_back(s);
    }
  }
  return p;
}

TEST(MergeSplit, Kuhn_cube_needs_splits_and_is_solved_after_them) {
  const MergeProblem raw = read_libscof_text(write_libscof(kuhn_cube()), "kuhn.ovm");
  ASSERT_GE(first_split_conflict(raw.mesh, raw.index4), 0);
  EXPECT_EQ(raw.nodes.size(), 24u);
  const MergeRun r = run_merge(raw);
  EXPECT_GT(r.splits, 0);
  EXPECT_EQ(first_split_conflict(r.problem.mesh, r.problem.index4), -1);
  EXPECT_EQ(r.problem.nodes.size(), raw.nodes.size());
  ASSERT_TRUE(r.feasible()) << merge_status_name(r.matchings.status) << ", first unmet: "
                            << first_violation(r.problem, r.matchings.unmet);
  EXPECT_TRUE(r.violations.empty());
  EXPECT_TRUE(r.graph.matches) << r.graph.num_mismatches << " mismatches, first "
                               << first_mismatch(r.problem, r.graph);
  int singular = 0;
  for (int e = 0; e < r.problem.mesh.num_edges(); ++e) singular += r.problem.index4[e] != 0;
  EXPECT_GE(singular, 12);  // a split cube edge leaves two pieces of index 1/4
}

// A rerouted path must end in the common tetrahedron and start in a tetrahedron aligned with its
// element (validate() after the splits); a corrupted sector (far end that is no edge) is an error.
TEST(MergeSplit, Bad_sector_is_an_error_naming_the_vertex) {
  MergeProblem p = kuhn_cube();
  p.nodes[0].far[1] = 7;  // the cube diagonal is not an edge at v0
  try {
    read_libscof_text(write_libscof(p), "kuhn.ovm");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("v0"), std::string::npos) << e.what();
  }
}

TEST(MergeSplit, Cli_reports_splits_and_a_verified_field) {
  const std::string file = (test::scratch_dir() / "kuhn.ovm").string();
  std::remove(file.c_str());
  {
    FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    const std::string text = write_libscof(kuhn_cube());
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  const test::CliRun a = test::run_hexable("merge " + file + " --json");
  ASSERT_EQ(a.status, 0) << a.text();
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_GT(j["splits"].get<int>(), 0);
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_TRUE(j["graph_matches"].get<bool>());
  EXPECT_EQ(j["input_tetrahedra"].get<int>(), 6);
  EXPECT_GT(j["tetrahedra"].get<int>(), 6);
  const test::CliRun t = test::run_hexable("merge " + file);
  EXPECT_NE(t.out.find("splits"), std::string::npos) << t.out;
}

}  // namespace
}  // namespace hexable
