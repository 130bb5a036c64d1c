#include "core/mesh/hex_analysis.h"

#include <algorithm>

namespace hexable {

HexAnalysis analyze_hex_mesh(const HexMesh& mesh, const VertexTypeTable* table) {
  HexAnalysis a;
  a.topo = build_topology(mesh);
  analyze_topology(mesh, a.topo, table, a);
  return a;
}

void analyze_topology(const HexMesh& mesh, const HexTopology& t, const VertexTypeTable* table, HexAnalysis& a) {
  a.interior_edge_valence.clear();
  a.boundary_edge_valence.clear();
  a.nonmanifold_vertices.clear();
  for (int e = 0; e < t.num_edges(); ++e)
    ++(t.edge_boundary[e] ? a.boundary_edge_valence : a.interior_edge_valence)[t.edge_valence[e]];
  a.link_shapes.assign(t.num_vertices, LinkShape::other);
  a.nonmanifold.assign(t.num_vertices, 0);
  a.vertex_type.assign(table ? t.num_vertices : 0, nullptr);
  a.vertex_types.reset();
  if (table) a.vertex_types.emplace();
  std::vector<std::pair<const VertexTypeEntry*, int>> found;  // few distinct types per mesh
  VertexLink link;
  const std::vector<int> misglued = misglued_link_vertices(t);
  for (int v = 0; v < t.num_vertices; ++v) {
    if (!t.vertex_used[v]) continue;
    if (std::binary_search(misglued.begin(), misglued.end(), v)) {
      a.nonmanifold[v] = 1;  // a link glued across no common quad: its shape is no test
      a.nonmanifold_vertices.push_back(v);
      if (table) ++a.vertex_types->outside;
      continue;
    }
    vertex_link(mesh, t, v, link);
    // A table type is an oriented sphere or disc, so a hit settles the link's shape too; only
    // links outside the tables need the general test.
    const VertexTypeEntry* type = table ? table->classify_entry(link) : nullptr;
    const LinkShape s = type ? (type->boundary.empty() ? LinkShape::sphere : LinkShape::disc) : link_shape(link);
    a.link_shapes[v] = s;
    // An interior vertex must have a sphere, a boundary vertex a disc (thesis 2.1.3).
    const bool manifold = t.vertex_boundary[v] ? s == LinkShape::disc : s == LinkShape::sphere;
    if (!manifold) {
      a.nonmanifold[v] = 1;
      a.nonmanifold_vertices.push_back(v);
      type = nullptr;
    }
    if (!table) continue;
    a.vertex_type[v] = type;
    if (!type) {
      ++a.vertex_types->outside;
      continue;
    }
    auto it = std::find_if(found.begin(), found.end(), [&](const auto& f) { return f.first == type; });
    if (it == found.end()) it = found.insert(found.end(), {type, 0});
    ++it->second;
  }
  for (const auto& [type, n] : found) a.vertex_types->by_type[type->id] = n;
  a.graph = singularity_graph(t, a.nonmanifold);
  a.hopf_poincare = hex_hopf_poincare(t, a.graph);
  a.quad_hopf_poincare = quad_hopf_poincare(t);
}

}  // namespace hexable
