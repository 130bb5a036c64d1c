#include "core/field/frames/signed_lifts.h"

#include <deque>

namespace hexable {

std::vector<Quat> signed_lifts(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c) {
  std::vector<int> sign(m.num_half_faces(), 0);
  auto set = [&](int h, int s) {
    sign[h] = s;
    if (m.opposite[h] >= 0) sign[m.opposite[h]] = s;
  };
  std::vector<char> seen(m.num_tets(), 0);
  for (int s = 0; s < m.num_tets(); ++s) {
    if (seen[s]) continue;
    std::deque<int> q{s};
    seen[s] = 1;
    while (!q.empty()) {
      const int t = q.front();
      q.pop_front();
      for (int i = 0; i < 4; ++i) {
        const int o = m.opposite[4 * t + i];
        if (o < 0 || seen[o / 4]) continue;
        seen[o / 4] = 1;
        set(4 * t + i, 1);
        q.push_back(o / 4);
      }
    }
  }
  // The sign sits on the lift of the face's lower half-face; the other gets the conjugate (the
  // table lift of R^-1 is -conj(q(R)) for half turns, so signing both table lifts alike would
  // break the pairing q_ji = q_ij^*).
  auto lift = [&](int h, int s) {
    const int o = m.opposite[h];
    const Quat& r = matching[std::min(h, o)].quaternion();
    const Quat l = s < 0 ? quat_scale(r, -1) : r;
    return h < o ? l : quat_conj(l);
  };
  std::deque<int> work;
  auto push_face_edges = [&](int h) {  // the three edges of half-face h (not at vertex h % 4)
    for (int k = 0; k < 6; ++k)
      if (kTetEdge[k][0] != h % 4 && kTetEdge[k][1] != h % 4) work.push_back(m.tet_edges[h / 4][k]);
  };
  for (int e = 0; e < m.num_edges(); ++e)
    if (!m.edge_boundary[e]) work.push_back(e);
  int next_free = 0;
  for (;;) {
    while (!work.empty()) {
      const int e = work.front();
      work.pop_front();
      if (m.edge_boundary[e]) continue;
      const int off = m.fan_offset[e], n = m.fan_size(e);
      int open = -1, count = 0;
      for (int k = 0; k < n; ++k)
        if (sign[m.fan_exit[off + k]] == 0) {
          open = k;
          ++count;
        }
      if (count != 1) continue;
      Quat prod = kQuatIdentity;
      for (int k = 0; k < n; ++k) {
        const int h = m.fan_exit[off + k];
        prod = quat_mul(lift(h, k == open ? 1 : sign[h]), prod);
      }
      const int h = m.fan_exit[off + open];
      const bool positive = c.holonomy[e] ? quat_dot(prod, *c.holonomy[e]) >= 0 : prod[0] >= 0;
      set(h, positive ? 1 : -1);
      push_face_edges(h);
    }
    while (next_free < m.num_half_faces() && (sign[next_free] != 0 || m.opposite[next_free] < 0)) ++next_free;
    if (next_free >= m.num_half_faces()) break;
    set(next_free, 1);
    push_face_edges(next_free);
  }
  std::vector<Quat> lifts(m.num_half_faces(), kQuatIdentity);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] >= 0) lifts[h] = lift(h, sign[h]);
  return lifts;
}

}  // namespace hexable
