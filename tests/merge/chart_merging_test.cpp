#include <gtest/gtest.h>

#include "core/merge/chart_merging.h"
#include "core/merge/from_hex.h"
#include "core/merge/frames.h"
#include "core/merge/verify_graph.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_fixtures.h"

namespace hexable {
namespace {

std::string describe(const std::vector<Violation>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 5; ++i) s += v[i].constraint + ": " + v[i].detail + "; ";
  return s + std::to_string(v.size()) + " violations";
}

// Pillowings of part of the centre block of a 4x4x4 grid: interior nodes of several types.
HexMesh pillowed(int cells) {
  const std::vector<int> block = {21, 22, 25, 26, 37, 38, 41, 42};
  return pillow(structured_grid(4, 4, 4), std::vector<int>(block.begin(), block.begin() + cells));
}

HexMesh edge_fan(int valence, int layers) {
  const HexCells c = hex_edge_fan(valence, layers);
  return {c.points, c.hexes};
}

TEST(FromHex, Reference_satisfies_the_constraint_system) {
  for (int cells : {1, 3, 8}) {
    const HexMergeInput in = merge_problem_from_hex(pillowed(cells));
    const auto viol = check_matchings(in.problem, in.reference);
    EXPECT_TRUE(viol.empty()) << cells << " pillowed cells: " << describe(viol);
  }
}

TEST(FromHex, Grid_corner_sectors_are_quarter_turns) {
  const HexMergeInput in = merge_problem_from_hex(structured_grid(1, 1, 1));
  int sectors = 0;
  for (const NodeConstraint& c : in.problem.nodes)
    if (c.kind == NodeKind::sector) {
      ++sectors;
      EXPECT_EQ(c.sector_quarters, 1) << "sector at " << vert_name(c.centre);
    }
  EXPECT_EQ(sectors, 24);
}

TEST(ChartMerging, Checker_rejects_a_changed_matching) {
  const HexMergeInput in = merge_problem_from_hex(edge_fan(5, 1));
  std::vector<Oct> bad = in.reference;
  for (int h = 0; h < in.problem.mesh.num_half_faces(); ++h)
    if (in.problem.mesh.opposite[h] > h) {
      bad[h] = Oct::rot(2, 1) * bad[h];
      bad[in.problem.mesh.opposite[h]] = bad[h].inverse();
      break;
    }
  EXPECT_FALSE(check_matchings(in.problem, bad).empty());
}

TEST(ChartMerging, Hex_inputs_are_feasible_and_checked) {
  for (int valence = 3; valence <= 6; ++valence) {
    const HexMergeInput in = merge_problem_from_hex(edge_fan(valence, 2));
    const MergeResult r = determine_matchings(in.problem);
    ASSERT_EQ(r.status, MergeStatus::feasible) << "valence " << valence;
    EXPECT_TRUE(check_matchings(in.problem, r.matching).empty()) << "valence " << valence;
    EXPECT_EQ(r.branches, 0);
  }
}

}  // namespace
}  // namespace hexable

namespace hexable {
namespace {

TEST(MergeFrames, Eigen_frames_reproduce_the_hex_graph) {
  for (int valence : {3, 5}) {
    const HexMergeInput in = merge_problem_from_hex(edge_fan(valence, 2));
    const MergeResult r = determine_matchings(in.problem);
    ASSERT_EQ(r.status, MergeStatus::feasible);
    FrameStats stats;
    OctField f{eigen_frames(in.problem, r.matching, {}, &stats), r.matching};
    const GraphCheck g = verify_graph(in.problem, f);
    EXPECT_TRUE(g.matches) << "valence " << valence << ": " << g.num_mismatches << " mismatches, first "
                           << (g.mismatches.empty() ? "" : g.mismatches[0]) << ", alignment " << g.max_alignment_deg;
    OctField s{smooth_frames(in.problem, r.matching, 50), r.matching};
    EXPECT_TRUE(verify_graph(in.problem, s).matches) << "Algorithm 5, valence " << valence;
  }
}

}  // namespace
}  // namespace hexable
