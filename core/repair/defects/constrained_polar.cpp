#include "core/repair/defects/constrained_polar.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "core/repair/defects/dual_path_search.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/check/local_check.h"
#include "core/repair/defects/vertex_triangle_unzip.h"

namespace hexable {

namespace {

// Root chart -> chart of each star tetrahedron, through faces containing v.
std::map<int, Oct> star_transport(const TetMesh& m, const OctField& f, int v) {
  std::map<int, Oct> r;
  std::vector<int> queue = {vertex_tets(m, v)[0]};
  r[queue[0]] = Oct::identity();
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int t = queue[q];
    for (int i = 0; i < 4; ++i) {
      const int o = m.opposite[half_face(t, i)];
      if (m.tets[t][i] == v || o < 0 || r.count(o / 4)) continue;
      r[o / 4] = f.matching[half_face(t, i)] * r.at(t);
      queue.push_back(o / 4);
    }
  }
  return r;
}

Dir chart_dir(const OctField& f, int t, const Vec3& world) {
  return closest_dir(rotate_inverse(f.frames[t], world));
}

}  // namespace

std::vector<ConstrainedSector> constrained_polar_sectors(const TetMesh& m, const OctField& f, int v) {
  std::vector<ConstrainedSector> out;
  const std::map<int, Oct> T = star_transport(m, f, v);
  std::vector<int> edges;  // edges at v
  for (const auto& [t, unused] : T)
    for (int i = 0; i < 6; ++i) {
      const int e = m.tet_edges[t][i];
      if (m.edges[e][0] == v || m.edges[e][1] == v) edges.push_back(e);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Dir> feature_dirs, normals;
  for (int e : edges) {
    if (!on_feature_curve(m, e)) continue;
    const int w = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
    const int t = edge_fan(m, e).tets[0];
    feature_dirs.push_back(T.at(t).inverse().apply(chart_dir(f, t, sub(m.points[w], m.points[v]))));
  }
  if (feature_dirs.empty()) return out;
  for (const auto& [t, tr] : T)
    for (int i = 0; i < 4; ++i)
      if (m.tets[t][i] != v && on_feature_surface(m, half_face(t, i)))
        normals.push_back(tr.inverse().apply(chart_dir(f, t, m.half_face_normal(half_face(t, i)))));
  struct Singular {
    int e;
    Dir out;
    int index4;
  };
  std::vector<Singular> singular;
  for (int e : edges) {
    if (m.edge_boundary[e] || on_feature_curve(m, e)) continue;
    const EdgeType te = edge_type(m, f, e);
    if (te.kind != EdgeKind::admissible) continue;
    const int t = edge_fan(m, e).tets[0];
    singular.push_back({e, T.at(t).inverse().apply(outward_axis_in(m, f, te, e, v, t)), te.index4});
  }
  for (const Singular& s : singular) {
    const bool tangential = !normals.empty() && std::all_of(normals.begin(), normals.end(), [&](Dir n) {
      return dir_axis(n) != dir_axis(s.out);
    });
    if (!m.vertex_boundary[v] && tangential) {
      out.push_back({1, v, s.e, -1});
      continue;
    }
    if (s.index4 != -1) continue;
    const auto parallel_feature = std::find(feature_dirs.begin(), feature_dirs.end(), s.out);
    if (parallel_feature != feature_dirs.end()) {
      int k = 0, e1 = -1;
      for (int e : edges)
        if (on_feature_curve(m, e) && k++ == parallel_feature - feature_dirs.begin()) e1 = e;
      out.push_back({2, v, s.e, e1});
      continue;
    }
    for (const Singular& o : singular)
      if (o.e > s.e && o.index4 == -1 && o.out == s.out) out.push_back({3, v, s.e, o.e});
  }
  std::stable_sort(out.begin(), out.end(), [](const ConstrainedSector& a, const ConstrainedSector& b) { return a.type < b.type; });
  return out;
}

RepairOutcome repair_constrained_polar(const TetMesh& m, OctField& f, int v, const SignatureTable& table) {
  const std::vector<ConstrainedSector> sectors = constrained_polar_sectors(m, f, v);
  const std::size_t before = sectors.size();
  if (before == 0) return {false, vert_name(v) + ": no constrained polar sector", {}};
  std::map<int, int> other_before;
  for (int t : vertex_tets(m, v))
    for (int w : m.tets[t])
      if (!other_before.count(w)) other_before[w] = local_counts(m, f, {w}, table).other();
  RepairOutcome out = unzip_triangle_at(m, f, v, [&](int x, int y) {
    return constrained_polar_sectors(m, f, v).size() < before &&
           local_counts(m, f, {v, x, y}, table).other() <= other_before.at(v) + other_before.at(x) + other_before.at(y);
  }, {sectors.front().e0});
  if (!out.repaired) out.reason += " (lowering its " + std::to_string(before) + " constrained polar sectors)";
  return out;
}

}  // namespace hexable
