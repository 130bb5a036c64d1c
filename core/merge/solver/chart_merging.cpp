#include "core/merge/solver/chart_merging.h"

#include "core/merge/solver/solver.h"
#include "core/util/error.h"

namespace hexable {

const char* merge_status_name(MergeStatus s) {
  switch (s) {
    case MergeStatus::feasible: return "feasible";
    case MergeStatus::infeasible: return "infeasible";
    case MergeStatus::search_limit: return "search_limit";
  }
  return "?";
}

namespace {

// Matchings probed per FindBestPatch step, on distinct patches (each probe propagates one
// candidate and is undone).
constexpr int kProbeBudget = 64;
// Branch points of the search over patches before the face search takes over (patch_search.h).
constexpr long kPatchBranches = 20000;

// The search runs as a short portfolio of exhaustive attempts (a restart keeps completeness: each
// attempt alone is exhaustive, only capped). Probing decides the patches of complete node
// constraints in a few branches where plain branching needs many, but costs a propagation per
// probe and can order the branching badly where the constraints leave freedom (graph JSON inputs
// with underived node relations), where plain branching does better.
struct Attempt {
  int probe_budget;
  long max_backtracks;  // 0: none (the last attempt, within the caller's limit on branch points)
};
// Caps grow by about 5x per attempt, alternating the two orders, so an input that one order solves
// with f failed branches costs O(f) in all. The caps count failed branches (backtracks), not
// branch points: an attempt that keeps choosing well is never restarted, however many patches it
// has to choose (docs/performance.md has the measurements behind both choices).
constexpr Attempt kAttempts[] = {{kProbeBudget, 16}, {0, 100}, {kProbeBudget, 400}, {0, 2000}, {kProbeBudget, 0}};

}  // namespace

MergeResult determine_matchings(const MergeProblem& p, const MergeOptions& options) {
  if (options.hint && static_cast<int>(options.hint->size()) != p.mesh.num_half_faces())
    throw Error("merge hint: " + std::to_string(options.hint->size()) + " matchings for " +
                std::to_string(p.mesh.num_half_faces()) + " half-faces of the problem's mesh");
  MergeResult res;
  SearchEffort effort;  // of all attempts
  PatchReport patch;
  long open_first = 0;
  SearchMemory memory;
  long patch_budget = options.patch_search && !options.hint ? std::min(kPatchBranches, options.max_branches) : 0;
  const auto attempt = [&](int probe_budget, long max_backtracks) {
    MergeOptions o = options;
    o.max_branches = options.max_branches - effort.branches;  // the caller's limit holds for the sum
    merge_solver::Solver s(p, o, probe_budget, max_backtracks, memory);
    s.search_patches_first(patch_budget);
    res = s.run();
    if (patch_budget > 0) patch = res.patch;
    patch_budget = 0;
    effort += res;
  };
  for (const Attempt& a : kAttempts) {
    attempt(a.probe_budget, a.max_backtracks);
    if (&a == kAttempts) open_first = res.open_at_singular_vertices;
    if (res.status != MergeStatus::search_limit || a.max_backtracks == 0 || effort.branches >= options.max_branches) break;
  }
  const long nogoods = static_cast<long>(memory.nogoods.size());
  // Nogoods prune, they do not prove (nogoods.h): "infeasible" from a search that had any is
  // confirmed by one that learns none, exhaustive with backjumping alone.
  if (res.status == MergeStatus::infeasible && nogoods > 0) {
    if (effort.branches < options.max_branches) {
      memory.forget_nogoods();
      memory.learning = false;
      attempt(kProbeBudget, 0);
      res.confirmed_without_nogoods = true;
    } else {
      res.status = MergeStatus::search_limit;  // no branch left to confirm it
    }
  }
  static_cast<SearchEffort&>(res) = effort;
  res.patch = patch;
  res.open_at_singular_vertices = open_first;
  res.nogoods = nogoods;
  res.geometric_hint = !memory.geometric.empty();
  return res;
}

}  // namespace hexable
