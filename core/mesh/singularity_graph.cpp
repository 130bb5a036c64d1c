#include "core/mesh/singularity_graph.h"

#include <algorithm>

namespace hexable {

int SingularityGraph::num_open_arcs() const {
  return static_cast<int>(std::count_if(arcs.begin(), arcs.end(), [](const SingularArc& a) { return !a.closed; }));
}
int SingularityGraph::num_closed_arcs() const { return static_cast<int>(arcs.size()) - num_open_arcs(); }

namespace {

// Singular edges at v, gathered into a small buffer.
void singular_edges_at(const HexTopology& t, int v, std::vector<int>& out) {
  out.clear();
  for (int i = t.vertex_edge_offsets[v]; i < t.vertex_edge_offsets[v + 1]; ++i) {
    const int e = t.vertex_edges[i];
    if (edge_index_quarters(t, e) != 0) out.push_back(e);
  }
}

int other_end(const HexTopology& t, int e, int v) { return t.edge_vertices[e][0] == v ? t.edge_vertices[e][1] : t.edge_vertices[e][0]; }

}  // namespace

SingularityGraph singularity_graph(const HexTopology& t, const std::vector<char>& nonmanifold) {
  SingularityGraph g;
  g.is_node.assign(t.num_vertices, 0);
  g.edge_arc.assign(t.num_edges(), -1);
  std::vector<int> at;
  // A vertex on a singular edge is a node unless it continues exactly one arc: two singular edges
  // of equal index and kind (both interior or both boundary), an interior arc not touching the
  // boundary, and a manifold link.
  for (int v = 0; v < t.num_vertices; ++v) {
    singular_edges_at(t, v, at);
    if (at.empty()) continue;
    bool continues = at.size() == 2 && !nonmanifold[v] &&
                     edge_index_quarters(t, at[0]) == edge_index_quarters(t, at[1]) &&
                     t.edge_boundary[at[0]] == t.edge_boundary[at[1]] &&
                     (t.edge_boundary[at[0]] || !t.vertex_boundary[v]);
    if (!continues) {
      g.is_node[v] = 1;
      g.nodes.push_back(v);
    }
  }
  // Trace arcs from nodes first, then the remaining (closed) cycles, in edge-id order.
  const auto trace = [&](int e, int from) {
    SingularArc arc;
    arc.index_quarters = edge_index_quarters(t, e);
    arc.boundary = t.edge_boundary[e];
    arc.vertices.push_back(from);
    const int id = static_cast<int>(g.arcs.size());
    int v = from;
    for (;;) {
      g.edge_arc[e] = id;
      arc.edges.push_back(e);
      v = other_end(t, e, v);
      if (g.is_node[v]) {
        arc.vertices.push_back(v);
        break;
      }
      singular_edges_at(t, v, at);
      const int next = at[0] == e ? at[1] : at[0];
      if (g.edge_arc[next] >= 0) {  // back at the start of a cycle
        arc.closed = true;
        break;
      }
      arc.vertices.push_back(v);
      e = next;
    }
    g.arcs.push_back(std::move(arc));
  };
  for (const int v : g.nodes) {
    singular_edges_at(t, v, at);
    const std::vector<int> starts = at;
    for (const int e : starts)
      if (g.edge_arc[e] < 0) trace(e, v);
  }
  for (int e = 0; e < t.num_edges(); ++e)
    if (edge_index_quarters(t, e) != 0 && g.edge_arc[e] < 0) trace(e, t.edge_vertices[e][0]);
  // Number arcs by their smallest edge so that the order does not depend on the tracing.
  std::vector<int> order(g.arcs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const auto smallest = [&](int a) { return *std::min_element(g.arcs[a].edges.begin(), g.arcs[a].edges.end()); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return smallest(a) < smallest(b); });
  std::vector<SingularArc> sorted;
  std::vector<int> renumber(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    renumber[order[i]] = static_cast<int>(i);
    sorted.push_back(std::move(g.arcs[order[i]]));
  }
  g.arcs = std::move(sorted);
  for (auto& a : g.edge_arc)
    if (a >= 0) a = renumber[a];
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
    index.values.push_back(edge_index_quarters(t, e) / 4.0);
    arc.values.push_back(g.edge_arc[e]);
    boundary.values.push_back(t.edge_boundary[e]);
  }
  vtk.cell_data = {valence, index, arc, boundary};
  vtk.point_data = {node, hex_valence};
  return vtk;
}

}  // namespace hexable
