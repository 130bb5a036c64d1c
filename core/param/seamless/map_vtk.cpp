#include "core/param/seamless/map_vtk.h"

#include <Eigen/Dense>

#include "core/io/vtk_legacy.h"
#include "core/util/rotation_eigen.h"

namespace hexable {

std::string write_map_vtk(const TetMesh& m, const ParamMap& p) {
  io::VtkLegacy v;
  v.title = "hexable seamless map: per-corner parameter coordinates u";
  io::VtkArray u{"u", 3, {}}, vertex{"vertex", 1, {}}, tet{"tet", 1, {}}, det{"det", 1, {}}, tree{"tree", 1, {}};
  for (int t = 0; t < m.num_tets(); ++t) {
    Eigen::Matrix3d ue, xe;
    std::array<int, 4> ids;
    for (int k = 0; k < 4; ++k) {
      const int w = m.tets[t][k];
      v.points.push_back(m.points[w]);
      ids[k] = 4 * t + k;
      for (int a = 0; a < 3; ++a) u.values.push_back(p.u[t][k][a]);
      vertex.values.push_back(w);
      if (k == 0) continue;
      ue.col(k - 1) = p.u[t][k] - p.u[t][0];
      xe.col(k - 1) = to_eigen(sub(m.points[w], m.points[m.tets[t][0]]));
    }
    v.add_cell(10, ids);
    tet.values.push_back(t);
    det.values.push_back(ue.determinant() / xe.determinant());
    int on_tree = 0;
    for (int k = 0; k < 4; ++k) on_tree += p.tree_face[half_face(t, k)];
    tree.values.push_back(on_tree);
  }
  v.point_data = {u, vertex};
  v.cell_data = {tet, det, tree};
  return io::write_vtk_legacy(v);
}

}  // namespace hexable
