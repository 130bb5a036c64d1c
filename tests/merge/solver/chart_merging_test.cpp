#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <optional>

#include "core/cgal/random_hex_mesh.h"
#include "core/field/field_io.h"
#include "core/merge/solver/chart_merging.h"
#include "core/merge/inputs/from_field.h"
#include "core/merge/solver/merge_hint.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/frames/frames.h"
#include "core/merge/verify_graph.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/util/error.h"
#include "tests/support/random_merge_input.h"

namespace hexable {
namespace {

std::string describe(const MergeProblem& p, const std::vector<Violation>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 5; ++i) s += violation_where(p, v[i]) + ": " + v[i].detail + "; ";
  return s + std::to_string(v.size()) + " violations";
}

// Pillowings of part of the centre block of a 4x4x4 grid: interior nodes of several types.
HexMesh pillowed(int cells) {
  const std::vector<int> block = {21, 22, 25, 26, 37, 38, 41, 42};
  return pillow(structured_grid(4, 4, 4), std::vector<int>(block.begin(), block.begin() + cells));
}

HexMesh edge_fan(int valence, int layers) {
  const HexMesh c = hex_edge_fan(valence, layers);
  return {c.points, c.hexes};
}

TEST(FromHex, Reference_satisfies_the_constraint_system) {
  for (int cells : {1, 3, 8}) {
    const HexMergeInput in = merge_problem_from_hex(pillowed(cells));
    const auto viol = check_matchings(in.problem, in.reference);
    EXPECT_TRUE(viol.empty()) << cells << " pillowed cells: " << describe(in.problem, viol);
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
                           << first_mismatch(in.problem, g) << ", alignment " << g.max_alignment_deg;
    OctField s{smooth_frames(in.problem, r.matching, 50), r.matching};
    EXPECT_TRUE(verify_graph(in.problem, s).matches) << "Algorithm 5, valence " << valence;
  }
}

}  // namespace
}  // namespace hexable

namespace hexable {
namespace {

TEST(ChartMerging, Result_is_independent_of_the_candidate_order_up_to_gauge) {
  for (int valence : {3, 5, 6}) {
    const HexMergeInput in = merge_problem_from_hex(edge_fan(valence, 2));
    const MergeResult base = determine_matchings(in.problem);
    ASSERT_EQ(base.status, MergeStatus::feasible);
    EXPECT_TRUE(gauge_equivalent(in.problem, in.reference, base.matching)) << "valence " << valence;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      MergeOptions o;
      o.shuffle_seed = seed;
      const MergeResult r = determine_matchings(in.problem, o);
      ASSERT_EQ(r.status, MergeStatus::feasible) << "shuffle seed " << seed;
      EXPECT_TRUE(check_matchings(in.problem, r.matching).empty());
      EXPECT_TRUE(gauge_equivalent(in.problem, base.matching, r.matching))
          << "valence " << valence << ", shuffle seed " << seed;
    }
  }
}

// A node type with no compatible field (the inset of 5.1.3): the edge indices of a cube, so the
// edge terms are those of a hex mesh, but one corner sector prescribed at 270 degrees.
TEST(ChartMerging, Inconsistent_corner_sector_is_infeasible_and_located) {
  HexMergeInput in = merge_problem_from_hex(structured_grid(1, 1, 1));
  NodeConstraint* sector = nullptr;
  for (NodeConstraint& c : in.problem.nodes)
    if (c.kind == NodeKind::sector && !sector) sector = &c;
  ASSERT_NE(sector, nullptr);
  sector->sector_quarters = 3;
  sector->elements[0].target = Oct::rot(2, -3).apply(Dir::PosX);
  EXPECT_FALSE(check_matchings(in.problem, in.reference).empty());
  const MergeResult r = determine_matchings(in.problem);
  EXPECT_EQ(r.status, MergeStatus::infeasible);
  ASSERT_FALSE(r.unmet.empty());
  bool located = false;
  const int v = sector->centre;
  for (const Violation& u : r.unmet) {
    const auto& mesh = in.problem.mesh;
    located = located || (u.kind == ViolationKind::node && &in.problem.nodes[u.element] == sector) ||
              (u.kind == ViolationKind::edge_holonomy && (mesh.edges[u.element][0] == v || mesh.edges[u.element][1] == v));
  }
  EXPECT_TRUE(located) << "first unmet: " << first_violation(in.problem, r.unmet);
}

}  // namespace
}  // namespace hexable

namespace hexable {
namespace {

// The property: every matching set returned satisfies (5.6)-(5.9), and is independent of
// the order in which equal-priority candidates are processed, up to gauge. Up to gauge holds
// where the search decides every matching without branching (it then also equals the hex
// reference); where it branches, (5.6)-(5.9) admit gauge-inequivalent solutions (the
// underdetermined inputs of 5.1.3, e.g. the twist between tubes meeting at a star node) and only
// the checker is asserted.
RC_GTEST_PROP(ChartMerging, Random_hex_matchings_are_checked_and_order_independent_up_to_gauge, ()) {
  const auto mesh_seed = *rc::gen::inRange<std::uint64_t>(1, 1u << 30);
  const auto shuffle = *rc::gen::inRange<std::uint64_t>(1, 1u << 30);
  const std::optional<HexMergeInput> in = test::random_hex_merge_input(mesh_seed);
  RC_PRE(in.has_value());
  const MergeResult base = determine_matchings(in->problem);
  RC_ASSERT(base.status == MergeStatus::feasible);
  RC_ASSERT(check_matchings(in->problem, base.matching).empty());
  MergeOptions o;
  o.shuffle_seed = shuffle;
  const MergeResult r = determine_matchings(in->problem, o);
  RC_ASSERT(r.status == MergeStatus::feasible);
  RC_ASSERT(check_matchings(in->problem, r.matching).empty());
  RC_CLASSIFY(base.branches > 0 || r.branches > 0, "branched");
  if (base.branches == 0 && r.branches == 0) {
    RC_ASSERT(gauge_equivalent(in->problem, base.matching, r.matching));
    RC_ASSERT(gauge_equivalent(in->problem, in->reference, base.matching));
  }
}

// Nogoods prune but prove nothing (nogoods.h): with the nogoods of earlier attempts the search
// calls this feasible input infeasible after 48 branches (found by the property above with fresh
// seeds, about once in 1,000 cases). The attempt without nogoods that must then confirm it finds
// a solution, which the checker accepts. (If a change of the search no longer ends here, the
// last assertion says so: find another such case with fresh seeds.)
TEST(ChartMerging, Restarts_keep_the_search_complete) {
  const std::optional<HexMergeInput> in = test::random_hex_merge_input(243221624);
  ASSERT_TRUE(in.has_value());
  MergeOptions o;
  o.shuffle_seed = 255817769;
  o.patch_search = false;  // the attempts of the search over faces (the one over patches merges it)
  const MergeResult r = determine_matchings(in->problem, o);
  ASSERT_EQ(r.status, MergeStatus::feasible);
  EXPECT_TRUE(check_matchings(in->problem, r.matching).empty());
  EXPECT_GT(r.nogoods, 0);  // measured 162
  EXPECT_TRUE(r.confirmed_without_nogoods);
  // With no branch left for the confirming attempt, the unconfirmed "infeasible" is a limit.
  o.max_branches = 48;  // what the attempts with nogoods spend
  const MergeResult capped = determine_matchings(in->problem, o);
  EXPECT_EQ(capped.status, MergeStatus::search_limit) << merge_status_name(capped.status);
  EXPECT_FALSE(capped.confirmed_without_nogoods);
}

// The other side of the confirmation: corner constraints of the random hex inputs given the
// other handedness (two targets swapped, seeds 1..20). Each search must end: feasible with checked
// matchings, or infeasible, and an "infeasible" reached with nogoods must have been confirmed by
// the search without them, and every "infeasible" names constraints that failed. Floors on the
// inputs searched, on those where that confirmation ran and agreed, and on those naming the
// swapped corner.
TEST(ChartMerging, Infeasible_after_nogoods_is_confirmed_without_them) {
  int searched = 0, confirmed = 0, infeasible = 0, named_corner = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::optional<HexMergeInput> in = test::random_hex_merge_input(seed);
    if (!in) continue;
    for (std::size_t c = 0; c < in->problem.nodes.size(); ++c) {
      if (in->problem.nodes[c].kind != NodeKind::corner) continue;
      MergeProblem p = in->problem;
      std::swap(p.nodes[c].elements[0].target, p.nodes[c].elements[1].target);
      const MergeResult r = determine_matchings(p);
      const std::string where = "seed " + std::to_string(seed) + ", corner " + std::to_string(c);
      ++searched;
      ASSERT_NE(r.status, MergeStatus::search_limit) << where;
      if (r.status == MergeStatus::feasible) {
        EXPECT_TRUE(check_matchings(p, r.matching).empty()) << where;
        continue;
      }
      EXPECT_EQ(r.confirmed_without_nogoods, r.nogoods > 0) << where;
      confirmed += r.confirmed_without_nogoods;
      ++infeasible;
      EXPECT_FALSE(r.unmet.empty()) << where << ": infeasible, but no constraint named";
      for (const Violation& u : r.unmet) {
        if (u.kind == ViolationKind::node && u.element == static_cast<int>(c)) {
          ++named_corner;
          break;
        }
      }
    }
  }
  std::printf("corners swapped: %d searched, %d infeasible, %d confirmed, %d naming the swapped corner\n", searched, infeasible,
              confirmed, named_corner);
  EXPECT_GE(searched, 150);   // measured 186
  EXPECT_GE(confirmed, 40);   // measured 54
  // The swapped corner is set by constrained chart merging (eq. 5.13), so the conflicts mostly
  // show up elsewhere; the named constraints are where the search failed, not a minimal cause.
  EXPECT_GE(named_corner, 20);  // measured 29 of 186
}

// Probe results kept between FindBestPatch steps (solver.h) are exact: with and without
// them the search takes the same steps and returns the same matchings, on s06b and the random hex
// inputs of seeds 1..40 (test::field_and_hex_inputs) each in three candidate orders; floors on the
// searches that really reused a probe result.
TEST(ChartMerging, Kept_probe_results_change_no_search_step) {
  int searches = 0, reusing = 0;
  long reused = 0, probes = 0, field_reused = 0;
  const std::vector<test::NamedMergeInput> inputs = test::field_and_hex_inputs(40);
  for (const auto& [name, problem, reference] : inputs) {
    for (std::uint64_t shuffle : {0u, 1u, 2u}) {
      MergeOptions kept, fresh;
      kept.shuffle_seed = fresh.shuffle_seed = shuffle;
      kept.patch_search = fresh.patch_search = false;  // probes are the search over faces'
      fresh.keep_probes = false;
      const MergeResult a = determine_matchings(problem, kept), b = determine_matchings(problem, fresh);
      const std::string where = name + ", shuffle " + std::to_string(shuffle);
      ASSERT_EQ(a.status, MergeStatus::feasible) << where;
      EXPECT_EQ(a.status, b.status) << where;
      EXPECT_EQ(a.branches, b.branches) << where;
      EXPECT_EQ(a.backtracks, b.backtracks) << where;
      EXPECT_EQ(a.decided, b.decided) << where;
      EXPECT_EQ(a.nogoods, b.nogoods) << where;
      EXPECT_EQ(a.probes + a.probes_reused, b.probes) << where;
      EXPECT_EQ(b.probes_reused, 0) << where;
      EXPECT_EQ(a.matching, b.matching) << where;
      ++searches;
      reusing += a.probes_reused > 0;
      reused += a.probes_reused;
      probes += b.probes;
      if (name == "s06b") field_reused += a.probes_reused;
    }
  }
  std::printf("kept probes: %d searches, %d reuse results, %ld of %ld probes reused (%ld on s06b)\n", searches, reusing,
              reused, probes, field_reused);
  EXPECT_GE(searches, 90);
  EXPECT_GE(reusing, 30);
  EXPECT_GE(reused, 20000);
  EXPECT_GE(field_reused, 1000);
}

// Stars of singular vertices joined to their tubes before the volume forest (docs/merging.md): the
// same problems stay feasible with checked matchings, and fewer faces at singular vertices are
// left to the search (on most inputs, not on each: the forest grown afterwards differs too).
TEST(ChartMerging, Star_zippering_keeps_solutions_and_leaves_fewer_open_faces_at_singular_vertices) {
  const std::vector<test::NamedMergeInput> inputs = test::field_and_hex_inputs(40);
  int fewer = 0;
  long open_with = 0, open_without = 0;
  for (const auto& [name, problem, reference] : inputs) {
    MergeOptions without;
    without.star_zippering = false;
    const MergeResult a = determine_matchings(problem), b = determine_matchings(problem, without);
    ASSERT_EQ(a.status, MergeStatus::feasible) << name;
    ASSERT_EQ(b.status, MergeStatus::feasible) << name;
    EXPECT_TRUE(check_matchings(problem, a.matching).empty()) << name;
    EXPECT_TRUE(check_matchings(problem, b.matching).empty()) << name;
    if (name == "s06b") {
      EXPECT_LT(a.open_at_singular_vertices, b.open_at_singular_vertices);
    }
    fewer += a.open_at_singular_vertices < b.open_at_singular_vertices;
    open_with += a.open_at_singular_vertices;
    open_without += b.open_at_singular_vertices;
  }
  std::printf("star zippering: %zu inputs, %d with fewer open faces at singular vertices (%ld instead of %ld)\n",
              inputs.size(), fewer, open_with, open_without);
  EXPECT_GE(inputs.size(), 30u);
  EXPECT_GE(fewer, 20);
  EXPECT_LT(open_with, open_without);
}

}  // namespace
}  // namespace hexable
