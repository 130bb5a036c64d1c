#include "core/repair/geometric/tet_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexable {

double scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const std::array<Vec3, 4> p = {a, b, c, d};
  double largest = 0;
  for (int i = 0; i < 4; ++i) {
    double product = 1;
    for (int j = 0; j < 4; ++j)
      if (j != i) product *= norm(sub(p[j], p[i]));
    largest = std::max(largest, product);
  }
  if (!(largest > 0)) return 0;
  return std::sqrt(2.0) * orient3d(a, b, c, d) / largest;
}

double shape_distortion(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // J = E W^-1 with E = [b - a, c - a, d - a] and W the edges of the unit regular tetrahedron
  // (1, 0, 0), (1/2, sqrt(3)/2, 0), (1/2, sqrt(3)/6, sqrt(2/3)); W^-1 is upper triangular.
  const Vec3 e1 = sub(b, a), e2 = sub(c, a), e3 = sub(d, a);
  const double det_e = dot(e1, cross(e2, e3));
  const double det_w = std::sqrt(2.0) / 2;  // det W = sqrt(3)/2 * sqrt(2/3)
  const double det_j = det_e / det_w;
  if (!(det_j > 0)) return std::numeric_limits<double>::infinity();
  // The columns of J = E W^-1 (W upper triangular, solved column by column): e1,
  // (2 e2 - e1) / sqrt3 and (3 e3 - e1 - e2) / sqrt6.
  const double s3 = std::sqrt(3.0), s6 = std::sqrt(6.0);
  Vec3 j1 = e1, j2, j3;
  for (int k = 0; k < 3; ++k) {
    j2[k] = (2 * e2[k] - e1[k]) / s3;
    j3[k] = (3 * e3[k] - e1[k] - e2[k]) / s6;
  }
  const double frob = dot(j1, j1) + dot(j2, j2) + dot(j3, j3);
  return frob / std::cbrt(det_j * det_j);
}

std::array<Vec3, 4> tet_points(const TetMesh& m, int t, int v, const Vec3& x) {
  std::array<Vec3, 4> p;
  for (int i = 0; i < 4; ++i) p[i] = m.tets[t][i] == v ? x : m.points[m.tets[t][i]];
  return p;
}

TetQuality tet_quality(const TetMesh& m) {
  TetQuality q;
  q.tets = m.num_tets();
  if (q.tets == 0) return q;
  double sum = 0, low = std::numeric_limits<double>::infinity();
  for (int t = 0; t < m.num_tets(); ++t) {
    const std::array<Vec3, 4> p = tet_points(m, t);
    const double sj = scaled_jacobian(p[0], p[1], p[2], p[3]);
    sum += sj;
    low = std::min(low, sj);
    q.inverted += !(sj > 0);
  }
  q.min_scaled_jacobian = low;
  q.mean_scaled_jacobian = sum / q.tets;
  return q;
}

}  // namespace hexable
