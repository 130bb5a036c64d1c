#include "core/repair/defects/zipper_unzip.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/repair/edits/arc_zip.h"
#include "core/repair/defects/dual_path_search.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/check/local_check.h"
#include "core/repair/check/meshability.h"
#include "core/repair/defects/zipper_zip.h"

namespace hexable {

namespace {

struct Strip {
  std::vector<int> disk, vertices;
  std::string failure;
};

// Grows the strip from the front edge (a, p) along u (world), see the header.
Strip grow_strip(const TetMesh& m, int a, int p, const Vec3& u, int max_triangles) {
  Strip s;
  s.vertices = {a, p};
  int x = a, y = p;  // x on the path from a, y on the path from p
  const double min_cos = std::cos(80.0 * std::numbers::pi / 180.0);
  while (static_cast<int>(s.disk.size()) < max_triangles) {
    const int e = find_edge(m, x, y);
    if (m.edge_boundary[e] && !s.disk.empty()) return s;
    const Vec3& px = m.points[x];
    const Vec3& py = m.points[y];
    // The side that lags behind along u grows: its new edge must advance along u, so that the
    // unzipped arc runs with the streamline (a sideways edge would turn the arc's axis).
    const bool grow_x = dot(sub(px, py), u) < 0;
    const Vec3& from = grow_x ? px : py;
    int best = -1, best_h = -1;
    double best_cos = min_cos;
    for (int t : edge_fan(m, e).tets)
      for (int z : m.tets[t]) {
        if (z == x || z == y || std::count(s.vertices.begin(), s.vertices.end(), z)) continue;
        const double c = dot(unit(sub(m.points[z], from)), u);
        const int h = oriented_half_face(m, y, x, z);
        if (c <= best_cos || h < 0 || on_feature_surface(m, h)) continue;
        best = z, best_h = h, best_cos = c;
      }
    if (best < 0) {
      s.failure = "no triangle at " + edge_name(e) + " advances within the cone";
      return s;
    }
    s.disk.push_back(best_h);
    s.vertices.push_back(best);
    (grow_x ? x : y) = best;
  }
  s.failure = "no boundary within " + std::to_string(max_triangles) + " triangles";
  return s;
}

}  // namespace

RepairOutcome unzip_zipper_node(const TetMesh& m, OctField& f, const FieldGraph& g, int p,
                                const SignatureTable& table, int max_triangles) {
  RepairOutcome out;
  const std::vector<std::vector<int>> arcs = zipper_arcs(g, p, out.reason);
  if (arcs.empty()) return out;
  const int a = arcs[0][1];
  const int e0 = find_edge(m, p, a);
  const EdgeType t0 = edge_type(m, f, e0);
  const int c0 = edge_fan(m, e0).tets[0];
  const Vec3 along = rotate(f.frames[c0], dir_vector(outward_axis_in(m, f, t0, e0, p, c0)));
  const Strip s = grow_strip(m, a, p, Vec3{-along[0], -along[1], -along[2]}, max_triangles);
  if (!s.failure.empty()) {
    out.reason = vert_name(p) + ": " + s.failure;
    return out;
  }
  const LocalCounts before = local_counts(m, f, s.vertices, table);
  const std::vector<int> boundary = disk_boundary_edges(m, s.disk);
  const int edges_before = count_edge_defects(m, f, boundary);
  std::vector<Oct> saved;
  for (int h : s.disk) saved.push_back(f.matching[h]);
  const TwistOutcome z = zip_arc(m, f, s.disk, e0);
  if (!z.ok) {
    out.reason = vert_name(p) + ": " + z.failure;
    return out;
  }
  if (count_edge_defects(m, f, boundary) <= edges_before && local_counts(m, f, s.vertices, table).non_meshable < before.non_meshable) {
    out.repaired = true;
    out.changed_edges = z.changed_edges;
    return out;
  }
  for (std::size_t q = 0; q < s.disk.size(); ++q) {
    f.matching[s.disk[q]] = saved[q];
    f.matching[m.opposite[s.disk[q]]] = saved[q].inverse();
  }
  out.reason = vert_name(p) + ": unzipping the strip of " + std::to_string(s.disk.size()) +
               " triangles to the boundary does not lower the non-meshable vertices there";
  return out;
}

}  // namespace hexable
