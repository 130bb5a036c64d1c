// The search over faces (thesis 5.1.3, FindBestPatch): probes of the candidates of open
// matchings, decidable patches set without branching, branching on the matching with the fewest
// survivors, conflict-directed backjumping with learned nogoods (docs/merging.md, "The search").
#include "core/merge/solver/geometric_hint.h"
#include "core/merge/solver/merge_hint.h"
#include "core/merge/solver/solver.h"

namespace hexable::merge_solver {

// FindBestPatch: the undetermined matching with the fewest candidates that survive propagation.
// Active variables first (most active first), then the others in id order; a later variable
// replaces the best only with strictly fewer candidates. Stops early at a matching with at most
// one survivor, a doomed state and a probe that completed the matchings.
Solver::Pick Solver::find_best_patch() {
  const int total = sys_.num_vars();
  Pick best;
  int probed = 0;
  std::vector<std::uint64_t> probed_pairs;
  doomed_ = false;
  if (active_stale_) {
    // Re-sorted only after conflicts, not at every step (this loop is the search's hot path).
    active_.clear();
    for (int v = 0; v < total; ++v)
      if (mem_.activity[v] > 0) active_.push_back(v);
    std::stable_sort(active_.begin(), active_.end(), [&](int a, int b) { return mem_.activity[a] > mem_.activity[b]; });
    active_stale_ = false;
  }
  const std::size_t num_active = active_.size();
  std::vector<int> reps;
  for (std::size_t k = 0; k < num_active + static_cast<std::size_t>(total); ++k) {
    const int v = k < num_active ? active_[k] : static_cast<int>(k - num_active);
    if (!state_.open(v) || (k >= num_active && mem_.activity[v] > 0)) continue;
    representatives(v, Mode::relaxed, reps);
    dropped_why_ = DecisionLevels{};
    if (reps.size() > 1 && probed < probe_budget_ && new_patch(v, probed_pairs)) {
      ++probed;
      reps = survivors(v, reps);
      if (doomed_ || !completed_.empty()) break;
    }
    if (best.var < 0 || reps.size() < best.reps.size()) {
      best.var = v;
      std::swap(best.reps, reps);
      // The candidates left are a cover of the domain up to the gauge of the two charts; that
      // argument holds in every sub-assignment (smaller charts have larger gauge groups), so
      // the patch follows from the domain's reasons and those of the dropped candidates.
      best.why = state_.why(v);
      best.why |= dropped_why_;
      if (best.reps.size() <= 1) break;
    }
  }
  return best;
}

// A matching with one survivor is a decidable patch (its degree of freedom is fixed by the
// constraints that zippering reaches from it) and is set without branching; none means the
// current branch is infeasible; otherwise the best matching is branched on.
Solver::Step Solver::search_step(MergeResult& res) {
  Pick best = find_best_patch();
  if (!completed_.empty()) {
    if (accept(res, std::move(completed_))) {
      res.completed_by_probe = true;
      return Step::done;
    }
    completed_.clear();
    completed_failed_ = true;  // a constraint propagation missed: search on
    return Step::next;
  }
  if (doomed_) {
    conflict_why_ = dropped_why_;
    return Step::conflict;
  }
  if (best.reps.empty()) {
    conflict_why_ = best.why;
    return Step::conflict;
  }
  if (best.reps.size() == 1) {
    ++decided_;
    assign(best.var, best.reps[0], best.why);
    return Step::next;
  }
  if (++effort_.branches > o_.max_branches) {
    res.status = MergeStatus::search_limit;
    return Step::done;
  }
  if (o_.progress && effort_.branches % 100 == 0)
    o_.progress("matchings: " + std::to_string(effort_.branches) + " branch points");
  order_candidates(best.var, best.reps);
  std::vector<int> rest(best.reps.rbegin(), best.reps.rend() - 1);
  stack_.push_back({state_.mark(), best.var, std::move(rest), best.why});
  assign(best.var, best.reps[0], DecisionLevels::of(depth()));
  return Step::next;
}

// The candidate that keeps both charts gauge-equivalent to the hint first (merge_hint.h); without
// a hint, at faces on boundary fans, the geometric hint's (geometric_hint.h).
void Solver::order_candidates(int v, std::vector<int>& reps) {
  const std::vector<Oct>* hint = o_.hint;
  if (!hint && o_.geometric_order && on_boundary_fan(sys_.mesh, sys_.var_h[v])) {
    hint = &mem_.geometric_order(sys_.problem);
    if (hint->empty()) return;
  }
  if (!hint) return;
  // The current matchings, read by the relation where it walks (not copied for every call).
  const auto given = [this](int g) { return known(g) ? mat(g).id() : -1; };
  hint_first(sys_.problem, state_.charts(), sys_.var_h[v], given, *hint, reps);
}

bool Solver::probe(int v, int id) {
  const SearchState::Mark saved = state_.mark();
  const long forced = forced_;
  probing_ = true;
  probe_read_.clear();
  ++probe_serial_;
  assign(v, id, DecisionLevels::of(depth() + 1));
  const bool ok = propagate();
  // A hint asks for its own solution up to gauge (merge_hint.h), which another candidate's
  // completion need not be: only unhinted searches take one.
  if (ok && !o_.hint && !completed_failed_ && state_.assigned() == sys_.num_vars()) completed_ = matchings();
  probing_ = false;
  for (int c : cons_) queued_[c] = 0;
  cons_.clear();
  // A refuted candidate is a conflict like one met by backtracking: probes refute most candidates.
  if (!ok) count_conflict(conflict_);
  conflict_ = -1;
  state_.undo(saved);
  forced_ = forced;
  return ok;
}

// The candidates of v whose probe does not fail; the reasons of the others into dropped_why_.
std::vector<int> Solver::survivors(int v, const std::vector<int>& reps) {
  std::vector<int> out;
  for (int id : reps) {
    const long key = static_cast<long>(v) * Oct::order + id;
    if (const auto it = probed_.find(key); it != probed_.end() && still_valid(it->second)) {
      ++effort_.probes_reused;
      if (it->second.ok) out.push_back(id);
      else dropped_why_ |= it->second.why;
      continue;
    }
    ++effort_.probes;
    if (probe(v, id)) {
      out.push_back(id);
      if (!completed_.empty()) return out;  // a solution: run() checks and returns it
      if (o_.keep_probes) probed_[key] = {true, {}, clock_, std::move(probe_read_)};
      continue;
    }
    if (!conflict_why_.has(depth() + 1)) {
      doomed_ = true;
      dropped_why_ = conflict_why_;
      return {};
    }
    conflict_why_.remove(depth() + 1);
    dropped_why_ |= conflict_why_;
    // Levels past the cap are not told apart from the probe's own: not kept then.
    if (o_.keep_probes && depth() + 1 < DecisionLevels::kCap) probed_[key] = {false, conflict_why_, clock_, std::move(probe_read_)};
  }
  return out;
}

// The decisions of levels 1..h in `why` as a nogood (levels beyond DecisionLevels::kCap are not
// told apart: no nogood then).
void Solver::learn(const DecisionLevels& why, int h) {
  if (h >= DecisionLevels::kCap || !mem_.learning) return;
  Nogood n;
  for (int k = 1; k <= h; ++k)
    if (why.has(k)) n.literals.push_back({stack_[k - 1].var, static_cast<std::int8_t>(state_.value(stack_[k - 1].var))});
  const std::size_t before = mem_.nogoods.size();
  mem_.add(std::move(n));
  // A new constraint: the probes kept whose propagation reached its matchings may now end otherwise.
  if (mem_.nogoods.size() > before)
    for (const auto& [v, value] : mem_.nogoods.back().literals) touch(v);
}

// Conflict-directed backjumping: the conflict follows from the decisions in conflict_why_, so
// every level deeper than the deepest of them fails the same way and is skipped. A level whose
// values have all failed passes the union of their reasons on (CBJ, docs/merging.md); each step
// is learned as a nogood.
bool Solver::backtrack() {
  count_conflict(conflict_);
  bump(conflict_, conflict_why_);
  conflict_ = -1;
  ++effort_.backtracks;
  DecisionLevels why = conflict_why_;
  for (;;) {
    const int h = why.deepest(depth());
    if (h == 0) return false;
    learn(why, h);
    effort_.levels_skipped += depth() - h;
    stack_.resize(h);
    Branch& top = stack_.back();
    why.remove(h);
    top.failed |= why;
    if (top.rest.empty()) {
      why = top.failed;
      stack_.pop_back();
      continue;
    }
    const int id = top.rest.back();
    top.rest.pop_back();
    // Undone changes are changes to the probes kept (they may have read the undone values).
    state_.for_each_change_since(top.mark, [this](int v) { touch(v); });
    state_.undo(top.mark);
    cons_.clear();
    work_.clear();
    std::fill(queued_.begin(), queued_.end(), 0);
    std::fill(in_work_.begin(), in_work_.end(), 0);
    for (int v = 0; v < sys_.num_vars(); ++v) push_var(v);
    assign(top.var, id, DecisionLevels::of(h));
    return true;
  }
}

}  // namespace hexable::merge_solver
