#include "core/operations/compound_split.h"

#include "core/field/edge_type.h"
#include "core/operations/arc_zip.h"
#include "core/operations/meshability.h"

namespace hexable {

namespace {

bool on_feature_curve(const TetMesh& m, int e) { return !m.tags.edge.empty() && m.tags.edge[e] >= 0; }
bool feature_face(const TetMesh& m, int h) { return !m.tags.half_face.empty() && m.tags.half_face[h] >= 0; }

}  // namespace

RepairOutcome split_compound_edge(const TetMesh& m, OctField& f, int e1) {
  RepairOutcome out;
  if (e1 < 0 || e1 >= m.num_edges()) {
    out.reason = edge_name(e1) + " out of range";
    return out;
  }
  if (m.edge_boundary[e1]) {
    out.reason = edge_name(e1) + " is a boundary edge (its split needs the boundary constraint, not done)";
    return out;
  }
  if (edge_type(m, f, e1).kind != EdgeKind::compound) {
    out.reason = edge_name(e1) + " is not compound";
    return out;
  }
  const int off = m.fan_offset[e1], n = m.fan_size(e1);
  auto defects = [&](const int (&edges)[3]) {
    int d = 0;
    for (int e : edges) d += edge_defect(m, f, e, edge_type(m, f, e)) != EdgeDefect::none;
    return d;
  };
  int candidates = 0, best_h = -1, best_id = 0, best = 4;
  for (int k = 0; k < n; ++k) {
    const int h = m.fan_exit[off + k];
    if (feature_face(m, h)) continue;
    int tri[3] = {e1, 0, 0}, no = 1;
    for (int e : half_face_edges(m, h))
      if (e != e1) tri[no++] = e;
    if (m.edge_boundary[tri[1]] || m.edge_boundary[tri[2]] || on_feature_curve(m, tri[1]) || on_feature_curve(m, tri[2]))
      continue;
    ++candidates;
    const int before = defects(tri);
    const Oct saved = f.matching[h];
    for (int id = 1; id < 10; ++id) {
      if (!twist_disk_to(m, f, {h}, e1, Oct::from_id(id)).ok) continue;
      const int after = defects(tri);
      if (edge_defect(m, f, e1, edge_type(m, f, e1)) == EdgeDefect::none && after < before && after < best)
        best = after, best_h = h, best_id = id;
      f.matching[h] = saved;
      f.matching[m.opposite[h]] = saved.inverse();
    }
  }
  if (best_h >= 0) {
    twist_disk_to(m, f, {best_h}, e1, Oct::from_id(best_id));
    out.repaired = true;
    out.changed_edges = {};
    for (int e : half_face_edges(m, best_h)) out.changed_edges.push_back(e);
    return out;
  }
  out.reason = edge_name(e1) + ": " +
               (candidates == 0 ? std::string("no incident non-feature triangle with interior, non-feature other edges")
                                : std::to_string(candidates) +
                                      " triangles tried, none leaves it admissible with fewer defects on the triangle");
  return out;
}

}  // namespace hexable
