#include "core/merge/solver/chart_merging.h"

#include "core/merge/solver/geometric_hint.h"
#include "core/merge/solver/merge_hint.h"
#include "core/merge/solver/merge_solver.h"
#include "core/merge/problem/node_paths.h"
#include "core/util/random.h"

namespace hexable {

const char* merge_status_name(MergeStatus s) {
  switch (s) {
    case MergeStatus::feasible: return "feasible";
    case MergeStatus::infeasible: return "infeasible";
    case MergeStatus::search_limit: return "search_limit";
  }
  return "?";
}

namespace merge_solver {

// Matchings probed per FindBestPatch step, on distinct patches (each probe propagates one
// candidate and is undone).
constexpr int kProbeBudget = 64;
// Branch points of the search over patches before the face search takes over (patch_search.h).
constexpr long kPatchBranches = 20000;

// The search runs as a short portfolio of exhaustive attempts (a restart keeps completeness: each
// attempt alone is exhaustive, only capped). Probing decides the patches of complete node
// constraints (hex-induced inputs: a few branches where plain branching needs thousands), but
// costs a propagation per probe and can order the branching badly where the constraints leave
// freedom (graph JSON inputs with underived node relations: 107 plain branches, > 1000 probed).
struct Attempt {
  int probe_budget;
  long max_backtracks;  // 0: none (the last attempt, within the caller's limit on branch points)
};
// Caps grow by about 5x per attempt, alternating the two orders, so an input that one order solves
// with f failed branches costs O(f) in all (fields' graphs, issue 16: 23 probed branches after a
// failed plain attempt before). The caps count failed branches (backtracks), not branch points: an
// attempt that keeps choosing well is never restarted, however many patches it has to choose
// (s16u with its source as hint: 72 branches and no backtrack, where caps on branch points
// restarted it twice and it took 190).
constexpr Attempt kAttempts[] = {{kProbeBudget, 16}, {0, 100}, {kProbeBudget, 400}, {0, 2000}, {kProbeBudget, 0}};

bool Solver::drain(Mode mode) {
  while (!work_.empty()) {
    const int v = work_.front();
    work_.pop_front();
    in_work_[v] = 0;
    if (s_.value[v] >= 0) continue;
    representatives(v, mode, reps_);
    if (reps_.size() != 1) continue;
    ++chosen_;
    assign(v, reps_[0], s_.why[v]);
    if (!propagate()) return false;
  }
  return true;
}

bool Solver::merge_free(const int* first, const int* last) {
  for (const int* h = first; h != last; ++h) {
    const int v = var_of_[*h];
    if (v < 0 || s_.value[v] >= 0) continue;
    representatives(v, Mode::path, reps_);
    if (reps_.size() != 1) continue;
    ++chosen_;
    assign(v, reps_[0], s_.why[v]);
    if (!propagate()) return false;
  }
  return true;
}

bool Solver::phases() {
  const int ne = m_.num_edges();
  for (int c = 0; c < num_cons_; ++c) push_con(c);
  if (!propagate()) return false;
  std::vector<int> list;
  // Algorithm 2: singular edge fans, then tangent continuity and sector paths.
  for (int e = 0; e < ne; ++e)
    if (p_.index4[e] != 0) list.insert(list.end(), steps_.begin() + con_off_[e], steps_.begin() + con_off_[e + 1]);
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  // Tangent continuity and sector paths join the tubes of arcs (Algorithm 2); corner, star and
  // normal paths join tubes at nodes and to the boundary before the volume forest exists, while
  // the tetrahedra of their vertex stars are still free (Algorithm 4, lines 1-5 and 13-14).
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < static_cast<int>(p_.nodes.size()); ++c) {
      const bool arc = p_.nodes[c].kind == NodeKind::tangent || p_.nodes[c].kind == NodeKind::sector;
      const int* path = steps_.data() + con_off_[ncyc_ + c];
      if (arc == (pass == 0) && !merge_free(path, steps_.data() + con_off_[ncyc_ + c + 1])) return false;
    }
  if (!drain(Mode::strict)) return false;
  // Stars of singular vertices (docs/merging.md): the star of each vertex of a singular edge
  // joins its tube through the faces at the vertex, before the volume forest reaches it from
  // outside. Where the star's other tetrahedra were free, the determined faces in the link of an
  // interior vertex on one arc (a sphere) are then the two singular fans and a tree, so zippering
  // (eq. 5.12) closes the fan of every other edge at the vertex in turn; grown from outside, the
  // star left a cycle of open faces around the arc, whose one value the search had to choose.
  if (o_.star_zippering)
    for (int v = 0; v < m_.num_vertices(); ++v) {
      if (!on_singular_edge_[v]) continue;
      const std::vector<int> faces = singular_star_faces(m_, p_.index4, v);
      if (!merge_free(faces.data(), faces.data() + faces.size())) return false;
    }
  if (!drain(Mode::strict)) return false;
  growth_ = true;
  // Algorithm 3: boundary fans (the interior dual paths of boundary dual edges).
  list.clear();
  for (int e = 0; e < ne; ++e)
    if (m_.edge_boundary[e] && p_.index4[e] == 0)
      list.insert(list.end(), steps_.begin() + con_off_[e], steps_.begin() + con_off_[e + 1]);
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  // Algorithm 4: the volume forest grown from the boundary tetrahedra.
  list.clear();
  std::vector<char> seen(m_.num_tets(), 0);
  std::vector<int> order;
  for (int t = 0; t < m_.num_tets(); ++t)
    if (p_.tet_boundary[t] >= 0) {
      seen[t] = 1;
      order.push_back(t);
    }
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const int o = m_.opposite[4 * order[k] + i];
      list.push_back(4 * order[k] + i);
      if (o >= 0 && !seen[o / 4]) {
        seen[o / 4] = 1;
        order.push_back(o / 4);
      }
    }
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  open_at_start_ = open_at_singular_vertices();
  return true;
}

long Solver::open_at_singular_vertices() const {
  long open = 0;
  for (int h = 0; h < m_.num_half_faces(); ++h) {
    const int o = m_.opposite[h];
    if (o < h || known(h)) continue;  // each interior face once
    for (int i = 0; i < 4; ++i)
      if (i != h % 4 && on_singular_edge_[m_.tets[h / 4][i]]) {
        ++open;
        break;
      }
  }
  return open;
}

void Solver::seed(std::vector<int> half_faces) {
  if (o_.shuffle_seed) {
    Rng rng(o_.shuffle_seed ^ half_faces.size());
    for (int k = static_cast<int>(half_faces.size()) - 1; k > 0; --k) std::swap(half_faces[k], half_faces[rng.below(k + 1)]);
  }
  for (int h : half_faces)
    if (var_of_[h] >= 0) push_var(var_of_[h]);
}

Violation Solver::describe(int c) const {
  const int ne = m_.num_edges();
  if (c < ne)
    return {ViolationKind::edge_holonomy, c,
            "fan holonomy for index " + std::to_string(p_.index4[c]) + "/4 (eq. 5.6) between " + vert_name(m_.edges[c][0]) +
                " and " + vert_name(m_.edges[c][1])};
  if (c < ncyc_) {
    const BoundaryCycle& b = cycles_[c - ne];
    return {ViolationKind::edge_holonomy, b.edge,
            "boundary cycle around " + vert_name(b.vertex) + " (implied by the fan holonomies at it, eq. 5.6)"};
  }
  return {ViolationKind::node, c - ncyc_,
          "node constraint (eqs. 5.7-5.9) in the chart of " + tet_name(p_.nodes[c - ncyc_].common_tet)};
}

bool Solver::probe(int v, int id) {
  const State::Mark saved = s_.mark();
  const long forced = forced_;
  probing_ = true;
  probe_read_.clear();
  ++probe_serial_;
  assign(v, id, DecisionLevels::of(depth() + 1));
  const bool ok = propagate();
  // A hint asks for its own solution up to gauge (merge_hint.h), which another candidate's
  // completion need not be: only unhinted searches take one.
  if (ok && !o_.hint && !completed_failed_ && s_.assigned == static_cast<long>(var_h_.size())) {
    completed_.resize(m_.num_half_faces());
    for (int h = 0; h < m_.num_half_faces(); ++h) completed_[h] = mat(h);
  }
  probing_ = false;
  for (int c : cons_) queued_[c] = 0;
  cons_.clear();
  // A refuted candidate is a conflict like one met by backtracking: probes refute most candidates.
  if (!ok) count_conflict(conflict_);
  conflict_ = -1;
  s_.undo(saved);
  forced_ = forced;
  return ok;
}

std::vector<int> Solver::survivors(int v, const std::vector<int>& reps) {
  std::vector<int> out;
  for (int id : reps) {
    const long key = static_cast<long>(v) * Oct::order + id;
    if (const auto it = probed_.find(key); it != probed_.end() && still_valid(it->second)) {
      ++probes_reused_;
      if (it->second.ok) out.push_back(id);
      else dropped_why_ |= it->second.why;
      continue;
    }
    ++probes_;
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

// The candidate that keeps both charts gauge-equivalent to the hint first (merge_hint.h).
void Solver::order_by_hint(int v, std::vector<int>& reps, const std::vector<Oct>& hint) const {
  // The current matchings, read by the relation where it walks (not copied for every call).
  hint_first(p_, s_.charts, var_h_[v], [this](int g) { return known(g) ? mat(g).id() : -1; }, hint, reps);
}

// The decisions of levels 1..h in `why` as a nogood (levels beyond DecisionLevels::kCap are not
// told apart: no nogood then).
void Solver::learn(const DecisionLevels& why, int h) {
  if (h >= DecisionLevels::kCap || !mem_.learning) return;
  Nogood n;
  for (int k = 1; k <= h; ++k)
    if (why.has(k)) n.literals.push_back({stack_[k - 1].var, s_.value[stack_[k - 1].var]});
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
  ++backtracks_;
  DecisionLevels why = conflict_why_;
  for (;;) {
    const int h = why.deepest(depth());
    if (h == 0) return false;
    learn(why, h);
    jumped_ += depth() - h;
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
    for (std::size_t k = top.mark.changes; k < s_.trail.size(); ++k) touch(s_.trail[k].var);
    s_.undo(top.mark);
    cons_.clear();
    work_.clear();
    std::fill(queued_.begin(), queued_.end(), 0);
    std::fill(in_work_.begin(), in_work_.end(), 0);
    for (int v = 0; v < static_cast<int>(var_h_.size()); ++v) push_var(v);
    assign(top.var, id, DecisionLevels::of(h));
    return true;
  }
}

// The state after the phases, at the fixpoint the search starts from, handed to the search over
// patches; the state itself is left as it was for the face search if that one fails. `ok` turns
// false on a conflict before it (the face search then ends as without it).
bool Solver::solve_patches(MergeResult& res, bool& ok) {
  ok = propagate() && drain(Mode::strict);
  const long total = static_cast<long>(var_h_.size());
  if (ok) {
    for (int v = 0; v < total; ++v) push_var(v);
    ok = drain(Mode::relaxed);
  }
  if (!ok || s_.assigned == total) return false;
  PatchSearch search(*this);
  std::vector<Oct> matching;
  const MergeStatus status = search.run(patch_budget_, matching);
  res.patch = search.stats();
  res.patch.ran = true;
  res.patch.status = status;
  o_.max_branches -= res.patch.branches;  // the caller's limit holds for both searches
  if (status != MergeStatus::feasible || !check_matchings(p_, matching).empty()) return false;
  res.status = MergeStatus::feasible;
  res.matching = std::move(matching);
  res.patch.solved = true;
  return true;
}

MergeResult Solver::run() {
  MergeResult res;
  const long total = static_cast<long>(var_h_.size());
  bool ok = phases();
  const bool solved = ok && patch_budget_ > 0 && solve_patches(res, ok);
  while (!solved) {
    ok = ok && propagate() && drain(Mode::strict);
    if (ok && s_.assigned < total) {
      for (int v = 0; v < total; ++v) push_var(v);
      ok = drain(Mode::relaxed);
    }
    if (ok && s_.assigned == total) {
      std::vector<Oct> matching(m_.num_half_faces(), Oct::identity());
      for (int h = 0; h < m_.num_half_faces(); ++h) matching[h] = mat(h);
      if (check_matchings(p_, matching).empty()) {
        res.status = MergeStatus::feasible;
        res.matching = std::move(matching);
        break;
      }
      conflict_why_ = DecisionLevels::up_to(depth());  // a constraint propagation missed
      ok = false;
    }
    if (ok) {
      // FindBestPatch: the undetermined matching with the fewest candidates that survive
      // propagation. A matching with one survivor is a decidable patch (its degree of freedom is
      // fixed by the constraints that zippering reaches from it) and is set without branching;
      // none means the current branch is infeasible.
      int best = -1;
      std::vector<int> best_reps;
      DecisionLevels best_dropped;  // the reasons of the best matching's dropped candidates
      int probed = 0;
      std::vector<std::uint64_t> probed_pairs;
      doomed_ = false;
      // Active variables first (most active first), then the others in id order; a later
      // variable replaces the best only with strictly fewer candidates.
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
        if (s_.value[v] >= 0 || (k >= num_active && mem_.activity[v] > 0)) continue;
        representatives(v, Mode::relaxed, reps);
        dropped_why_ = DecisionLevels{};
        if (reps.size() > 1 && probed < probe_budget_ && new_patch(v, probed_pairs)) {
          ++probed;
          reps = survivors(v, reps);
          if (doomed_ || !completed_.empty()) break;
        }
        if (best < 0 || reps.size() < best_reps.size()) {
          best = v;
          std::swap(best_reps, reps);
          // The candidates left are a cover of the domain up to the gauge of the two charts; that
          // argument holds in every sub-assignment (smaller charts have larger gauge groups), so
          // the patch follows from the domain's reasons and those of the dropped candidates.
          best_dropped = s_.why[v];
          best_dropped |= dropped_why_;
          if (best_reps.size() <= 1) break;
        }
      }
      if (!completed_.empty()) {
        if (check_matchings(p_, completed_).empty()) {
          res.status = MergeStatus::feasible;
          res.matching = std::move(completed_);
          res.completed_by_probe = true;
          break;
        }
        completed_.clear();
        completed_failed_ = true;  // a constraint propagation missed: search on
        continue;
      }
      if (doomed_) {
        conflict_why_ = dropped_why_;
        ok = false;
        continue;
      }
      if (best_reps.empty()) {
        conflict_why_ = best_dropped;
        ok = false;
        continue;
      }
      if (best_reps.size() == 1) {
        ++decided_;
        assign(best, best_reps[0], best_dropped);
        continue;
      }
      if (++branches_ > o_.max_branches) {
        res.status = MergeStatus::search_limit;
        break;
      }
      if (o_.progress && branches_ % 100 == 0) o_.progress("matchings: " + std::to_string(branches_) + " branch points");
      if (o_.hint) {
        order_by_hint(best, best_reps, *o_.hint);
      } else if (o_.geometric_order && on_boundary_fan(m_, var_h_[best])) {
        if (!mem_.geometric_built) {
          mem_.geometric = geometric_hint(p_);
          mem_.geometric_built = true;
        }
        if (!mem_.geometric.empty()) order_by_hint(best, best_reps, mem_.geometric);
      }
      std::vector<int> rest(best_reps.rbegin(), best_reps.rend() - 1);
      stack_.push_back({s_.mark(), best, std::move(rest), best_dropped});
      assign(best, best_reps[0], DecisionLevels::of(depth()));
      continue;
    }
    if (max_backtracks_ > 0 && backtracks_ >= max_backtracks_) {
      res.status = MergeStatus::search_limit;
      break;
    }
    if (!backtrack()) {
      res.status = MergeStatus::infeasible;
      std::vector<std::pair<int, int>> by_count;
      for (int c = 0; c < num_cons_; ++c)
        if (conflicts_[c] > 0) by_count.push_back({-conflicts_[c], c});
      std::sort(by_count.begin(), by_count.end());
      for (std::size_t k = 0; k < by_count.size() && k < 20; ++k) res.unmet.push_back(describe(by_count[k].second));
      break;
    }
    ok = true;
  }
  res.branches = branches_;
  res.backtracks = backtracks_;
  res.forced = forced_;
  res.chosen = chosen_;
  res.decided = decided_;
  res.probes = probes_;
  res.probes_reused = probes_reused_;
  res.levels_skipped = jumped_;
  res.open_at_singular_vertices = open_at_start_;
  return res;
}

}  // namespace merge_solver


MergeResult determine_matchings(const MergeProblem& p, const MergeOptions& options) {
  if (options.hint && static_cast<int>(options.hint->size()) != p.mesh.num_half_faces())
    throw Error("merge hint: " + std::to_string(options.hint->size()) + " matchings for " +
                std::to_string(p.mesh.num_half_faces()) + " half-faces of the problem's mesh");
  MergeResult res;
  PatchReport patch;
  long branches = 0, backtracks = 0, skipped = 0, probes = 0, reused = 0, open_first = 0;
  SearchMemory memory;
  long patch_budget = options.patch_search && !options.hint ? std::min(merge_solver::kPatchBranches, options.max_branches) : 0;
  const auto attempt = [&](int probe_budget, long max_backtracks) {
    MergeOptions o = options;
    o.max_branches = options.max_branches - branches;  // the caller's limit holds for the sum
    merge_solver::Solver s(p, o, probe_budget, max_backtracks, memory);
    s.search_patches_first(patch_budget);
    res = s.run();
    if (patch_budget > 0) patch = res.patch;
    patch_budget = 0;
    branches += res.branches + res.patch.branches;
    backtracks += res.backtracks;
    skipped += res.levels_skipped;
    probes += res.probes;
    reused += res.probes_reused;
  };
  for (const merge_solver::Attempt& a : merge_solver::kAttempts) {
    attempt(a.probe_budget, a.max_backtracks);
    if (&a == merge_solver::kAttempts) open_first = res.open_at_singular_vertices;
    if (res.status != MergeStatus::search_limit || a.max_backtracks == 0 || branches >= options.max_branches) break;
  }
  const long nogoods = static_cast<long>(memory.nogoods.size());
  // Nogoods prune, they do not prove (nogoods.h): "infeasible" from a search that had any is
  // confirmed by one that learns none, exhaustive with backjumping alone.
  if (res.status == MergeStatus::infeasible && nogoods > 0) {
    if (branches < options.max_branches) {
      memory.forget_nogoods();
      memory.learning = false;
      attempt(merge_solver::kProbeBudget, 0);
      res.confirmed_without_nogoods = true;
    } else {
      res.status = MergeStatus::search_limit;  // no branch left to confirm it
    }
  }
  res.branches = branches;
  res.backtracks = backtracks;
  res.patch = patch;
  res.levels_skipped = skipped;
  res.probes = probes;
  res.probes_reused = reused;
  res.open_at_singular_vertices = open_first;
  res.nogoods = nogoods;
  res.geometric_hint = !memory.geometric.empty();
  return res;
}

}  // namespace hexable
