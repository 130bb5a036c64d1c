#include "core/param/one_ring_json.h"

#include <unordered_map>

namespace hexable {

nlohmann::ordered_json one_ring_json(const std::vector<OneRingResult>& results, const FieldGraph& g, double seconds) {
  std::unordered_map<int, const FieldNode*> node;
  for (const FieldNode& n : g.nodes) node[n.vertex] = &n;
  int passed = 0, exact = 0;
  nlohmann::ordered_json by_start = {{"frames", 0}, {"conforming", 0}, {"charts", 0}};
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  for (const OneRingResult& r : results) {
    passed += r.passed, exact += r.exact;
    if (r.passed && !r.exact) by_start[one_ring_start_name(r.start)] = by_start[one_ring_start_name(r.start)].get<int>() + 1;
    if (r.passed) continue;
    const auto it = node.find(r.vertex);
    nlohmann::ordered_json type = nullptr;
    if (it != node.end() && it->second->type >= 0) type = it->second->type;
    failures.push_back({{"vertex", r.vertex},
                        {"boundary", r.boundary},
                        {"class", it == node.end() ? "not_a_node" : node_class_name(it->second->cls)},
                        {"type", type},
                        {"failure", one_ring_failure_name(r.failure)},
                        {"residual", r.residual},
                        {"min_det", r.min_det},
                        {"reason", r.reason}});
  }
  const int tested = static_cast<int>(results.size());
  return {{"tested", tested}, {"passed", passed}, {"failed", tested - passed}, {"exact", exact},
          {"passed_by_start", by_start},
          {"seconds", seconds}, {"failures", failures}};
}

}  // namespace hexable
