#include "core/merge/problem/boundary_cycles.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "core/merge/inputs/from_hex.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/util/error.h"
#include "tests/support/random_merge_input.h"

namespace hexable {
namespace {

bool holds(const BoundaryCycle& c, const std::vector<Oct>& matching) {
  return (c.allowed >> path_transport(matching, c.steps).id()) & 1u;
}

// Each cycle's holonomy under the hex reference solution; also that changing any one matching
// of the cycle changes it (the steps are one closed chain through every matching they name).
void expect_cycles_hold(const HexMergeInput& in, std::size_t min_cycles) {
  const std::vector<BoundaryCycle> cycles = boundary_vertex_cycles(in.problem);
  ASSERT_GE(cycles.size(), min_cycles);
  const TetMesh& m = in.problem.mesh;
  for (const BoundaryCycle& c : cycles) {
    ASSERT_TRUE(m.vertex_boundary[c.vertex]);
    EXPECT_TRUE(holds(c, in.reference)) << vert_name(c.vertex);
    std::vector<Oct> changed = in.reference;
    const int h = c.steps[c.steps.size() / 2];
    changed[h] = Oct::rot(0, 1) * changed[h];
    changed[m.opposite[h]] = changed[h].inverse();
    EXPECT_NE(path_transport(changed, c.steps), path_transport(in.reference, c.steps)) << vert_name(c.vertex);
  }
}

TEST(BoundaryCycles, Hex_reference_closes_every_cycle) {
  // Face-interior hex vertices of a 2x2x2 grid: one per face at least; pillowing keeps them.
  expect_cycles_hold(merge_problem_from_hex(structured_grid(2, 2, 2)), 6);
  expect_cycles_hold(merge_problem_from_hex(pillow(structured_grid(3, 3, 3), {13})), 6);
}

// Corners and feature curves of a cube have cycles (their singular edges are boundary edges); a
// vertex where one interior singular arc ends on a smooth part of the boundary has one allowing
// the two quarter turns about the normal (Algorithm 3's idx(p)).
TEST(BoundaryCycles, Corners_and_arc_ends_have_cycles) {
  const HexMergeInput cube = merge_problem_from_hex(structured_grid(1, 1, 1));
  const TetMesh& m = cube.problem.mesh;
  int corners = 0;
  for (const BoundaryCycle& c : boundary_vertex_cycles(cube.problem)) {
    int singular = 0;
    for (int e = 0; e < m.num_edges(); ++e)
      if (m.edges[e][0] == c.vertex || m.edges[e][1] == c.vertex) {
        EXPECT_TRUE(m.edge_boundary[e] || cube.problem.index4[e] == 0) << edge_name(e);
        singular += cube.problem.index4[e] != 0;
      }
    corners += singular == 3;
  }
  EXPECT_EQ(corners, 8);
  expect_cycles_hold(cube, 8);
  const HexMergeInput pillowed = merge_problem_from_hex(pillow(structured_grid(2, 2, 1), {0}));
  const TetMesh& pm = pillowed.problem.mesh;
  int arc_ends = 0;
  for (const BoundaryCycle& c : boundary_vertex_cycles(pillowed.problem)) {
    int interior_singular = 0;
    for (int e = 0; e < pm.num_edges(); ++e)
      if ((pm.edges[e][0] == c.vertex || pm.edges[e][1] == c.vertex) && !pm.edge_boundary[e])
        interior_singular += pillowed.problem.index4[e] != 0;
    EXPECT_LE(interior_singular, 1) << vert_name(c.vertex);
    EXPECT_EQ(c.allowed == oct_bit(Oct::identity()), interior_singular == 0) << vert_name(c.vertex);
    arc_ends += interior_singular;
  }
  std::printf("pillowed grid: %d cycles at arc ends\n", arc_ends);
  expect_cycles_hold(pillowed, 1);
}

// Random hex inputs (tests/support/random_merge_input.h), seeds 1..40: the floors are on the
// inputs and cycles really checked.
TEST(BoundaryCycles, Random_hex_references_close_every_cycle) {
  int inputs = 0;
  std::size_t checked = 0, arc_ends = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::optional<HexMergeInput> in = test::random_hex_merge_input(seed);
    if (!in) continue;
    ++inputs;
    for (const BoundaryCycle& c : boundary_vertex_cycles(in->problem)) {
      EXPECT_TRUE(holds(c, in->reference)) << "seed " << seed << ", " << vert_name(c.vertex);
      ++checked;
      arc_ends += c.allowed != oct_bit(Oct::identity());
    }
  }
  std::printf("boundary cycles: %d inputs, %zu cycles checked, %zu at arc ends\n", inputs, checked, arc_ends);
  EXPECT_GE(inputs, 30);
  EXPECT_GE(checked, 800u);
}

}  // namespace
}  // namespace hexable
