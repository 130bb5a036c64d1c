#include "core/mesh/vertex_links.h"

#include <algorithm>
#include <numeric>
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

namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

int after(const std::array<int, 3>& tri, int x) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == x) return tri[(k + 1) % 3];
  return -1;
}
int before(const std::array<int, 3>& tri, int x) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == x) return tri[(k + 2) % 3];
  return -1;
}

}  // namespace

LinkShape link_shape(const VertexLink& link) {
  const int nv = link.num_vertices, nt = static_cast<int>(link.triangles.size());
  if (nv == 0 || nt == 0) return LinkShape::other;
  // Links are small: a dense table of the triangle on the left of each directed edge a->b.
  thread_local std::vector<int> left, parent, around, first;
  left.assign(static_cast<std::size_t>(nv) * nv, -1);
  parent.resize(nv);
  std::iota(parent.begin(), parent.end(), 0);
  around.assign(nv, 0);
  first.assign(nv, -1);
  for (int t = 0; t < nt; ++t) {
    const auto& tri = link.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (a < 0 || a >= nv || b < 0 || b >= nv || a == b) return LinkShape::other;
      int& slot = left[static_cast<std::size_t>(a) * nv + b];
      if (slot >= 0) return LinkShape::other;  // two triangles on one side of an edge
      slot = t;
      ++around[a];
      if (first[a] < 0) first[a] = t;
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  }
  const auto triangle_with = [&](int a, int b) { return left[static_cast<std::size_t>(a) * nv + b]; };
  int directed = 0, boundary = 0;
  for (int a = 0; a < nv; ++a)
    for (int b = 0; b < nv; ++b)
      if (triangle_with(a, b) >= 0) {
        ++directed;
        if (triangle_with(b, a) < 0) ++boundary;
      }
  for (int x = 0; x < nv; ++x) {
    if (around[x] == 0 || find_root(parent, x) != find_root(parent, 0)) return LinkShape::other;
    // Walk the fan of x forwards from one of its triangles, then backwards if it is open: it
    // must reach all triangles at x (one cycle or one path).
    const int start = first[x];
    int seen = 1;
    bool open = false;
    for (int t = start;;) {
      const int next = triangle_with(x, before(link.triangles[t], x));
      if (next < 0) {
        open = true;
        break;
      }
      if (next == start) break;
      ++seen, t = next;
      if (seen > around[x]) return LinkShape::other;
    }
    if (open)
      for (int t = start;;) {
        const int prev = triangle_with(after(link.triangles[t], x), x);
        if (prev < 0) break;
        ++seen, t = prev;
        if (seen > around[x]) return LinkShape::other;
      }
    if (seen != around[x]) return LinkShape::other;
  }
  const int edges = (directed + boundary) / 2;  // interior edges twice, boundary edges once
  const int euler = nv - edges + nt;
  if (boundary == 0) return euler == 2 ? LinkShape::sphere : LinkShape::other;
  return euler == 1 ? LinkShape::disc : LinkShape::other;
}

}  // namespace hexable
