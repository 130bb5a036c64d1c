#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "core/merge/from_hex.h"
#include "core/merge/libscof.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/util/error.h"

namespace hexable {
namespace {

HexMergeInput fan_input(int valence, int layers) {
  const HexMesh c = hex_edge_fan(valence, layers);
  return merge_problem_from_hex({c.points, c.hexes});
}

// The matchings of `a`'s half-faces moved onto `b`'s (same tetrahedra, any local vertex order).
std::vector<Oct> moved(const TetMesh& a, const TetMesh& b, const std::vector<Oct>& m) {
  std::map<std::pair<int, std::array<int, 3>>, int> in_b;
  for (int h = 0; h < b.num_half_faces(); ++h) {
    auto v = b.half_face_vertices(h);
    std::sort(v.begin(), v.end());
    in_b[{h / 4, v}] = h;
  }
  std::vector<Oct> out(b.num_half_faces());
  for (int h = 0; h < a.num_half_faces(); ++h) {
    auto v = a.half_face_vertices(h);
    std::sort(v.begin(), v.end());
    out[in_b.at({h / 4, v})] = m[h];
  }
  return out;
}

TEST(Libscof, Round_trip_keeps_the_constraints_and_the_result) {
  for (int valence : {3, 5}) {
    const HexMergeInput in = fan_input(valence, 2);
    const std::string text = write_libscof(in.problem);
    const MergeProblem back = read_libscof_text(text, "fan.ovm");
    ASSERT_EQ(back.mesh.num_tets(), in.problem.mesh.num_tets());
    EXPECT_EQ(back.nodes.size(), in.problem.nodes.size());
    for (int e = 0; e < back.mesh.num_edges(); ++e)
      EXPECT_EQ(back.index4[e], in.problem.index4[find_edge(in.problem.mesh, back.mesh.edges[e][0], back.mesh.edges[e][1])]);
    const auto viol = check_matchings(back, moved(in.problem.mesh, back.mesh, in.reference));
    EXPECT_TRUE(viol.empty()) << viol.size() << " violations, first " << (viol.empty() ? "" : viol[0].constraint);
    auto kinds = [](const MergeProblem& p) {
      std::multiset<std::pair<int, int>> k;
      for (const NodeConstraint& c : p.nodes) k.insert({static_cast<int>(c.kind), c.centre});
      return k;
    };
    EXPECT_EQ(kinds(back), kinds(in.problem));
    const MergeRun a = run_merge(in.problem), b = run_merge(back);
    ASSERT_EQ(b.matchings.status, MergeStatus::feasible);
    EXPECT_TRUE(a.graph.matches && b.graph.matches);
    EXPECT_EQ(a.matchings.branches, b.matchings.branches);
  }
}

TEST(Libscof, Bad_values_are_located) {
  const std::string text = write_libscof(fan_input(4, 1).problem);
  std::string bad = text;
  const auto at = bad.find("EProp int \"edge_valance\"\n");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at + 25, 1, "7");
  EXPECT_THROW(read_libscof_text(bad, "bad.ovm"), Error);
  std::string missing = text.substr(0, text.find("EProp"));
  try {
    read_libscof_text(missing, "missing.ovm");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("edge_valance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hexable
