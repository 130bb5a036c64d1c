#include "core/repair/reframed_repair.h"

#include <algorithm>

#include "core/mesh/tet_edit.h"
#include "core/util/error.h"

namespace hexable {

namespace {

int defects(const MeshabilityCounts& c) { return c.non_meshable_edges + c.non_meshable_vertices; }

// Later driver runs added to the first's report: operations, failures, steps and rounds add up;
// `before` stays the input's.
void add_run(CorrectionReport& total, const CorrectionReport& r) {
  for (std::size_t i = 0; i < OperationCounts::size(); ++i) total.operations.n[i] += r.operations.n[i];
  for (std::size_t i = 0; i < FailureCounts::size(); ++i) total.failures.n[i] += r.failures.n[i];
  total.steps.insert(total.steps.end(), r.steps.begin(), r.steps.end());
  for (const std::string& s : r.first_reasons)
    if (total.first_reasons.size() < 8) total.first_reasons.push_back(s);
  total.rounds += r.rounds;
  total.constrained_polar_left = r.constrained_polar_left;
  TighteningReport& t = total.tightening;
  if (t.sweeps + t.anneals == 0) t.potential_before = r.tightening.potential_before;
  if (r.tightening.sweeps + r.tightening.anneals > 0) t.potential_after = r.tightening.potential_after;
  t.twists += r.tightening.twists, t.sweeps += r.tightening.sweeps, t.anneals += r.tightening.anneals;
  t.proposals += r.tightening.proposals;
}

int operations(const CorrectionReport& r) {
  int n = 0;
  for (int x : r.operations.n) n += x;
  return n;
}

}  // namespace

ReframedRepair correct_field_reframed(TetMesh& m, OctField& f, const SignatureTable& table,
                                      const CorrectionOptions& options, int frame_rounds) {
  if (frame_rounds < 1) throw Error("frame rounds must be at least 1");
  ReframedRepair out;
  out.report = correct_field(m, f, table, options);
  MeshabilityCounts own = out.report.after;
  TetMesh best_mesh;
  OctField best_field;
  for (int round = 0;; ++round) {
    compact_unused_vertices(m);
    const int disagreeing = frame_disagreements(m, f);
    FieldFrameInputs inputs;
    const FixedFrameStats stats = recompute_frames(m, f, {}, &inputs);
    Meshability check = check_meshability(m, f, table);
    out.rounds.push_back(check.counts);
    if (round == 0 || defects(check.counts) < defects(out.written.counts)) {
      out.kept_round = round;
      out.written = std::move(check);
      out.after_repair_frames = own;
      out.disagreeing_repair_frames = disagreeing;
      out.stats = stats;
      out.inputs = std::move(inputs);
      best_mesh = m;
      best_field = f;
    }
    if (defects(out.rounds.back()) == 0 || round + 1 >= frame_rounds) break;
    // Again from the recomputed frames: the driver's readings are now those of a field that
    // realizes its matchings; a run that changes nothing would recompute the same frames.
    const CorrectionReport again = correct_field(m, f, table, options);
    add_run(out.report, again);
    own = again.after;
    if (operations(again) == 0) break;
  }
  m = std::move(best_mesh);
  f = std::move(best_field);
  out.report.after = out.written.counts;
  return out;
}

}  // namespace hexable
