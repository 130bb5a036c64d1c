// `hexable repair FILE`: the frame field correction of thesis 7.4.1 (core/repair/
// correction_driver.h) on a tet mesh with a field from the file or a seeded random one; counts
// of non-meshable elements before and after, the operations done, the time. Progress on stderr.
// `--method` picks the method compared in thesis 7.6.1 (method_options, docs/repair.md).
// Step (1) edits the mesh (collapses, splits), so `-o` writes the edited mesh with its field:
// frames and matchings (core/field/field_io.h), the frames recomputed for the final matchings
// after --frame-rounds of repairs from recomputed frames (thesis 5.1.4, reframed_repair.h; unless
// --keep-frames); `after` is the check of the field as written.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/field_hopf_poincare.h"
#include "core/field/field_io.h"
#include "core/field/frames/field_frames.h"
#include "core/field/frames/forced_disagreements.h"
#include "core/field/frames/frame_report_json.h"
#include "core/field/random_field.h"
#include "core/field/sh/aligned_field.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/correction_driver.h"
#include "core/repair/reframed_repair.h"
#include "core/repair/defect_categories.h"
#include "core/repair/geometric/tet_quality.h"
#include "core/repair/io/meshability_json.h"
#include "tools/one_ring_report.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"
#include "tools/qtn_out.h"
#include "tools/table_bounds.h"

namespace {

struct Options {
  std::string file, out, qtn_out, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
  std::uint64_t random = 0, smooth = 0;
  int anneal = hexable::TighteningOptions{}.anneal_sweeps;
  std::uint64_t anneal_seed = 1;
  int rounds = 4, smoothing = 0, decompose = 4, frame_rounds = 4, follow_sweeps = 0;
  int relocate = -1, improve = -1, improve_rings = 2, two_stage = -1, inner = -1;  // -1: the method's
  bool one_ring = false;
  std::string vertices = "singular";
  bool json = false, quiet = false, aligned = false, no_tighten = false, polar_sector_repair = false, selected_zippers = false;
  bool keep_frames = false, no_boundary_arcs = false, no_graph_guard = false, graph_guard = false, mesh_edits = false,
       no_mesh_edits = false, with_geometric = false, with_tighten = false;
  int max_splits = hexable::AlignOptions{}.max_splits;
  double min_quality = -1;  // -1: the method's
  std::string method = "full";
  bool decompose_given = false;
  hexable::cli::TableBoundOptions wider;
};

// The frames to write: the frames for the final matchings of thesis 5.1.4, with repair rounds
// from those frames until their check is clean (core/repair/reframed_repair.h), unless
// --keep-frames keeps the repair's own. `after` is the check of the frames written,
// `after_repair_frames` that of the kept field with the repair's own frames.
struct FrameChoice {
  hexable::CorrectionReport report;
  hexable::FixedFrameStats stats;
  hexable::FieldFrameInputs inputs;
  int disagreeing_repair = 0;
  hexable::MeshabilityCounts repair_counts;
  hexable::Meshability written;        // the check of the frames written
  hexable::FrameAgreement agreement;   // of the frames written
  std::vector<hexable::MeshabilityCounts> rounds;  // the check of each round's recomputed frames
  int kept_round = 0;
  bool use_refit = false;
};

FrameChoice repair_and_frame(hexable::TetMesh& m, hexable::OctField& f, const hexable::SignatureTable& table,
                             const hexable::CorrectionOptions& opt, bool recompute, int frame_rounds) {
  using namespace hexable;
  FrameChoice c;
  if (!recompute) {
    c.report = correct_field(m, f, table, opt);
    compact_unused_vertices(m);
    c.written = check_meshability(m, f, table);
    c.repair_counts = c.written.counts;
    c.disagreeing_repair = frame_disagreements(m, f);
    c.agreement = frame_agreement(m, f);
    return c;
  }
  ReframedRepair r = correct_field_reframed(m, f, table, opt, frame_rounds);
  c.report = std::move(r.report);
  c.stats = r.stats;
  c.inputs = std::move(r.inputs);
  c.disagreeing_repair = r.disagreeing_repair_frames;
  c.repair_counts = r.after_repair_frames;
  c.written = std::move(r.written);
  c.rounds = std::move(r.rounds);
  c.kept_round = r.kept_round;
  c.agreement = frame_agreement(m, f);
  c.use_refit = true;
  return c;
}

nlohmann::ordered_json tet_quality_json(const hexable::TetQuality& q) {
  return {{"min_scaled_jacobian", q.min_scaled_jacobian}, {"mean_scaled_jacobian", q.mean_scaled_jacobian},
          {"inverted", q.inverted}};
}

// What 7.4.2 did (core/repair/geometric/): the options, the moves, the energies and qualities.
nlohmann::ordered_json align_report_json(const hexable::CorrectionOptions& opt, const hexable::CorrectionReport& r) {
  const hexable::AlignReport& a = r.align;
  nlohmann::ordered_json e_before, e_after;
  const char* names[] = {"alignment", "shrink", "curvature", "deformation", "repulsion"};
  for (int k = 0; k < 5; ++k) e_before[names[k]] = a.energy_before[k], e_after[names[k]] = a.energy_after[k];
  return {{"enabled", opt.align.enabled()},
          {"relocation_sweeps_per_call", opt.align.relocation_sweeps},
          {"improvement_sweeps_per_call", opt.align.improvement_sweeps},
          {"rings", opt.align.rings},
          {"graph_guard", opt.align.guard},
          {"first_stage_rounds", opt.first_stage_rounds},
          {"first_stage_rounds_run", r.first_stage_rounds},
          {"inner", opt.inner_aligns},
          {"calls", a.calls},
          {"relocation_sweeps", a.relocation_sweeps},
          {"relocation_moves", a.relocation_moves},
          {"improvement_sweeps", a.improvement_sweeps},
          {"improvement_moves", a.improvement_moves},
          {"mesh_edits", opt.align.mesh_edits},
          {"splits", a.splits},
          {"flips", a.flips},
          {"repulsion_vertices", a.repulsion_vertices},
          {"singular_vertices", a.singular_vertices},
          {"movable_singular_vertices", a.movable_singular},
          {"energy_before", e_before},
          {"energy_after", e_after},
          {"distortion_before", a.distortion_before},
          {"distortion_after", a.distortion_after}};
}

// 7.4.2 and the two-stage scheme: the method's (method_options), changed by the options given.
void set_geometric_options(const Options& o, hexable::CorrectionOptions& opt) {
  if (o.with_geometric) opt.use_two_stage();
  if (o.relocate >= 0) opt.align.relocation_sweeps = o.relocate;
  if (o.improve >= 0) opt.align.improvement_sweeps = o.improve;
  opt.align.rings = o.improve_rings;
  if (o.no_graph_guard) opt.align.guard = false;
  if (o.graph_guard) opt.align.guard = true;
  if (o.mesh_edits) opt.align.mesh_edits = true;
  if (o.no_mesh_edits) opt.align.mesh_edits = false;
  opt.align.max_splits = o.max_splits;
  if (o.min_quality >= 0) opt.align.weights.min_quality = o.min_quality;
  if (o.two_stage >= 0) opt.first_stage_rounds = o.two_stage;
  if (o.inner >= 0) opt.inner_aligns = o.inner;
  if (opt.first_stage_rounds == 0 && o.inner < 0) opt.inner_aligns = 1;
  if (o.with_tighten) opt.tighten = true;
}

void run(const Options& o) {
  using namespace hexable;
  if ((o.random != 0) + (o.smooth != 0) + o.aligned > 1)
    throw Error("--random, --smooth-random and --aligned exclude each other");
  if (o.rounds < 1) throw Error("--rounds must be at least 1");
  if (o.smoothing < 0) throw Error("--smoothing must not be negative");
  if (o.decompose < 0) throw Error("--decompose-candidates must not be negative");
  if (o.relocate < -1 || o.improve < -1 || o.two_stage < -1 || o.inner == 0 || o.inner < -1)
    throw Error("--relocate, --improve and --two-stage must not be negative, --inner at least 1");
  cli::OutputPlan().input(o.file).output(o.out, "-o").output(o.qtn_out, "--qtn-out").check();
  FieldFile in = cli::read_field_of(o.file, "repair");
  const int tets_input = in.mesh.num_tets();
  const bool random = o.random || o.smooth;
  OctField f;
  if (random) {
    f = field_from_frames(in.mesh, o.random ? uniform_random_frames(in.mesh.num_tets(), o.random)
                                            : smooth_random_frames(in.mesh, o.smooth));
    if (!o.quiet)
      std::fprintf(stderr, "hexable repair: %s random field, seed %llu\n", o.random ? "uniform" : "smooth",
                   static_cast<unsigned long long>(o.random ? o.random : o.smooth));
  } else if (o.aligned) {
    sh::AlignedOptions ao;
    if (!o.quiet) ao.smooth.progress = [](const std::string& s) { std::fprintf(stderr, "hexable repair: aligned field: %s\n", s.c_str()); };
    sh::AlignedField a = sh::aligned_field(in.mesh, ao);
    in.mesh = std::move(a.mesh);
    f = std::move(a.field);
  } else if (in.frames.empty()) {
    throw Error(o.file + ": no 'frame' cell array; give --random SEED, --smooth-random SEED or --aligned");
  } else {
    f = in.field(o.file);  // a repaired file's matchings are its field
  }
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  // --no-tighten turns `full` into `thesis` (docs/repair.md, "Methods"); the report names what ran.
  RepairMethod chosen = RepairMethod::full;
  for (RepairMethod m : {RepairMethod::full, RepairMethod::thesis, RepairMethod::llx12, RepairMethod::jhw14})
    if (o.method == repair_method_name(m)) chosen = m;
  const RepairMethod method = o.no_tighten && chosen == RepairMethod::full ? RepairMethod::thesis : chosen;
  CorrectionOptions opt = method_options(method);
  opt.max_rounds = o.rounds;
  opt.smoothing_iterations = o.smoothing;
  if (o.decompose_given) opt.decompose_candidates = o.decompose;  // else the method's (0 for the baselines)
  opt.polar_sector_repair = o.polar_sector_repair;
  opt.boundary_arcs = opt.boundary_arcs && !o.no_boundary_arcs;
  opt.all_zipper_nodes = !o.selected_zippers;
  opt.tighten = opt.tighten && !o.no_tighten;
  opt.tightening.anneal_sweeps = o.anneal;
  opt.tightening.seed = o.anneal_seed;
  opt.tightening.follow_sweeps = o.keep_frames ? 0 : o.follow_sweeps;
  set_geometric_options(o, opt);
  if (opt.first_stage_rounds > 0 && !opt.align.enabled())
    throw Error("--two-stage needs --relocate, --improve or --mesh-edits (or --method thesis)");
  if (!o.quiet) opt.progress = [](const std::string& s) { std::fprintf(stderr, "hexable repair: %s\n", s.c_str()); };
  const int tets_before = in.mesh.num_tets();
  const SignatureTable table = load_signature_tables(o.vertex_types);
  const TetQuality quality_before = tet_quality(in.mesh);
  const auto t0 = std::chrono::steady_clock::now();
  // The field as written: unused vertices (left by collapses) dropped, which keeps tetrahedra and
  // half-faces, then frames that derive the repaired matchings where they can (5.1.4).
  const FrameChoice frames = repair_and_frame(in.mesh, f, table, opt, !o.keep_frames, o.frame_rounds);
  const CorrectionReport& r = frames.report;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  validate(in.mesh);
  validate(in.mesh, f);
  if (!o.quiet && !o.keep_frames) {
    std::string rounds;
    for (const MeshabilityCounts& c : frames.rounds)
      rounds += (rounds.empty() ? "" : ", ") + std::to_string(c.non_meshable_edges + c.non_meshable_vertices);
    std::fprintf(stderr,
                 "hexable repair: frames for the final matchings (5.1.4), %zu round%s (non-meshable edges plus "
                 "vertices with the recomputed frames: %s), round %d kept: %zu of %d interior faces disagree (%d with "
                 "the repair's frames)\n",
                 frames.rounds.size(), frames.rounds.size() == 1 ? "" : "s", rounds.c_str(), frames.kept_round + 1,
                 frames.agreement.disagreeing_faces.size(), frames.agreement.interior_faces, frames.disagreeing_repair);
  }
  // The driver's "after" line read the repair's frames; with frames that realize the matchings the
  // check may read otherwise (docs/fields.md, "What the check reads from the frames").
  const MeshabilityCounts& after = frames.written.counts;
  if (!o.quiet && frames.use_refit && after != frames.repair_counts)
    std::fprintf(stderr, "hexable repair: the check with the frames written: %s (with the repair's frames: %s)\n",
                 meshability_counts_line(after).c_str(), meshability_counts_line(frames.repair_counts).c_str());
  if (!o.out.empty()) cli::write_output(o.out, write_field_vtk(in.mesh, f), {o.file});
  if (!o.qtn_out.empty()) cli::write_output(o.qtn_out, write_qtn(f.frames), {o.file});
  nlohmann::ordered_json ops = nlohmann::ordered_json::object(), fails = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.operations.size(); ++i) ops[repair_op_name(r.operations.key(i))] = r.operations.n[i];
  for (std::size_t i = 0; i < r.failures.size(); ++i)
    if (r.failures.n[i]) fails[repair_attempt_name(r.failures.key(i))] = r.failures.n[i];
  nlohmann::ordered_json j = cli::report_head("repair");
  j.update(nlohmann::ordered_json{{"file", o.file},
                                  {"input_tetrahedra", tets_input},
                                  {"tetrahedra", tets_before},
                                  {"tetrahedra_after", in.mesh.num_tets()}});
  if (random) {
    j["frames"] = o.random ? "random" : "smooth-random";
    j["seed"] = o.random ? o.random : o.smooth;
  } else {
    j["frames"] = o.aligned ? "aligned" : "file";
  }
  j["method"] = repair_method_name(method);
  j["matchings"] = !random && !o.aligned && !in.matching.empty() ? "file" : "frames";
  j["tightening"] = {{"enabled", opt.tighten},
                     {"seed", opt.tightening.seed},
                     {"first_round_sweeps", opt.tightening.anneal_sweeps},
                     {"anneal_rounds", r.tightening.anneals},
                     {"twists", r.tightening.twists},
                     {"proposals", r.tightening.proposals},
                     {"potential_before", r.tightening.potential_before},
                     {"potential_after", r.tightening.potential_after}};
  j["geometric"] = align_report_json(opt, r);
  j["tet_quality"] = {{"before", tet_quality_json(quality_before)}, {"after", tet_quality_json(tet_quality(in.mesh))}};
  j["before"] = meshability_counts_json(r.before);
  j["before"]["hopf_poincare"] = hopf_poincare_json(r.hopf_poincare_before);
  j["after"] = meshability_counts_json(after);
  j["after"]["hopf_poincare"] = hopf_poincare_json(frames.written.hopf_poincare);
  j["before_categories"] = defect_categories_json(r.before_categories);
  j["after_categories"] = defect_categories_json(defect_categories(in.mesh, f, frames.written));
  j["after_repair_frames"] = meshability_counts_json(frames.repair_counts);
  nlohmann::ordered_json rounds_json = nlohmann::ordered_json::array();
  for (const MeshabilityCounts& c : frames.rounds) rounds_json.push_back(meshability_counts_json(c));
  j["frames_after"] = {{"recomputed", !o.keep_frames},
                       {"written", frames.use_refit ? "recomputed" : "repair"},
                       {"interior_faces", frames.agreement.interior_faces},
                       {"disagreeing_repair_frames", frames.disagreeing_repair},
                       {"disagreeing_recomputed_frames", frames.use_refit ? nlohmann::ordered_json(frames.agreement.disagreeing_faces.size()) : nlohmann::ordered_json()},
                       {"disagreeing_written", frames.agreement.disagreeing_faces.size()},
                       {"after_recomputed_frames", o.keep_frames ? nlohmann::ordered_json() : meshability_counts_json(after)},
                       {"rounds", rounds_json},
                       {"kept_round", frames.use_refit ? nlohmann::ordered_json(frames.kept_round + 1) : nlohmann::ordered_json()},
                       {"aligned_edge_tets", frames.inputs.aligned_edge_tets},
                       {"aligned_normal_tets", frames.inputs.aligned_normal_tets},
                       {"energy", frames.stats.energy},
                       {"report", frame_report_json(frames.agreement, frames.stats,
                                                    forced_disagreements(in.mesh, f.matching, frames.inputs.constraints))}};
  j["operations"] = ops;
  j["failures"] = fails;
  j["failure_examples"] = r.first_reasons;
  j["rounds"] = r.rounds;
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const StepRecord& s : r.steps)
    steps.push_back({{"round", s.round}, {"step", repair_step_name(s.step)}, {"repaired", s.repaired},
                     {"left", s.left}, {"after", meshability_counts_json(s.after)}});
  j["steps"] = steps;
  j["seconds"] = seconds;
  // The one-ring test as the final vertex test, beside the table verdict of `after`.
  std::vector<signed char> ring;
  if (o.one_ring) j["one_ring"] = cli::one_ring_report(in.mesh, f, frames.written, o.vertices, &ring);
  // The written field's nodes against a larger table too (the repair itself uses the standard one).
  if (o.wider.asked()) j["node_tables"] = cli::node_tables_report(in.mesh, f, frames.written.graph, table, o.wider, ring);
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s: %d tetrahedra", o.file.c_str(), tets_input);
  if (tets_before != tets_input)
    std::printf(", %d after the smooth field's splits (no tetrahedron with two feature faces)", tets_before);
  std::printf(", %d after the repair, %d round%s of steps (1)-(5), %.2f s\n", in.mesh.num_tets(), r.rounds,
              r.rounds == 1 ? "" : "s", seconds);
  for (const char* side : {"before", "after"})
    std::printf("  %-6s %d non-meshable edges, %d non-meshable vertices, %d zipper nodes, %d compound edges\n", side,
                j[side]["non_meshable_edges"].get<int>(), j[side]["non_meshable_vertices"].get<int>(),
                j[side]["zipper_nodes"].get<int>(), j[side]["compound_edges"].get<int>());
  if (o.one_ring)
    std::printf("  one-ring test (%s vertices): %d tested, %d passed, %d failed; the table verdict meshable and the "
                "one-ring failed at %d\n", o.vertices.c_str(), j["one_ring"]["tested"].get<int>(),
                j["one_ring"]["passed"].get<int>(), j["one_ring"]["failed"].get<int>(),
                j["one_ring"]["verdicts"]["table_only"].get<int>());
  if (o.wider.asked()) cli::print_node_tables(j["node_tables"]);
  std::printf("  operations:");
  for (const auto& [k, v] : ops.items()) std::printf(" %s %d", k.c_str(), v.get<int>());
  std::printf("\n");
}

}  // namespace

HEXABLE_COMMAND(repair, "Frame field correction toward a locally meshable field (thesis 7.4.1)") {
  auto o = std::make_shared<Options>();
  sub.add_option("FILE", o->file, "Tet mesh (.vtk, .vtu, .mesh, .msh, .ovm), with a 'frame' array unless a random field is asked")
      ->required();
  auto* r = sub.add_option("--random", o->random, "Independent uniform random frame per tetrahedron (seed)")
                ->check(hexable::cli::seed_check());
  auto* s = sub.add_option("--smooth-random", o->smooth, "Smooth random field, low-frequency rotations (seed)")
                ->check(hexable::cli::seed_check());
  auto* a = sub.add_flag("--aligned", o->aligned,
                         "Smooth feature-aligned field ([RSL16], as `hexable smooth`; splits tetrahedra with two feature faces)");
  r->excludes(s)->excludes(a);
  s->excludes(a);
  sub.add_option("--method", o->method,
                 "One of full, thesis, llx12, jhw14 (docs/repair.md, \"Methods\"). full: step (0) then steps (1)-(5) "
                 "(the default); thesis: steps (1)-(5) with 7.4.2 between and after them in the two-stage scheme of "
                 "7.4.3 (= --no-tighten); llx12: collapse of compound edges only; jhw14: split of compound edges only")
      ->check(hexable::cli::choice_check({"full", "thesis", "llx12", "jhw14"}));
  hexable::cli::add_output_option(sub, o->out,
                                  "Write the repaired mesh and field (frames, matchings, feature cells) as legacy VTK");
  hexable::cli::add_qtn_out_option(sub, o->qtn_out);
  sub.add_option("--rounds", o->rounds, "Maximum rounds of steps (1)-(5) (default 4)");
  sub.add_option("--smoothing", o->smoothing, "Algorithm 5 sweeps after the topological steps (default 0)");
  auto* decompose = sub.add_option("--decompose-candidates", o->decompose,
                                   "Step (3): arc detachments tried per non-meshable vertex, 0 skips it (default 4)");
  hexable::cli::add_vertex_types_option(sub, o->vertex_types);
  sub.add_flag("--polar-sector-repair", o->polar_sector_repair,
               "Step (5): try S3 (polar-sector repair) when S2 and S1 fail; it adds two zipper nodes");
  sub.add_flag("--no-boundary-arcs", o->no_boundary_arcs,
               "Step (3): do not move touching arcs or arcs with no partner off boundary vertices (thesis Fig. 7.10)");
  sub.add_flag("--selected-zippers-only", o->selected_zippers,
               "Step (5): only the zipper nodes thesis 7.4.1 selects (odd chains, long arcs), not all");
  sub.add_flag("--keep-frames", o->keep_frames,
               "Keep the repair's frames instead of recomputing frames for the final matchings (thesis 5.1.4)");
  sub.add_option("--frame-rounds", o->frame_rounds,
                 "Recomputations of the frames for the matchings (5.1.4), each not locally meshable one followed by "
                 "a repair from those frames; the best is written (default 4; not with --keep-frames)")
      ->check(CLI::PositiveNumber);
  sub.add_option("--follow-sweeps", o->follow_sweeps,
                 "Step (0): Algorithm 5 sweeps that keep the frames following each kept twist, so that the repair reads "
                 "frames near its matchings (default 0: frames fixed; not with --keep-frames)")
      ->check(CLI::NonNegativeNumber);
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_flag("--one-ring", o->one_ring,
               "Also run the one-ring seamless-map test on the repaired field (docs/meshability.md); both verdicts in the report");
  sub.add_option("--vertices", o->vertices, "Vertices for --one-ring: all, nodes or singular (default)")
      ->check(CLI::IsMember({"all", "nodes", "singular"}));
  hexable::cli::add_table_bound_options(sub, o->wider, hexable::cli::kNodeTablesHelp);
  sub.add_flag("--no-tighten", o->no_tighten,
               "Skip step (0), arc tightening by greedy and annealed disk twists (not in the thesis): run steps "
               "(1)-(5) alone");
  sub.add_option("--anneal", o->anneal, "Step (0): sweeps of the first annealing round (later rounds double)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--anneal-seed", o->anneal_seed, "Step (0): seed of the annealing")
      ->capture_default_str()
      ->check(hexable::cli::seed_check());
  sub.add_flag("--with-tighten", o->with_tighten, "Add step (0), arc tightening, to the method (e.g. to thesis)");
  sub.add_flag("--with-geometric", o->with_geometric,
               "Add 7.4.2 in the two-stage scheme of 7.4.3 to the method, as --method thesis runs it (e.g. to full)");
  sub.add_option("--relocate", o->relocate,
                 "7.4.2: sweeps of singular vertex relocation (E_a + E_s + E_c + E_d + E_r) per call (thesis: 3, else 0)");
  sub.add_option("--improve", o->improve,
                 "7.4.2: sweeps of vertex smoothing in the tet mesh improvement per call (thesis: 2, else 0)");
  sub.add_option("--improve-rings", o->improve_rings,
                 "7.4.2: the mesh improvement works on this ring of the singular vertices, -1 on all (default 2)");
  auto* edits = sub.add_flag("--mesh-edits", o->mesh_edits,
               "7.4.2: the mesh improvement's edge splits and 3-2 swaps around the singularity graph (thesis: on)");
  sub.add_flag("--no-mesh-edits", o->no_mesh_edits, "7.4.2: no edge splits or swaps")->excludes(edits);
  sub.add_option("--min-quality", o->min_quality,
                 "7.4.2: scaled Jacobian below which a relocation step may not take a tetrahedron (thesis: 0.1, else 0)");
  sub.add_option("--max-splits", o->max_splits, "7.4.2: edge splits per alignment call (default 200)")
      ->check(CLI::NonNegativeNumber);
  auto* no_guard = sub.add_flag("--no-graph-guard", o->no_graph_guard,
               "7.4.2: accept vertex moves that change how the check reads an edge or node (as the thesis; thesis's default)");
  sub.add_flag("--graph-guard", o->graph_guard, "7.4.2: refuse vertex moves that change how the check reads an edge or node")
      ->excludes(no_guard);
  sub.add_option("--two-stage", o->two_stage,
                 "7.4.3: first-stage rounds (Algorithm 6, no step (5)) before the second stage (Algorithm 7); 0: one "
                 "alignment per round (thesis: 2, else 0)");
  sub.add_option("--inner", o->inner, "7.4.3: alignments after each second-stage round (N_inner; thesis: 6)");
  sub.add_flag("--quiet", o->quiet, "No progress on stderr");
  sub.callback([o, decompose] {
    o->decompose_given = decompose->count() > 0;
    run(*o);
  });
}
