#include "core/field/frame_smoothing.h"

#include "core/field/edge_type.h"
#include "core/mesh/feature_tags.h"

namespace hexable {

namespace {

bool constrained_face(const TetMesh& m, int h) {
  return m.opposite[h] < 0 || on_feature_surface(m, h);
}

// One update of Algorithm 5 at t: the normalised sum of its frame and its neighbours' frames
// brought into its chart, projected.
void smooth_tet(const TetMesh& m, const std::vector<Oct>& matching, std::vector<Quat>& frames, int t,
                const FrameProjection& project, const std::vector<Quat>& lifts) {
  const bool signed_lifts = !lifts.empty();
  const Quat q = frames[t];
  Quat sum = q;
  for (int l = 0; l < 4; ++l) {
    const int h = half_face(t, l), o = m.opposite[h];
    if (o < 0) continue;
    const Quat e = quat_mul(frames[o / 4], signed_lifts ? lifts[h] : matching[h].quaternion());
    const double s = !signed_lifts && quat_dot(e, q) < 0 ? -1 : 1;
    for (int k = 0; k < 4; ++k) sum[k] += s * e[k];
  }
  if (quat_dot(sum, sum) < 1e-24) return;
  frames[t] = project(t, quat_normalised(sum));
}

}  // namespace

void locally_aligned_smooth_field(const TetMesh& m, const std::vector<Oct>& matching, std::vector<Quat>& frames,
                                  int iterations, const FrameProjection& project, const std::vector<Quat>& lifts) {
  for (int it = 0; it < iterations; ++it)
    for (int t = 0; t < m.num_tets(); ++t) smooth_tet(m, matching, frames, t, project, lifts);
}

void locally_aligned_smooth_tets(const TetMesh& m, const std::vector<Oct>& matching, std::vector<Quat>& frames,
                                 const std::vector<int>& tets, int iterations, const FrameProjection& project) {
  const std::vector<Quat> nearest_signs;
  for (int it = 0; it < iterations; ++it)
    for (int t : tets) smooth_tet(m, matching, frames, t, project, nearest_signs);
}

Quat project_to_constrained_faces(const TetMesh& m, int t, const Quat& q0) {
  Quat q = q0;
  for (int l = 0; l < 4; ++l) {
    const int h = half_face(t, l);
    if (!constrained_face(m, h)) continue;
    // The nearest frame whose axis nearest to the normal lies along it: F (s e_k) = n.
    const Vec3 n = m.half_face_normal(h);
    const Dir d = closest_dir(rotate_inverse(q, n));
    const double s = dir_sign(d);
    const AxisConstraint c[1] = {{dir_axis(d), {s * n[0], s * n[1], s * n[2]}}};
    q = project_rotation(q, c);
  }
  return q;
}

void smooth_frames_fixed_matchings(const TetMesh& m, OctField& f, int iterations) {
  locally_aligned_smooth_field(m, f.matching, f.frames, iterations,
                               [&m](int t, const Quat& q) { return project_to_constrained_faces(m, t, q); });
}

}  // namespace hexable
