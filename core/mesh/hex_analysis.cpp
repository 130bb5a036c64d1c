#include "core/mesh/hex_analysis.h"

namespace hexable {

HexAnalysis analyze_hex_mesh(const HexMesh& mesh) {
  HexAnalysis a;
  a.topo = build_topology(mesh);
  analyze_topology(mesh, a.topo, a);
  return a;
}

void analyze_topology(const HexMesh& mesh, const HexTopology& t, HexAnalysis& a) {
  a.interior_edge_valence.clear();
  a.boundary_edge_valence.clear();
  a.nonmanifold_vertices.clear();
  for (int e = 0; e < t.num_edges(); ++e)
    ++(t.edge_boundary[e] ? a.boundary_edge_valence : a.interior_edge_valence)[t.edge_valence[e]];
  a.link_shapes.assign(t.num_vertices, LinkShape::other);
  a.nonmanifold.assign(t.num_vertices, 0);
  VertexLink link;
  for (int v = 0; v < t.num_vertices; ++v) {
    if (!t.vertex_used[v]) continue;
    vertex_link(mesh, t, v, link);
    const LinkShape s = link_shape(link);
    a.link_shapes[v] = s;
    // An interior vertex must have a sphere, a boundary vertex a disc (thesis 2.1.3).
    const bool manifold = t.vertex_boundary[v] ? s == LinkShape::disc : s == LinkShape::sphere;
    if (!manifold) {
      a.nonmanifold[v] = 1;
      a.nonmanifold_vertices.push_back(v);
    }
  }
  a.graph = singularity_graph(t, a.nonmanifold);
  a.hopf_poincare = hex_hopf_poincare(t, a.graph);
  a.quad_hopf_poincare = quad_hopf_poincare(t);
}

}  // namespace hexable
