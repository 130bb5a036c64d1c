#include "core/mesh/hex_singularity_graph.h"

#include "core/mesh/graph_layout_vtk.h"
#include "core/topology/vertex_type_list.h"

namespace hexable {

SingularityGraph singularity_graph(const HexTopology& t, const std::vector<char>& nonmanifold) {
  SingularityGraph g;
  std::vector<EdgeIndex> index(t.num_edges());
  for (int e = 0; e < t.num_edges(); ++e) {
    const int i4 = edge_index4(t, e);
    index[e] = {static_cast<std::int16_t>(i4), i4 != 0, static_cast<bool>(t.edge_boundary[e])};
  }
  const SingularIncidence inc = singular_incidence(t.num_vertices, t.edge_vertices, index);
  g.is_node.assign(t.num_vertices, 0);
  // A vertex on a singular edge is a node unless it continues exactly one arc: two singular edges
  // of equal index and kind (both interior or both boundary), an interior arc not touching the
  // boundary, and a manifold link.
  for (int v = 0; v < t.num_vertices; ++v) {
    const std::span<const int> at = inc.at(v);
    if (at.empty()) continue;
    const bool continues = at.size() == 2 && !nonmanifold[v] && index[at[0]].index4 == index[at[1]].index4 &&
                           index[at[0]].boundary == index[at[1]].boundary &&
                           (index[at[0]].boundary || !t.vertex_boundary[v]);
    if (!continues) {
      g.is_node[v] = 1;
      g.nodes.push_back(v);
    }
  }
  trace_arcs(t.edge_vertices, index, inc, g.is_node, g);
  return g;
}

io::VtkLegacy singularity_graph_vtk(const HexMesh& mesh, const HexTopology& t, const SingularityGraph& g,
                                    const std::vector<const VertexTypeEntry*>* types) {
  std::vector<GraphArcCell> arcs;
  for (const SingularArc& a : g.arcs)
    arcs.push_back({a.index4 / 4.0, false, a.boundary, t.edge_valence[g.edges(a)[0]]});
  std::vector<GraphNodeCell> nodes;
  for (int v : g.nodes) {
    const VertexTypeEntry* e = types ? (*types)[v] : nullptr;
    nodes.push_back({v, false, t.vertex_boundary[v] != 0, 0, e ? std::stoi(e->id.substr(1)) : -1, t.hex_valence(v)});
  }
  return graph_layout_vtk("hexable hex singularity graph", mesh.points, g, arcs, nodes);
}

}  // namespace hexable
