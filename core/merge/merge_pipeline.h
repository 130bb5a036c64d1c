// The whole of chart merging (thesis 5.1): the up-front checks of the prescribed graph
// (graph_precheck.h), the mesh splits (mesh_split.h), matchings (Algorithm 1), the checker on
// them, frames with those matchings (5.1.4), and the verification of the resulting field against
// the prescribed graph, with timings. Used by `hexable merge`, the claims and the benchmarks.
#pragma once
#include <string>
#include <vector>

#include "core/merge/solver/chart_merging.h"
#include "core/merge/frames/frames.h"
#include "core/merge/problem/graph_precheck.h"
#include "core/merge/verify_graph.h"

namespace hexable {

struct MergeRun {
  MergeProblem problem;  // the problem solved: the input after the mesh splits
  int splits = 0;
  bool precheck_failed = false;  // then nothing else was run
  PrecheckResult precheck;       // when a table was given
  MergeResult matchings;
  std::vector<Violation> violations;  // of the returned matchings (empty unless a bug)
  OctField field;                     // frames + matchings on problem.mesh, when feasible
  FrameStats frame_stats;
  GraphCheck graph;
  // Wall-clock seconds per phase (reading the input is timed by the caller).
  struct Seconds {
    double precheck = 0, splits = 0, matchings = 0, frames = 0, graph = 0;
  } seconds;
  bool feasible() const { return !precheck_failed && matchings.status == MergeStatus::feasible; }
};

enum class FrameMethod { eigen, averaging };

// p needs mesh, index4 and nodes (alignment is assigned after the splits). With a table, the
// graph is prechecked first and a failing graph is answered without solving.
MergeRun run_merge(const MergeProblem& p, const MergeOptions& options = {}, FrameMethod method = FrameMethod::eigen,
                   const VertexTypeTable* precheck_table = nullptr);

}  // namespace hexable
