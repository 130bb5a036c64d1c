// The angle at the edge a-b between the half-planes through p and through q, in [0, pi]: the
// dihedral angle of the tetrahedron abpq at its edge ab. Sums of it around an edge give the
// valence of the edge (thesis 2.1, the mesh's own; 7.5.1, the image under a map).
#pragma once
#include <cmath>

#include "core/util/vec3.h"

namespace hexable {

inline double wedge_angle(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& q) {
  const Vec3 e = unit(sub(b, a));
  Vec3 side[2] = {sub(p, a), sub(q, a)};
  for (Vec3& x : side) {
    const double d = dot(x, e);
    for (int k = 0; k < 3; ++k) x[k] -= d * e[k];
  }
  const Vec3 c = cross(side[0], side[1]);
  return std::atan2(std::sqrt(dot(c, c)), dot(side[0], side[1]));
}

}  // namespace hexable
