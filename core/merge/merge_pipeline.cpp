#include "core/merge/merge_pipeline.h"

#include <chrono>

namespace hexable {

MergeRun run_merge(const MergeProblem& p, const MergeOptions& options, FrameMethod method) {
  MergeRun r;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  r.matchings = determine_matchings(p, options);
  r.seconds_matchings = std::chrono::duration<double>(clock::now() - t0).count();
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
  r.seconds_frames = std::chrono::duration<double>(clock::now() - t1).count();
  r.graph = verify_graph(p, r.field);
  return r;
}

}  // namespace hexable
