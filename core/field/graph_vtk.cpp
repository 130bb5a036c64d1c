#include "core/field/graph_vtk.h"

#include <string>

#include "core/io/vtk_legacy.h"
#include "core/mesh/graph_layout_vtk.h"

namespace hexable {

io::VtkLegacy graph_vtk(const TetMesh& m, const FieldGraph& g) {
  // The number of the node's table id (I03 -> 3, B017 -> 17; `boundary` tells the table).
  auto type_number = [&](const FieldNode& n) {
    if (n.type < 0 || !g.vertex_types) return -1;
    const auto& list = n.boundary ? g.vertex_types->boundary() : g.vertex_types->interior();
    return std::stoi(list.types[n.type].id.substr(1));
  };
  std::vector<GraphArcCell> arcs;
  for (const SingularArc& a : g.arcs) {
    const bool compound = g.kind(a) == EdgeKind::compound;
    arcs.push_back({a.index4 / 4.0, compound, a.boundary, compound ? -1 : valence_of_index(a.index4, a.boundary)});
  }
  std::vector<GraphNodeCell> nodes;
  for (const FieldNode& n : g.nodes)
    nodes.push_back({n.vertex, n.cls == NodeClass::compound, n.boundary, static_cast<int>(n.cls), type_number(n), -1});
  return graph_layout_vtk("hexable field singularity graph", m.points, g, arcs, nodes);
}

std::string write_graph_vtk(const TetMesh& m, const FieldGraph& g) { return io::write_vtk_legacy(graph_vtk(m, g)); }

}  // namespace hexable
