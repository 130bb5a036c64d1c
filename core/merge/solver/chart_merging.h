// DetermineMatchings (thesis 5.1.3, Algorithms 1-4): matchings satisfying eqs. 5.6-5.9, or
// INFEASIBLE. The solver is a propagation search over the matchings of the interior faces:
//  - chart-zippering (eq. 5.12) and constrained chart-merging (eqs. 5.10-5.11, 5.13) are one
//    rule: a constraint with one undetermined matching restricts it to the values that satisfy
//    it (a single value is then forced);
//  - a matching between two charts whose allowed values fall into one coset of the residual
//    gauge group of either chart (chart_forest.h) is set to a representative without loss of
//    generality: unconstrained merging (identity into a free chart), merging singular tubes along
//    tangent continuity and sector constraints, decidable corners and patches;
//  - candidates are taken in the order of Algorithms 2-4: singular edge fans, tangent
//    continuity and sector paths (MergeSingularArcCharts), boundary edge fans
//    (MergeBoundaryCharts), node paths and the dual spanning forest grown from the boundary
//    (MergeVolumeChart);
//  - when no such step is left, the open faces are searched over as patches first
//    (patch_search.h: the faces that zippering ties at regular edges are one variable, the fans
//    and node constraints across patches its constraints; arc consistency, dom/wdeg, restarts),
//    with at most 20,000 branch points; its solution, checked, is the answer. Where it ends
//    otherwise (its "infeasible" is not taken as a proof) the search over faces decides:
//  - in that search, FindBestPatch probes the representatives of undetermined
//    matchings (up to 64 per step): a candidate whose propagation (zippering and node
//    restriction) fails is dropped, which is sound; a matching left with one candidate is a
//    decidable patch and is set without branching. Otherwise the matching with the fewest
//    surviving candidates is branched on, with chronological backtracking; the search is
//    therefore exhaustive and a solution is found whenever one exists. Where it branches,
//    eqs. 5.6-5.9 may admit gauge-inequivalent solutions (the underdetermined inputs of 5.1.3).
//    A probe whose propagation determines every matching without a conflict has found a solution;
//    an unhinted search returns it (checked) instead of branching on.
//    The search runs as capped attempts alternating probing and plain branching (caps of 16,
//    100, 400, 2000 failed branches, then probing with no cap; the caller's max_branches bounds
//    the branch points of all attempts together): probing suits complete node constraints,
//    plain branching weaker ones (graph JSON nodes with relations left underived); each attempt
//    is exhaustive, so restarting keeps completeness. Boundary vertex cycles (boundary_cycles.h)
//    are derived constraints that zipper the boundary charts (Algorithm 3). Learning from failed
//    branches (docs/merging.md, "The search"): every restriction records the decisions it follows
//    from (decision_levels.h), a conflict jumps back to the deepest of them (conflict-directed
//    backjumping) and is learned as a nogood, which prunes but proves nothing (nogoods.h: an
//    "infeasible" reached with nogoods is confirmed without them); conflicts bump an
//    activity that orders branching. `branches` sums the attempts. A hint (merge_hint.h) only
//    reorders the candidates of a branch point.
// Every returned solution passes check_matchings().
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/merge/problem/merge_problem.h"

namespace hexable {

enum class MergeStatus : std::uint8_t { feasible, infeasible, search_limit };
const char* merge_status_name(MergeStatus s);

struct MergeOptions {
  long max_branches = 200000;  // search_limit beyond this many branch points
  // Permutes the candidate order within each phase (order independence property); 0 keeps it.
  std::uint64_t shuffle_seed = 0;
  std::function<void(const std::string&)> progress;  // long runs report here
  // Matchings to try first, up to gauge (merge_hint.h); one per half-face of the problem's mesh.
  const std::vector<Oct>* hint = nullptr;
  // Without a hint: order the candidates of faces on boundary fans by geometric_hint() (built at
  // the first branch point, geometric_hint.h).
  bool geometric_order = true;
  // Reuse probe results between FindBestPatch steps while nothing they read has changed (exact:
  // the same search, solver.h); off only to test that.
  bool keep_probes = true;
  // Join the star of every vertex of a singular edge to its tube through the faces at the vertex
  // before the volume forest grows (docs/merging.md, "Stars of singular vertices"); off only to
  // measure it.
  bool star_zippering = true;
  // Search over patches first (patch_search.h); off only to measure it.
  bool patch_search = true;
};

// The search over patches (patch_search.h), run first by the first attempt without a hint.
struct PatchReport {
  long faces = 0;      // the open interior faces it starts from
  long patches = 0;    // its variables: classes of those faces tied by zippering
  long junctions = 0;  // constraints over two or more patches
  long branches = 0, backtracks = 0, restarts = 0;  // its branch points are in MergeResult::branches too
  bool ran = false;     // false where the phases left no open face, or with a hint
  MergeStatus status = MergeStatus::search_limit;  // when it ran: search_limit is its limit
  bool solved = false;  // the matchings returned are its own (checked like every solution)
};

// What the searches spent; MergeResult sums it over the attempts.
struct SearchEffort {
  long branches = 0;               // branch points opened (of both searches)
  long backtracks = 0;             // failed branches of the search over faces
  long levels_skipped = 0;         // branch levels jumped over by backjumping (decision_levels.h)
  long probes = 0;                 // candidates propagated by FindBestPatch (and undone)
  long probes_reused = 0;          // probe results reused instead (MergeOptions::keep_probes)
  SearchEffort& operator+=(const SearchEffort& o) {
    branches += o.branches;
    backtracks += o.backtracks;
    levels_skipped += o.levels_skipped;
    probes += o.probes;
    probes_reused += o.probes_reused;
    return *this;
  }
};

struct MergeResult : SearchEffort {
  MergeStatus status = MergeStatus::infeasible;
  std::vector<Oct> matching;       // per half-face, when feasible
  long nogoods = 0;                // learned from conflicts, kept across attempts (nogoods.h)
  bool confirmed_without_nogoods = false;  // "infeasible" was searched again without them
  // Of the last attempt: matchings fixed by propagation / by gauge choice, and decidable patches
  // (one candidate survived propagation).
  long forced = 0, chosen = 0;
  long decided = 0;
  bool geometric_hint = false;     // the geometric hint was built and ordered some branch point
  bool completed_by_probe = false; // a probe's propagation determined every matching (unhinted)
  // Interior faces at vertices of singular edges still undetermined when the search began (the
  // first attempt; MergeOptions::star_zippering).
  long open_at_singular_vertices = 0;
  std::vector<Violation> unmet;    // when infeasible: the constraints that failed, located
  PatchReport patch;
};

MergeResult determine_matchings(const MergeProblem& p, const MergeOptions& options = {});

}  // namespace hexable
