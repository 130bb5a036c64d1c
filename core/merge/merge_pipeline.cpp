#include "core/merge/merge_pipeline.h"

#include <chrono>

#include "core/merge/inputs/mesh_split.h"

namespace hexable {

MergeRun run_merge(const MergeProblem& input, const MergeOptions& options, FrameMethod method,
                   const VertexTypeTable* table) {
  using clock = std::chrono::steady_clock;
  auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  MergeRun r;
  if (table) {
    const auto t = clock::now();
    r.precheck = precheck_graph(input, *table);
    r.seconds.precheck = since(t);
    if (!r.precheck.ok()) {
      r.precheck_failed = true;
      r.matchings.status = MergeStatus::infeasible;
      return r;
    }
  }
  const auto ts = clock::now();
  SplitProblem split = split_problem(input);
  r.problem = std::move(split.problem);
  r.splits = split.splits;
  r.seconds.splits = since(ts);
  const MergeProblem& p = r.problem;
  const auto t0 = clock::now();
  r.matchings = determine_matchings(p, options);
  r.seconds.matchings = since(t0);
  if (r.matchings.status != MergeStatus::feasible) return r;
  r.violations = check_matchings(p, r.matchings.matching);
  const auto t1 = clock::now();
  if (options.progress) options.progress("frames: " + std::to_string(p.mesh.num_tets()) + " tetrahedra");
  r.field.matching = r.matchings.matching;
  if (method == FrameMethod::eigen) {
    r.field.frames = eigen_frames(p, r.field.matching, {}, &r.frame_stats);
  } else {
    r.field.frames = smooth_frames(p, r.field.matching, FrameOptions{}.smoothing_iterations);
    r.frame_stats.energy = dirichlet_energy(p, r.field.matching, r.field.frames);
    r.frame_stats.max_alignment_deg = max_alignment_error_deg(p, r.field.frames);
  }
  r.seconds.frames = since(t1);
  const auto tg = clock::now();
  r.graph = verify_graph(p, r.field);
  r.seconds.graph = since(tg);
  return r;
}

}  // namespace hexable
