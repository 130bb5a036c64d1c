#include "core/mesh/hex_singularity_graph.h"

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

io::VtkLegacy singularity_graph_vtk(const HexMesh& mesh, const HexTopology& t, const SingularityGraph& g) {
  io::VtkLegacy vtk;
  vtk.title = "hexable singularity graph";
  std::vector<int> point_of(t.num_vertices, -1);
  io::VtkArray valence{"valence", 1, {}}, index{"index", 1, {}}, arc{"arc", 1, {}}, boundary{"boundary", 1, {}};
  io::VtkArray node{"node", 1, {}}, hex_valence{"hex_valence", 1, {}};
  for (int e = 0; e < t.num_edges(); ++e) {
    if (g.edge_arc[e] < 0) continue;
    int ids[2];
    for (int k = 0; k < 2; ++k) {
      const int v = t.edge_vertices[e][k];
      if (point_of[v] < 0) {
        point_of[v] = static_cast<int>(vtk.points.size());
        vtk.points.push_back(mesh.points[v]);
        node.values.push_back(g.is_node[v]);
        hex_valence.values.push_back(t.hex_valence(v));
      }
      ids[k] = point_of[v];
    }
    vtk.add_cell(3, ids);
    valence.values.push_back(t.edge_valence[e]);
    index.values.push_back(edge_index4(t, e) / 4.0);
    arc.values.push_back(g.edge_arc[e]);
    boundary.values.push_back(t.edge_boundary[e]);
  }
  vtk.cell_data = {valence, index, arc, boundary};
  vtk.point_data = {node, hex_valence};
  return vtk;
}

}  // namespace hexable
