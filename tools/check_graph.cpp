#include "tools/check_graph.h"

#include "core/field/graph_vtk.h"
#include "core/mesh/graph_layout_vtk.h"

namespace hexable::cli {

namespace {
enum Part { kArc, kNode, kNonMeshableEdge, kFeatureEdge, kBoundaryTriangle };
}  // namespace

std::string write_check_graph_vtk(const TetMesh& m, const Meshability& r) {
  io::VtkLegacy vtk = graph_vtk(m, r.graph);
  io::VtkArray part{"part", 1, std::vector<double>(r.graph.arcs.size(), kArc)}, defect{"defect", 1, {}};
  part.values.resize(vtk.num_cells(), kNode);
  defect.values.assign(vtk.num_cells(), 0);
  // An added cell: the graph layout's arrays with its boundary flag and id (edge e7 -> 7,
  // half-face f9 -> 9).
  auto add = [&](int type, std::span<const int> ids, Part p, int code, bool on_boundary, int id) {
    add_graph_layout_cell(vtk, type, ids, on_boundary, id);
    part.values.push_back(p);
    defect.values.push_back(code);
  };
  for (int e = 0; e < m.num_edges(); ++e)
    if (r.edge[e] != EdgeDefect::none)
      add(3, m.edges[e], kNonMeshableEdge, static_cast<int>(r.edge[e]), m.edge_boundary[e], e);
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) add(3, m.edges[e], kFeatureEdge, 0, m.edge_boundary[e], e);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] < 0) add(5, m.half_face_vertices(h), kBoundaryTriangle, 0, true, h);
  vtk.cell_data.push_back(std::move(part));
  vtk.cell_data.push_back(std::move(defect));
  return io::write_vtk_legacy(vtk);
}

}  // namespace hexable::cli
