#include "core/field/frames/frame_report.h"

namespace hexable {

FrameAgreement frame_agreement(const TetMesh& m, const OctField& f) {
  FrameAgreement a;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h) continue;
    ++a.interior_faces;
    if (derived_matching(f.frames[h / 4], f.frames[o / 4]) != f.matching[h]) a.disagreeing_faces.push_back(h);
  }
  for (int e = 0; e < m.num_edges(); ++e) {
    if (m.edge_boundary[e]) continue;
    const int off = m.fan_offset[e], n = m.fan_size(e);
    Oct hol;
    Quat prod = kQuatIdentity;
    for (int k = 0; k < n; ++k) {
      const int h = m.fan_exit[off + k], o = m.opposite[h];
      hol = f.matching[h] * hol;
      const Quat lift = f.matching[h].quaternion();
      // q_j ~ +-q_i lift^*: the sign the frames take.
      const double s = quat_dot(quat_mul(f.frames[h / 4], quat_conj(lift)), f.frames[o / 4]) < 0 ? -1 : 1;
      prod = quat_mul(quat_scale(lift, s), prod);
    }
    if (hol.is_identity() && prod[0] < 0) a.full_twist_edges.push_back(e);
  }
  return a;
}

}  // namespace hexable
