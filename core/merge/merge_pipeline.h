// The whole of chart merging (thesis 5.1): matchings (Algorithm 1), the checker on them, frames
// with those matchings (5.1.4), and the verification of the resulting field against the
// prescribed graph, with timings. Used by `hexable merge`, the claims and the benchmarks.
#pragma once
#include <string>
#include <vector>

#include "core/merge/chart_merging.h"
#include "core/merge/frames.h"
#include "core/merge/verify_graph.h"

namespace hexable {

struct MergeRun {
  MergeResult matchings;
  std::vector<Violation> violations;  // of the returned matchings (empty unless a bug)
  OctField field;                     // frames + matchings, when feasible
  FrameStats frame_stats;
  GraphCheck graph;
  double seconds_matchings = 0, seconds_frames = 0;
};

enum class FrameMethod { eigen, averaging };

MergeRun run_merge(const MergeProblem& p, const MergeOptions& options = {}, FrameMethod method = FrameMethod::eigen);

}  // namespace hexable
