#include "core/repair/defects/vertex_triangle_unzip.h"

#include <algorithm>

#include "core/repair/edits/disk_twist.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/check/meshability.h"

namespace hexable {

RepairOutcome unzip_triangle_at(const TetMesh& m, OctField& f, int v, const std::function<bool(int, int)>& accept,
                                const std::vector<int>& movable, int* candidates) {
  RepairOutcome out;
  int tried = 0;
  for (int t : vertex_tets(m, v)) {
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      // Faces containing v, each triangle once (from the half-face with the larger opposite).
      if (m.tets[t][i] == v || m.opposite[h] < h || on_feature_surface(m, h)) continue;
      const std::array<int, 3> tri = half_face_edges(m, h);
      bool free = true;
      for (int e : tri) {
        const bool at_v = m.edges[e][0] == v || m.edges[e][1] == v;
        free = free && !m.edge_boundary[e] && !on_feature_curve(m, e) &&
               (!at_v || std::find(movable.begin(), movable.end(), e) != movable.end() ||
                edge_type(m, f, e).kind == EdgeKind::regular);
      }
      if (!free) continue;
      ++tried;
      int x = -1, y = -1;
      for (int w : m.half_face_vertices(h))
        if (w != v) (x < 0 ? x : y) = w;
      const int edges_before = count_edge_defects(m, f, tri);
      const Oct saved = f.matching[h];
      for (int axis = 0; axis < 3; ++axis)
        for (int q : {1, -1}) {
          set_matching(m, f, h, saved * Oct::rot(axis, q).inverse());
          if (count_edge_defects(m, f, tri) <= edges_before && accept(x, y)) {
            out.repaired = true;
            out.changed_edges.assign(tri.begin(), tri.end());
            if (candidates) *candidates = tried;
            return out;
          }
          set_matching(m, f, h, saved);
        }
    }
  }
  if (candidates) *candidates = tried;
  out.reason = vert_name(v) + ": " + std::to_string(tried) + " triangles with regular edges at it tried, no quarter-turn unzip accepted";
  return out;
}

}  // namespace hexable
