// `hexable repair FILE`: the frame field correction of thesis 7.4.1 (core/operations/
// correction_driver.h) on a tet mesh with a field from the file or a seeded random one; counts
// of non-meshable elements before and after, the operations done, the time. Progress on stderr.
// Step (1) edits the mesh (collapses, splits), so `-o` writes the edited mesh with its field.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/merge/field_frames.h"
#include "core/mesh/tet_edit.h"
#include "core/operations/correction_driver.h"
#include "core/operations/meshability_json.h"
#include "core/util/error.h"
#include "tools/command.h"

namespace {

struct Options {
  std::string file, out, vertex_types = HEXABLE_DATA_DIR "/vertex_types/interior.json";
  std::uint64_t random = 0, smooth = 0;
  int anneal = hexable::TighteningOptions{}.anneal_sweeps;
  std::uint64_t anneal_seed = 1;
  int rounds = 4, smoothing = 0, decompose = 4;
  bool json = false, quiet = false, no_tighten = false, polar_sector_repair = false, selected_zippers = false;
  bool keep_frames = false;
};

void run(const Options& o) {
  using namespace hexable;
  if (o.random && o.smooth) throw Error("--random and --smooth-random exclude each other");
  if (o.rounds < 1) throw Error("--rounds must be at least 1");
  if (o.smoothing < 0) throw Error("--smoothing must not be negative");
  if (o.decompose < 0) throw Error("--decompose-candidates must not be negative");
  FieldFile in = read_field(o.file);
  const bool random = o.random || o.smooth;
  OctField f;
  if (random) {
    f = field_from_frames(in.mesh, o.random ? uniform_random_frames(in.mesh.num_tets(), o.random)
                                            : smooth_random_frames(in.mesh, o.smooth));
    if (!o.quiet)
      std::fprintf(stderr, "hexable repair: %s random field, seed %llu\n", o.random ? "uniform" : "smooth",
                   static_cast<unsigned long long>(o.random ? o.random : o.smooth));
  } else if (in.frames.empty()) {
    throw Error(o.file + ": no 'frame' cell array; give --random SEED or --smooth-random SEED");
  } else {
    f = in.field(o.file);  // a repaired file's matchings are its field
  }
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  CorrectionOptions opt;
  opt.max_rounds = o.rounds;
  opt.smoothing_iterations = o.smoothing;
  opt.decompose_candidates = o.decompose;
  opt.polar_sector_repair = o.polar_sector_repair;
  opt.all_zipper_nodes = !o.selected_zippers;
  opt.tighten = !o.no_tighten;
  opt.tightening.anneal_sweeps = o.anneal;
  opt.tightening.seed = o.anneal_seed;
  if (!o.quiet) opt.progress = [](const std::string& s) { std::fprintf(stderr, "hexable repair: %s\n", s.c_str()); };
  const int tets_before = in.mesh.num_tets();
  const auto t0 = std::chrono::steady_clock::now();
  const SignatureTable table = load_interior_signatures(o.vertex_types);
  const CorrectionReport r = correct_field(in.mesh, f, table, opt);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  validate(in.mesh);
  validate(in.mesh, f);
  // The field as written: unused vertices (left by collapses) dropped, which keeps tetrahedra and
  // half-faces, then frames that derive the repaired matchings where they can (5.1.4).
  compact_unused_vertices(in.mesh);
  MatchedFrames refit;
  if (!o.keep_frames) {
    refit = frames_for_matchings(in.mesh, f);
    if (!o.quiet)
      std::fprintf(stderr, "hexable repair: frames recomputed for the matchings: %d of %d interior faces disagree (%d before)\n",
                   refit.disagreeing_after, refit.interior_faces, refit.disagreeing_before);
  }
  // The written field's own check, which `hexable check` repeats on the file.
  const MeshabilityCounts after = check_meshability(in.mesh, f, table).counts;
  if (!o.out.empty()) cli::write_output(o.out, write_field_vtk(in.mesh, f), {o.file});
  nlohmann::ordered_json ops = nlohmann::ordered_json::object(), fails = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.operations) ops[k] = v;
  for (const auto& [k, v] : r.failures) fails[k] = v;
  nlohmann::ordered_json j = {{"file", o.file}, {"tetrahedra", tets_before}, {"tetrahedra_after", in.mesh.num_tets()}};
  if (random) {
    j["frames"] = o.random ? "random" : "smooth-random";
    j["seed"] = o.random ? o.random : o.smooth;
  } else {
    j["frames"] = "file";
  }
  j["matchings"] = !random && !in.matching.empty() ? "file" : "frames";
  j["tightening"] = {{"enabled", opt.tighten},
                     {"seed", opt.tightening.seed},
                     {"first_round_sweeps", opt.tightening.anneal_sweeps},
                     {"anneal_rounds", r.tightening.anneals},
                     {"twists", r.tightening.twists},
                     {"proposals", r.tightening.proposals},
                     {"potential_before", r.tightening.potential_before},
                     {"potential_after", r.tightening.potential_after}};
  j["before"] = meshability_counts_json(r.before);
  j["after"] = meshability_counts_json(after);
  j["after_repair_frames"] = meshability_counts_json(r.after);
  j["frames_after"] = {{"recomputed", !o.keep_frames},
                       {"interior_faces", refit.interior_faces},
                       {"disagreeing_before", o.keep_frames ? frame_disagreements(in.mesh, f) : refit.disagreeing_before},
                       {"disagreeing_after", o.keep_frames ? frame_disagreements(in.mesh, f) : refit.disagreeing_after},
                       {"aligned_edge_tets", refit.aligned_edge_tets},
                       {"aligned_normal_tets", refit.aligned_normal_tets},
                       {"energy", refit.energy}};
  j["operations"] = ops;
  j["failures"] = fails;
  j["failure_examples"] = r.first_reasons;
  j["rounds"] = r.rounds;
  j["seconds"] = seconds;
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s: %d tetrahedra (%d after), %d rounds, %.2f s\n", o.file.c_str(), tets_before, in.mesh.num_tets(),
              r.rounds, seconds);
  for (const char* side : {"before", "after"})
    std::printf("  %-6s %d non-meshable edges, %d non-meshable vertices, %d zipper nodes, %d compound edges\n", side,
                j[side]["non_meshable_edges"].get<int>(), j[side]["non_meshable_vertices"].get<int>(),
                j[side]["zipper_nodes"].get<int>(), j[side]["compound_edges"].get<int>());
  std::printf("  operations:");
  for (const auto& [k, v] : r.operations) std::printf(" %s %d", k.c_str(), v);
  std::printf("\n");
}

}  // namespace

HEXABLE_COMMAND(repair, "Frame field correction toward a locally meshable field (thesis 7.4.1)") {
  auto o = std::make_shared<Options>();
  sub.add_option("FILE", o->file, "Tet mesh (.vtk, .mesh, .ovm), with a 'frame' array unless a random field is asked")
      ->required();
  auto* r = sub.add_option("--random", o->random, "Independent uniform random frame per tetrahedron (seed)");
  auto* s = sub.add_option("--smooth-random", o->smooth, "Smooth random field, low-frequency rotations (seed)");
  r->excludes(s);
  sub.add_option("-o,--output", o->out, "Write the repaired mesh and field (frames, matchings, feature cells) as legacy VTK");
  sub.add_option("--rounds", o->rounds, "Maximum rounds of steps (1)-(5) (default 4)");
  sub.add_option("--smoothing", o->smoothing, "Algorithm 5 sweeps after the topological steps (default 0)");
  sub.add_option("--decompose-candidates", o->decompose,
                 "Step (3): arc detachments tried per non-meshable vertex, 0 skips it (default 4)");
  sub.add_option("--vertex-types", o->vertex_types, "Interior vertex type table (JSON)");
  sub.add_flag("--polar-sector-repair", o->polar_sector_repair,
               "Step (5): try S3 (polar-sector repair) when S2 and S1 fail; it adds two zipper nodes");
  sub.add_flag("--selected-zippers-only", o->selected_zippers,
               "Step (5): only the zipper nodes thesis 7.4.1 selects (odd chains, long arcs), not all");
  sub.add_flag("--keep-frames", o->keep_frames,
               "Keep the repair's frames instead of recomputing frames for the final matchings (thesis 5.1.4)");
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_flag("--no-tighten", o->no_tighten,
               "Skip step (0), arc tightening by greedy and annealed disk twists (not in the thesis): run steps "
               "(1)-(5) alone");
  sub.add_option("--anneal", o->anneal, "Step (0): sweeps of the first annealing round (later rounds double)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--anneal-seed", o->anneal_seed, "Step (0): seed of the annealing")->capture_default_str();
  sub.add_flag("--quiet", o->quiet, "No progress on stderr");
  sub.callback([o] { run(*o); });
}
