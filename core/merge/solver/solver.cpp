#include "core/merge/solver/solver.h"

#include "core/merge/solver/patch_search.h"

namespace hexable::merge_solver {

Solver::Solver(const MergeProblem& p, const MergeOptions& o, int probe_budget, long max_backtracks,
               SearchMemory& memory)
    : sys_(p), o_(o), probe_budget_(probe_budget), max_backtracks_(max_backtracks), mem_(memory), state_(sys_) {
  const int nv = sys_.num_vars(), nc = sys_.num_constraints;
  const TetMesh& m = sys_.mesh;
  mem_.resize(nv);
  con_stamp_.assign(nc, 0);
  on_singular_edge_.assign(m.num_vertices(), 0);
  for (int e = 0; e < m.num_edges(); ++e)
    if (p.index4[e] != 0) on_singular_edge_[m.edges[e][0]] = on_singular_edge_[m.edges[e][1]] = 1;
  queued_.assign(nc, 0);
  conflicts_.assign(nc, 0);
  read_by_.assign(nc, 0);
  in_work_.assign(nv, 0);
}

// The phases, the search over patches if asked for, then the search over faces from where the
// phases left the state.
MergeResult Solver::run() {
  MergeResult res;
  bool ok = phases();
  const bool solved = ok && patch_budget_ > 0 && solve_patches(res, ok);
  while (!solved) {
    ok = ok && settle();
    if (ok && state_.assigned() == sys_.num_vars()) {
      if (accept(res, matchings())) break;
      conflict_why_ = DecisionLevels::up_to(depth());  // a constraint propagation missed
      ok = false;
    }
    if (ok) {
      const Step step = search_step(res);
      if (step == Step::done) break;
      if (step == Step::next) continue;
    }
    if (max_backtracks_ > 0 && effort_.backtracks >= max_backtracks_) {
      res.status = MergeStatus::search_limit;
      break;
    }
    if (!backtrack()) {
      res.status = MergeStatus::infeasible;
      name_unmet(res);
      break;
    }
    ok = true;
  }
  static_cast<SearchEffort&>(res) = effort_;
  res.branches += res.patch.branches;
  res.forced = forced_;
  res.chosen = chosen_;
  res.decided = decided_;
  res.open_at_singular_vertices = open_at_start_;
  return res;
}

// Propagation and the gauge step to their fixpoint: along the volume forest first, then with free
// charts joining anything.
bool Solver::settle() {
  if (!propagate() || !drain(Mode::strict)) return false;
  if (state_.assigned() == sys_.num_vars()) return true;
  for (int v = 0; v < sys_.num_vars(); ++v) push_var(v);
  return drain(Mode::relaxed);
}

// Takes `matching` as the answer if it passes check_matchings(), as every answer does.
bool Solver::accept(MergeResult& res, std::vector<Oct> matching) const {
  if (!check_matchings(sys_.problem, matching).empty()) return false;
  res.status = MergeStatus::feasible;
  res.matching = std::move(matching);
  return true;
}

// The current matchings, one per half-face (all determined).
std::vector<Oct> Solver::matchings() const {
  std::vector<Oct> matching(sys_.mesh.num_half_faces(), Oct::identity());
  for (int h = 0; h < sys_.mesh.num_half_faces(); ++h) matching[h] = mat(h);
  return matching;
}

// The state after the phases, at the fixpoint the search starts from, handed to the search over
// patches; the state itself is left as it was for the face search if that one fails. `ok` turns
// false on a conflict before it (the face search then ends as without it).
bool Solver::solve_patches(MergeResult& res, bool& ok) {
  ok = settle();
  if (!ok || state_.assigned() == sys_.num_vars()) return false;
  PatchSearch search(sys_, state_, o_, mem_);
  std::vector<Oct> matching;
  const MergeStatus status = search.run(patch_budget_, matching);
  res.patch = search.stats();
  res.patch.ran = true;
  res.patch.status = status;
  o_.max_branches -= res.patch.branches;  // the caller's limit holds for both searches
  if (status != MergeStatus::feasible || !accept(res, std::move(matching))) return false;
  res.patch.solved = true;
  return true;
}

// An "infeasible" names the constraints that caused the most conflicts (at most 20).
void Solver::name_unmet(MergeResult& res) const {
  std::vector<std::pair<int, int>> by_count;
  for (int c = 0; c < sys_.num_constraints; ++c)
    if (conflicts_[c] > 0) by_count.push_back({-conflicts_[c], c});
  std::sort(by_count.begin(), by_count.end());
  for (std::size_t k = 0; k < by_count.size() && k < 20; ++k) res.unmet.push_back(describe(by_count[k].second));
}

Violation Solver::describe(int c) const {
  const TetMesh& m = sys_.mesh;
  const int ne = m.num_edges();
  if (c < ne)
    return {ViolationKind::edge_holonomy, c,
            "fan holonomy for index " + std::to_string(sys_.problem.index4[c]) + "/4 (eq. 5.6) between " +
                vert_name(m.edges[c][0]) + " and " + vert_name(m.edges[c][1])};
  if (c < sys_.first_node) {
    const BoundaryCycle& b = sys_.cycles[c - ne];
    return {ViolationKind::edge_holonomy, b.edge,
            "boundary cycle around " + vert_name(b.vertex) + " (implied by the fan holonomies at it, eq. 5.6)"};
  }
  return {ViolationKind::node, c - sys_.first_node,
          "node constraint (eqs. 5.7-5.9) in the chart of " + tet_name(sys_.node(c).common_tet)};
}

}  // namespace hexable::merge_solver
