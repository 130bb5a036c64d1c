#include "core/mesh/graph_layout_vtk.h"

namespace hexable {

namespace {
constexpr const char* kArrays[] = {"index", "compound", "boundary", "node_class", "node_type", "valence", "hex_valence", "id"};
constexpr int kNumArrays = 8;

void push(io::VtkLegacy& vtk, const double (&v)[kNumArrays]) {
  for (int i = 0; i < kNumArrays; ++i) vtk.cell_data[i].values.push_back(v[i]);
}
}  // namespace

io::VtkLegacy graph_layout_vtk(const std::string& title, const std::vector<std::array<double, 3>>& points,
                               const SingularArcs& arcs, const std::vector<GraphArcCell>& arc_cells,
                               const std::vector<GraphNodeCell>& nodes) {
  io::VtkLegacy vtk;
  vtk.title = title;
  vtk.points = points;
  for (const char* name : kArrays) vtk.cell_data.push_back({name, 1, {}});
  for (std::size_t k = 0; k < arcs.arcs.size(); ++k) {
    const GraphArcCell& a = arc_cells[k];
    vtk.add_cell(4, arcs.vertices(arcs.arcs[k]));
    push(vtk, {a.index, double(a.compound), double(a.boundary), -1, -1, double(a.valence), -1, double(k)});
  }
  for (const GraphNodeCell& n : nodes) {
    const int v[1] = {n.vertex};
    vtk.add_cell(1, v);
    push(vtk, {0, double(n.compound), double(n.boundary), double(n.node_class), double(n.node_type), -1,
               double(n.hex_valence), double(n.vertex)});
  }
  return vtk;
}

void add_graph_layout_cell(io::VtkLegacy& vtk, int type, std::span<const int> ids, bool boundary, int id) {
  vtk.add_cell(type, ids);
  push(vtk, {0, 0, double(boundary), -1, -1, -1, -1, double(id)});
}

}  // namespace hexable
