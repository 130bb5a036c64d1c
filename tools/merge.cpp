// `hexable merge INPUT [--from-hex | --from-field]`: chart merging (thesis 5.1), an octahedral
// field with the singularity graph of a hex mesh, of a field file, a graph JSON file or a libSCOF
// input. The graph is prechecked (tangent
// continuity, boundary, node types, eq. 2.3) and the mesh split (5.1) before solving; the
// matchings are checked against eqs. 5.6-5.9 and the field's graph against the prescribed one
// on every run. A failed precheck and INFEASIBLE are normal answers (exit 0).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/frames/forced_disagreements.h"
#include "core/field/frames/frame_report_json.h"
#include "core/merge/frames/frames.h"
#include "core/merge/inputs/field_graph_input.h"
#include "core/merge/inputs/from_field.h"
#include "core/merge/inputs/from_hex.h"
#include "core/merge/io/graph_json.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/merge/io/libscof.h"
#include "core/merge/solver/merge_hint.h"
#include "core/merge/merge_pipeline.h"
#include "core/merge/problem/renumber.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/field/field_io.h"
#include "core/topology/vertex_type_table.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"
#include "tools/qtn_out.h"

namespace {

struct Options {
  std::string input, out, qtn_out, libscof_out, graph_out, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
  bool from_hex = false, from_field = false, json = false, averaging = false, hint_source = false, force = false;
  bool no_geometric_order = false, no_star_zippering = false, no_patch_search = false;
  long max_branches = 200000;
  std::uint64_t renumber = 0;  // 0: the input's own numbering
};

// A file made before or during the run, written only once the run has succeeded.
struct PendingFile {
  std::string path, text;
};

// The tet mesh written beside the graph JSON `path` (same stem, .vtk).
std::string graph_mesh_path(const std::string& path) {
  const std::filesystem::path json(path);
  if (json.extension() != ".json") throw hexable::Error(path + " (--write-graph): the graph file must end in .json");
  return std::filesystem::path(json).replace_extension(".vtk").string();
}

// The graph JSON and its tet mesh beside it (docs/formats.md, "Graph JSON"): `p` carries the
// mesh and index4 of the graph as it was read (before the splits of 5.1).
void add_graph_files(std::vector<PendingFile>& files, const std::string& path, const hexable::MergeProblem& p,
                     const std::vector<hexable::GraphNode>& nodes) {
  using namespace hexable;
  const std::string mesh = graph_mesh_path(path);
  files.push_back({mesh, write_tet_mesh_vtk(p.mesh)});
  files.push_back({path, write_graph_json(p, nodes, std::filesystem::path(mesh).filename().string())});
}

// The tet mesh a graph JSON input names ("mesh", relative to the JSON's folder), checked before
// reading so that a JSON moved without its mesh says so; "" when the JSON itself cannot be read
// (its reader then names the problem).
std::string graph_json_mesh(const std::string& path) {
  nlohmann::json doc;
  try {
    std::ifstream in(path);
    doc = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return "";
  }
  if (!doc.is_object() || !doc.contains("mesh") || !doc["mesh"].is_string()) return "";
  const std::string name = doc["mesh"].get<std::string>();
  const std::string mesh = (std::filesystem::path(path).parent_path() / name).string();
  if (!std::filesystem::exists(mesh))
    throw hexable::Error(path + " names its tet mesh \"" + name + "\" (its \"mesh\" key), which is not at " + mesh +
                         ": keep the mesh beside the graph JSON (merge --write-graph writes both)");
  return mesh;
}

// The answer: precheck failures (before solving), or the matchings, frames and graph check.
// `read_splits`: splits the graph JSON reader made before the pipeline's own.
// `same_class`: whether the merged matchings are gauge-equivalent to the source's (--from-hex,
// --from-field), -1 when there is no source to compare with.
void print_report(const Options& o, const hexable::MergeRun& r, int input_tets, int read_splits,
                  const std::vector<std::string>& warnings, double seconds_read, int same_class) {
  using namespace hexable;
  const bool feasible = r.feasible();
  const int splits = read_splits + r.splits;
  auto issues = [](const std::vector<PrecheckIssue>& list) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const PrecheckIssue& i : list) a.push_back({{"check", i.check}, {"where", i.where}, {"detail", i.detail}});
    return a;
  };
  nlohmann::ordered_json j = cli::report_head("merge");
  j.update(nlohmann::ordered_json{{"file", o.input},
                              {"feasible", feasible},
                              {"status", r.precheck_failed ? "precheck" : merge_status_name(r.matchings.status)},
                              {"graph_matches", feasible && r.graph.matches},
                              {"tetrahedra", r.precheck_failed ? input_tets : r.problem.mesh.num_tets()},
                              {"input_tetrahedra", input_tets},
                              {"splits", splits},
                              {"precheck", issues(r.precheck.failures)},
                              {"precheck_unchecked", issues(r.precheck.unchecked)},
                              {"eq_2_3", r.precheck.eq_2_3.str()}});
  if (o.renumber) j["renumber_seed"] = o.renumber;
  if (!r.precheck_failed) {
    j["singular_edges"] = r.graph.singular_edges;
    j["node_constraints"] = r.problem.nodes.size();
    j["branches"] = r.matchings.branches;
    j["backtracks"] = r.matchings.backtracks;
    j["nogoods"] = r.matchings.nogoods;
    j["levels_skipped"] = r.matchings.levels_skipped;
    j["probes"] = r.matchings.probes;
    j["probes_reused"] = r.matchings.probes_reused;
    j["open_at_singular_vertices"] = r.matchings.open_at_singular_vertices;
    j["completed_by_probe"] = r.matchings.completed_by_probe;
    const PatchReport& ps = r.matchings.patch;
    j["patch_search"] = {{"faces", ps.faces},           {"patches", ps.patches},
                         {"junctions", ps.junctions},
                         {"branches", ps.branches},     {"backtracks", ps.backtracks},
                         {"restarts", ps.restarts},     {"status", ps.ran ? merge_status_name(ps.status) : "not_run"},
                         {"solved", ps.solved}};
    j["confirmed_without_nogoods"] = r.matchings.confirmed_without_nogoods;
    j["hint"] = o.hint_source ? "source" : r.matchings.geometric_hint ? "geometric" : "none";
    j["constraints_violated"] = r.violations.size();
  }
  j["seconds"] = {{"read", seconds_read},        {"precheck", r.seconds.precheck}, {"splits", r.seconds.splits},
                  {"matchings", r.seconds.matchings}, {"frames", r.seconds.frames},     {"graph", r.seconds.graph}};
  if (feasible) {
    j["frames"] = {{"method", o.averaging ? "averaging (Algorithm 5)" : "eigen (5.14) and L-BFGS"},
                   {"energy", r.frame_stats.energy},
                   {"cg_iterations", r.frame_stats.cg_iterations},
                   {"max_alignment_deg", r.graph.max_alignment_deg}};
    j["frames"]["report"] =
        frame_report_json(frame_agreement(r.problem.mesh, r.field), r.frame_stats,
                          forced_disagreements(r.problem.mesh, r.field.matching, merge_frame_constraints(r.problem)));
    nlohmann::ordered_json mismatches = nlohmann::ordered_json::array();
    for (const GraphMismatch& g : r.graph.mismatches) mismatches.push_back(mismatch_text(r.problem, g));
    j["graph_mismatches"] = mismatches;
    if (same_class >= 0) j["same_class_as_source"] = same_class == 1;
  } else if (!r.precheck_failed) {
    nlohmann::ordered_json unmet = nlohmann::ordered_json::array();
    for (const Violation& v : r.matchings.unmet)
      unmet.push_back({{"constraint", violation_where(r.problem, v)}, {"detail", v.detail}});
    j["unmet"] = unmet;
  }
  j["warnings"] = warnings;
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  for (const auto& w : warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  std::printf("%s: %d tetrahedra, %d splits (thesis 5.1), eq. 2.3 sum %s\n", o.input.c_str(), input_tets, splits,
              r.precheck.eq_2_3.str().c_str());
  if (o.renumber) std::printf("  renumbered with seed %llu\n", static_cast<unsigned long long>(o.renumber));
  for (const PrecheckIssue& i : r.precheck.unchecked)
    std::printf("  precheck: not checked: %s: %s\n", i.where.c_str(), i.detail.c_str());
  if (r.precheck_failed) {
    std::printf("  precheck: FAILED, not solved (%zu problems)\n", r.precheck.failures.size());
    for (const PrecheckIssue& i : r.precheck.failures)
      std::printf("    %s at %s: %s\n", i.check.c_str(), i.where.c_str(), i.detail.c_str());
    return;
  }
  std::printf("  solved on %d tetrahedra, %d singular edges, %zu node constraints\n", r.problem.mesh.num_tets(),
              r.graph.singular_edges, r.problem.nodes.size());
  std::printf("  matchings: %s (%ld branches, %.3f s)\n", merge_status_name(r.matchings.status), r.matchings.branches,
              r.seconds.matchings);
  for (const Violation& v : r.matchings.unmet)
    std::printf("    unmet: %s: %s\n", violation_where(r.problem, v).c_str(), v.detail.c_str());
  if (feasible)
    std::printf("  frames: %.3f s, graph %s (%d mismatches), max alignment error %.2g deg\n", r.seconds.frames,
                r.graph.matches ? "matches" : "DIFFERS", r.graph.num_mismatches, r.graph.max_alignment_deg);
  if (feasible && same_class >= 0)
    std::printf("  matchings %s the source's up to gauge\n", same_class ? "equal" : "differ from");
}

void run(const Options& o) {
  using namespace hexable;
  HexMeshInput hex;
  MergeProblem p;
  int read_splits = 0;
  const auto t_read = std::chrono::steady_clock::now();
  auto ends_with = [&](const std::string& ext) {
    return o.input.size() > ext.size() && o.input.compare(o.input.size() - ext.size(), ext.size(), ext) == 0;
  };
  if (!o.graph_out.empty() && !o.from_hex && !o.from_field)
    throw Error("--write-graph needs --from-hex or --from-field (the graph of a hex mesh or of a field)");
  if (o.hint_source && !o.from_hex && !o.from_field)
    throw Error("--hint-source needs --from-hex or --from-field (the source whose matchings order the search)");
  const bool graph_input = !o.from_hex && !o.from_field && ends_with(".json");
  const std::string tables = cli::vertex_types_folder(o.vertex_types);
  cli::OutputPlan()
      .input(o.input)
      .input(graph_input ? graph_json_mesh(o.input) : "")
      .output(o.out, "-o")
      .output(o.qtn_out, "--qtn-out")
      .output(o.libscof_out, "--write-libscof")
      .output(o.graph_out, "--write-graph")
      .output(o.graph_out.empty() ? "" : graph_mesh_path(o.graph_out), "the tet mesh of --write-graph", false)
      .force(o.force)
      .check();
  std::vector<PendingFile> files;
  // An optional output that cannot be made is a warning; the merge goes on.
  auto optional_graph = [&](auto make) {
    try {
      make();
    } catch (const Error& e) {
      const std::string w = "--write-graph: not written: " + std::string(e.what());
      if (o.json) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
      hex.warnings.push_back(w);
    }
  };
  std::vector<Oct> source;  // the source's matchings in the coordinates of 5.1.2 (merge_hint.h)
  if (o.from_hex) {
    hex = cli::read_hex_mesh_of(o.input, "merge --from-hex");
    HexMergeInput in = merge_problem_from_hex(hex.mesh);
    p = in.problem;
    source = std::move(in.reference);
    if (!o.graph_out.empty())
      optional_graph([&] {
        const VertexTypeTable types = VertexTypeTable::load(tables);
        add_graph_files(files, o.graph_out, p, hex_graph_nodes(hex.mesh, types));
      });
  } else if (o.from_field) {
    // As --from-hex: constraints read off the field's own matchings (exact); --write-graph writes
    // the graph with its node types, whose constraints the graph JSON reader derives anew.
    const FieldFile file = cli::read_field_of(o.input, "merge --from-field");
    hex.warnings = file.warnings;
    const OctField field = file.field(o.input);
    if (!o.graph_out.empty()) optional_graph([&] {
        const auto types = std::make_shared<const VertexTypeTable>(VertexTypeTable::load(tables));
        const FieldGraphInput in = field_graph_input(file.mesh, field, index_vertex_types(types), o.input);
        MergeProblem graph;
        graph.mesh = file.mesh;
        graph.index4 = in.index4;
        add_graph_files(files, o.graph_out, graph, in.nodes);
      });
    FieldMergeInput in = merge_problem_from_field(file.mesh, field, o.input);
    p = std::move(in.problem);
    read_splits = in.splits;
    source = std::move(in.reference);
  } else if (ends_with(".ovm")) {
    p = read_libscof(o.input);
  } else if (graph_input) {
    GraphInput g = read_graph_json(o.input, VertexTypeTable::load(tables));
    p = std::move(g.problem);
    read_splits = g.splits;
    hex.warnings = std::move(g.warnings);  // of the tet mesh file, reported like a hex mesh's
  } else {
    throw Error(o.input + ": merge reads a libSCOF .ovm file or a graph .json file as they are; give --from-field for a "
                          "field file (a tet mesh with frames, as smooth, repair and hex2tet write) or --from-hex for a "
                          "hex mesh");
  }
  const double seconds_read = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_read).count();
  if (o.renumber) {
    Renumbering map;
    p = renumber(p, o.renumber, &map);
    if (!source.empty()) source = renumbered(source, map);
  }
  if (!o.libscof_out.empty()) files.push_back({o.libscof_out, write_libscof(p)});
  MergeOptions mo;
  mo.max_branches = o.max_branches;
  if (o.hint_source) mo.hint = &source;
  mo.geometric_order = !o.no_geometric_order;
  mo.star_zippering = !o.no_star_zippering;
  mo.patch_search = !o.no_patch_search;
  if (p.mesh.num_tets() > 200000) mo.progress = [](const std::string& s) { std::fprintf(stderr, "hexable: %s\n", s.c_str()); };
  const VertexTypeTable table = VertexTypeTable::load(tables);
  const MergeRun r = run_merge(p, mo, o.averaging ? FrameMethod::averaging : FrameMethod::eigen, &table);
  int same_class = -1;
  if (r.feasible() && !source.empty() && static_cast<int>(source.size()) == r.problem.mesh.num_half_faces())
    same_class = gauge_equivalent(r.problem, r.field.matching, source) ? 1 : 0;
  // Files first, the report last: a run whose write fails prints no report.
  if (!o.out.empty() && r.feasible()) files.insert(files.begin(), {o.out, write_field_vtk(r.problem.mesh, r.field)});
  if (!o.qtn_out.empty() && r.feasible()) files.push_back({o.qtn_out, write_qtn(r.field.frames)});
  for (const PendingFile& f : files) cli::write_output(f.path, f.text, {o.input});
  print_report(o, r, p.mesh.num_tets(), read_splits, hex.warnings, seconds_read, same_class);
}

}  // namespace

HEXABLE_COMMAND(merge, "Chart merging: an octahedral field with a prescribed singularity graph (thesis 5.1)") {
  auto o = std::make_shared<Options>();
  sub.add_option("INPUT", o->input, "libSCOF .ovm tet mesh with constraints, graph .json, a hex mesh (.vtk, .mesh, .ovm) with --from-hex, or a field .vtk with --from-field")->required();
  sub.add_option("--write-libscof", o->libscof_out, "Write the constraint problem in the libSCOF OVM format");
  sub.add_option("--write-graph", o->graph_out,
                 "With --from-hex or --from-field: write the graph JSON (and its tet mesh, same stem, .vtk)");
  auto* hex = sub.add_flag("--from-hex", o->from_hex, "INPUT is a hex mesh: its 24-tet split with its singularity graph");
  sub.add_flag("--from-field", o->from_field,
               "INPUT is a field file (docs/formats.md): its singularity graph with the node constraints of its own "
               "matchings; --write-graph needs it locally meshable (nodes typed from the tables)")
      ->excludes(hex);
  hexable::cli::add_output_option(sub, o->out, "Write the field (tet mesh, frames, matchings) as legacy VTK");
  hexable::cli::add_qtn_out_option(sub, o->qtn_out);
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_flag("--force", o->force,
               "Replace files the command writes without their being named (the tet mesh beside --write-graph)");
  sub.add_flag("--averaging", o->averaging, "Frames by Algorithm 5 (iterative averaging) instead of eigen relaxation");
  hexable::cli::add_vertex_types_option(sub, o->vertex_types);
  sub.add_flag("--hint-source", o->hint_source,
               "With --from-hex or --from-field: at branch points try first the candidate that agrees with the source's "
               "own matchings up to gauge (order only; the answer is checked as always; docs/merging.md, \"Hints\")");
  sub.add_flag("--no-geometric-order", o->no_geometric_order,
               "Do not order the candidates at boundary fans by the smooth field of the boundary (docs/merging.md, "
               "\"Hints\")");
  sub.add_flag("--no-star-zippering", o->no_star_zippering,
               "Do not join the stars of singular vertices to their tubes before the volume forest (docs/merging.md, "
               "\"Stars of singular vertices\"); for measuring it");
  sub.add_flag("--no-patch-search", o->no_patch_search,
               "Do not search over patches first (docs/merging.md, \"Patches\"): the search over faces alone; for "
               "measuring it");
  sub.add_option("--renumber", o->renumber,
                 "Solve the input under another numbering (seeded: tetrahedra permuted, each one's vertices in another "
                 "even order; docs/merging.md, \"Numbering\"): the search's cost on that numbering. The files written "
                 "by -o and --write-libscof are on the renumbered mesh")
      ->check(hexable::cli::seed_check())
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
  sub.add_option("--max-branches", o->max_branches, "Give up (status search_limit) after this many branch points")
      ->check(CLI::Range(1L, 1000000000L));
  sub.callback([o] { run(*o); });
}
