#include "core/repair/edits/triangle_twist.h"

#include "core/mesh/feature_tags.h"
#include "core/repair/edits/disk_twist.h"
#include "core/repair/check/meshability.h"

namespace hexable {

namespace {

int defects(const TetMesh& m, const OctField& f, const std::array<int, 3>& edges) {
  int d = 0;
  for (int e : edges) d += edge_defect(m, f, e, edge_type(m, f, e)) != EdgeDefect::none;
  return d;
}

}  // namespace

RepairOutcome best_triangle_twist(const TetMesh& m, OctField& f, int e, const std::vector<int>& faces) {
  RepairOutcome out;
  int candidates = 0, best_h = -1, best = 4;
  Oct best_r;
  for (int h : faces) {
    if (m.opposite[h] < 0 || on_feature_surface(m, h)) continue;
    const std::array<int, 3> tri = half_face_edges(m, h);
    bool free = true;
    for (int x : tri)
      if (x != e) free = free && !m.edge_boundary[x] && !on_feature_curve(m, x);
    if (!free) continue;
    ++candidates;
    const int before = defects(m, f, tri);
    const Oct saved = f.matching[h];
    for (int id = 1; id < Oct::order; ++id) {
      set_matching(m, f, h, saved * Oct::from_id(id).inverse());  // R' = R h^-1 (disk_twist.h)
      const int after = defects(m, f, tri);
      if (after < before && after < best && edge_defect(m, f, e, edge_type(m, f, e)) == EdgeDefect::none)
        best = after, best_h = h, best_r = f.matching[h];
      set_matching(m, f, h, saved);
    }
  }
  if (best_h >= 0) {
    set_matching(m, f, best_h, best_r);
    out.repaired = true;
    for (int x : half_face_edges(m, best_h)) out.changed_edges.push_back(x);
    return out;
  }
  out.reason = edge_name(e) + ": " +
               (candidates == 0 ? std::string("no incident non-feature triangle with interior, non-feature other edges")
                                : std::to_string(candidates) +
                                      " triangles tried, none leaves it meshable with fewer defects on the triangle");
  return out;
}

}  // namespace hexable
