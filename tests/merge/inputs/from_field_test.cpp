// Chart-merging inputs read off a field (core/merge/inputs/from_field.h): the field's own matchings, in
// the coordinate choice of 5.1.2, satisfy the constraints; the constraints do not depend on the
// field's charts (a gauge transform F' = F g^-1, R'_ij = g_j R_ij g_i^-1 gives a reference that
// satisfies the first problem's constraints); and the solver merges them.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <map>

#include "core/field/field_io.h"
#include "core/merge/solver/chart_merging.h"
#include "core/merge/inputs/field_graph_input.h"
#include "core/merge/inputs/from_field.h"
#include "core/util/random.h"

namespace {

using namespace hexable;

// `hexable repair s02c_prism.vtk --aligned -o`: 2 interior singular edges, 8 typed nodes.
const FieldFile& repaired_prism() {
  static const FieldFile f = read_field(std::string(HEXABLE_DATA_DIR) + "/fields/s02c_prism_repaired.vtk");
  return f;
}

std::map<NodeKind, int> kinds(const MergeProblem& p) {
  std::map<NodeKind, int> k;
  for (const NodeConstraint& c : p.nodes) ++k[c.kind];
  return k;
}

TEST(FromField, The_fields_matchings_satisfy_the_constraints_read_off_them) {
  const FieldFile& file = repaired_prism();
  const OctField f = file.field("s02c_prism_repaired.vtk");
  const FieldMergeInput in = merge_problem_from_field(file.mesh, f, "s02c");
  EXPECT_TRUE(check_matchings(in.problem, in.reference).empty());
  // Every vertex on a singular edge is constrained: nodes by corners, sectors or stars, arc
  // points by tangent continuity or straight sectors.
  std::vector<char> constrained(in.problem.mesh.num_vertices(), 0);
  for (const NodeConstraint& c : in.problem.nodes) constrained[c.centre] = 1;
  int singular_vertices = 0, interior = 0;
  for (int e = 0; e < in.problem.mesh.num_edges(); ++e) {
    if (in.problem.index4[e] == 0) continue;
    interior += !in.problem.mesh.edge_boundary[e];
    for (int v : in.problem.mesh.edges[e]) {
      EXPECT_TRUE(constrained[v]) << vert_name(v);
      ++singular_vertices;
    }
  }
  EXPECT_GT(singular_vertices, 0);
  EXPECT_EQ(interior, 2);
  // The source edges keep their indices (the splits keep vertex ids).
  const std::vector<int> index4 = field_edge_indices(file.mesh, f);
  for (int e = 0; e < file.mesh.num_edges(); ++e) {
    const int x = find_edge(in.problem.mesh, file.mesh.edges[e][0], file.mesh.edges[e][1]);
    if (x >= 0) {
      EXPECT_EQ(in.problem.index4[x], index4[e]) << edge_name(e);
    }
  }
  const MergeResult r = determine_matchings(in.problem);
  ASSERT_EQ(r.status, MergeStatus::feasible);
  EXPECT_TRUE(check_matchings(in.problem, r.matching).empty());
}

RC_GTEST_PROP(FromField, Constraints_read_off_a_field_do_not_depend_on_its_charts, ()) {
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const FieldFile& file = repaired_prism();
  const TetMesh& m = file.mesh;
  const OctField f = file.field("s02c_prism_repaired.vtk");
  Rng rng(seed);
  std::vector<Oct> g(m.num_tets());
  for (Oct& x : g) x = Oct::from_id(static_cast<int>(rng.below(24)));
  const OctField f2 = change_gauge(m, f, g);
  const FieldMergeInput a = merge_problem_from_field(m, f, "s02c");
  const FieldMergeInput b = merge_problem_from_field(m, f2, "s02c regauged");
  RC_ASSERT(a.problem.index4 == b.problem.index4);
  RC_ASSERT(kinds(a.problem) == kinds(b.problem));
  RC_ASSERT(check_matchings(a.problem, b.reference).empty());
  RC_ASSERT(check_matchings(b.problem, a.reference).empty());
}

}  // namespace
