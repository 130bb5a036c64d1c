// Fuzz target: the graph JSON reader (core/merge/io/graph_json.h) and the derivation of node
// constraints from vertex types, on arbitrary bytes read as the file data/meshes/fuzz.json. Only
// the graph part is fuzzed: an input naming another mesh than the fixed valence5_edge_tets.vtk is
// skipped (a fuzzer must not read arbitrary files). Either the reader throws hexable::Error, or
// the problem is valid and chart merging (capped) answers; a feasible answer passes the checker
// of eqs. 5.6-5.9.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "core/merge/solver/chart_merging.h"
#include "core/merge/io/graph_json.h"
#include "core/topology/vertex_type_table.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hexable::VertexTypeTable types = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  const std::string text(reinterpret_cast<const char*>(data), size);
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_discarded() && doc.is_object() && doc.contains("mesh") && doc["mesh"] != "valence5_edge_tets.vtk")
    return 0;
  try {
    const hexable::GraphInput g = hexable::read_graph_json_text(text, HEXABLE_DATA_DIR "/meshes/fuzz.json", types);
    hexable::validate(g.problem);
    hexable::MergeOptions o;
    o.max_branches = 20;
    const hexable::MergeResult r = hexable::determine_matchings(g.problem, o);
    if (r.status == hexable::MergeStatus::feasible && !hexable::check_matchings(g.problem, r.matching).empty())
      __builtin_trap();
  } catch (const hexable::Error&) {
  }
  return 0;
}
