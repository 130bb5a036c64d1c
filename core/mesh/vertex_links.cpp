#include "core/mesh/vertex_links.h"

#include <algorithm>
#include <vector>

namespace hexable {

void vertex_link(const HexMesh& mesh, const HexTopology& topo, int v, VertexLink& link) {
  const int e0 = topo.vertex_edge_offsets[v], e1 = topo.vertex_edge_offsets[v + 1];
  link.num_vertices = e1 - e0;
  link.triangles.clear();
  const auto link_vertex = [&](int w) {
    for (int i = e0; i < e1; ++i) {
      const auto& ab = topo.edge_vertices[topo.vertex_edges[i]];
      if (ab[0] == w || ab[1] == w) return i - e0;
    }
    return -1;  // unreachable: every hex edge at v is in vertex_edges
  };
  for (int i = topo.vertex_hex_offsets[v]; i < topo.vertex_hex_offsets[v + 1]; ++i) {
    const auto& hex = mesh.hexes[topo.vertex_hexes[i]];
    const int c = static_cast<int>(std::find(hex.begin(), hex.end(), v) - hex.begin());
    const auto& n = hex_local::kCornerNeighbors[c];
    link.triangles.push_back({link_vertex(hex[n[0]]), link_vertex(hex[n[1]]), link_vertex(hex[n[2]])});
  }
}

}  // namespace hexable
