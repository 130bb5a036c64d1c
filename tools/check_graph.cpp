#include "tools/check_graph.h"

#include "core/field/graph_vtk.h"

namespace hexable::cli {

namespace {
enum Part { kArc, kNode, kNonMeshableEdge, kFeatureEdge, kBoundaryTriangle };
}  // namespace

std::string write_check_graph_vtk(const TetMesh& m, const Meshability& r) {
  io::VtkLegacy vtk = graph_vtk(m, r.graph);
  io::VtkArray part{"part", 1, std::vector<double>(r.graph.arcs.size(), kArc)}, defect{"defect", 1, {}};
  part.values.resize(vtk.num_cells(), kNode);
  defect.values.assign(vtk.num_cells(), 0);
  // The graph's arrays, in graph_vtk's order (index, compound, boundary, node_class, node_type),
  // on an added cell: no index, not compound, no node class or type.
  auto add = [&](int type, std::span<const int> ids, Part p, int code, bool on_boundary) {
    vtk.add_cell(type, ids);
    part.values.push_back(p);
    defect.values.push_back(code);
    const double fill[] = {0, 0, static_cast<double>(on_boundary), -1, -1};
    for (int i = 0; i < 5; ++i) vtk.cell_data[i].values.push_back(fill[i]);
  };
  for (int e = 0; e < m.num_edges(); ++e)
    if (r.edge[e] != EdgeDefect::none) add(3, m.edges[e], kNonMeshableEdge, static_cast<int>(r.edge[e]), m.edge_boundary[e]);
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) add(3, m.edges[e], kFeatureEdge, 0, m.edge_boundary[e]);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] < 0) add(5, m.half_face_vertices(h), kBoundaryTriangle, 0, true);
  vtk.cell_data.push_back(std::move(part));
  vtk.cell_data.push_back(std::move(defect));
  return io::write_vtk_legacy(vtk);
}

}  // namespace hexable::cli
