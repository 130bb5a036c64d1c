#include "core/operations/polar_wedge.h"

#include "core/field/edge_type.h"
#include "core/operations/disk_twist.h"
#include "core/operations/edge_sectors.h"
#include "core/operations/meshability.h"

namespace hexable {

RepairOutcome repair_polar_wedge(const TetMesh& m, OctField& f, int e) {
  RepairOutcome out;
  if (e < 0 || e >= m.num_edges()) {
    out.reason = edge_name(e) + " out of range";
    return out;
  }
  const int off = m.fan_offset[e], n = m.fan_size(e);
  int wedges = 0, candidates = 0;
  for (const EdgeSector& s : edge_sectors(m, f, e)) {
    if (s.valence != 0 || !s.aligned) continue;
    ++wedges;
    for (int k = 0; k + 1 < s.count; ++k) {
      const int h = m.fan_exit[off + (s.first + k) % n];
      if (!m.tags.half_face.empty() && m.tags.half_face[h] >= 0) continue;
      int others[2], no = 0;
      for (int x : half_face_edges(m, h))
        if (x != e) others[no++] = x;
      bool free = true;
      for (int x : others)
        free = free && !m.edge_boundary[x] && (m.tags.edge.empty() || m.tags.edge[x] < 0) &&
               edge_type(m, f, x).kind == EdgeKind::regular;
      if (!free) continue;
      ++candidates;
      const Oct saved = f.matching[h];
      for (int axis = 0; axis < 3; ++axis)
        for (int q : {1, -1}) {
          DiskSection sec;
          sec.half_faces = {h};
          sec.h = {Oct::rot(axis, q)};
          apply_disk_section(m, f, sec);
          bool good = edge_defect(m, f, e, edge_type(m, f, e)) == EdgeDefect::none;
          for (int x : others) {
            const EdgeType t = edge_type(m, f, x);
            good = good && edge_defect(m, f, x, t) == EdgeDefect::none && std::abs(t.index4) == 1;
          }
          if (good) {
            out.repaired = true;
            out.changed_edges = {e, others[0], others[1]};
            return out;
          }
          f.matching[h] = saved;
          f.matching[m.opposite[h]] = saved.inverse();
        }
    }
  }
  out.reason = edge_name(e) + ": " +
               (wedges == 0 ? std::string("no polar sector wedge")
                            : candidates == 0 ? std::string("no free non-feature triangle inside the wedge (needs a split)")
                                              : "no quarter turn on a triangle inside the wedge opens it to a meshable edge");
  return out;
}

}  // namespace hexable
