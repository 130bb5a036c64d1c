// The search over patches (docs/merging.md, "Patches"). After the phases of Algorithms 2-4 the
// open matchings fall into patches: a regular edge whose fan crosses two open faces ties them by
// zippering (eq. 5.12: one value of either gives the other), so the faces between two charts
// that are joined across such edges take one value together (the one degree of freedom of 5.1.3).
// The patches are the variables of a small problem whose constraints are the fans that cross
// more than one patch (the junctions), the boundary vertex cycles and the node constraints
// (eqs. 5.6-5.9) that read more than one; what the fans crossing one patch ask is folded into its
// domain. A branch point then costs a pass over a patch's junctions instead of a propagation over
// every face it zippers.
//
// The search itself: propagation at the level of patches (a fan with one open patch restricts it,
// a fan with two is made arc consistent, node constraints restrict on subsets as in the search
// over faces, node_restriction.h); the patch with the fewest candidates up to the gauge of the two
// charts it joins (ChartForest: one representative per double coset, the same without-loss-of-
// generality argument as the search over faces) per weight of its junctions and their failures
// (dom/wdeg) first; the first attempt's first branch points ordered by the smooth field of the
// boundary; restarts with doubling caps that keep the weights. It is exact: a solution assigns
// every face, and the caller checks it with check_matchings(). It reads the solver's constraints
// and its state after the phases through const references and changes neither: its own state is
// the patches' values and domains with a copy of the chart forest.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/merge/problem/chart_forest.h"
#include "core/merge/solver/chart_merging.h"
#include "core/merge/solver/constraint_system.h"
#include "core/merge/solver/nogoods.h"
#include "core/merge/solver/search_state.h"

namespace hexable::merge_solver {

class PatchSearch {
 public:
  // The patches of the open variables of `state`; `memory` caches the geometric hint
  // (nogoods.h), the one thing written outside the search.
  PatchSearch(const ConstraintSystem& sys, const SearchState& state, const MergeOptions& o, SearchMemory& memory);
  // feasible (then `matching` holds one per half-face), infeasible (the tree was exhausted) or
  // search_limit after `max_branches` branch points.
  MergeStatus run(long max_branches, std::vector<Oct>& matching);
  const PatchReport& stats() const { return stats_; }

 private:
  using Perm = std::array<std::int8_t, 24>;  // a patch's value -> a face's value
  int value_of(int v) const;  // -1 while its patch is open
  Oct mat(int h) const;
  bool holds(int c) const;  // constraint c < ncyc (a fan or cycle) with every patch set
  bool node_step(int c);    // node constraint: restricts each patch its determined elements fix
  bool fan_step(int c);
  bool brute_force_step(int c, int a, int b);
  void fan_parts(int c, const int pos[2], Oct part[3]) const;
  bool restrict(int k, std::uint32_t mask);
  void assign(int k, int value);
  void queue_junctions(int k);
  bool propagate();
  void candidates(int k, std::vector<int>& out) const;
  int choose(std::vector<int>& best);
  void order_geometric(int k, std::vector<int>& cands) const;
  void undo(std::size_t trail, std::size_t charts);

  const ConstraintSystem& sys_;
  const SearchState& state_;  // after the phases: the variables determined before
  const MergeOptions& o_;
  SearchMemory& mem_;
  std::vector<int> patch_;         // per variable: its patch (-1: determined before)
  std::vector<Perm> perm_;         // per variable: its value as a function of its patch's
  std::vector<Perm> inv_perm_;     // and the patch's value as a function of its own
  std::vector<int> root_;          // per patch: the variable whose value is the patch's
  std::vector<int> member_off_, members_;  // per patch: its variables
  std::vector<int> con_;           // junctions: constraint ids of the solver
  std::vector<int> con_patch_off_, con_patches_;  // per junction: its patches, each once
  std::vector<int> patch_con_off_, patch_cons_;   // per patch: its junctions
  std::vector<std::int8_t> val_;
  std::vector<std::uint32_t> dom_;
  std::vector<long> patch_weight_;  // per patch: its junctions and their failures (dom/wdeg)
  std::vector<int> cands_;          // choose()'s buffer
  struct Change {
    int k;
    std::int8_t val;
    std::uint32_t dom;
  };
  std::vector<Change> trail_;
  ChartForest charts_;
  std::vector<int> queue_;
  std::vector<char> queued_;
  int failed_ = -1;  // the junction of the last conflict
  std::vector<int> unary_;  // constraints reading one patch: folded into its domain at the root
  PatchReport stats_;
};

}  // namespace hexable::merge_solver
