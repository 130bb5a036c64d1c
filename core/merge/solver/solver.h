// One attempt of DetermineMatchings (chart_merging.h has the algorithm and the API): the search
// over faces with its propagation, run after the phases of Algorithms 2-4 and the search over
// patches. Its files: solver.cpp (construction, the attempt from the phases to the answer),
// propagation.cpp (zippering, node restriction, nogoods, gauge representatives), phases.cpp (the
// phases of Algorithms 2-4), face_search.cpp (FindBestPatch, probes, backjumping, learning).
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/merge/solver/chart_merging.h"
#include "core/merge/solver/constraint_system.h"
#include "core/merge/solver/decision_levels.h"
#include "core/merge/solver/nogoods.h"
#include "core/merge/solver/search_state.h"

namespace hexable::merge_solver {

// Where the gauge step may join a free chart (representatives()): strict only to a chart that
// reaches the boundary, once the volume forest grows (Algorithm 4); path (along node paths) and
// relaxed (when nothing else is left) to any chart.
enum class Mode { strict, relaxed, path };

class Solver {
 public:
  Solver(const MergeProblem& p, const MergeOptions& o, int probe_budget, long max_backtracks, SearchMemory& memory);

  // The attempt's answer; `branches` counts the branch points of both searches.
  MergeResult run();
  // Before its own search, this attempt tries the search over patches (patch_search.h) with at
  // most `branches` branch points; its solution, checked, is taken.
  void search_patches_first(long branches) { patch_budget_ = branches; }

 private:
  // solver.cpp
  bool solve_patches(MergeResult& res, bool& ok);
  bool settle();
  bool accept(MergeResult& res, std::vector<Oct> matching) const;
  std::vector<Oct> matchings() const;
  void name_unmet(MergeResult& res) const;
  Violation describe(int c) const;

  // propagation.cpp
  bool process(int c);
  bool process_node(int c);
  bool process_nogood(int n);
  void representatives(int v, Mode mode, std::vector<int>& reps);
  bool drain(Mode mode);
  // Sets, in order, each matching of the half-faces [first, last) that is free up to gauge (one
  // representative, free charts included: constrained chart merging, eqs. 5.10-5.11), each
  // followed by propagation; false on a conflict.
  bool merge_free(const int* first, const int* last);

  // phases.cpp
  bool phases();
  long open_at_singular_vertices() const;
  void seed(std::vector<int> half_faces);

  // face_search.cpp
  // One step of the search over faces: go on, a conflict (backtrack), or the answer is in.
  enum class Step { next, conflict, done };
  Step search_step(MergeResult& res);
  struct Pick {
    int var = -1;
    std::vector<int> reps;  // its candidates that survived the probes
    DecisionLevels why;     // the reasons of its dropped candidates and of its domain
  };
  Pick find_best_patch();
  void order_candidates(int v, std::vector<int>& reps);
  bool backtrack();
  bool probe(int v, int id);
  std::vector<int> survivors(int v, const std::vector<int>& reps);
  void learn(const DecisionLevels& why, int h);

  Oct mat(int h) const {
    const int v = sys_.var_of[h];
    return v < 0 ? Oct::identity() : sys_.matching(h, state_.value(v));
  }
  bool known(int h) const {
    const int v = sys_.var_of[h];
    return v < 0 || !state_.open(v);
  }
  // Constraint c < num_constraints is an edge, cycle or node constraint, c >= num_constraints a
  // learned nogood.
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
    if (!in_work_[v] && state_.open(v)) {
      in_work_[v] = 1;
      work_.push_back(v);
    }
  }
  void push_tet_vars(int t) {
    for (int i = 0; i < 4; ++i)
      if (sys_.var_of[half_face(t, i)] >= 0) push_var(sys_.var_of[half_face(t, i)]);
  }
  // Sets v; `why` (the decisions its value follows from) replaces the domain's reason.
  void assign(int v, int id, const DecisionLevels& why) {
    touch(v);
    state_.assign(v, id, why);
    const int h = sys_.var_h[v];
    // Propagation reads matchings, not charts: a probe, undone right after, leaves them alone.
    if (!probing_) state_.join_charts(h / 4, sys_.mesh.opposite[h] / 4, Oct::from_id(id));
    for (int k = sys_.var_con_off[v]; k < sys_.var_con_off[v + 1]; ++k)
      if (sys_.var_cons[k] != zippering_) push_con(sys_.var_cons[k]);
    for (int n : mem_.of_var[v]) push_con(sys_.num_constraints + n);
    if (!probing_) {
      push_tet_vars(h / 4);
      push_tet_vars(sys_.mesh.opposite[h] / 4);
    }
    if (o_.progress && (state_.assigned() & 0xFFFF) == 0)
      o_.progress("matchings: " + std::to_string(state_.assigned()) + " of " + std::to_string(sys_.num_vars()) +
                  " determined");
  }
  // Restricts v to `mask`, which follows from the decisions `why`; a wipeout is a conflict.
  bool restrict(int v, std::uint32_t mask, const DecisionLevels& why) {
    const std::uint32_t d = state_.domain(v) & mask;
    if (d == state_.domain(v)) return true;
    state_.narrow(v, d, why);
    if (d == 0) {
      touch(v);
      conflict_why_ = state_.why(v);
      return false;
    }
    if ((d & (d - 1)) == 0) {
      ++forced_;
      assign(v, std::countr_zero(d), state_.why(v));  // which touches v
    } else {
      touch(v);
      if (!probing_) push_var(v);
    }
    return true;
  }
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
  // True the first time in `seen` that a matching between these two charts is probed: the
  // matchings between two charts are one patch (one degree of freedom, settled by zippering,
  // 5.1.3), so probing it once per step spends the budget on distinct patches.
  bool new_patch(int v, std::vector<std::uint64_t>& seen) const {
    const int h = sys_.var_h[v];
    int a = state_.charts().find(h / 4).root, b = state_.charts().find(sys_.mesh.opposite[h] / 4).root;
    if (a > b) std::swap(a, b);
    const std::uint64_t key = static_cast<std::uint64_t>(a) << 32 | static_cast<std::uint32_t>(b);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) return false;
    seen.push_back(key);
    return true;
  }
  // A change of v outside probes: the probe results that read its constraints are stale.
  void touch(int v) {
    if (probing_) return;
    ++clock_;
    for (int k = sys_.var_con_off[v]; k < sys_.var_con_off[v + 1]; ++k) con_stamp_[sys_.var_cons[k]] = clock_;
    for (int n : mem_.of_var[v]) {
      const int c = sys_.num_constraints + n;
      if (c >= static_cast<int>(con_stamp_.size())) con_stamp_.resize(c + 1, 0);
      con_stamp_[c] = clock_;
    }
  }
  // A failed constraint bumps its matchings; a conflict bumps its decisions (levels in `why`).
  void bump(int c, const DecisionLevels& why) {
    active_stale_ = true;
    if (c >= sys_.num_constraints)
      for (const auto& [v, value] : mem_.nogoods[c - sys_.num_constraints].literals) mem_.bump_var(v);
    else if (c >= 0)
      for (int k = sys_.con_off[c]; k < sys_.con_off[c + 1]; ++k)
        if (sys_.step_var[k] >= 0) mem_.bump_var(sys_.step_var[k]);
    for (int k = 1; k <= depth(); ++k)
      if (why.has(k)) mem_.bump_var(stack_[k - 1].var);
    mem_.decay();
  }
  void count_conflict(int c) {
    if (c >= 0 && c < sys_.num_constraints) ++conflicts_[c];
  }
  int depth() const { return static_cast<int>(stack_.size()); }

  const ConstraintSystem sys_;
  MergeOptions o_;
  int probe_budget_;
  long max_backtracks_;  // an attempt ends after this many failed branches (0: never)
  long patch_budget_ = 0;
  // Nogoods and activity, kept across the attempts (nogoods.h): a restart starts where the
  // failed branches pointed.
  SearchMemory& mem_;
  SearchState state_;

  // Propagation: the constraints and the variables (for the gauge step) queued.
  std::deque<int> cons_, work_;
  std::vector<char> queued_, in_work_;
  std::vector<int> reps_;  // drain() and merge_free(): representatives() without an allocation per call
  // The edge or cycle constraint whose zippering (eq. 5.12) sets a matching: the matching satisfies
  // it by construction, so its assignment does not queue it again (-1: none).
  int zippering_ = -1;
  int conflict_ = -1;
  DecisionLevels conflict_why_;  // of the last conflict: the decisions it follows from
  bool growth_ = false;  // free charts may join boundary charts (after the node paths)
  std::vector<char> on_singular_edge_;  // per vertex: an end of a singular edge

  // Branching: per open branch point the state before it, its variable, the values left and the
  // decisions below it that its failed values follow from (with the domain's reasons): where the
  // search jumps when every value has failed.
  struct Branch {
    SearchState::Mark mark;
    int var;
    std::vector<int> rest;
    DecisionLevels failed;
  };
  std::vector<Branch> stack_;
  std::vector<int> active_;   // the variables with activity, most active first (ties by id)
  bool active_stale_ = true;  // activity changed since active_ was sorted
  // Per edge, cycle or node constraint: the conflicts it caused, in backtracking or by refuting a
  // probed candidate (an "infeasible" names the most frequent).
  std::vector<int> conflicts_;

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
  bool still_valid(const ProbeResult& r) const {
    for (int c : r.read)
      if (c < static_cast<int>(con_stamp_.size()) && con_stamp_[c] > r.time) return false;
    return true;
  }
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
  // Of the last survivors() call: the reasons of the dropped values (the probe level removed),
  // and whether a probe failed for reasons independent of its value (the state is infeasible).
  DecisionLevels dropped_why_;
  bool doomed_ = false;

  SearchEffort effort_;  // of the search over faces (its branch points the caller's limit bounds)
  long forced_ = 0, chosen_ = 0, decided_ = 0;
  long open_at_start_ = 0;  // open_at_singular_vertices() when the search starts
};

}  // namespace hexable::merge_solver
