// `hexable smooth MESH -o field.vtk`: the smooth feature-aligned octahedral field of [RSL16]
// (core/field/sh/aligned_field.h), the input field of the thesis' evaluation (7.4, 7.6.1),
// written with its matchings in the field format every command reads (docs/formats.md,
// "Repaired fields"). Report: constraints, energies, alignment, singular edges, meshability,
// seconds by phase. Progress on stderr. The field file has the same bytes for any thread count;
// so has the report but for "seconds".
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/edge_type.h"
#include "core/field/field_io.h"
#include "core/field/sh/aligned_field.h"
#include "core/mesh/tet_edit.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/repair/check/meshability.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"
#include "tools/qtn_out.h"

namespace {

struct Options {
  std::string file, out, qtn_out, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
  double crease_deg = hexable::sh::ConstraintOptions{}.crease_deg;
  bool json = false, quiet = false;
};

nlohmann::ordered_json alignment_json(const hexable::sh::AlignmentStats& s) {
  return {{"max_deg", s.max_deg}, {"mean_deg", s.mean_deg}, {"count", s.count}};
}

void run(const Options& o) {
  using namespace hexable;
  using Clock = std::chrono::steady_clock;
  cli::OutputPlan().input(o.file).output(o.out, "-o").output(o.qtn_out, "--qtn-out").check();
  const auto t0 = Clock::now();
  TetMeshFile in = cli::read_tet_mesh_of(o.file, "smooth");
  for (const auto& w : in.warnings)
    if (!o.quiet) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  const double seconds_read = std::chrono::duration<double>(Clock::now() - t0).count();
  sh::AlignedOptions ao;
  ao.constraints.crease_deg = o.crease_deg;
  if (!o.quiet) ao.smooth.progress = [](const std::string& s) { std::fprintf(stderr, "hexable smooth: %s\n", s.c_str()); };
  const sh::AlignedField a = sh::aligned_field(in.mesh, ao);
  const TetMesh& m = a.mesh;
  // The mesh as written, without the unused copies of repeated points the reader left (every
  // command reading the file would warn of them again); tetrahedra and half-faces are kept.
  TetMesh written = m;
  compact_unused_vertices(written);
  const auto t1 = Clock::now();
  const Meshability mesh_check = check_meshability(written, a.field, load_signature_tables(o.vertex_types));
  const double seconds_check = std::chrono::duration<double>(Clock::now() - t1).count();
  if (!o.out.empty()) cli::write_output(o.out, write_field_vtk(written, a.field), {o.file});
  if (!o.qtn_out.empty()) cli::write_output(o.qtn_out, write_qtn(a.field.frames), {o.file});

  const std::vector<EdgeType>& types = mesh_check.graph.types;
  const std::vector<int> singular = sh::singular_edges(written, types);
  int compound = 0;
  for (const EdgeType& t : types) compound += t.kind == EdgeKind::compound;
  const sh::FeatureConstraints& c = a.constraints;
  const sh::SmoothStats& s = a.smooth;
  nlohmann::ordered_json kinds = nlohmann::ordered_json::object();
  for (int k = 0; k < 4; ++k) kinds[sh::constraint_kind_name(static_cast<sh::ConstraintKind>(k))] = c.count[k];
  nlohmann::ordered_json j = cli::report_head("smooth");
  j.update(nlohmann::ordered_json{
      {"file", o.file},
      {"tetrahedra", in.mesh.num_tets()},
      {"splits", a.splits},
      {"unresolved_tets", a.unresolved_tets},
      {"tetrahedra_after_splits", m.num_tets()},
      {"constrained_vertices", kinds},
      {"contradictory_corners", c.contradictory_corners},
      {"features",
       {{"untagged", c.untagged},
        {"feature_triangles", c.feature_faces.size()},
        {"crease_edges", c.crease_edges},
        {"curve_edges", c.curve_edges},
        {"seam_edges", c.seam_edges},
        {"crease_deg", o.crease_deg}}},
      {"energy",
       {{"least_squares", s.least_squares_energy},
        {"before_refinement", s.energy_projected},
        {"after_refinement", s.energy_refined}}},
      {"iterations", {{"cg", s.cg_iterations}, {"lbfgs", s.lbfgs_iterations}, {"lbfgs_runs", s.lbfgs_runs}}},
      {"alignment",
       {{"surface", alignment_json(sh::face_alignment(m, a.field.frames, c))},
        {"curve", alignment_json(sh::curve_alignment(m, a.field.frames, c))}}},
      {"singular_edge_count", singular.size()},
      {"singular_edges", singular},
      {"compound_edges", compound},
      {"non_meshable_edges", mesh_check.counts.non_meshable_edges},
      {"non_meshable_vertices", mesh_check.counts.non_meshable_vertices},
      {"seconds",
       {{"read", seconds_read},
        {"split", a.seconds_split},
        {"constraints", a.seconds_constraints},
        {"least_squares", s.seconds_solve},
        {"projection", s.seconds_project},
        {"refinement", s.seconds_refine},
        {"cells", a.seconds_cells},
        {"meshability", seconds_check},
        {"total", std::chrono::duration<double>(Clock::now() - t0).count()}}}});
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  std::printf("%s: %d tetrahedra (%d after %d splits)\n", o.file.c_str(), in.mesh.num_tets(), m.num_tets(), a.splits);
  std::printf("  constrained vertices: %d normal, %d tangent, %d corner (%d contradictory), %d free\n",
              c.count[1], c.count[2], c.count[3], c.contradictory_corners, c.count[0]);
  std::printf("  energy: %.6g before refinement, %.6g after\n", s.energy_projected, s.energy_refined);
  std::printf("  alignment: surface max %.3g deg, curve max %.3g deg\n", j["alignment"]["surface"]["max_deg"].get<double>(),
              j["alignment"]["curve"]["max_deg"].get<double>());
  std::printf("  %zu singular edges, %d compound, %d non-meshable edges, %d non-meshable vertices\n", singular.size(),
              compound, mesh_check.counts.non_meshable_edges, mesh_check.counts.non_meshable_vertices);
}

}  // namespace

HEXABLE_COMMAND(smooth, "Smooth feature-aligned octahedral field ([RSL16]) with its matchings") {
  auto o = std::make_shared<Options>();
  sub.add_option("MESH", o->file, "Tet mesh (.vtk, .vtu, .mesh, .msh, .ovm); HexMe or gmsh feature tags are used")->required();
  hexable::cli::add_output_option(sub, o->out, "Write the (split) mesh and field: frames, matchings, feature cells (legacy VTK)");
  sub.add_option("--crease-angle", o->crease_deg, "Feature triangles folding more than this (degrees) meet at a crease")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 89.0));
  hexable::cli::add_qtn_out_option(sub, o->qtn_out);
  hexable::cli::add_vertex_types_option(sub, o->vertex_types);
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_flag("--quiet", o->quiet, "No progress on stderr");
  sub.callback([o] { run(*o); });
}
