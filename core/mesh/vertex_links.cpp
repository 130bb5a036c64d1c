#include "core/mesh/vertex_links.h"

#include <algorithm>
#include <array>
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

std::vector<int> misglued_link_vertices(const HexTopology& topo) {
  // (corner, its two neighbours in the quad, the quad) for every corner of every quad, sorted:
  // equal corner triples of different quads are next to each other.
  std::vector<std::array<int, 4>> corners;
  corners.reserve(4 * topo.quad_vertices.size());
  for (int q = 0; q < topo.num_quads(); ++q) {
    const auto& f = topo.quad_vertices[q];
    for (int k = 0; k < 4; ++k) {
      const int a = f[(k + 1) % 4], b = f[(k + 3) % 4];
      corners.push_back({f[k], std::min(a, b), std::max(a, b), q});
    }
  }
  std::sort(corners.begin(), corners.end());
  std::vector<int> out;
  for (std::size_t i = 1; i < corners.size(); ++i) {
    const auto &x = corners[i - 1], &y = corners[i];
    if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2] && x[3] != y[3] && (out.empty() || out.back() != x[0]))
      out.push_back(x[0]);
  }
  return out;
}

}  // namespace hexable
