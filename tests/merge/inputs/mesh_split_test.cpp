#include <gtest/gtest.h>

#include <cmath>

#include "core/merge/problem/merge_problem.h"
#include "core/merge/inputs/mesh_split.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

namespace hexable {
namespace {

double length(const TetMesh& m, int e) {
  const Vec3 &a = m.points[m.edges[e][0]], &b = m.points[m.edges[e][1]];
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Edges from the cell centres marked singular: every tetrahedron of the split then touches two.
TEST(MeshSplit, Splits_remove_conflicts_and_keep_the_singular_length) {
  const HexMesh h = jittered_grid(2, 1, 1, 0.1, 3);
  const HexSplit s = split_hexes(h.points, h.hexes);
  SplitInput in{s.mesh, std::vector<int>(s.mesh.num_edges(), 0)};
  const int nv = static_cast<int>(h.points.size());
  double total = 0;
  int marked = 0;
  for (int e = 0; e < s.mesh.num_edges(); ++e) {
    const int a = s.mesh.edges[e][0], b = s.mesh.edges[e][1];
    const bool centre_edge = (a < nv) != (b < nv) && !s.mesh.edge_boundary[e] && (marked++ % 7 == 0);
    if (!centre_edge) continue;
    in.index4[e] = 1;
    total += length(s.mesh, e);
  }
  MergeProblem p{in.mesh, in.index4, {}, {}, {}};
  EXPECT_ANY_THROW(assign_alignment(p));
  const SplitResult r = split_for_merging(in);
  EXPECT_GT(r.splits, 0);
  validate(r.mesh);
  MergeProblem q{r.mesh, r.index4, {}, {}, {}};
  EXPECT_NO_THROW(assign_alignment(q));
  double after = 0;
  for (int e = 0; e < r.mesh.num_edges(); ++e)
    if (r.index4[e] != 0) {
      EXPECT_EQ(r.index4[e], 1);
      after += length(r.mesh, e);
    }
  EXPECT_NEAR(after, total, 1e-9 * total);
}

}  // namespace
}  // namespace hexable
