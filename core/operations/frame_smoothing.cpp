#include "core/operations/frame_smoothing.h"

#include <cmath>

#include "core/field/edge_type.h"

namespace hexable {

namespace {

double dot4(const Quat& a, const Quat& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

Quat normalised(Quat q) {
  const double l = std::sqrt(dot4(q, q));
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

void locally_aligned_smooth_field(const TetMesh& m, const std::vector<Oct>& matching, std::vector<Quat>& frames,
                                  int iterations, const FrameProjection& project, const std::vector<Quat>& lifts) {
  const bool signed_lifts = !lifts.empty();
  for (int it = 0; it < iterations; ++it)
    for (int t = 0; t < m.num_tets(); ++t) {
      const Quat q = frames[t];
      Quat sum = q;
      for (int l = 0; l < 4; ++l) {
        const int h = 4 * t + l, o = m.opposite[h];
        if (o < 0) continue;
        const Quat e = quat_mul(frames[o / 4], signed_lifts ? lifts[h] : matching[h].quaternion());
        const double s = !signed_lifts && dot4(e, q) < 0 ? -1 : 1;
        for (int k = 0; k < 4; ++k) sum[k] += s * e[k];
      }
      if (dot4(sum, sum) < 1e-24) continue;
      frames[t] = project(t, normalised(sum));
    }
}

Quat project_to_constrained_faces(const TetMesh& m, int t, const Quat& q0) {
  Quat q = q0;
  for (int l = 0; l < 4; ++l) {
    const int h = 4 * t + l;
    if (!constrained_face(m, h)) continue;
    const Vec3 n = m.half_face_normal(h);
    const Dir d = closest_dir(rotate_inverse(q, n));
    q = normalised(quat_mul(rotation_between(rotate(q, dir_vector(d)), n), q));
  }
  return q;
}

void smooth_frames_fixed_matchings(const TetMesh& m, OctField& f, int iterations) {
  locally_aligned_smooth_field(m, f.matching, f.frames, iterations,
                               [&m](int t, const Quat& q) { return project_to_constrained_faces(m, t, q); });
}

}  // namespace hexable
