#include "core/mesh/hopf_poincare.h"

#include <algorithm>
#include <numeric>

#include "core/util/union_find.h"

namespace hexable {

HexHopfPoincare hex_hopf_poincare(const HexTopology& t, const SingularityGraph& g) {
  // Sum numerators over the common denominator 8 first, then reduce once.
  std::int64_t nodes8 = 0;
  for (const int v : g.nodes) nodes8 += t.vertex_boundary[v] ? 4 - t.hex_valence(v) : 8 - t.hex_valence(v);
  return {Rational(nodes8, 8), Rational(-g.open_index4_sum(), 4)};
}

std::vector<QuadHopfPoincare> quad_hopf_poincare(const HexTopology& t) {
  const int nb = static_cast<int>(t.boundary_quads.size());
  // Boundary quads by edge: (edge, position in boundary_quads), sorted, to join neighbours.
  std::vector<std::pair<int, int>> by_edge;
  by_edge.reserve(4 * static_cast<std::size_t>(nb));
  const auto edge_of = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    for (int i = t.vertex_edge_offsets[lo]; i < t.vertex_edge_offsets[lo + 1]; ++i)
      if (t.edge_vertices[t.vertex_edges[i]][1] == hi) return t.vertex_edges[i];
    return -1;  // unreachable: quad sides are edges
  };
  for (int i = 0; i < nb; ++i) {
    const auto& q = t.quad_vertices[t.boundary_quads[i]];
    for (int k = 0; k < 4; ++k) by_edge.emplace_back(edge_of(q[k], q[(k + 1) % 4]), i);
  }
  std::sort(by_edge.begin(), by_edge.end());
  std::vector<int> parent(nb);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 1; i < by_edge.size(); ++i)
    if (by_edge[i].first == by_edge[i - 1].first)
      parent[find_root(parent, by_edge[i].second)] = find_root(parent, by_edge[i - 1].second);
  // Components numbered by their first boundary quad.
  std::vector<int> component(nb, -1), root_component(nb, -1);
  int count = 0;
  for (int i = 0; i < nb; ++i) {
    const int r = find_root(parent, i);
    if (root_component[r] < 0) root_component[r] = count++;
    component[i] = root_component[r];
  }
  std::vector<QuadHopfPoincare> out(count);
  std::vector<std::int64_t> idx4(count, 0), verts(count, 0), edges(count, 0);
  for (int c = 0; c < count; ++c) out[c].component = c;
  for (int i = 0; i < nb; ++i) ++out[component[i]].quads;
  for (std::size_t i = 0; i < by_edge.size(); ++i)
    if (i == 0 || by_edge[i].first != by_edge[i - 1].first) ++edges[component[by_edge[i].second]];
  // Quad valence of each vertex within each component: (vertex, component) pairs, sorted.
  std::vector<std::pair<int, int>> corners;
  corners.reserve(4 * static_cast<std::size_t>(nb));
  for (int i = 0; i < nb; ++i)
    for (const int v : t.quad_vertices[t.boundary_quads[i]]) corners.emplace_back(v, component[i]);
  std::sort(corners.begin(), corners.end());
  for (std::size_t i = 0; i < corners.size();) {
    std::size_t j = i;
    while (j < corners.size() && corners[j] == corners[i]) ++j;
    const int c = corners[i].second;
    ++verts[c];
    idx4[c] += 4 - static_cast<std::int64_t>(j - i);
    i = j;
  }
  for (int c = 0; c < count; ++c) {
    out[c].sum = Rational(idx4[c], 4);
    out[c].euler_characteristic = static_cast<int>(verts[c] - edges[c] + out[c].quads);
  }
  return out;
}

}  // namespace hexable
