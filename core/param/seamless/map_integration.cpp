#include "core/param/seamless/map_integration.h"

#include <algorithm>

#include "core/mesh/dual_tree.h"
#include "core/param/seamless/seamless_system.h"
#include "core/util/rotation_eigen.h"

namespace hexable {

namespace {

int slot_of(const TetMesh& m, int t, int v) {
  return static_cast<int>(std::find(m.tets[t].begin(), m.tets[t].end(), v) - m.tets[t].begin());
}

// u of tetrahedron t with Jacobian j, given the value ua at its vertex a.
void place(const TetMesh& m, int t, const Eigen::Matrix3d& j, int a, const Eigen::Vector3d& ua, ParamMap& p) {
  const Eigen::Vector3d pa = to_eigen(m.points[a]);
  for (int k = 0; k < 4; ++k) p.u[t][k] = j * (to_eigen(m.points[m.tets[t][k]]) - pa) + ua;
}

}  // namespace

ParamMap integrate_map(const TetMesh& m, const OctField& f, const Eigen::VectorXd& x) {
  const int n = m.num_tets();
  ParamMap p;
  p.u.resize(n);
  p.tree_face.assign(m.num_half_faces(), 0);
  auto jac = [&](int t) {
    Eigen::Matrix3d j;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) j(r, c) = x[9 * t + 3 * r + c];
    return j;
  };
  walk_dual_tree(m, [&](int t) { place(m, t, jac(t), m.tets[t][0], Eigen::Vector3d::Zero(), p); },
                 [&](int i, int h, int j) {
                   p.tree_face[h] = p.tree_face[m.opposite[h]] = 1;
                   const int k = h % 4, a = m.tets[i][(k + 1) % 4];  // a vertex of the shared face
                   place(m, j, jac(j), a, matching_matrix(f.matching[h]) * p.u[i][(k + 1) % 4], p);
                 });
  return p;
}

std::vector<FaceTransition> face_transitions(const TetMesh& m, const OctField& f, const ParamMap& p) {
  std::vector<FaceTransition> out;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h) continue;  // boundary (-1) or counted from the lower half-face
    const int i = m.half_face_tet(h), j = m.half_face_tet(o);
    const Eigen::Matrix3d r = matching_matrix(f.matching[h]);
    std::array<Eigen::Vector3d, 3> t;
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      if (k == h % 4) continue;
      const int v = m.tets[i][k];
      t[n++] = p.u[j][slot_of(m, j, v)] - r * p.u[i][k];
    }
    FaceTransition ft{h, (t[0] + t[1] + t[2]) / 3, 0};
    for (const auto& ti : t) ft.spread = std::max(ft.spread, (ti - ft.t).norm());
    out.push_back(ft);
  }
  return out;
}

}  // namespace hexable
