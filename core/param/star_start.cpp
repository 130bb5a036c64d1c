#include "core/param/star_start.h"

#include <Eigen/Dense>
#include <algorithm>

#include "core/util/rotation_eigen.h"

namespace hexable {

Eigen::VectorXd chart_start(const TetMesh& m, const OctField& f, const StarSystem& s) {
  const int n = static_cast<int>(s.tets.size());
  std::vector<Eigen::Matrix3d> j(n);
  std::vector<char> set(n, 0);
  auto local = [&](int t) {
    return static_cast<int>(std::lower_bound(s.tets.begin(), s.tets.end(), t) - s.tets.begin());
  };
  // Breadth first over the star's interior faces (those through v), from local tetrahedron 0.
  std::vector<int> queue = {0};
  j[0] = to_eigen(quat_to_matrix(f.frames[s.tets[0]])).transpose();
  set[0] = 1;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int i = queue[q], t = s.tets[i];
    for (int k = 0; k < 4; ++k) {
      if (k == s.vertex_slot[i]) continue;
      const int h = half_face(t, k), o = m.opposite[h];
      if (o < 0) continue;
      const int other = local(m.half_face_tet(o));
      if (set[other]) continue;
      Eigen::Matrix3d r;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) r(a, b) = f.matching[h].matrix()[a][b];
      j[other] = r * j[i];
      set[other] = 1;
      queue.push_back(other);
    }
  }
  Eigen::VectorXd x(9 * n);
  for (int i = 0; i < n; ++i) {
    // A star whose dual is not connected (a pinched vertex) keeps the frames on the other parts.
    const Eigen::Matrix3d ji = set[i] ? j[i] : Eigen::Matrix3d(to_eigen(quat_to_matrix(f.frames[s.tets[i]])).transpose());
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) x[9 * i + 3 * a + b] = ji(a, b);
  }
  return x;
}

}  // namespace hexable
