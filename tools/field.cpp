// `hexable field FILE`: the edge types and singularity graph of an octahedral field on a tet
// mesh (thesis 4.2, 7.2.2-7.2.3). Frames come from FILE's `frame` array, a `.qtn` file, or a
// seeded random field; matchings from FILE's `matching` array when it has one and its frames are
// used (a repaired field), else derived from the frames. The report is a short summary or JSON
// (docs/formats.md for the files).
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "core/field/field_io.h"
#include "core/field/field_hopf_poincare.h"
#include "core/field/graph_vtk.h"
#include "core/field/random_field.h"
#include "core/field/sh/aligned_field.h"
#include "core/field/singularity_graph.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/outputs.h"
#include "tools/table_bounds.h"

namespace {

struct Options {
  std::string file, qtn, graph_out, field_out, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
  std::uint64_t random = 0, smooth = 0;
  bool json = false, aligned = false;
  hexable::cli::TableBoundOptions wider;
};

// Every node with its class and vertex type; boundary nodes whose configuration several types
// show list them all (node_type.h).
nlohmann::ordered_json node_list(const hexable::TetMesh& m, const hexable::OctField& f,
                                 const hexable::SignatureTable& table, const hexable::FieldGraph& g) {
  using namespace hexable;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const FieldNode& n : g.nodes) {
    nlohmann::ordered_json j = {{"vertex", n.vertex}, {"boundary", n.boundary}, {"class", node_class_name(n.cls)}};
    j["type"] = n.type >= 0 ? nlohmann::ordered_json(node_type_id(table, n.boundary, n.type)) : nlohmann::ordered_json();
    if (n.candidates > 1) {
      nlohmann::ordered_json c = nlohmann::ordered_json::array();
      for (int t : node_type_candidates(m, f, table, g, n)) c.push_back(node_type_id(table, n.boundary, t));
      j["candidates"] = c;
    }
    list.push_back(j);
  }
  return list;
}

nlohmann::ordered_json report(const hexable::TetMesh& m, const hexable::FieldGraph& g) {
  using namespace hexable;
  std::map<int, int> inner, outer;
  int compound_inner = 0, compound_outer = 0, boundary_edges = 0;
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeType& t = g.types[e];
    boundary_edges += t.boundary;
    if (t.kind == EdgeKind::compound) ++(t.boundary ? compound_outer : compound_inner);
    if (t.kind == EdgeKind::admissible) ++(t.boundary ? outer : inner)[t.index4];
  }
  auto by_index = [](const std::map<int, int>& c) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (auto it = c.rbegin(); it != c.rend(); ++it) j[quarter_string(it->first)] = it->second;
    return j;
  };
  int closed = 0;
  for (const SingularArc& a : g.arcs) closed += a.closed;
  std::map<NodeClass, int> cls;
  for (const FieldNode& n : g.nodes) ++cls[n.cls];
  const int valid = cls[NodeClass::valid], zipper = cls[NodeClass::zipper];
  return {{"vertices", m.num_vertices()},
          {"tetrahedra", m.num_tets()},
          {"edges", m.num_edges()},
          {"boundary_edges", boundary_edges},
          {"interior_singular_edges", by_index(inner)},
          {"boundary_singular_edges", by_index(outer)},
          {"compound_edges", compound_inner + compound_outer},
          {"boundary_compound_edges", compound_outer},
          {"arcs", g.arcs.size()},
          {"closed_arcs", closed},
          {"nodes",
           {{"valid", valid},
            {"zipper", zipper},
            {"invalid", static_cast<int>(g.nodes.size()) - valid - zipper},
            {"turning_point", cls[NodeClass::turning_point]},
            {"compound", cls[NodeClass::compound]},
            {"unmatched", cls[NodeClass::unmatched]}}}};
}

nlohmann::ordered_json type_counts(const hexable::SignatureTable& table, const hexable::FieldGraph& g) {
  std::map<std::string, int> count;
  for (const hexable::FieldNode& n : g.nodes)
    if (n.type >= 0) ++count[hexable::node_type_id(table, n.boundary, n.type)];
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [id, k] : count) j[id] = k;
  return j;
}

void run(const Options& o) {
  using namespace hexable;
  if ((o.random != 0) + (o.smooth != 0) + o.aligned > 1)
    throw Error("--random, --smooth-random and --aligned exclude each other");
  cli::OutputPlan().input(o.file).input(o.qtn).output(o.graph_out, "--graph-out").output(o.field_out, "--field-out").check();
  FieldFile in = cli::read_field_of(o.file, "field");
  std::string source = "file";
  std::vector<Quat> frames = in.frames;
  const bool file_matchings = !in.matching.empty() && !o.random && !o.smooth && !o.aligned && o.qtn.empty();
  if (o.random || o.smooth) {
    frames = o.random ? uniform_random_frames(in.mesh.num_tets(), o.random) : smooth_random_frames(in.mesh, o.smooth);
    source = o.random ? "random" : "smooth-random";
  } else if (o.aligned) {
    sh::AlignedField a = sh::aligned_field(in.mesh);
    in.mesh = std::move(a.mesh);
    frames = std::move(a.field.frames);
    source = "aligned";
  } else if (!o.qtn.empty()) {
    frames = read_qtn(o.qtn, in.mesh.num_tets());
    normalise_file_frames(frames, o.qtn, {}, in.warnings);
    source = "qtn";
  } else if (frames.empty()) {
    throw Error(o.file + ": no 'frame' cell array; give --random SEED, --smooth-random SEED, --aligned or --qtn FILE");
  }
  const OctField f = file_matchings ? in.field(o.file) : field_from_frames(in.mesh, frames, &in.warnings);
  const SignatureTable table = load_signature_tables(o.vertex_types);
  const FieldGraph g = field_singularity_graph(in.mesh, f, table);
  const std::optional<HexHopfPoincare> hp = field_hopf_poincare(g);
  auto j = report(in.mesh, g);
  j["node_types"] = type_counts(table, g);
  j["hopf_poincare"] = hopf_poincare_json(hp);
  nlohmann::ordered_json head = cli::report_head("field");
  head["file"] = o.file;
  head["frames"] = source;
  if (o.random || o.smooth) head["seed"] = o.random ? o.random : o.smooth;
  head["matchings"] = file_matchings ? "file" : "frames";
  head["frame_disagreements"] = file_matchings ? in.frame_disagreements : 0;
  head.update(j);
  if (o.wider.asked()) head["node_tables"] = cli::node_tables_report(in.mesh, f, g, table, o.wider);
  head["warnings"] = in.warnings;
  std::vector<std::string> inputs = {o.file};
  if (!o.qtn.empty()) inputs.push_back(o.qtn);
  if (!o.graph_out.empty()) cli::write_output(o.graph_out, write_graph_vtk(in.mesh, g), inputs);
  if (!o.field_out.empty()) cli::write_output(o.field_out, write_field_vtk(in.mesh, f), inputs);
  if (o.json) {
    head["node_list"] = node_list(in.mesh, f, table, g);
    std::cout << head.dump() << "\n";
    return;
  }
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  std::printf("%s: %d tetrahedra, %d edges (%d on the boundary), frames from %s, matchings from %s",
              o.file.c_str(), in.mesh.num_tets(), in.mesh.num_edges(), head["boundary_edges"].get<int>(), source.c_str(),
              file_matchings ? "the file" : "the frames");
  if (head.contains("seed")) std::printf(" (seed %llu)", static_cast<unsigned long long>(head["seed"].get<std::uint64_t>()));
  std::printf("\n");
  for (const char* key : {"interior_singular_edges", "boundary_singular_edges"}) {
    std::printf("  %s:", key);
    if (head[key].empty()) std::printf(" none");
    for (const auto& [k, v] : head[key].items()) std::printf(" %s: %d", k.c_str(), v.get<int>());
    std::printf("\n");
  }
  std::printf("  compound edges: %d\n  arcs: %zu (%d closed)\n  nodes: %d valid, %d zipper, %d invalid\n",
              head["compound_edges"].get<int>(), g.arcs.size(), head["closed_arcs"].get<int>(),
              head["nodes"]["valid"].get<int>(), head["nodes"]["zipper"].get<int>(),
              head["nodes"]["invalid"].get<int>());
  if (hp)
    std::printf("  eq. 2.3: nodes %s, arcs %s, total %s%s\n", hp->node_terms.str().c_str(), hp->arc_terms.str().c_str(),
                hp->total().str().c_str(), hp->total().is_zero() ? " (holds)" : " (does not vanish)");
  else
    std::printf("  eq. 2.3: not defined (a node is not valid or untyped, or an arc is compound)\n");
  if (o.wider.asked()) cli::print_node_tables(head["node_tables"]);
}

}  // namespace

HEXABLE_COMMAND(field, "Edge types and singularity graph of an octahedral field on a tet mesh") {
  auto o = std::make_shared<Options>();
  sub.add_option("FILE", o->file, "Tet mesh (.vtk, .vtu, .mesh, .msh, .ovm), with or without a 'frame' array")->required();
  auto* r = sub.add_option("--random", o->random, "Independent uniform random frame per tetrahedron (seed)")
                ->check(hexable::cli::seed_check());
  auto* s = sub.add_option("--smooth-random", o->smooth, "Smooth random field, low-frequency rotations (seed)")
                ->check(hexable::cli::seed_check());
  auto* q = sub.add_option("--qtn", o->qtn, "Frames from an AlgoHex-style .qtn file (w x y z per cell)");
  auto* a = sub.add_flag("--aligned", o->aligned,
                         "Smooth feature-aligned field ([RSL16], as `hexable smooth`; splits tetrahedra with two feature faces)");
  r->excludes(s)->excludes(q)->excludes(a);
  s->excludes(q)->excludes(a);
  q->excludes(a);
  sub.add_option("--graph-out", o->graph_out, "Write the singularity graph as legacy VTK");
  sub.add_option("--field-out", o->field_out, "Write the field (mesh, frames, matchings) as legacy VTK");
  hexable::cli::add_vertex_types_option(sub, o->vertex_types);
  sub.add_flag("--json", o->json, "Print a JSON report");
  hexable::cli::add_table_bound_options(sub, o->wider, hexable::cli::kNodeTablesHelp);
  sub.callback([o] { run(*o); });
}
