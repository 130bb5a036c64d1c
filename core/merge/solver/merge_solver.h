// The chart-merging solver's internals (chart_merging.h has the algorithm and the API): its
// undoable search state and the Solver class, whose propagation (merge_propagation.cpp: zippering,
// node restriction, nogoods, gauge representatives) and search (chart_merging.cpp: phases of
// Algorithms 2-4, FindBestPatch, backjumping) live in two files.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/merge/problem/boundary_cycles.h"
#include "core/merge/problem/chart_forest.h"
#include "core/merge/solver/chart_merging.h"
#include "core/merge/solver/decision_levels.h"
#include "core/merge/solver/nogoods.h"
#include "core/merge/solver/patch_search.h"
#include "core/util/error.h"

namespace hexable::merge_solver {

inline constexpr std::uint32_t kAll = (1u << 24) - 1;

// True if one g in Oct maps the targets onto the transported axes; `mat` looks matchings up.
template <class F>
bool node_holds(const NodeConstraint& c, const F& mat, std::uint32_t subset = ~0u) {
  Dir moved[16];
  const std::size_t n = std::min<std::size_t>(c.elements.size(), 16);
  for (std::size_t i = 0; i < n; ++i) {
    if (!((subset >> i) & 1u)) continue;
    Oct r;
    for (int h : c.elements[i].path) r = mat(h) * r;
    moved[i] = r.apply(c.elements[i].axis);
  }
  for (int id = 0; id < Oct::order; ++id) {
    const Oct g = Oct::from_id(id);
    bool ok = true;
    for (std::size_t i = 0; ok && i < n; ++i) ok = !((subset >> i) & 1u) || g.apply(c.elements[i].target) == moved[i];
    if (ok) return true;
  }
  return false;
}

// The elements of a node constraint that restrict the unknown element i waits for (owner[j]: the
// one undetermined matching or patch on element j's path, -1 if none): those of `known` and every
// element with the same owner; 0 unless i is the first of them and they are at least two (one
// element alone holds for some rotation).
inline std::uint32_t node_subset(const int* owner, int n, int i, std::uint32_t known) {
  std::uint32_t subset = known;
  for (int j = 0; j < n; ++j)
    if (owner[j] == owner[i]) {
      if (j < i) return 0;
      subset |= 1u << j;
    }
  return std::popcount(subset) < 2 ? 0 : subset;
}

enum class Mode { strict, relaxed, path };

// The search state, undoable: probes and backtracking return to a mark instead of copying it.
struct State {
  std::vector<std::int8_t> value;
  std::vector<std::uint32_t> domain;
  std::vector<DecisionLevels> why;  // per variable: the decisions its domain follows from
  ChartForest charts;
  long assigned = 0;

  struct Change {
    int var;
    std::int8_t value;
    std::uint32_t domain;
    DecisionLevels why;
  };
  std::vector<Change> trail;
  struct Mark {
    std::size_t changes, charts;
  };
  Mark mark() const { return {trail.size(), charts.mark()}; }
  void save(int v) { trail.push_back({v, value[v], domain[v], why[v]}); }
  void undo(const Mark& m) {
    for (; trail.size() > m.changes; trail.pop_back()) {
      const Change& c = trail.back();
      if (c.value < 0 && value[c.var] >= 0) --assigned;
      value[c.var] = c.value;
      domain[c.var] = c.domain;
      why[c.var] = c.why;
    }
    charts.undo(m.charts);
  }
};

class Solver {
 public:
  Solver(const MergeProblem& p, const MergeOptions& o, int probe_budget, long max_backtracks, SearchMemory& memory);

  MergeResult run();
  // Before its own search, this attempt tries the search over patches (patch_search.h) with at
  // most `branches` branch points; its solution, checked, is taken.
  void search_patches_first(long branches) { patch_budget_ = branches; }

 private:
  friend class PatchSearch;
  long patch_budget_ = 0;
  bool solve_patches(MergeResult& res, bool& ok);
  Oct mat(int h) const {
    const int v = var_of_[h];
    if (v < 0) return Oct::identity();
    const Oct r = Oct::from_id(s_.value[v]);
    return var_h_[v] == h ? r : r.inverse();
  }
  bool known(int h) const {
    const int v = var_of_[h];
    return v < 0 || s_.value[v] >= 0;
  }
  // Constraint c < num_cons_ is an edge or node constraint, c >= num_cons_ a learned nogood.
  void push_con(int c) {
    if (c >= static_cast<int>(queued_.size())) {
      queued_.resize(c + 1, 0);
      read_by_.resize(c + 1, 0);
    }
    if (!queued_[c]) {
      queued_[c] = 1;
      cons_.push_back(c);
    }
  }
  void push_var(int v) {
    if (!in_work_[v] && s_.value[v] < 0) {
      in_work_[v] = 1;
      work_.push_back(v);
    }
  }
  void push_tet_vars(int t) {
    for (int i = 0; i < 4; ++i)
      if (var_of_[4 * t + i] >= 0) push_var(var_of_[4 * t + i]);
  }
  // Sets v; `why` (the decisions its value follows from) replaces the domain's reason.
  void assign(int v, int id, const DecisionLevels& why) {
    s_.save(v);
    touch(v);
    s_.value[v] = static_cast<std::int8_t>(id);
    s_.domain[v] = 1u << id;
    s_.why[v] = why;
    ++s_.assigned;
    const int h = var_h_[v];
    // Propagation reads matchings, not charts: a probe, undone right after, leaves them alone.
    if (!probing_) s_.charts.assign(h / 4, m_.opposite[h] / 4, Oct::from_id(id));
    for (int k = var_con_off_[v]; k < var_con_off_[v + 1]; ++k)
      if (var_cons_[k] != zippering_) push_con(var_cons_[k]);
    for (int n : mem_.of_var[v]) push_con(num_cons_ + n);
    if (!probing_) {
      push_tet_vars(h / 4);
      push_tet_vars(m_.opposite[h] / 4);
    }
    if (o_.progress && (s_.assigned & 0xFFFF) == 0)
      o_.progress("matchings: " + std::to_string(s_.assigned) + " of " + std::to_string(var_h_.size()) + " determined");
  }
  // Restricts v to `mask`, which follows from the decisions `why`; a wipeout is a conflict.
  bool restrict(int v, std::uint32_t mask, const DecisionLevels& why) {
    const std::uint32_t d = s_.domain[v] & mask;
    if (d == s_.domain[v]) return true;
    s_.save(v);
    s_.domain[v] = d;
    s_.why[v] |= why;
    if (d == 0) {
      touch(v);
      conflict_why_ = s_.why[v];
      return false;
    }
    if ((d & (d - 1)) == 0) {
      ++forced_;
      assign(v, std::countr_zero(d), s_.why[v]);  // which touches v
    } else {
      touch(v);
      if (!probing_) push_var(v);
    }
    return true;
  }
  bool process(int c);
  // The edge or cycle constraint whose zippering (eq. 5.12) sets a matching: the matching satisfies
  // it by construction, so its assignment does not queue it again (-1: none).
  int zippering_ = -1;
  bool propagate() {
    while (!cons_.empty()) {
      const int c = cons_.front();
      cons_.pop_front();
      queued_[c] = 0;
      if (probing_ && read_by_[c] != probe_serial_) {
        read_by_[c] = probe_serial_;
        probe_read_.push_back(c);
      }
      if (!process(c)) {
        conflict_ = c;
        return false;
      }
    }
    return true;
  }
  bool process_node(int c);
  void representatives(int v, Mode mode, std::vector<int>& reps);
  std::vector<int> reps_;  // drain() and merge_free(): representatives() without an allocation per call
  bool drain(Mode mode);
  // Sets, in order, each matching of the half-faces [first, last) that is free up to gauge (one
  // representative, free charts included: constrained chart merging, eqs. 5.10-5.11), each
  // followed by propagation; false on a conflict.
  bool merge_free(const int* first, const int* last);
  bool phases();
  long open_at_singular_vertices() const;
  void seed(std::vector<int> half_faces);
  bool backtrack();
  bool probe(int v, int id);
  // True the first time in `seen` that a matching between these two charts is probed: the
  // matchings between two charts are one patch (one degree of freedom, settled by zippering,
  // 5.1.3), so probing it once per step spends the budget on distinct patches.
  bool new_patch(int v, std::vector<std::uint64_t>& seen) const {
    const int h = var_h_[v];
    int a = s_.charts.find(h / 4).root, b = s_.charts.find(m_.opposite[h] / 4).root;
    if (a > b) std::swap(a, b);
    const std::uint64_t key = static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) return false;
    seen.push_back(key);
    return true;
  }
  std::vector<int> survivors(int v, const std::vector<int>& reps);
  // Probe results kept between FindBestPatch steps: a probe's outcome and reasons follow from
  // the matchings read by the constraints it processed, so while none of those constraints has
  // seen a change (outside probes; undoing at a backtrack and a learned nogood on its matchings
  // count as changes) since, probing again would repeat it exactly. The search is the same as
  // without the cache, only cheaper: a step changes a region, most probes lie elsewhere.
  struct ProbeResult {
    bool ok = false;
    DecisionLevels why;     // a failure's reasons, the probe's own level removed
    long time = 0;          // clock_ when probed
    std::vector<int> read;  // the constraints it processed
  };
  std::unordered_map<long, ProbeResult> probed_;
  std::vector<long> con_stamp_;  // per constraint (nogoods included): clock_ at the last change of one of its matchings
  long clock_ = 0;
  bool probing_ = false;
  std::vector<int> probe_read_;  // the constraints processed by the running probe, each once
  std::vector<long> read_by_;    // per constraint: the last probe (probe_serial_) that processed it
  long probe_serial_ = 0;
  // A probe that determined every matching without a conflict found a solution: its matchings
  // (checked by check_matchings() before they are returned).
  std::vector<Oct> completed_;
  bool completed_failed_ = false;  // one did not pass the check: probes are not taken as solutions
  void touch(int v) {
    if (probing_) return;
    ++clock_;
    for (int k = var_con_off_[v]; k < var_con_off_[v + 1]; ++k) con_stamp_[var_cons_[k]] = clock_;
    for (int n : mem_.of_var[v]) {
      if (num_cons_ + n >= static_cast<int>(con_stamp_.size())) con_stamp_.resize(num_cons_ + n + 1, 0);
      con_stamp_[num_cons_ + n] = clock_;
    }
  }
  bool still_valid(const ProbeResult& r) const {
    for (int c : r.read)
      if (c < static_cast<int>(con_stamp_.size()) && con_stamp_[c] > r.time) return false;
    return true;
  }
  void order_by_hint(int v, std::vector<int>& reps, const std::vector<Oct>& hint) const;
  Violation describe(int c) const;

  const MergeProblem& p_;
  const TetMesh& m_;
  MergeOptions o_;
  int probe_budget_;
  long max_backtracks_;  // an attempt ends after this many failed branches (0: never)
  // Nogoods and activity, kept across the attempts (nogoods.h): a restart starts where the
  // failed branches pointed.
  SearchMemory& mem_;
  std::vector<int> active_;   // the variables with activity, most active first (ties by id)
  bool active_stale_ = true;  // activity changed since active_ was sorted
  // A failed constraint bumps its matchings; a conflict bumps its decisions (levels in `why`).
  void bump(int c, const DecisionLevels& why) {
    active_stale_ = true;
    if (c >= num_cons_)
      for (const auto& [v, value] : mem_.nogoods[c - num_cons_].literals) mem_.bump_var(v);
    else if (c >= 0)
      for (int k = con_off_[c]; k < con_off_[c + 1]; ++k)
        if (var_of_[steps_[k]] >= 0) mem_.bump_var(var_of_[steps_[k]]);
    for (int k = 1; k <= depth(); ++k)
      if (why.has(k)) mem_.bump_var(stack_[k - 1].var);
    mem_.decay();
  }
  bool process_nogood(int n);
  void learn(const DecisionLevels& why, int h);
  std::vector<int> var_of_, var_h_;
  std::vector<int> con_off_, steps_, var_con_off_, var_cons_, fill_;
  std::vector<int> step_var_;    // per step: the variable of its half-face, or -1
  std::vector<char> step_fwd_;   // per step: the variable's value is the step's matching (not its inverse)
  std::vector<std::uint32_t> allowed_;
  std::vector<BoundaryCycle> cycles_;
  int num_cons_ = 0, ncyc_ = 0;  // ncyc_: the edge constraints and boundary vertex cycles
  State s_;
  std::deque<int> cons_, work_;
  std::vector<char> queued_, in_work_;
  struct Branch {
    State::Mark mark;  // the state before the branch
    int var;
    std::vector<int> rest;
    // The decisions below this level that its failed values follow from (with the domain's
    // reasons): where the search jumps when every value has failed.
    DecisionLevels failed;
  };
  std::vector<Branch> stack_;
  int depth() const { return static_cast<int>(stack_.size()); }
  int conflict_ = -1;
  DecisionLevels conflict_why_;  // of the last conflict: the decisions it follows from
  // Of the last survivors() call: the reasons of the dropped values (the probe level removed),
  // and whether a probe failed for reasons independent of its value (the state is infeasible).
  DecisionLevels dropped_why_;
  bool doomed_ = false;
  bool growth_ = false;  // free charts may join boundary charts (after the node paths)
  // Per edge, cycle or node constraint: the conflicts it caused, in backtracking or by refuting a
  // probed candidate (an "infeasible" names the most frequent).
  std::vector<int> conflicts_;
  void count_conflict(int c) {
    if (c >= 0 && c < num_cons_) ++conflicts_[c];
  }
  long forced_ = 0, chosen_ = 0, decided_ = 0, branches_ = 0, backtracks_ = 0, jumped_ = 0;
  long open_at_start_ = 0;  // open_at_singular_vertices() when the search starts
  std::vector<char> on_singular_edge_;  // per vertex: an end of a singular edge
  long probes_ = 0, probes_reused_ = 0;
};

}  // namespace hexable::merge_solver
