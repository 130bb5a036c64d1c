#include "core/repair/geometric/target_edge_length.h"

#include <limits>

namespace hexable {

std::vector<double> target_edge_lengths(const TetMesh& m) {
  std::vector<double> sum(m.num_vertices(), 0);
  std::vector<int> count(m.num_vertices(), 0);
  for (const auto& e : m.edges) {
    const double l = norm(sub(m.points[e[0]], m.points[e[1]]));
    for (int v : e) sum[v] += l, ++count[v];
  }
  for (int v = 0; v < m.num_vertices(); ++v) sum[v] = count[v] ? sum[v] / count[v] : std::numeric_limits<double>::quiet_NaN();
  return sum;
}

}  // namespace hexable
