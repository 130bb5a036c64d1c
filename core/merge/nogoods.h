// What the chart-merging search learns from failed branches (chart_merging.cpp, docs/merging.md
// "The search"), kept across its attempts:
//  - nogoods: sets of decisions (matching = value) that no solution contains. A conflict whose
//    reasons are the decisions D (decision_levels.h) gives the nogood D. It holds for the problem,
//    not only the branch: forced values follow from D, and every gauge choice in the derivation is
//    without loss of generality in any sub-assignment of it (smaller charts have larger gauge
//    groups, chart_forest.h) and leaves the decided matchings, inside the charts, unchanged;
//  - activity (VSIDS-like): the matchings of failed constraints and the decisions of conflicts are
//    bumped, older bumps decay; branching prefers active matchings. Order only, never the answer.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/group/octahedral.h"

namespace hexable {

struct Nogood {
  std::vector<std::pair<int, std::int8_t>> literals;  // (variable, value): not all at once
};

struct SearchMemory {
  std::vector<Nogood> nogoods;
  std::vector<std::vector<int>> of_var;  // per variable: the nogoods it occurs in
  std::vector<double> activity;          // per variable
  double bump = 1;
  // Not learned but kept across the attempts alike: the geometric hint (geometric_hint.h), built
  // at the first branch point of any attempt; empty if it could not be built.
  std::vector<Oct> geometric;
  bool geometric_built = false;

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
