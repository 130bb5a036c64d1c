#include "tools/one_ring_report.h"

#include <chrono>
#include <unordered_map>

#include "core/field/node_type_miss.h"
#include "core/param/one_ring_json.h"
#include "core/param/one_ring_vertices.h"
#include "tools/table_bounds.h"

namespace hexable::cli {
namespace {

// The vertices the one-ring test passes and the table verdict rejects, each with why the tables
// reject it: its node class and, for an unmatched node, why no type fits (node_type_miss.h).
nlohmann::ordered_json one_ring_only(const TetMesh& m, const OctField& f, const Meshability& r,
                                     const std::vector<OneRingResult>& results) {
  std::unordered_map<int, const FieldNode*> node;
  for (const FieldNode& n : r.graph.nodes) node[n.vertex] = &n;
  const SignatureTable table = r.graph.vertex_types ? index_vertex_types(r.graph.vertex_types) : SignatureTable{};
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const OneRingResult& x : results) {
    if (!x.passed || r.vertex_ok[x.vertex]) continue;
    const auto it = node.find(x.vertex);
    nlohmann::ordered_json e = {{"vertex", x.vertex}, {"boundary", x.boundary},
                                {"class", it == node.end() ? "not_a_node" : node_class_name(it->second->cls)}};
    if (x.boundary) {
      e["map_boundary_turn"] = x.boundary_turn;
      e["frames_boundary_turn"] = frames_boundary_turn(m, f, r.graph.types, x.vertex);
    }
    if (it != node.end() && it->second->cls == NodeClass::unmatched && !table.empty())
      e["miss"] = miss_json(node_type_miss(m, f, table, r.graph, x.vertex));
    out.push_back(e);
  }
  return out;
}

}  // namespace

nlohmann::ordered_json one_ring_report(const TetMesh& m, const OctField& f, const Meshability& r,
                                       const std::string& which, std::vector<signed char>* per_vertex) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> vs = one_ring_vertices(m, r.graph, parse_one_ring_vertices(which));
  const std::vector<OneRingResult> results = one_ring_tests(m, f, r.graph.types, vs);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json j = one_ring_json(results, r.graph, seconds);
  j["vertices"] = which;
  // Both verdicts on the tested vertices: [table meshable][one-ring passed].
  int n[2][2] = {{0, 0}, {0, 0}};
  for (const OneRingResult& x : results) n[r.vertex_ok[x.vertex] != 0][x.passed ? 1 : 0]++;
  if (per_vertex) {
    per_vertex->assign(m.num_vertices(), -1);
    for (const OneRingResult& x : results) (*per_vertex)[x.vertex] = x.passed ? 1 : 0;
  }
  j["verdicts"] = {{"both_meshable", n[1][1]}, {"table_only", n[1][0]}, {"one_ring_only", n[0][1]}, {"neither", n[0][0]}};
  j["one_ring_only"] = one_ring_only(m, f, r, results);
  // The table verdict beside each failure: `table_meshable` true is a vertex of `table_only`.
  for (auto& x : j["failures"]) x["table_meshable"] = r.vertex_ok[x["vertex"].get<int>()] != 0;
  return j;
}

}  // namespace hexable::cli
