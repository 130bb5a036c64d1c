#include "core/repair/defects/feature_polar.h"

#include <algorithm>

#include "core/field/edge_type.h"
#include "core/field/surface_sector.h"
#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/edits/disk_twist.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/check/edge_sectors.h"
#include "core/repair/check/feature_sectors.h"
#include "core/repair/check/meshability.h"

namespace hexable {

namespace {

bool surface_face(const TetMesh& m, int h) { return is_surface_face(m, h, SurfaceKind::boundary_and_features); }

bool off_features(const TetMesh& m, int y) {
  if (m.vertex_boundary[y] || is_feature_point(m, y)) return false;
  for (int t : vertex_tets(m, y)) {
    for (int i = 0; i < 4; ++i)
      if (m.tets[t][i] != y && on_feature_surface(m, half_face(t, i))) return false;
    for (int e : m.tet_edges[t])
      if ((m.edges[e][0] == y || m.edges[e][1] == y) && on_feature_curve(m, e)) return false;
  }
  return true;
}

// The twist of one triangle (v, x, y) inside the polar sector `s` that opens it; false if none.
bool twist_inside(const TetMesh& m, OctField& f, int v, const FeatureSector& s, RepairOutcome& out) {
  const int polar = feature_polar_sectors(m, f, v);
  int tried = 0, best_h = -1, best_score = -1;
  Oct best_r;
  for (std::size_t i = 1; i < s.faces.size(); ++i) {
    const int x = face_from_vertex(m, s.faces[i], v)[1];  // the inner edge {v, x_i}
    const int e = find_edge(m, v, x);
    if (edge_type(m, f, e).kind != EdgeKind::regular) continue;
    for (int h : edge_fan(m, e).exits) {
      if (surface_face(m, h)) continue;
      const auto tri = m.half_face_vertices(h);
      int y = -1;
      for (int z : tri)
        if (z != v && z != x) y = z;
      if (!off_features(m, y)) continue;
      ++tried;
      const std::array<int, 3> edges = half_face_edges(m, h);
      const Oct saved = f.matching[h];
      for (int id = 1; id < Oct::order; ++id) {
        set_matching(m, f, h, saved * Oct::from_id(id).inverse());
        if (feature_polar_sectors(m, f, v) < polar && count_edge_defects(m, f, edges) == 0) {
          const EdgeType arc = edge_type(m, f, find_edge(m, v, y));
          const int score = arc.kind == EdgeKind::admissible && arc.index4 == -1 ? 1 : 0;
          if (score > best_score) best_score = score, best_h = h, best_r = f.matching[h];
        }
        set_matching(m, f, h, saved);
      }
    }
  }
  if (best_h < 0) {
    out.reason = vert_name(v) + ": " +
                 (tried == 0 ? std::string("no non-feature triangle on a regular edge inside the polar sector with its "
                                           "third vertex off the features")
                             : std::to_string(tried) + " triangles tried, no twist opens the sector with meshable edges");
    return false;
  }
  set_matching(m, f, best_h, best_r);
  for (int e : half_face_edges(m, best_h)) out.changed_edges.push_back(e);
  return true;
}

}  // namespace

RepairOutcome repair_feature_polar_sector(TetMesh& m, OctField& f, int v) {
  RepairOutcome out;
  if (v < 0 || v >= m.num_vertices()) {
    out.reason = vert_name(v) + " out of range";
    return out;
  }
  auto first_polar = [&] {
    for (const FeatureSector& s : feature_sectors(m, f, v))
      if (is_polar_sector(s)) return s;
    return FeatureSector{};
  };
  FeatureSector s = first_polar();
  if (s.faces.empty()) {
    out.reason = vert_name(v) + " has no feature-feature polar sector";
    return out;
  }
  const TetMesh m0 = m;
  const OctField f0 = f;
  if (s.faces.size() == 1) {
    // No inner edge: split the outer edge of the single triangle to make one.
    const auto tri = face_from_vertex(m, s.faces[0], v);
    split_mesh_edge(m, f, find_edge(m, tri[1], tri[2]));
    s = first_polar();
    if (s.faces.size() < 2) {
      m = m0;
      f = f0;
      out.reason = vert_name(v) + ": the split did not give the polar sector an inner edge";
      return out;
    }
  }
  if (!twist_inside(m, f, v, s, out)) {
    m = m0;
    f = f0;
    return out;
  }
  out.repaired = true;
  return out;
}

}  // namespace hexable
