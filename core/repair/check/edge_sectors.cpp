#include "core/repair/check/edge_sectors.h"

#include <cmath>

#include "core/field/edge_type.h"

namespace hexable {

namespace {

bool feature_face(const TetMesh& m, int h) {
  return !m.tags.half_face.empty() && m.tags.half_face[h] >= 0;
}

EdgeSector sector(const TetMesh& m, const OctField& f, int e, int first, int count, int entry, int exit) {
  const int off = m.fan_offset[e], n = m.fan_size(e);
  const int a = m.edges[e][0], b = m.edges[e][1];
  const Vec3 ev = {m.points[b][0] - m.points[a][0], m.points[b][1] - m.points[a][1], m.points[b][2] - m.points[a][2]};
  const double len = std::sqrt(ev[0] * ev[0] + ev[1] * ev[1] + ev[2] * ev[2]);
  const Vec3 u = {ev[0] / len, ev[1] / len, ev[2] / len};
  const int t0 = m.fan_tets[off + first], t1 = m.fan_tets[off + (first + count - 1) % n];
  const Dir n0 = closest_dir(rotate_inverse(f.frames[t0], m.half_face_normal(entry)));
  const Dir n1 = closest_dir(rotate_inverse(f.frames[t1], m.half_face_normal(exit)));
  Oct r = Oct::identity();
  double angle = 0;
  for (int k = 0; k < count; ++k) {
    const int p = (first + k) % n;
    angle += dihedral(m, m.fan_tets[off + p], a, b);
    if (k + 1 == count) break;
    const int x = m.fan_exit[off + p];
    r = f.matching[x] * r;
    angle -= twist(f.frames[m.fan_tets[off + p]], f.frames[m.fan_tets[off + (p + 1) % n]], f.matching[m.opposite[x]], u);
  }
  EdgeSector s;
  s.first = first;
  s.count = count;
  Vec3 chart_e = rotate_inverse(f.frames[t1], ev);
  chart_e[dir_axis(n1)] = 0;
  const Dir d = closest_dir(chart_e);
  const Dir moved = r.apply(n0);
  if (dir_axis(moved) == dir_axis(d)) {
    s.aligned = false;
    return s;
  }
  const int quarter = quarter_turns(moved, n1, d);
  s.valence = nearest_valence(angle, 2 + quarter, 0);
  return s;
}

}  // namespace

std::vector<EdgeSector> edge_sectors(const TetMesh& m, const OctField& f, int e) {
  const int off = m.fan_offset[e], n = m.fan_size(e);
  std::vector<int> cuts;  // fan positions k whose exit face is a feature face
  const bool boundary = m.edge_boundary[e];
  for (int k = 0; k < (boundary ? n - 1 : n); ++k)
    if (feature_face(m, m.fan_exit[off + k])) cuts.push_back(k);
  std::vector<EdgeSector> out;
  if (boundary) {
    int first = 0, entry = m.fan_entry_boundary[e];
    for (int c : cuts) {
      out.push_back(sector(m, f, e, first, c - first + 1, entry, m.fan_exit[off + c]));
      first = c + 1;
      entry = m.opposite[m.fan_exit[off + c]];
    }
    out.push_back(sector(m, f, e, first, n - first, entry, m.fan_exit[off + n - 1]));
    return out;
  }
  const int nc = static_cast<int>(cuts.size());
  for (int i = 0; i < nc; ++i) {
    const int c = cuts[i], next = cuts[(i + 1) % nc];
    const int first = (c + 1) % n;
    const int count = ((next - c) % n + n - 1) % n + 1;
    out.push_back(sector(m, f, e, first, count, m.opposite[m.fan_exit[off + c]], m.fan_exit[off + next]));
  }
  return out;
}

}  // namespace hexable
