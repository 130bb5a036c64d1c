#include "core/mesh/vertex_type_bounds.h"

#include <algorithm>

namespace hexable {

bool within_table_bounds(const HexTopology& t, int v, const VertexTypeTable& table) {
  const bool boundary = t.vertex_boundary[v];
  const VertexTypeConvention& c = (boundary ? table.boundary() : table.interior()).convention;
  if (c.max_hexahedra && t.hex_valence(v) > *c.max_hexahedra) return false;
  const auto allowed = [](const std::vector<int>& set, int val) { return std::find(set.begin(), set.end(), val) != set.end(); };
  for (int i = t.vertex_edge_offsets[v]; i < t.vertex_edge_offsets[v + 1]; ++i) {
    const int e = t.vertex_edges[i];
    if (!allowed(t.edge_boundary[e] ? c.boundary_valences : c.interior_valences, t.edge_valence[e])) return false;
  }
  return true;
}

}  // namespace hexable
