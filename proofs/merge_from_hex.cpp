// Chart merging on hex-induced inputs (thesis 5.1, issue 6): the singularity graph of a hex mesh
// is globally meshable, so DetermineMatchings must find matchings (feasible), the checker of
// eqs. 5.6-5.9 must accept them, and the field with eigen-relaxed frames (5.1.4) must have
// exactly the prescribed singularity graph, edge by edge, with exact alignment. Cases: jittered
// grids (boundary singularities only) and stacks of hexahedra around an interior edge of valence
// 3..5 (interior arcs meeting the boundary): the indices -1/4, 0, 1/4 of 5.1. Valences 6 and 7
// (index -1/2, -3/4) have the right matchings, but the double-cover rule of 5.1.4 (lifted
// holonomy with positive first component) picks the smallest turn, so the frames' valence can
// come out as 2 or 3. Pillowed meshes with interior nodes are not among
// them: the search exceeds its branch limit there (see docs/performance.md).
#include "core/merge/from_hex.h"
#include "core/merge/merge_pipeline.h"
#include "core/mesh/hex_fixtures.h"
#include "core/util/random.h"
#include <algorithm>

#include "proofs/harness/claim.h"

HEXABLE_CLAIM(merge_from_hex,
              "merge --from-hex is feasible, passes the checker of eqs. 5.6-5.9 and reproduces the hex "
              "singularity graph exactly, on 40 random jittered grids and interior-edge fans of valence 3..5",
              "thesis 5.1.1-5.1.4, eqs. 5.6-5.9 and 5.14, lines 436-709", true) {
  hexable::Rng rng(ctx.seed);
  long tets = 0, singular = 0, branches = 0;
  double worst_alignment = 0;
  for (int s = 0; s < 40; ++s) {
    const std::uint64_t seed = rng.fork();
    hexable::Rng r(seed);
    hexable::HexCells cells;
    std::string recipe;
    if (r.below(2) == 0) {
      const int nx = 1 + r.below(3), ny = 1 + r.below(3), nz = 1 + r.below(3);
      cells = hexable::hex_grid(nx, ny, nz, 0.2, r.fork());
      recipe = "jittered grid " + std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
    } else {
      const int valence = 3 + r.below(3), layers = 1 + r.below(3);
      cells = hexable::hex_edge_fan(valence, layers);
      recipe = "edge fan of valence " + std::to_string(valence) + ", " + std::to_string(layers) + " layers";
    }
    const std::string name = "case " + std::to_string(s) + " (seed " + std::to_string(seed) + ", " + recipe + ")";
    const hexable::HexMergeInput in = hexable::merge_problem_from_hex({cells.points, cells.hexes});
    const hexable::MergeRun run = hexable::run_merge(in.problem);
    if (!v.check(run.matchings.status == hexable::MergeStatus::feasible,
                 name + ": " + hexable::merge_status_name(run.matchings.status)))
      continue;
    v.check(run.violations.empty(), name + ": the checker finds " + std::to_string(run.violations.size()) +
                                        " violated constraints, first " +
                                        (run.violations.empty() ? "" : run.violations[0].constraint));
    v.check(run.graph.matches, name + ": graph differs in " + std::to_string(run.graph.num_mismatches) +
                                   " edges, first " + (run.graph.mismatches.empty() ? "" : run.graph.mismatches[0]) +
                                   ", alignment " + std::to_string(run.graph.max_alignment_deg) + " deg");
    tets += in.problem.mesh.num_tets();
    singular += run.graph.singular_edges;
    branches += run.matchings.branches;
    worst_alignment = std::max(worst_alignment, run.graph.max_alignment_deg);
  }
  v.note("40 inputs, " + std::to_string(tets) + " tetrahedra, " + std::to_string(singular) +
         " prescribed singular edges, " + std::to_string(branches) + " branch points in total");
  v.note("largest alignment error after projection: " + std::to_string(worst_alignment) + " degrees");
}
