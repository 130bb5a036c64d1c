#include "core/repair/defects/boundary_arc_detach.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>

#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/check/local_check.h"
#include "core/repair/edits/arc_zip.h"
#include "core/repair/edits/edge_collapse.h"

namespace hexable {

namespace {

int other_end(const TetMesh& m, int e, int v) { return m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]; }

// True when (v, b) is a boundary edge off feature curves whose boundary faces lie within 45
// degrees of being orthogonal to `axis` (world coordinates).
bool arc_end_target(const TetMesh& m, int v, int b, const Vec3& axis) {
  const int e = find_edge(m, v, b);
  if (e < 0 || !m.edge_boundary[e] || on_feature_curve(m, e)) return false;
  int faces = 0;
  for (int t : vertex_tets(m, v)) {
    if (std::find(m.tets[t].begin(), m.tets[t].end(), b) == m.tets[t].end()) continue;
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      if (m.opposite[h] >= 0 || m.tets[t][i] == v || m.tets[t][i] == b) continue;
      ++faces;
      if (std::abs(dot(m.half_face_normal(h), axis)) < std::cos(std::numbers::pi / 4)) return false;
    }
  }
  return faces > 0;
}

// The interior, non-feature triangle (v, x, y) oriented as the fan disks are, or -1.
int disk_face(const TetMesh& m, int v, int x, int y) {
  const int h = oriented_half_face(m, v, x, y);
  return h < 0 || m.opposite[h] < 0 || on_feature_surface(m, h) ? -1 : h;
}

// Link paths a ... b to the neighbours b of v that `target` accepts, breadth first (each target
// once, nearest first), through disk triangles whose inner edges (v, w) are interior, regular and
// off feature curves.
std::vector<std::vector<int>> link_paths(const TetMesh& m, const OctField& f, int v, int a,
                                         const std::function<bool(int)>& target, const BoundaryArcOptions& o) {
  std::map<int, int> parent = {{a, -1}}, depth = {{a, 0}};
  std::vector<int> queue = {a};
  std::vector<std::vector<int>> out;
  for (std::size_t q = 0; q < queue.size() && static_cast<int>(out.size()) < o.max_candidates; ++q) {
    const int x = queue[q];
    if (depth[x] >= o.max_path) continue;
    for (int t : edge_fan(m, find_edge(m, v, x)).tets)
      for (int y : m.tets[t]) {
        if (y == v || y == x || parent.count(y) || disk_face(m, v, x, y) < 0) continue;
        if (target(y)) {
          parent[y] = x;
          std::vector<int> path = {y};
          for (int w = x; w >= 0; w = parent[w]) path.push_back(w);
          std::reverse(path.begin(), path.end());
          out.push_back(std::move(path));
          continue;
        }
        const int ey = find_edge(m, v, y);
        if (m.edge_boundary[ey] || on_feature_curve(m, ey) || edge_type(m, f, ey).kind != EdgeKind::regular) continue;
        parent[y] = x;
        depth[y] = depth[x] + 1;
        queue.push_back(y);
      }
  }
  return out;
}

// One candidate: the disk along `path` twisted so that e0 is regular, kept as described in the
// header (partner -1 for an arc with no partner).
bool try_disk(const TetMesh& m, OctField& f, int v, int e0, int partner, const std::vector<int>& path,
              const SignatureTable& table, RepairOutcome& out) {
  std::vector<int> disk;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) disk.push_back(disk_face(m, v, path[i], path[i + 1]));
  std::vector<int> verts = {v};
  verts.insert(verts.end(), path.begin(), path.end());
  const std::vector<int> rim = disk_boundary_edges(m, disk);
  const int edges_before = count_edge_defects(m, f, rim);
  const int before = local_counts(m, f, verts, table).non_meshable;
  std::vector<Oct> saved;
  for (int h : disk) saved.push_back(f.matching[h]);
  const TwistOutcome z = zip_arc(m, f, disk, e0);
  if (!z.ok) return false;
  if (edge_type(m, f, e0).kind == EdgeKind::regular &&
      (partner < 0 || edge_type(m, f, partner).kind == EdgeKind::regular) &&
      count_edge_defects(m, f, rim) <= edges_before && local_counts(m, f, verts, table).non_meshable < before) {
    out.repaired = true;
    out.changed_edges = z.changed_edges;
    return true;
  }
  for (std::size_t i = 0; i < disk.size(); ++i) {
    f.matching[disk[i]] = saved[i];
    f.matching[m.opposite[disk[i]]] = saved[i].inverse();
  }
  return false;
}

}  // namespace

RepairOutcome detach_boundary_arc(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                  const BoundaryArcOptions& o) {
  RepairOutcome out;
  if (!m.vertex_boundary[v]) {
    out.reason = vert_name(v) + ": not a boundary vertex";
    return out;
  }
  std::vector<int> singular;
  std::vector<EdgeType> types;
  for (int e : vertex_edges(m, v)) {
    if (m.edge_boundary[e] || on_feature_curve(m, e)) continue;
    const EdgeType t = edge_type(m, f, e);
    if (t.kind != EdgeKind::admissible) continue;
    singular.push_back(e);
    types.push_back(t);
  }
  const bool touching = singular.size() == 2 && types[0].index4 == types[1].index4 && std::abs(types[0].index4) == 1;
  int tried = 0, paths = 0;
  for (std::size_t k = 0; k < singular.size(); ++k) {
    const int e0 = singular[k], a = other_end(m, e0, v);
    const int partner = touching ? singular[1 - k] : -1;
    std::vector<std::vector<int>> candidates;
    if (touching) {
      const int b = other_end(m, partner, v);
      candidates = link_paths(m, f, v, a, [b](int y) { return y == b; }, o);
    }
    const Vec3 axis = rotate(f.frames[types[k].axis_tet], dir_vector(types[k].axis));
    for (std::vector<int>& p : link_paths(m, f, v, a, [&](int y) { return arc_end_target(m, v, y, axis); }, o))
      candidates.push_back(std::move(p));
    for (const std::vector<int>& path : candidates) {
      ++paths;
      if (tried++ >= o.max_candidates) break;
      const bool to_partner = touching && path.back() == other_end(m, partner, v);
      if (try_disk(m, f, v, e0, to_partner ? partner : -1, path, table, out)) return out;
    }
  }
  out.reason = vert_name(v) + ": " + std::to_string(singular.size()) + " interior singular edges" +
               (touching ? " (a touching arc)" : "") + ", " + std::to_string(paths) +
               " link paths to the partner or to a boundary edge orthogonal to the arc, " +
               std::to_string(std::min(tried, o.max_candidates)) + " disks tried, none lowers the non-meshable vertices there";
  return out;
}

}  // namespace hexable
