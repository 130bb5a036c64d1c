// A hint for the chart-merging search (docs/merging.md, "Hints"): the matchings of a field on
// the problem's mesh in the coordinates of 5.1.2, such as the source field of `merge --from-field`
// (FieldMergeInput::reference). At a branch point the search tries first the candidate that keeps
// the two charts it joins gauge-equivalent to the hint; the other candidates follow, so the
// search stays exhaustive and every answer is checked as without a hint. What a hint changes is
// the order, and so the number of branches and which of several gauge-inequivalent solutions
// (5.1.3) comes out: with the source field as hint, the one of the source where it is a solution.
#pragma once
#include <functional>
#include <vector>

#include "core/merge/problem/chart_forest.h"
#include "core/merge/problem/merge_problem.h"

namespace hexable {

// Gauges relating matchings a to b on one component: g_t in the stabilizer of t's aligned axes
// (5.1.2) with a_h = g_j b_h g_i^-1 across every half-face h (from t_i to t_j) where a is given.
struct GaugeRelation {
  std::vector<int> tets;     // the component of `start` in the faces where a is given
  std::vector<Oct> gauge;    // per entry of tets
  int disagreements = 0;     // faces (and stabilizers) that no single choice satisfies, minimised
};

// Breadth-first from `start` over the interior half-faces h with a[h] >= 0 (the Oct id of a_h),
// for every g_start in the stabilizer of start's axes; the choice with the fewest disagreements
// is kept, the first in id order among equals (the gauges follow the walk's tree).
GaugeRelation relate_up_to_gauge(const MergeProblem& p, int start, const std::vector<int>& a,
                                 const std::vector<Oct>& b);
// The same with a(h) for a[h] (the search reads its current matchings without copying them).
GaugeRelation relate_up_to_gauge(const MergeProblem& p, int start, const std::function<int(int)>& a,
                                 const std::vector<Oct>& b);

// Moves to the front of `reps` (candidates for the matching of half-face h, between the charts of
// its two tetrahedra in `charts`) the one that keeps both charts gauge-equivalent to the hint: in
// the double coset of the hint's matching across h in the charts' gauges (representatives of the
// search), inside one chart equal to it. `given` reads the current matchings (-1: open). Where a
// chart disagrees with the hint already, its best-fitting gauge is used.
void hint_first(const MergeProblem& p, const ChartForest& charts, int h, const std::function<int(int)>& given,
                const std::vector<Oct>& hint, std::vector<int>& reps);

// True if one gauge maps b to a on every interior half-face, each mesh component.
bool gauge_equivalent(const MergeProblem& p, const std::vector<Oct>& a, const std::vector<Oct>& b);

}  // namespace hexable
