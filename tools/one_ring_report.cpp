#include "tools/one_ring_report.h"

#include <chrono>

#include "core/param/one_ring_json.h"
#include "core/param/one_ring_vertices.h"

namespace hexable::cli {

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
  return j;
}

}  // namespace hexable::cli
