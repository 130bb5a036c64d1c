#include "core/param/star_start.h"

#include <Eigen/Dense>

#include "core/param/jacobian_energy.h"

namespace hexable {

Eigen::VectorXd chart_start(const TetMesh& m, const OctField& f, const StarSystem& s) {
  const int n = static_cast<int>(s.tets.size());
  std::vector<Eigen::Matrix3d> j(n);
  std::vector<char> set(n, 0);
  // Breadth first over the star's interior faces (those through v), from local tetrahedron 0.
  std::vector<int> queue = {0};
  j[0] = unflatten(s.initial.segment<9>(0));  // F_0^T
  set[0] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q], t = s.tets[i];
    for (int k = 0; k < 4; ++k) {
      if (k == s.vertex_slot[i]) continue;
      const int h = half_face(t, k), o = m.opposite[h];
      if (o < 0) continue;
      const int other = star_local_index(s, m.half_face_tet(o));
      if (set[other]) continue;
      j[other] = oct_matrix(f.matching[h]) * j[i];
      set[other] = 1;
      queue.push_back(other);
    }
  }
  // A star whose dual is not connected (a pinched vertex) keeps the frames on the other parts.
  Eigen::VectorXd x = s.initial;
  for (int i = 0; i < n; ++i)
    if (set[i]) x.segment<9>(9 * i) = flatten(j[i]);
  return x;
}

}  // namespace hexable
