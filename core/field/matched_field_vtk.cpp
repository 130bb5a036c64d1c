#include "core/field/matched_field_vtk.h"

#include <span>

#include "core/io/vtk_legacy.h"
#include "core/mesh/tet_edit.h"

namespace hexable {

std::string write_matched_field_vtk(TetMesh m, const OctField& f) {
  compact_unused_vertices(m);
  io::VtkLegacy vtk;
  vtk.title = "hexable repaired octahedral field";
  vtk.points.assign(m.points.begin(), m.points.end());
  io::VtkArray frames{"frame", 4, {}}, matching{"matching", 4, {}}, ids{"CellEntityIds", 1, {}};
  for (int t = 0; t < m.num_tets(); ++t) {
    vtk.add_cell(10, m.tets[t]);
    frames.values.insert(frames.values.end(), f.frames[t].begin(), f.frames[t].end());
    for (int i = 0; i < 4; ++i) matching.values.push_back(f.matching[4 * t + i].id());
    ids.values.push_back(0);
  }
  auto feature = [&](int type, std::span<const int> v, int tag) {
    vtk.add_cell(type, v);
    frames.values.insert(frames.values.end(), {1, 0, 0, 0});  // ignored on non-tetrahedra
    matching.values.insert(matching.values.end(), {0, 0, 0, 0});
    ids.values.push_back(tag);
  };
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.tags.vertex[v] >= 0) feature(1, std::array<int, 1>{v}, m.tags.vertex[v]);
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) feature(3, m.edges[e], m.tags.edge[e]);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.tags.half_face[h] >= 0 && (m.opposite[h] < 0 || h < m.opposite[h]))
      feature(5, m.half_face_vertices(h), m.tags.half_face[h]);
  vtk.cell_data.push_back(std::move(frames));
  vtk.cell_data.push_back(std::move(matching));
  vtk.cell_data.push_back(std::move(ids));
  return io::write_vtk_legacy(vtk);
}

}  // namespace hexable
