// `hexable check FIELD [--json]`: the local meshability check (core/repair/check/meshability.h)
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
#include "core/repair/io/meshability_json.h"
#include "core/util/error.h"
#include "tools/command.h"
#include "tools/conventions.h"
#include "tools/mesh_kind.h"

namespace {

struct Options {
  std::string file, vertex_types = HEXABLE_DATA_DIR "/vertex_types";
  bool json = false;
};

nlohmann::ordered_json check_report(const std::string& file, const hexable::FieldFile& in,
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
  j["warnings"] = in.warnings;
  return j;
}

void run(const Options& o) {
  using namespace hexable;
  const FieldFile in = cli::read_field_of(o.file, "check");
  const OctField f = in.field(o.file);
  const Meshability r = check_meshability(in.mesh, f, load_interior_signatures(o.vertex_types));
  const nlohmann::ordered_json j = check_report(o.file, in, r);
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
}

}  // namespace

HEXABLE_COMMAND(check, "Local meshability check of a field file (the counts of repair's 'after')") {
  auto o = std::make_shared<Options>();
  sub.add_option("FIELD", o->file, "Field file (legacy VTK with 'frame' and, if written by hexable, 'matching')")
      ->required();
  hexable::cli::add_vertex_types_option(sub, o->vertex_types);
  sub.add_flag("--json", o->json, "Print a JSON report");
  sub.callback([o] { run(*o); });
}
