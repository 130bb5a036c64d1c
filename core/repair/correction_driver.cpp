#include "core/repair/correction_driver.h"

#include <algorithm>
#include <set>

#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/arc_tightening.h"
#include "core/repair/edits/compound_split.h"
#include "core/repair/defects/boundary_arc_detach.h"
#include "core/repair/defects/constrained_polar.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/check/edge_sectors.h"
#include "core/repair/defects/feature_polar.h"
#include "core/field/frame_smoothing.h"
#include "core/repair/defects/node_decomposition.h"
#include "core/repair/defects/polar_wedge.h"
#include "core/repair/check/local_check.h"
#include "core/repair/defects/zipper_polar.h"
#include "core/repair/defects/zipper_selection.h"
#include "core/repair/defects/zipper_unzip.h"
#include "core/repair/defects/zipper_zip.h"
#include "core/repair/io/meshability_json.h"

namespace hexable {

namespace {

// One correction in progress: the report being written, the options it runs with, and the
// progress, failure and step records every step makes.
struct CorrectionRun {
  CorrectionReport& report;
  const CorrectionOptions& options;
  void say(const std::string& s) const {
    if (options.progress) options.progress(s);
  }
  void failed(RepairAttempt op, const std::string& why) {
    ++report.failures[op];
    if (report.first_reasons.size() < 8)
      report.first_reasons.push_back(std::string(repair_attempt_name(op)) + ": " + why);
  }
  void record(RepairStep step, int repaired, int left, const Meshability& now) {
    const bool in_rounds = step != RepairStep::tighten && step != RepairStep::tighten_again && step != RepairStep::smoothing;
    report.steps.push_back({in_rounds ? report.rounds : 0, step, repaired, left, now.counts});
  }
};

std::vector<int> edges_at(const TetMesh& m, int a, int b) {
  std::vector<int> out = vertex_edges(m, a), at_b = vertex_edges(m, b);
  out.insert(out.end(), at_b.begin(), at_b.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Step (1a): interior compound edges collapsed where the conditions of edge_collapse.h allow
// (7.4.1: "the invalid vertex number will be decreased by one upon success"), in batches of
// collapses with disjoint regions (one rebuild each). A collapse is kept only when the edges at
// the merged vertex have fewer defects than those at both ends before; edges touching the
// boundary are left to the split of step (1b).
int collapse_compound_edges(TetMesh& m, OctField& f, const SignatureTable& table, Meshability& now, CorrectionRun& run) {
  int done = 0;
  for (int pass = 0; pass < 8; ++pass) {
    std::vector<char> used(m.num_vertices(), 0);
    std::vector<Collapse> batch;
    std::vector<int> before;
    for (int e = 0; e < m.num_edges(); ++e) {
      if (now.edge[e] != EdgeDefect::compound) continue;
      const int a = m.edges[e][0], b = m.edges[e][1];
      if (m.vertex_boundary[a] || m.vertex_boundary[b]) continue;
      std::string why;
      for (int remove : {a, b}) {
        const Collapse c{e, remove};
        const std::vector<int> region = collapse_region(m, c);
        if (std::any_of(region.begin(), region.end(), [&](int v) { return used[v]; })) {
          why.clear();  // deferred to the next pass
          break;
        }
        why = collapse_field_refusal(m, f, c);
        if (!why.empty()) continue;
        for (int v : region) used[v] = 1;
        batch.push_back(c);
        before.push_back(count_edge_defects(m, f, edges_at(m, a, b)));
        break;
      }
      if (!why.empty() && pass == 0) run.failed(RepairAttempt::collapse, why);
    }
    if (batch.empty()) break;
    const TetMesh m0 = m;
    const OctField f0 = f;
    collapse_mesh_edges(m, f, batch);
    std::vector<Collapse> kept;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const int b = m0.edges[batch[i].edge][0] == batch[i].remove ? m0.edges[batch[i].edge][1] : m0.edges[batch[i].edge][0];
      if (count_edge_defects(m, f, vertex_edges(m, b)) < before[i])
        kept.push_back(batch[i]);
      else
        run.failed(RepairAttempt::collapse, edge_name(batch[i].edge) + ": the merged vertex " + vert_name(b) +
                                   " would have as many edge defects as both ends had");
    }
    if (kept.size() != batch.size()) {
      m = m0;
      f = f0;
      if (!kept.empty()) collapse_mesh_edges(m, f, kept);
    }
    done += static_cast<int>(kept.size());
    run.report.operations[RepairOp::collapse] += static_cast<int>(kept.size());
    now = check_meshability(m, f, table);
    if (kept.empty()) break;
  }
  return done;
}

// Step (1b): polar sector wedges of a single tetrahedron (a, b, c, d) have no triangle inside;
// splitting the opposite edge {c, d} makes one, (a, b, mid), for the wedge repair of step (1c).
int split_single_tet_wedges(TetMesh& m, OctField& f, const SignatureTable& table, Meshability& now, CorrectionRun& run) {
  std::vector<int> to_split;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (now.edge[e] != EdgeDefect::polar_wedge) continue;
    const EdgeFan fan = edge_fan(m, e);
    const int n = fan.size();
    for (const EdgeSector& s : edge_sectors(m, f, e)) {
      if (!s.aligned || s.valence != 0 || s.count != 1) continue;
      const int t = fan.tets[s.first % n];
      std::vector<int> cd;
      for (int x : m.tets[t])
        if (x != m.edges[e][0] && x != m.edges[e][1]) cd.push_back(x);
      to_split.push_back(find_edge(m, cd[0], cd[1]));
    }
  }
  if (to_split.empty()) return 0;
  std::sort(to_split.begin(), to_split.end());
  to_split.erase(std::unique(to_split.begin(), to_split.end()), to_split.end());
  TetEdit edit = split_edges(m, to_split);
  f = transfer_field(f, edit);
  m = std::move(edit.mesh);
  run.report.operations[RepairOp::wedge_split] += static_cast<int>(to_split.size());
  now = check_meshability(m, f, table);
  return static_cast<int>(to_split.size());
}

// Step (1c): split every remaining non-meshable edge (compound_split.h), open every polar sector
// wedge with a triangle inside (polar_wedge.h).
int meshable_edges(const TetMesh& m, OctField& f, const Meshability& now, CorrectionRun& run) {
  int done = 0;
  if (run.options.splits == EdgeSplits::none) return 0;
  const bool compound_only = run.options.splits == EdgeSplits::compound;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (now.edge[e] == EdgeDefect::none || (compound_only && now.edge[e] != EdgeDefect::compound)) continue;
    // An earlier repair this round may have changed the edge: look again.
    const EdgeDefect d = edge_defect(m, f, e, edge_type(m, f, e));
    if (d != now.edge[e]) continue;
    const bool split = d != EdgeDefect::polar_wedge;
    const RepairOutcome o = split ? split_edge(m, f, e) : repair_polar_wedge(m, f, e);
    if (o.repaired) {
      ++done;
      ++run.report.operations[split ? RepairOp::split : RepairOp::polar_wedge];
    } else {
      run.failed(split ? RepairAttempt::split : RepairAttempt::polar_wedge, o.reason);
    }
  }
  return done;
}

// Step (2): feature-feature polar sectors (feature_polar.h), at vertices on feature curves in id
// order; twice at most per vertex (an interior feature surface has a sector on each side).
int feature_polar(TetMesh& m, OctField& f, const SignatureTable& table, Meshability& now, CorrectionRun& run, int& left) {
  const std::vector<char> on_curve = feature_curve_vertices(m);
  int done = 0;
  left = 0;
  for (int v = 0; v < static_cast<int>(on_curve.size()); ++v) {
    if (!on_curve[v]) continue;
    for (int k = 0; k < 2 && feature_polar_sectors(m, f, v) > 0; ++k) {
      const RepairOutcome o = repair_feature_polar_sector(m, f, v);
      if (!o.repaired) {
        run.failed(RepairAttempt::feature_polar, o.reason);
        break;
      }
      ++done;
    }
    left += feature_polar_sectors(m, f, v);
  }
  run.report.operations[RepairOp::feature_polar] += done;
  if (done) now = check_meshability(m, f, table);
  return done;
}

// On a feature surface, curve or the boundary: the vertices step (3) queues (7.4.1).
std::vector<char> feature_vertices(const TetMesh& m) {
  std::vector<char> on = feature_curve_vertices(m);
  for (int v = 0; v < m.num_vertices(); ++v) on[v] = on[v] || m.vertex_boundary[v];
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (on_feature_surface(m, h))
      for (int v : m.half_face_vertices(h)) on[v] = 1;
  return on;
}

// Step (3): non-meshable vertices other than zipper nodes. Off features in id order (the thesis
// takes a random order); on features through a queue, fewer incident singular edges first, with
// the neighbours a repair invalidates (Fig. 7.15) pushed back, each vertex tried at most twice.
// Each vertex: detach an arc, else (at a boundary vertex) move a touching arc or an arc with no
// partner off it, else detach a zipper node (arcs take priority, 7.3.3).
int decompose_nodes(const TetMesh& m, OctField& f, const SignatureTable& table, const Meshability& now, CorrectionRun& run) {
  std::vector<char> zipper(m.num_vertices(), 0);
  for (const FieldNode& n : now.graph.nodes) zipper[n.vertex] = n.cls == NodeClass::zipper;
  std::vector<int> singular(m.num_vertices(), 0);
  for (int e = 0; e < m.num_edges(); ++e)
    if (now.graph.types[e].kind != EdgeKind::regular) ++singular[m.edges[e][0]], ++singular[m.edges[e][1]];
  const std::vector<char> on_feature = feature_vertices(m);
  DecompositionOptions d;
  d.max_candidates = run.options.decompose_candidates;
  int done = 0;
  auto repair = [&](int v) -> RepairOutcome {
    const RepairOutcome arc = detach_singular_arc(m, f, v, table, d);
    if (arc.repaired) {
      ++run.report.operations[RepairOp::decompose];
      return arc;
    }
    // At a boundary vertex: a touching arc or an arc with no partner, moved off it across a disk
    // in its link (Fig. 7.10).
    if (run.options.boundary_arcs && m.vertex_boundary[v]) {
      const RepairOutcome end = detach_boundary_arc(m, f, v, table);
      if (end.repaired) {
        ++run.report.operations[RepairOp::boundary_arc];
        return end;
      }
      run.failed(RepairAttempt::boundary_arc, end.reason);
    }
    const RepairOutcome zip = detach_zipper_node(m, f, v, table, d);
    if (zip.repaired) {
      ++run.report.operations[RepairOp::detach_zipper];
      return zip;
    }
    run.failed(RepairAttempt::decompose, arc.reason);
    return zip;
  };
  std::set<std::pair<int, int>> queue;  // (incident singular edges, vertex)
  std::vector<int> attempts(m.num_vertices(), 0);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (now.vertex_ok[v] || zipper[v] || singular[v] == 0) continue;
    if (on_feature[v]) {
      queue.insert({singular[v], v});
      continue;
    }
    done += repair(v).repaired;
  }
  while (!queue.empty()) {
    const int v = queue.begin()->second;
    queue.erase(queue.begin());
    ++attempts[v];
    const LocalCounts c = local_counts(m, f, {v}, table);
    if (c.other() == 0) continue;  // repaired meanwhile, or now a zipper node (step 5)
    const RepairOutcome o = repair(v);
    if (!o.repaired) continue;
    ++done;
    for (int e : o.changed_edges)
      for (int w : m.edges[e]) {
        if (!on_feature[w] || attempts[w] >= 2 || local_counts(m, f, {w}, table).other() == 0) continue;
        queue.insert({singular[w], w});
      }
  }
  return done;
}

// Step (4): constrained polar sectors at vertices on feature curves, type 1 first (its repair
// may create type 2 ones, 7.4.1), then types 2 and 3. Returns the repairs; `left` the sectors left.
int constrained_sectors(const TetMesh& m, OctField& f, const SignatureTable& table, CorrectionRun& run, int& left) {
  left = 0;
  const std::vector<char> on_curve = feature_curve_vertices(m);
  int done = 0;
  for (int type = 1; type <= 3; ++type)
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (!on_curve[v]) continue;
      const std::vector<ConstrainedSector> c = constrained_polar_sectors(m, f, v);
      if (c.empty() || c.front().type != type) continue;
      const RepairOutcome o = repair_constrained_polar(m, f, v, table);
      if (o.repaired) {
        ++done;
        ++run.report.operations[RepairOp::constrained_polar];
      } else {
        run.failed(RepairAttempt::constrained_polar, o.reason);
      }
    }
  for (int v = 0; v < m.num_vertices(); ++v)
    if (on_curve[v]) left += static_cast<int>(constrained_polar_sectors(m, f, v).size());
  return done;
}

// Step (5): zipper nodes, the ones 7.4.1 selects first (zipper_selection.h), then, unless asked
// not to, the others (7.4.2, which would remove them by relocation, is not implemented).
// Strategies: S2 unzipping (primary in the thesis), S1 zipping, then S3 polar-sector repair if
// enabled. A node is skipped when an earlier repair this round changed an edge at it (its arcs
// in the graph are then out of date).
int zipper_nodes(const TetMesh& m, OctField& f, const SignatureTable& table, const Meshability& now, CorrectionRun& run) {
  std::vector<char> touched(m.num_vertices(), 0);
  const ZipperSelection sel = select_zipper_nodes(now.graph);
  std::vector<int> order = sel.selected;
  if (run.options.all_zipper_nodes) order.insert(order.end(), sel.rest.begin(), sel.rest.end());
  int done = 0;
  for (int p : order) {
    if (touched[p]) continue;
    RepairOutcome o = unzip_zipper_node(m, f, now.graph, p, table);
    RepairOp op = RepairOp::unzip;
    if (!o.repaired) {
      const RepairOutcome z = zip_zipper_node(m, f, now.graph, p);
      if (z.repaired) o = z, op = RepairOp::zip;
    }
    if (!o.repaired && run.options.polar_sector_repair) {
      const RepairOutcome s3 = open_zipper_sector(m, f, p, table);
      if (s3.repaired) o = s3, op = RepairOp::polar_sector;
    }
    if (!o.repaired) {
      run.failed(RepairAttempt::zipper, o.reason);
      continue;
    }
    ++done;
    ++run.report.operations[op];
    for (int e : o.changed_edges) touched[m.edges[e][0]] = touched[m.edges[e][1]] = 1;
  }
  return done;
}

// Step (0) (arc_tightening.h), run first and, if asked, once more after the rounds; the report
// adds up the twists and rounds, potential_before is the first run's, potential_after the last's.
void tighten(const TetMesh& m, OctField& f, const SignatureTable& table, Meshability& now, CorrectionRun& run, RepairStep step) {
  TighteningOptions to = run.options.tightening;
  if (!to.progress) to.progress = run.options.progress;
  const TighteningReport t = tighten_arcs(m, f, table, to);
  TighteningReport& total = run.report.tightening;
  if (total.sweeps + total.anneals == 0) total.potential_before = t.potential_before;
  total.potential_after = t.potential_after;
  total.twists += t.twists, total.sweeps += t.sweeps, total.anneals += t.anneals, total.proposals += t.proposals;
  run.report.operations[RepairOp::tighten] += t.twists;
  now = check_meshability(m, f, table);
  run.record(step, t.twists, now.counts.non_meshable_edges + now.counts.non_meshable_vertices, now);
  run.say(std::string(repair_step_name(step)) + ": " + std::to_string(t.twists) + " disk twists in " +
          std::to_string(t.sweeps) + " greedy sweeps and " + std::to_string(t.anneals) +
          " annealing rounds tighten arcs, potential " + std::to_string(t.potential_before) + " -> " +
          std::to_string(t.potential_after) + "; " + meshability_counts_line(now.counts));
}

// Algorithm 5, one sweep at a time: a sweep that moves no frame is a fixed point, so the sweeps
// after it are not run and the count is of the sweeps that changed the field.
int smooth(const TetMesh& m, OctField& f, int sweeps) {
  int done = 0;
  for (; done < sweeps; ++done) {
    const std::vector<Quat> before = f.frames;
    smooth_frames_fixed_matchings(m, f, 1);
    if (f.frames == before) break;
  }
  return done;
}

// AlignSingularGraphToFrameField (7.4.3) up to `calls` times, stopping once the field is locally
// meshable (Algorithm 7, lines 3-7; in Algorithm 6 too, where there is then nothing to align for)
// or a call left as many defects as before;
// returns the vertex moves, splits and swaps. The check is read again after each call: unguarded
// moves (graph_guard.h) may flip an edge's index sign, as in the thesis.
int align(TetMesh& m, OctField& f, const SignatureTable& table, Meshability& now, CorrectionRun& run, int calls) {
  int moves = 0;
  for (int c = 0; c < calls; ++c) {
    const int left = now.counts.non_meshable_edges + now.counts.non_meshable_vertices;
    if (left == 0) break;
    const AlignReport a = align_singular_graph(m, f, table, now, run.options.align);
    run.report.align.add(a);
    const int done = a.relocation_moves + a.improvement_moves + a.splits + a.flips;
    moves += done;
    now = check_meshability(m, f, table);
    // Unguarded descents always find some move: the next call is made only when this one
    // lowered what is left (not the thesis's rule, which runs N_inner calls; for time).
    if (done == 0 || now.counts.non_meshable_edges + now.counts.non_meshable_vertices >= left) break;
  }
  run.record(RepairStep::align, moves, now.counts.non_meshable_edges + now.counts.non_meshable_vertices, now);
  run.say("round " + std::to_string(run.report.rounds) + " 7.4.2: " + std::to_string(moves) +
          " vertex moves, edge splits and swaps (relocation and mesh improvement), scaled Jacobian min " +
          std::to_string(run.report.align.quality_after.min_scaled_jacobian) + " mean " +
          std::to_string(run.report.align.quality_after.mean_scaled_jacobian) + "; " + meshability_counts_line(now.counts));
  return moves;
}

}  // namespace

const char* repair_method_name(RepairMethod m) {
  switch (m) {
    case RepairMethod::full: return "full";
    case RepairMethod::thesis: return "thesis";
    case RepairMethod::llx12: return "llx12";
    case RepairMethod::jhw14: return "jhw14";
  }
  return "?";
}

void CorrectionOptions::use_two_stage() {
  align = thesis_align_options();
  first_stage_rounds = 2;
  inner_aligns = 6;
}

CorrectionOptions method_options(RepairMethod method) {
  CorrectionOptions o;
  if (method == RepairMethod::full) return o;
  o.tighten = false;
  if (method == RepairMethod::thesis) {
    o.use_two_stage();
    return o;
  }
  // The baselines: step (1) reduced to one operation on compound edges, no later step.
  o.collapse = method == RepairMethod::llx12;
  o.splits = method == RepairMethod::jhw14 ? EdgeSplits::compound : EdgeSplits::none;
  o.split_wedges = false;
  o.feature_polar = false;
  o.decompose_candidates = 0;
  o.constrained_polar = false;
  o.zipper_nodes = false;
  return o;
}

CorrectionReport correct_field(TetMesh& m, OctField& f, const SignatureTable& table,
                               const CorrectionOptions& options) {
  CorrectionReport r;
  CorrectionRun run{r, options};
  Meshability now = check_meshability(m, f, table);
  r.before = now.counts;
  r.before_categories = defect_categories(m, f, now);
  r.hopf_poincare_before = now.hopf_poincare;
  run.say("before: " + meshability_counts_line(r.before));
  if (options.tighten) tighten(m, f, table, now, run, RepairStep::tighten);
  // Step (3) is the costly one: it is skipped in a round when nothing changed the field since it
  // last ran and repaired nothing (it would fail again, identically).
  bool decompose_stale = true;
  bool first_stage = options.align.enabled() && options.first_stage_rounds > 0;
  for (r.rounds = 0; r.rounds < options.max_rounds;) {
    ++r.rounds;
    if (first_stage && r.rounds > options.first_stage_rounds) first_stage = false;
    r.first_stage_rounds += first_stage;
    const std::string round = "round " + std::to_string(r.rounds) + " ";
    const int collapsed = options.collapse ? collapse_compound_edges(m, f, table, now, run) : 0;
    const int wedge_splits = options.split_wedges ? split_single_tet_wedges(m, f, table, now, run) : 0;
    const int split = meshable_edges(m, f, now, run);
    if (split) now = check_meshability(m, f, table);
    run.record(RepairStep::edges, collapsed + wedge_splits + split,
               now.counts.non_meshable_edges + now.counts.non_meshable_vertices, now);
    run.say(round + "step (1): " + std::to_string(collapsed) + " compound edges collapsed, " +
            std::to_string(wedge_splits) + " single-tetrahedron wedges split, " + std::to_string(split) +
            " edges split or polar wedges opened");
    int polar = 0;
    if (options.feature_polar) {
      int polar_left = 0;
      polar = feature_polar(m, f, table, now, run, polar_left);
      run.record(RepairStep::feature_polar, polar, polar_left, now);
      run.say(round + "step (2): " + std::to_string(polar) + " feature-feature polar sectors opened, " +
              std::to_string(polar_left) + " left");
    }
    if (collapsed + wedge_splits + split + polar > 0) decompose_stale = true;
    int decomposed = 0;
    if (options.decompose_candidates > 0) {
      decomposed = decompose_stale ? decompose_nodes(m, f, table, now, run) : 0;
      decompose_stale = decomposed > 0;
      if (decomposed) now = check_meshability(m, f, table);
      const int others_left = now.counts.non_meshable_vertices - now.counts.zipper_nodes;
      run.record(RepairStep::decompose, decomposed, others_left, now);
      run.say(round + "step (3): " + std::to_string(decomposed) + " arcs or zipper nodes detached from nodes, " +
              std::to_string(others_left) + " non-meshable vertices other than zipper nodes left");
    }
    int opened = 0;
    if (options.constrained_polar) {
      int left = 0;
      opened = constrained_sectors(m, f, table, run, left);
      if (opened) now = check_meshability(m, f, table);
      r.constrained_polar_left = left;
      run.record(RepairStep::constrained_polar, opened, left, now);
      run.say(round + "step (4): " + std::to_string(opened) + " constrained polar sectors repaired, " +
              std::to_string(left) + " left");
    }
    int zipped = 0;
    if (options.zipper_nodes && !first_stage) {
      zipped = zipper_nodes(m, f, table, now, run);
      if (zipped) now = check_meshability(m, f, table);
      run.record(RepairStep::zipper, zipped, now.counts.non_meshable_edges + now.counts.non_meshable_vertices, now);
      run.say(round + "step (5): " + std::to_string(zipped) + " zipper nodes repaired");
    }
    if (opened + zipped > 0) decompose_stale = true;
    const int moved = options.align.enabled() ? align(m, f, table, now, run, first_stage ? 1 : options.inner_aligns) : 0;
    if (moved > 0) decompose_stale = true;  // the cones of step (3) read positions
    if (collapsed + split + polar + decomposed + opened + zipped > 0) continue;
    if (!first_stage) break;
    first_stage = false;  // Algorithm 6 has nothing left to repair: on to Algorithm 7
  }
  if (options.tighten && options.tighten_after && now.counts.non_meshable_vertices + now.counts.non_meshable_edges > 0)
    tighten(m, f, table, now, run, RepairStep::tighten_again);
  if (options.smoothing_iterations > 0) {
    const int sweeps = smooth(m, f, options.smoothing_iterations);
    r.operations[RepairOp::smoothing_sweeps] = sweeps;
    now = check_meshability(m, f, table);
    run.record(RepairStep::smoothing, sweeps, now.counts.non_meshable_edges + now.counts.non_meshable_vertices, now);
    run.say("Algorithm 5: " + std::to_string(sweeps) + " sweeps");
  }
  r.after = now.counts;
  run.say("after: " + meshability_counts_line(r.after));
  return r;
}

}  // namespace hexable
