#include "core/operations/correction_driver.h"

#include <algorithm>

#include "core/operations/compound_split.h"
#include "core/operations/frame_smoothing.h"
#include "core/operations/node_decomposition.h"
#include "core/operations/polar_wedge.h"
#include "core/operations/zipper_zip.h"

namespace hexable {

namespace {

struct Run {
  CorrectionReport& r;
  const CorrectionOptions& o;
  void say(const std::string& s) const {
    if (o.progress) o.progress(s);
  }
  void failed(const std::string& op, const std::string& why) {
    ++r.failures[op];
    if (r.first_reasons.size() < 8) r.first_reasons.push_back(op + ": " + why);
  }
};

std::string counts_line(const MeshabilityCounts& c) {
  return std::to_string(c.non_meshable_edges) + " non-meshable edges, " + std::to_string(c.non_meshable_vertices) +
         " non-meshable vertices, " + std::to_string(c.zipper_nodes) + " zipper nodes, " +
         std::to_string(c.compound_edges) + " compound edges";
}

// Step (1): split every compound (or otherwise non-meshable) edge, open every polar sector wedge.
int meshable_edges(const TetMesh& m, OctField& f, const Meshability& now, Run& run) {
  int done = 0;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (now.edge[e] == EdgeDefect::none) continue;
    // An earlier repair this round may have changed the edge: look again.
    const EdgeDefect d = edge_defect(m, f, e, edge_type(m, f, e));
    if (d != now.edge[e]) continue;
    const bool split = d != EdgeDefect::polar_wedge;
    const char* op = split ? "split" : "polar_wedge";
    const RepairOutcome o = split ? split_edge(m, f, e) : repair_polar_wedge(m, f, e);
    if (o.repaired) {
      ++done;
      ++run.r.operations[op];
    } else {
      run.failed(op, o.reason);
    }
  }
  return done;
}

// Step (3): non-meshable vertices other than zipper nodes, in id order, by detaching arcs.
int decompose_nodes(const TetMesh& m, OctField& f, const SignatureTable& table, const Meshability& now, Run& run) {
  std::vector<char> zipper(m.num_vertices(), 0);
  for (const FieldNode& n : now.graph.nodes) zipper[n.vertex] = n.cls == NodeClass::zipper;
  int done = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (now.vertex_ok[v] || zipper[v]) continue;
    const RepairOutcome o = detach_singular_arc(m, f, v, table, run.o.decompose_candidates);
    if (o.repaired)
      ++done;
    else
      run.failed("decompose", o.reason);
  }
  run.r.operations["decompose"] += done;
  return done;
}

// Step (5): zipper nodes by S1; a node is skipped when an earlier zip this round changed one of
// the edges at it (its arcs in the graph are then out of date).
int zipper_nodes(const TetMesh& m, OctField& f, const Meshability& now, Run& run) {
  std::vector<char> touched(m.num_vertices(), 0);
  int done = 0;
  for (const FieldNode& n : now.graph.nodes) {
    if (n.cls != NodeClass::zipper || touched[n.vertex]) continue;
    const RepairOutcome o = zip_zipper_node(m, f, now.graph, n.vertex);
    if (!o.repaired) {
      run.failed("zip", o.reason);
      continue;
    }
    ++done;
    for (int e : o.changed_edges) touched[m.edges[e][0]] = touched[m.edges[e][1]] = 1;
  }
  run.r.operations["zip"] += done;
  return done;
}

}  // namespace

CorrectionReport correct_field(const TetMesh& m, OctField& f, const SignatureTable& table,
                               const CorrectionOptions& options) {
  CorrectionReport r;
  for (const char* k : {"split", "collapse", "polar_wedge", "feature_polar", "decompose", "constrained_polar",
                        "zip", "unzip", "polar_sector", "smoothing_sweeps"})
    r.operations[k] = 0;
  Run run{r, options};
  Meshability now = check_meshability(m, f, table);
  r.before = now.counts;
  run.say("before: " + counts_line(r.before));
  for (r.rounds = 0; r.rounds < options.max_rounds;) {
    ++r.rounds;
    const int split = meshable_edges(m, f, now, run);
    run.say("round " + std::to_string(r.rounds) + " step (1): " + std::to_string(split) +
            " edges split or polar wedges opened");
    if (split) now = check_meshability(m, f, table);
    const int decomposed = options.decompose_candidates > 0 ? decompose_nodes(m, f, table, now, run) : 0;
    if (decomposed) now = check_meshability(m, f, table);
    run.say("round " + std::to_string(r.rounds) + " step (3): " + std::to_string(decomposed) +
            " arcs detached from nodes; steps (2) and (4): not implemented, " +
            std::to_string(now.counts.non_meshable_vertices - now.counts.zipper_nodes) +
            " non-meshable vertices other than zipper nodes left");
    const int zipped = zipper_nodes(m, f, now, run);
    run.say("round " + std::to_string(r.rounds) + " step (5): " + std::to_string(zipped) + " zipper nodes zipped");
    if (zipped) now = check_meshability(m, f, table);
    if (split + decomposed + zipped == 0) break;
  }
  if (options.smoothing_iterations > 0) {
    smooth_frames_fixed_matchings(m, f, options.smoothing_iterations);
    r.operations["smoothing_sweeps"] = options.smoothing_iterations;
    now = check_meshability(m, f, table);
    run.say("Algorithm 5: " + std::to_string(options.smoothing_iterations) + " sweeps");
  }
  r.after = now.counts;
  run.say("after: " + counts_line(r.after));
  return r;
}

}  // namespace hexable
