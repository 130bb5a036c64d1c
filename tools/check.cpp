// `hexable check FIELD [--json] [--one-ring [--vertices all|nodes|singular]] [--max-hexahedra N ...]`: the local meshability check (core/repair/check/meshability.h)
// of a field file as it stands, with the counts `hexable repair --json` reports as `after` for
// the file it wrote (docs/formats.md, "Check report"). The matchings are the file's when it has
// a `matching` array, else derived from the frames. One report object, built in steps, so that
// further checks of a field file (eq. 2.3, node types) add their keys in one place.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/field/field_hopf_poincare.h"
#include "core/field/field_io.h"
#include "core/repair/defect_categories.h"
#include "core/repair/io/meshability_json.h"
#include "core/util/error.h"
#include "tools/check_graph.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"
#include "tools/one_ring_report.h"
#include "tools/outputs.h"
#include "tools/table_bounds.h"

namespace {

struct Options {
  std::string file, graph_out, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
  bool json = false, one_ring = false;
  std::string vertices = "singular";
  hexable::cli::TableBoundOptions wider;
};

nlohmann::ordered_json check_report(const std::string& file, const hexable::FieldFile& in, const hexable::OctField& f,
                                    const hexable::Meshability& r) {
  nlohmann::ordered_json j = hexable::cli::report_head("check");
  j.update(nlohmann::ordered_json{{"file", file},
                                  {"vertices", in.mesh.num_vertices()},
                                  {"tetrahedra", in.mesh.num_tets()},
                                  {"matchings", in.matching.empty() ? "frames" : "file"},
                                  {"frame_disagreements", in.frame_disagreements}});
  j["locally_meshable"] = hexable::locally_meshable(r.counts);
  j["counts"] = hexable::meshability_counts_json(r.counts);
  // Eq. 2.3 of the field's graph (thesis 2.1.4), defined when every node is typed from the tables.
  j["counts"]["hopf_poincare"] = hexable::hopf_poincare_json(r.hopf_poincare);
  j["categories"] = hexable::defect_categories_json(hexable::defect_categories(in.mesh, f, r));
  j["warnings"] = in.warnings;
  return j;
}

void run(const Options& o) {
  using namespace hexable;
  cli::OutputPlan().input(o.file).output(o.graph_out, "--graph-out").check();
  const FieldFile in = cli::read_field_of(o.file, "check");
  const OctField f = in.field(o.file);
  const SignatureTable table = load_signature_tables(o.vertex_types);
  const Meshability r = check_meshability(in.mesh, f, table);
  nlohmann::ordered_json j = check_report(o.file, in, f, r);
  std::vector<signed char> ring;
  if (o.one_ring) j["one_ring"] = cli::one_ring_report(in.mesh, f, r, o.vertices, &ring);
  if (o.wider.asked()) j["node_tables"] = cli::node_tables_report(in.mesh, f, r.graph, table, o.wider, ring);
  if (!o.graph_out.empty()) cli::write_output(o.graph_out, cli::write_check_graph_vtk(in.mesh, r), {o.file});
  if (o.json) {
    std::cout << j.dump() << "\n";
    return;
  }
  for (const auto& w : in.warnings) std::fprintf(stderr, "hexable: warning: %s\n", w.c_str());
  std::printf("%s: %d tetrahedra, matchings from %s: %s\n", o.file.c_str(), in.mesh.num_tets(),
              in.matching.empty() ? "the frames" : "the file", j["locally_meshable"] ? "locally meshable" : "not locally meshable");
  std::printf("  ");
  const char* sep = "";
  for (const auto& [k, v] : j["counts"].items()) {
    if (!v.is_number_integer()) continue;  // eq. 2.3, printed below
    std::printf("%s%s %d", sep, k.c_str(), v.get<int>());
    sep = ", ";
  }
  std::printf("\n");
  if (r.hopf_poincare)
    std::printf("  eq. 2.3: %s\n", j["counts"]["hopf_poincare"]["total"].get<std::string>().c_str());
  else
    std::printf("  eq. 2.3: not defined (a node is not typed from the tables, or an arc is compound)\n");
  if (o.wider.asked()) cli::print_node_tables(j["node_tables"]);
  if (!o.one_ring) return;
  const auto& one = j["one_ring"];
  std::printf("  one-ring test (%s vertices): %d tested, %d passed (%d exact), %d failed, %.2f s\n",
              o.vertices.c_str(), one["tested"].get<int>(), one["passed"].get<int>(), one["exact"].get<int>(),
              one["failed"].get<int>(), one["seconds"].get<double>());
  for (const auto& x : one["failures"])
    std::printf("    v%d (%s): %s\n", x["vertex"].get<int>(), x["class"].get<std::string>().c_str(),
                x["reason"].get<std::string>().c_str());
  for (const auto& x : one["one_ring_only"])
    std::printf("    v%d (%s) passes; the tables reject it%s%s\n", x["vertex"].get<int>(), x["class"].get<std::string>().c_str(),
                x.contains("miss") ? ": " : "", x.contains("miss") ? (x["miss"]["reason"].get<std::string>() + ", " +
                                                                       x["miss"]["detail"].get<std::string>()).c_str() : "");
}

}  // namespace

HEXABLE_COMMAND(check, "Local meshability check of a field file (the counts of repair's 'after')") {
  auto o = std::make_shared<Options>();
  sub.add_option("FIELD", o->file, "Field file (legacy VTK with 'frame' and, if written by hexable, 'matching')")
      ->required();
  hexable::cli::add_vertex_types_option(sub, o->vertex_types);
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.add_option("--graph-out", o->graph_out,
                 "Write the singularity graph with the non-meshable edges, feature curves and boundary as legacy VTK");
  sub.add_flag("--one-ring", o->one_ring, "Also run the one-ring seamless-map test (thesis 7.5.1/7.6.1, docs/meshability.md)");
  sub.add_option("--vertices", o->vertices, "Vertices for --one-ring: all, nodes or singular (default: singular and feature vertices)")
      ->check(CLI::IsMember({"all", "nodes", "singular"}));
  hexable::cli::add_table_bound_options(sub, o->wider, hexable::cli::kNodeTablesHelp);
  sub.callback([o] { run(*o); });
}
