// `hexable param FIELD -o map.vtk [--json]`: the seamless map of a field file on its whole tet
// mesh (thesis 7.5.1; core/param/seamless/): the integrable Jacobian optimisation, the map
// integrated to per-corner coordinates (written to map.vtk, docs/formats.md "Seamless map"),
// the translations of every interior face, and the map's validity (locally injective,
// conforming and aligned, the field's edge indices reproduced). An invalid map is an answer
// (exit 0, "valid": false); bad input is exit 1. Progress per Newton step and per penalty stage
// on stderr.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/param/seamless/map_vtk.h"
#include "core/param/seamless/refined_map.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"

namespace {

struct Options {
  std::string file, out;
  bool json = false, quiet = false;
  hexable::SeamlessMapOptions map;
  hexable::RefinementOptions refine;
};

// SIGXCPU, the soft CPU-time limit (the workflow's job limit, RLIMIT_CPU): during a refined
// attempt the attempt is abandoned at its next Newton step and the map before it stands, so a
// limit reached while refining does not cost the verdict already computed. During the first
// attempt the signal takes its default action (the process ends, as it would without this).
volatile std::sig_atomic_t g_cpu_limit_reached = 0;
extern "C" void on_cpu_limit(int) { g_cpu_limit_reached = 1; }

void stop_at_cpu_limit(bool refining) {
  if (!g_cpu_limit_reached) return;
  if (!refining) {
    std::signal(SIGXCPU, SIG_DFL);
    std::raise(SIGXCPU);
  }
  throw hexable::Error("stopped by the CPU time limit (SIGXCPU)");
}

nlohmann::ordered_json param_report(const std::string& file, int input_tets, const hexable::RefinedMap& r,
                                    double seconds) {
  using namespace hexable;
  const TetMesh& m = r.mesh;
  const SeamlessMap& s = r.map;
  const MapValidity& v = s.validity;
  nlohmann::ordered_json j = cli::report_head("param");
  j.update(nlohmann::ordered_json{{"file", file}, {"tetrahedra", m.num_tets()}, {"valid", v.valid},
                                  {"injective", v.injective}, {"conforming", v.conforming}, {"aligned", v.aligned},
                                  {"topology_reproduced", v.topology_reproduced}, {"flipped_tets", v.flipped},
                                  {"flipped_first", v.flipped_tets}, {"min_det", v.min_det},
                                  {"integrability_residual", s.optimisation.residual},
                                  {"projected_residual", s.optimisation.projected_residual},
                                  {"initial_residual", s.optimisation.initial_residual},
                                  {"integrable", s.optimisation.converged}, {"stalled", s.optimisation.stalled},
                                  {"unmet", s.unmet},
                                  {"max_spread", v.max_spread}, {"conformity_tolerance", v.tolerance},
                                  {"max_misalignment", v.max_misalignment}, {"misaligned", v.misaligned},
                                  {"edges_compared", v.edges_compared},
                                  {"singular_edges_compared", v.singular_edges_compared}});
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (const IndexChange& c : v.index_changes)
    changes.push_back({{"edge", c.edge}, {"boundary", c.boundary}, {"kind", edge_kind_name(c.kind)},
                       {"field_valence", c.field_valence}, {"map_quarter_turns", c.map_quarter_turns}});
  j["index_changes"] = changes;
  j["iterations"] = s.optimisation.newton_steps;
  j["stages"] = s.optimisation.stages;
  j["unknowns"] = s.optimisation.unknowns;
  j["reduced"] = s.optimisation.reduced;
  j["early_projection"] = s.optimisation.early_projection;
  j["full_steps"] = s.optimisation.full_steps;
  j["factorizations"] = s.optimisation.factorizations;
  j["cg_iterations"] = s.optimisation.cg_iterations;
  j["refits"] = s.optimisation.refits;
  j["forced_flat_tets"] = s.optimisation.flat_tets.size();
  j["cut_faces"] = s.cut_faces;
  j["seconds"] = seconds;
  j["translations"] = {{"faces", s.translations.faces}, {"tree_faces", s.translations.tree_faces},
                       {"nonzero", s.translations.nonzero}, {"max_norm", s.translations.max_norm}};
  j["failure"] = v.failure;
  j["input_tetrahedra"] = input_tets;
  j["refinements"] = r.refinements;
  nlohmann::ordered_json attempts = nlohmann::ordered_json::array();
  for (const MapAttempt& a : r.attempts)
    attempts.push_back({{"tetrahedra", a.tetrahedra}, {"valid", a.valid}, {"seconds", a.seconds}, {"failure", a.failure}});
  j["attempts"] = attempts;
  return j;
}

void run(const Options& o) {
  using namespace hexable;
  cli::OutputPlan().input(o.file).output(o.out, "-o").check();
  const FieldFile in = cli::read_field_of(o.file, "param");
  const OctField f = in.field(o.file);
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  const auto start = std::chrono::steady_clock::now();
  bool refining = false;
  std::signal(SIGXCPU, on_cpu_limit);
  const IntegrableProgress progress = [&](double mu, int steps, double residual, bool stage_end) {
    stop_at_cpu_limit(refining);
    if (!o.quiet)
      std::fprintf(stderr, "hexable: param: penalty %.0e%s, %d Newton steps, residual %.3g\n", mu,
                   stage_end ? " done" : "", steps, residual);
  };
  const RefineProgress on_refine = [&](const MapAttempt& last, int next) {
    refining = true;
    if (!o.quiet)
      std::fprintf(stderr, "hexable: param: the map on %d tetrahedra is not valid (%s); again on the refinement, %d tetrahedra\n",
                   last.tetrahedra, last.failure.c_str(), next);
  };
  const RefinedMap r = refined_seamless_map(in.mesh, f, o.refine, o.map, progress, on_refine);
  const SeamlessMap& s = r.map;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.out.empty()) cli::write_output(o.out, write_map_vtk(r.mesh, s.map), {o.file});
  const nlohmann::ordered_json j = param_report(o.file, in.mesh.num_tets(), r, seconds);
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s: %d tetrahedra: seamless map %s (%d Newton steps, %.2f s)\n", o.file.c_str(), in.mesh.num_tets(),
              s.validity.valid ? "valid" : "not valid", s.optimisation.newton_steps, seconds);
  if (r.refinements > 0)
    std::printf("  on the mesh refined %d time%s (%d tetrahedra; %zu attempts)\n", r.refinements,
                r.refinements > 1 ? "s" : "", r.mesh.num_tets(), r.attempts.size());
  std::printf("  integrability residual %.3g (projected %.3g), min det J %.3g, %d flipped, max spread %.3g\n",
              s.optimisation.residual, s.optimisation.projected_residual, s.validity.min_det, s.validity.flipped,
              s.validity.max_spread);
  std::printf("  %d edges compared (%d singular or boundary-singular), %zu index changes; translations: %d of %d faces nonzero\n",
              s.validity.edges_compared, s.validity.singular_edges_compared, s.validity.index_changes.size(),
              s.translations.nonzero, s.translations.faces);
  if (!s.validity.valid) std::printf("  %s\n", s.validity.failure.c_str());
}

}  // namespace

HEXABLE_COMMAND(param, "Seamless map of a field file (thesis 7.5.1): per-corner parameter coordinates and their validity") {
  auto o = std::make_shared<Options>();
  sub.add_option("FIELD", o->file, "Field file (legacy VTK with 'frame' and, if written by hexable, 'matching')")
      ->required();
  hexable::cli::add_output_option(sub, o->out, "Write the map (legacy VTK, per-corner point data 'u')");
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_flag("--quiet", o->quiet, "No progress on stderr");
  sub.add_option("--fit-reweightings", o->map.optimisation.fit_reweightings,
                 "Refits of the start on the corner classes with inverted tetrahedra weighted tenfold")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  sub.add_option("--penalty-start", o->map.optimisation.penalty_start, "First integrability penalty mu")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub.add_option("--penalty-factor", o->map.optimisation.penalty_factor, "Factor of mu between stages")
      ->capture_default_str()
      ->check(CLI::Range(1.5, 1e6));
  sub.add_option("--penalty-max", o->map.optimisation.penalty_max, "Largest penalty mu (the last stage)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub.add_option("--newton-per-stage", o->map.optimisation.newton_per_stage, "Newton steps at most per stage")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub.add_option("--reach-margin", o->map.optimisation.reach_margin,
                 "Stop once the residual is above this x the tolerance x factor^(stages left); 0: never")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--refine", o->refine.max_refinements,
                 "While the map is not valid, split every edge and try again, at most this many times")
      ->capture_default_str()
      ->check(CLI::Range(0, 3));
  sub.add_option("--refine-max-tets", o->refine.max_tets, "No refinement past this many tetrahedra")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub.callback([o] { run(*o); });
}
