#include <gtest/gtest.h>

#include "core/merge/solver/chart_merging.h"
#include "core/merge/problem/renumber.h"
#include "tests/support/random_merge_input.h"

namespace hexable {
namespace {

// The repaired HexMe field s06b and the random hex inputs of seeds 1..12, with their references.
std::vector<test::NamedMergeInput> inputs() { return test::field_and_hex_inputs(12); }

// The renumbered problem is the same problem: its mesh and constraints validate, and the
// reference solution carried by the half-face map satisfies the renumbered constraints. A map
// that sent a half-face to the wrong side or tetrahedron would break a fan, a path or a node.
TEST(Renumber, Renumbered_problem_keeps_the_reference_solution) {
  int checked = 0;
  long tets = 0, moved = 0, reordered = 0;
  for (const test::NamedMergeInput& in : inputs())
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      Renumbering map;
      const MergeProblem q = renumber(in.problem, seed, &map);
      validate(q.mesh);
      validate(q);
      const std::vector<Violation> v = check_matchings(q, renumbered(in.reference, map));
      EXPECT_TRUE(v.empty()) << in.name << ", renumbering " << seed << ": " << first_violation(q, v);
      EXPECT_EQ(numbered_back(renumbered(in.reference, map), map), in.reference) << in.name;
      tets += in.problem.mesh.num_tets();
      for (int t = 0; t < in.problem.mesh.num_tets(); ++t) {
        moved += map.tet[t] != t;
        reordered += q.mesh.tets[map.tet[t]] != in.problem.mesh.tets[t];
      }
      ++checked;
    }
  // Measured: 39 renumberings of 13 inputs; 12893 of the tetrahedra moved, 11875 reordered (11 of
  // the 12 even permutations change the local order).
  EXPECT_GE(checked, 36);
  EXPECT_GE(10 * moved, 9 * tets);
  EXPECT_GE(10 * reordered, 8 * tets);
}

// Merging under any numbering solves the problem: both searches (over patches first, and over
// faces alone) on each renumbering are feasible, and their matchings, numbered back, satisfy the
// original constraints. Floors on the searches that branched (the ones whose order the numbering
// changes), on those the search over patches solved and on those a probe of the search over faces
// completed.
TEST(Renumber, Merging_a_renumbered_problem_solves_the_original) {
  int merged = 0, by_patches = 0, by_probe = 0;
  int branched[2] = {0, 0};  // over faces alone, over patches first
  for (const test::NamedMergeInput& in : inputs())
    for (std::uint64_t seed : {4u, 5u})
      for (bool patches : {true, false}) {
        Renumbering map;
        const MergeProblem q = renumber(in.problem, seed, &map);
        MergeOptions o;
        o.patch_search = patches;
        const MergeResult r = determine_matchings(q, o);
        const std::string where = in.name + ", renumbering " + std::to_string(seed) + (patches ? "" : ", faces only");
        ASSERT_EQ(r.status, MergeStatus::feasible) << where;
        const std::vector<Violation> v = check_matchings(in.problem, numbered_back(r.matching, map));
        EXPECT_TRUE(v.empty()) << where << ": " << first_violation(in.problem, v);
        ++merged;
        branched[patches] += r.branches > 0;
        by_patches += r.patch.solved;
        by_probe += r.completed_by_probe;
      }
  std::printf("renumbered: %d searches, %d and %d branched (over faces alone, over patches first), %d solved over patches, "
              "%d completed by a probe\n",
              merged, branched[0], branched[1], by_patches, by_probe);
  EXPECT_GE(merged, 48);
  EXPECT_GE(branched[0], 5);
  EXPECT_GE(branched[1], 5);
  EXPECT_GE(by_patches, 5);
  EXPECT_GE(by_probe, 8);
}

}  // namespace
}  // namespace hexable
