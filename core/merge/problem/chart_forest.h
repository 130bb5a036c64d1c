// Charts of chart merging (thesis 5.1.3): tetrahedra joined by determined matchings, as a
// union-find forest whose links carry the transport between charts. Each chart keeps the
// residual gauge group of 5.1.2 in the chart of its root: the rotations that fix every aligned
// axis of its tetrahedra (singular edge +u, boundary normal +v, moved into the root chart) and
// commute with the holonomy of every dual cycle closed inside it. Merging chart B into chart A
// through an undetermined matching R is then free up to that group: R and g R (g in the group
// of B at the merged tetrahedron) give gauge-equivalent solutions, so one representative per
// coset suffices (the "arbitrary choice" of constrained chart merging, eqs. 5.10-5.11).
// The forest is undoable (the search's probes and backtracking return to a mark): union by size
// without path compression, so undoing a merge is exact and find() walks O(log n) links.
#pragma once
#include <cstdint>
#include <vector>

#include "core/group/octahedral.h"
#include "core/merge/problem/merge_problem.h"

namespace hexable {

class ChartForest {
 public:
  ChartForest() = default;
  explicit ChartForest(const MergeProblem& p);

  struct Found {
    int root;
    Oct x;  // transport from the root chart to the tetrahedron's chart
  };
  Found find(int t) const;
  // Records matching r from the chart of tetrahedron i to that of j.
  void assign(int i, int j, Oct r);
  // The residual gauge group of a chart, as a mask over Oct, in the chart of tetrahedron t.
  std::uint32_t gauge_at(int t) const { return gauge_at(find(t)); }
  std::uint32_t gauge_at(const Found& f) const;  // of a tetrahedron already found
  int num_charts() const { return charts_; }
  // Whether the chart contains a boundary tetrahedron (the roots of the volume forest, Alg. 4).
  bool anchored(int t) const { return anchored_[find(t).root]; }
  bool anchored(const Found& f) const { return anchored_[f.root]; }
  // The number of assign() calls so far; undo(mark) takes back every later one.
  std::size_t mark() const { return trail_.size(); }
  void undo(std::size_t mark);

 private:
  struct Change {
    int top, low;  // low = -1: a cycle closed inside chart `top`
    std::uint32_t cent;
    std::uint8_t dirs;
    char anchored;
  };
  std::vector<Change> trail_;
  std::vector<int> parent_, size_;
  std::vector<Oct> rel_;             // transport from the parent's chart to this one
  std::vector<std::uint8_t> dirs_;   // per root: aligned axes in its chart (bit per Dir)
  std::vector<std::uint32_t> cent_;  // per root: elements commuting with its cycle holonomies
  std::vector<char> anchored_;      // per root
  int charts_ = 0;
};

// g M g^-1 for every element of a mask.
std::uint32_t conjugate_mask(std::uint32_t mask, Oct g);
// The double coset L r R: every a r b with a in mask `left` and b in mask `right`.
std::uint32_t double_coset(std::uint32_t left, Oct r, std::uint32_t right);
// Candidates up to gauge for an undetermined matching with allowed values `d` (eqs. 5.10-5.11),
// into `out`, in the order the searches try them. Inside one chart every value, the one
// continuing the chart's coordinates (`smooth`: trivial holonomy about the cycles through the
// face) first: away from singular edges it is the answer. Between two charts with gauge groups
// gi (the chart the matching leaves) and gj: one value per double coset gj r gi, a single one if
// either chart is free (its group is all of Oct).
void chart_continuing_first(std::uint32_t d, int smooth, std::vector<int>& out);
void double_coset_representatives(std::uint32_t d, std::uint32_t gi, std::uint32_t gj, std::vector<int>& out);
// Elements fixing every Dir in a 6-bit set.
std::uint32_t stabilizer_of_dirs(std::uint8_t dirs);
// Elements commuting with h.
std::uint32_t centralizer(Oct h);

}  // namespace hexable
