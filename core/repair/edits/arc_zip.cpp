#include "core/repair/edits/arc_zip.h"

#include <algorithm>

#include "core/field/edge_type.h"

namespace hexable {

Oct holonomy_for_index(const TetMesh& m, const OctField& f, int e, int t, int index4) {
  const Vec3& a = m.points[m.edges[e][0]];
  const Vec3& b = m.points[m.edges[e][1]];
  const Dir d = closest_dir(rotate_inverse(f.frames[t], Vec3{b[0] - a[0], b[1] - a[1], b[2] - a[2]}));
  return Oct::rot(dir_axis(d), dir_sign(d) * index4);
}

TwistOutcome twist_disk_to(const TetMesh& m, OctField& f, const std::vector<int>& disk, int e, Oct target) {
  TwistOutcome out;
  if (e < 0 || e >= m.num_edges() || m.edge_boundary[e]) {
    out.failure = edge_name(e) + " is not an interior edge";
    return out;
  }
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  // The disk face in e's fan: crossing it forward from its W tetrahedron, or entering it.
  int ref = -1, start = -1;
  bool forward = false;
  for (int i = 0; i < static_cast<int>(disk.size()); ++i)
    for (int k = 0; k < n; ++k) {
      const int x = fan.exits[k];
      if (x != disk[i] && m.opposite[x] != disk[i]) continue;
      if (ref >= 0) {
        out.failure = edge_name(e) + " is inside the disk, not on its boundary";
        return out;
      }
      ref = i;
      forward = x == disk[i];
      start = forward ? k : (k + 1) % n;
    }
  if (ref < 0) {
    out.failure = edge_name(e) + " does not touch the disk";
    return out;
  }
  const Oct h0 = holonomy(m, f, e, start);
  // forward: H' = H h^-1; backward: H' = h H (the crossing is the first or last factor).
  const Oct h = forward ? target.inverse() * h0 : target * h0.inverse();
  const DiskSection s = disk_section(m, f, disk, ref, h);
  if (!s.failure.empty()) {
    out.failure = s.failure;
    return out;
  }
  apply_disk_section(m, f, s);
  out.ok = true;
  out.changed_edges = disk_boundary_edges(m, disk);
  return out;
}

TwistOutcome zip_arc(const TetMesh& m, OctField& f, const std::vector<int>& disk, int e2) {
  return twist_disk_to(m, f, disk, e2, Oct::identity());
}

TwistOutcome unzip_arc(const TetMesh& m, OctField& f, const std::vector<int>& disk, int e2, int index4) {
  if (e2 < 0 || e2 >= m.num_edges()) return {false, edge_name(e2) + " out of range", {}};
  // The W tetrahedron of e2's disk face carries the chart the target is expressed in.
  for (int h : disk)
    for (int e : half_face_edges(m, h))
      if (e == e2) return twist_disk_to(m, f, disk, e2, holonomy_for_index(m, f, e2, h / 4, index4));
  return {false, edge_name(e2) + " does not touch the disk", {}};
}

}  // namespace hexable
