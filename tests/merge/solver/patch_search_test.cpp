// The search over patches (core/merge/solver/patch_search.h) against the search over faces alone: both
// are exhaustive, so on every input they must agree on feasibility, and where the search over
// patches ends by itself its own verdict must be that one (a solution it finds passes
// check_matchings; "infeasible" from it on a feasible input would mean a without-loss-of-
// generality step or a folded constraint that loses solutions).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <optional>
#include <string>

#include "core/merge/solver/chart_merging.h"
#include "tests/support/random_merge_input.h"

namespace hexable {
namespace {

struct Tally {
  int searched = 0, ran = 0, solved = 0, refuted = 0;
  long branches = 0, patches = 0;
};

void compare(const MergeProblem& p, const std::string& where, Tally& t, std::uint64_t shuffle = 0) {
  MergeOptions patches, faces;
  patches.shuffle_seed = faces.shuffle_seed = shuffle;
  faces.patch_search = false;
  const MergeResult a = determine_matchings(p, patches), b = determine_matchings(p, faces);
  ++t.searched;
  ASSERT_NE(b.status, MergeStatus::search_limit) << where;
  EXPECT_EQ(a.status, b.status) << where;
  if (a.status == MergeStatus::feasible) {
    EXPECT_TRUE(check_matchings(p, a.matching).empty()) << where;
  }
  EXPECT_FALSE(b.patch.solved) << where;
  if (!a.patch.ran) return;  // the phases determined every face
  ++t.ran;
  EXPECT_EQ(a.patch.status, b.status) << where << ": the search over patches ends "
                                      << merge_status_name(a.patch.status);
  EXPECT_EQ(a.patch.solved, a.patch.status == MergeStatus::feasible) << where << ": its solution was rejected";
  t.solved += a.patch.solved;
  t.refuted += a.patch.status == MergeStatus::infeasible;
  t.branches += a.patch.branches;
  t.patches += a.patch.patches;
}

// s06b and the random hex inputs of seeds 1..40, each in three candidate orders of the phases
// (all feasible), and the same inputs with one corner of the other handedness (seeds 1..20, the
// inputs of ChartMerging.Infeasible_after_nogoods_is_confirmed_without_them, most infeasible).
// Floors on the searches where the search over patches ran, solved and refuted.
TEST(PatchSearch, Agrees_with_the_search_over_faces_on_feasibility) {
  Tally feasible, swapped;
  for (const auto& [name, problem, reference] : test::field_and_hex_inputs(40))
    for (std::uint64_t shuffle : {0u, 1u, 2u}) compare(problem, name + ", shuffle " + std::to_string(shuffle), feasible, shuffle);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto in = test::random_hex_merge_input(seed);
    if (!in) continue;
    for (std::size_t c = 0; c < in->problem.nodes.size(); ++c) {
      if (in->problem.nodes[c].kind != NodeKind::corner) continue;
      MergeProblem p = in->problem;
      std::swap(p.nodes[c].elements[0].target, p.nodes[c].elements[1].target);
      compare(p, "seed " + std::to_string(seed) + ", corner " + std::to_string(c) + " swapped", swapped);
    }
  }
  for (const auto* t : {&feasible, &swapped})
    std::printf("%s: %d searches, the search over patches ran on %d (%ld patches, %ld branch points in all), solved %d, "
                "refuted %d\n",
                t == &feasible ? "feasible inputs" : "corners swapped", t->searched, t->ran, t->patches, t->branches,
                t->solved, t->refuted);
  // Measured: 123 feasible searches, 90 of which reach it, all solved by it (86 branch points);
  // 186 with a corner swapped, 124 reach it, all refuted by it.
  EXPECT_GE(feasible.searched, 120);
  EXPECT_GE(feasible.solved, 80);
  EXPECT_GE(swapped.searched, 150);
  EXPECT_GE(swapped.refuted, 110);
}

// The same comparison on random hex inputs drawn by rapidcheck (RC_PARAMS seeds them; CI fixes
// the seed, scripts/fresh-seeds.sh draws one), each as it is (feasible) and, where it has a
// corner, with its first corner of the other handedness (most of those infeasible): the search
// over patches, where it runs, ends as the search over faces does, and a solution of it passes
// the checker. Floors, per 100 cases, on the searches where it solved and where it refuted.
TEST(PatchSearch, Random_hex_inputs_end_as_the_search_over_faces_ends) {
  int cases = 0, solved = 0, refuted = 0;
  const auto compare = [&](const MergeProblem& p) {
    MergeOptions faces;
    faces.patch_search = false;
    const MergeResult a = determine_matchings(p), b = determine_matchings(p, faces);
    RC_ASSERT(b.status != MergeStatus::search_limit);
    RC_ASSERT(a.status == b.status);
    if (a.status == MergeStatus::feasible) RC_ASSERT(check_matchings(p, a.matching).empty());
    if (!a.patch.ran) return;
    RC_ASSERT(a.patch.status == b.status);
    RC_ASSERT(a.patch.solved == (a.patch.status == MergeStatus::feasible));
    solved += a.patch.solved;
    refuted += a.patch.status == MergeStatus::infeasible;
  };
  const bool ok = rc::check("the search over patches ends as the search over faces", [&] {
    const auto mesh_seed = *rc::gen::inRange<std::uint64_t>(1, 1u << 30);
    const std::optional<HexMergeInput> in = test::random_hex_merge_input(mesh_seed);
    RC_PRE(in.has_value());
    ++cases;
    compare(in->problem);
    for (std::size_t c = 0; c < in->problem.nodes.size(); ++c)
      if (in->problem.nodes[c].kind == NodeKind::corner) {
        MergeProblem p = in->problem;
        std::swap(p.nodes[c].elements[0].target, p.nodes[c].elements[1].target);
        compare(p);
        break;
      }
  });
  EXPECT_TRUE(ok);
  std::printf("random hex inputs: %d cases, the search over patches solved %d and refuted %d\n", cases, solved, refuted);
  // Measured per 100 cases with six seeds (the CI seed among them): solved 70-79, refuted 5-15.
  EXPECT_GE(100 * solved, 40 * cases);
  EXPECT_GE(100 * refuted, 3 * cases);
}

}  // namespace
}  // namespace hexable
