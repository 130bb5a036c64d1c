#include "core/field/graph_vtk.h"

#include <string>

#include "core/io/vtk_legacy.h"

namespace hexable {

io::VtkLegacy graph_vtk(const TetMesh& m, const FieldGraph& g) {
  io::VtkLegacy vtk;
  vtk.title = "hexable field singularity graph";
  vtk.points.assign(m.points.begin(), m.points.end());
  io::VtkArray index{"index", 1, {}}, compound{"compound", 1, {}}, boundary{"boundary", 1, {}},
      cls{"node_class", 1, {}}, type{"node_type", 1, {}};
  // The number of the node's table id (I03 -> 3, B017 -> 17; `boundary` tells the table).
  auto type_number = [&](const FieldNode& n) {
    if (n.type < 0 || !g.vertex_types) return -1;
    const auto& list = n.boundary ? g.vertex_types->boundary() : g.vertex_types->interior();
    return std::stoi(list.types[n.type].id.substr(1));
  };
  for (const SingularArc& a : g.arcs) {
    vtk.add_cell(4, g.vertices(a));
    index.values.push_back(a.index4 / 4.0);
    compound.values.push_back(g.kind(a) == EdgeKind::compound);
    boundary.values.push_back(a.boundary);
    cls.values.push_back(-1);
    type.values.push_back(-1);
  }
  for (const FieldNode& n : g.nodes) {
    const int v[1] = {n.vertex};
    vtk.add_cell(1, v);
    index.values.push_back(0);
    compound.values.push_back(n.cls == NodeClass::compound);
    boundary.values.push_back(n.boundary);
    cls.values.push_back(static_cast<int>(n.cls));
    type.values.push_back(type_number(n));
  }
  for (auto* a : {&index, &compound, &boundary, &cls, &type}) vtk.cell_data.push_back(std::move(*a));
  return vtk;
}

std::string write_graph_vtk(const TetMesh& m, const FieldGraph& g) { return io::write_vtk_legacy(graph_vtk(m, g)); }

}  // namespace hexable
