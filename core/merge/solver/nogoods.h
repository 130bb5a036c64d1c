// What the chart-merging search learns from failed branches (face_search.cpp, docs/merging.md
// "The search"):
//  - nogoods, kept across the attempts: sets of decisions (matching = value) learned from
//    conflicts. A conflict whose reasons are the decisions D (decision_levels.h) gives the nogood
//    D: forced values follow from D, and every gauge choice in the derivation is without loss of
//    generality in any sub-assignment of it (smaller charts have larger gauge groups,
//    chart_forest.h). But the values of D are absolute, in the gauges that earlier gauge choices
//    fixed, and those carry no decision level: where another path or attempt chooses those gauges
//    otherwise (its probes decide other patches first), D can exclude every solution. So nogoods
//    prune and order the search but prove nothing: an "infeasible" reached with nogoods is
//    confirmed by a search without them (`learning` off; docs/merging.md, "Nogoods");
//  - activity (VSIDS-like), kept across the attempts: the matchings of failed constraints and the
//    decisions of conflicts are bumped, older bumps decay; branching prefers active matchings.
//    Order only, never the answer.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/group/octahedral.h"
#include "core/merge/solver/geometric_hint.h"

namespace hexable {

struct Nogood {
  std::vector<std::pair<int, std::int8_t>> literals;  // (variable, value): not all at once
};

struct SearchMemory {
  std::vector<Nogood> nogoods;
  std::vector<std::vector<int>> of_var;  // per variable: the nogoods it occurs in
  std::vector<double> activity;          // per variable
  double bump = 1;
  bool learning = true;                  // off: conflicts add no nogoods
  // Not learned but kept across the attempts alike: the geometric hint (geometric_hint.h), built
  // by geometric_order() at the first branch point that either search orders by it; empty if it
  // could not be built.
  std::vector<Oct> geometric;
  bool geometric_built = false;
  const std::vector<Oct>& geometric_order(const MergeProblem& p) {
    if (!geometric_built) {
      geometric = geometric_hint(p);
      geometric_built = true;
    }
    return geometric;
  }

  void resize(int num_vars) {
    if (static_cast<int>(of_var.size()) != num_vars) {
      of_var.assign(num_vars, {});
      activity.assign(num_vars, 0);
      nogoods.clear();
    }
  }
  int add(Nogood n) {
    const int id = static_cast<int>(nogoods.size());
    for (const auto& [v, value] : n.literals) of_var[v].push_back(id);
    nogoods.push_back(std::move(n));
    return id;
  }
  void forget_nogoods() {
    nogoods.clear();
    for (std::vector<int>& n : of_var) n.clear();
  }
  void bump_var(int v) { activity[v] += bump; }
  // Older bumps decay: later ones weigh more (rescaled before overflow).
  void decay() {
    bump /= 0.95;
    if (bump > 1e100) {
      for (double& a : activity) a *= 1e-100;
      bump *= 1e-100;
    }
  }
};

}  // namespace hexable
