#include "core/repair/check/edge_sectors.h"

#include <cmath>

#include "core/field/edge_type.h"
#include "core/mesh/feature_tags.h"

namespace hexable {

namespace {

bool feature_face(const TetMesh& m, int h) {
  return on_feature_surface(m, h);
}

EdgeSector sector(const TetMesh& m, const OctField& f, int e, int first, int count, int entry, int exit) {
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  const int a = m.edges[e][0], b = m.edges[e][1];
  const Vec3 ev = {m.points[b][0] - m.points[a][0], m.points[b][1] - m.points[a][1], m.points[b][2] - m.points[a][2]};
  const double len = std::sqrt(ev[0] * ev[0] + ev[1] * ev[1] + ev[2] * ev[2]);
  const Vec3 u = {ev[0] / len, ev[1] / len, ev[2] / len};
  const int t0 = fan.tets[first], t1 = fan.tets[(first + count - 1) % n];
  const Dir n0 = closest_dir(rotate_inverse(f.frames[t0], m.half_face_normal(entry)));
  const Dir n1 = closest_dir(rotate_inverse(f.frames[t1], m.half_face_normal(exit)));
  Oct r = Oct::identity();
  double angle = 0;
  for (int k = 0; k < count; ++k) {
    const int p = (first + k) % n;
    angle += dihedral(m, fan.tets[p], a, b);
    if (k + 1 == count) break;
    const int x = fan.exits[p];
    r = f.matching[x] * r;
    angle -= twist(f.frames[fan.tets[p]], f.frames[fan.tets[(p + 1) % n]], f.matching[m.opposite[x]], u);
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
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  std::vector<int> cuts;  // fan positions k whose exit face is a feature face
  const bool boundary = m.edge_boundary[e];
  for (int k = 0; k < (boundary ? n - 1 : n); ++k)
    if (feature_face(m, fan.exits[k])) cuts.push_back(k);
  std::vector<EdgeSector> out;
  if (boundary) {
    int first = 0, entry = m.fan_entry_boundary[e];
    for (int c : cuts) {
      out.push_back(sector(m, f, e, first, c - first + 1, entry, fan.exits[c]));
      first = c + 1;
      entry = m.opposite[fan.exits[c]];
    }
    out.push_back(sector(m, f, e, first, n - first, entry, fan.exits[n - 1]));
    return out;
  }
  const int nc = static_cast<int>(cuts.size());
  for (int i = 0; i < nc; ++i) {
    const int c = cuts[i], next = cuts[(i + 1) % nc];
    const int first = (c + 1) % n;
    const int count = ((next - c) % n + n - 1) % n + 1;
    out.push_back(sector(m, f, e, first, count, m.opposite[fan.exits[c]], fan.exits[next]));
  }
  return out;
}

}  // namespace hexable
