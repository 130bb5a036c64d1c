#include "core/operations/frame_smoothing.h"

#include <cmath>

#include "core/field/edge_type.h"

namespace hexable {

namespace {

Quat normalised(Quat q) {
  const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& x : q) x /= l;
  return q;
}

// The smallest rotation taking unit vector a onto unit vector b (both in world space).
Quat rotation_between(const Vec3& a, const Vec3& b) {
  const double c = dot(a, b);
  const Vec3 x = cross(a, b);
  if (c < -1 + 1e-12) {  // opposite: a half turn about any axis orthogonal to a
    const Vec3 o = std::abs(a[0]) < 0.9 ? Vec3{0, -a[2], a[1]} : Vec3{-a[2], 0, a[0]};
    return normalised({0, o[0], o[1], o[2]});
  }
  return normalised({1 + c, x[0], x[1], x[2]});
}

bool constrained_face(const TetMesh& m, int h) {
  return m.opposite[h] < 0 || (!m.tags.half_face.empty() && m.tags.half_face[h] >= 0);
}

}  // namespace

void smooth_frames_fixed_matchings(const TetMesh& m, OctField& f, int iterations) {
  for (int it = 0; it < iterations; ++it)
    for (int t = 0; t < m.num_tets(); ++t) {
      Quat q = f.frames[t];
      Quat sum = q;
      for (int l = 0; l < 4; ++l) {
        const int h = 4 * t + l, o = m.opposite[h];
        if (o < 0) continue;
        Quat e = quat_mul(f.frames[o / 4], f.matching[h].quaternion());
        const double d = e[0] * q[0] + e[1] * q[1] + e[2] * q[2] + e[3] * q[3];
        for (int k = 0; k < 4; ++k) sum[k] += d < 0 ? -e[k] : e[k];
      }
      if (sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2] + sum[3] * sum[3] < 1e-24) continue;
      q = normalised(sum);
      for (int l = 0; l < 4; ++l) {
        const int h = 4 * t + l;
        if (!constrained_face(m, h)) continue;
        const Vec3 n = m.half_face_normal(h);
        const Dir d = closest_dir(rotate_inverse(q, n));
        q = normalised(quat_mul(rotation_between(rotate(q, dir_vector(d)), n), q));
      }
      f.frames[t] = q;
    }
}

}  // namespace hexable
