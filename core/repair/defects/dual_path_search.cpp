#include "core/repair/defects/dual_path_search.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "core/repair/edits/disk_twist.h"
#include "core/mesh/feature_tags.h"
#include "core/util/error.h"

namespace hexable {

namespace {

Dir opposite(Dir d) { return make_dir(dir_axis(d), -dir_sign(d)); }


// The two link paths a ... b around the loop bounding the link triangles of P, or none when
// the triangles do not bound one simple loop through a and b.
std::vector<std::vector<int>> loop_halves(const TetMesh& m, int v, const std::vector<int>& tets, int a, int b) {
  std::map<std::pair<int, int>, int> count;
  for (int t : tets) {
    std::vector<int> x;
    for (int w : m.tets[t])
      if (w != v) x.push_back(w);
    for (int i = 0; i < 3; ++i) ++count[std::minmax(x[i], x[(i + 1) % 3])];
  }
  std::map<int, std::vector<int>> nb;
  for (const auto& [edge, c] : count)
    if (c == 1) nb[edge.first].push_back(edge.second), nb[edge.second].push_back(edge.first);
  for (const auto& [w, list] : nb)
    if (list.size() != 2) return {};
  if (!nb.count(a) || !nb.count(b) || a == b) return {};
  std::vector<std::vector<int>> halves;
  for (int first : nb.at(a)) {
    std::vector<int> path = {a, first};
    while (path.back() != b && path.back() != a && path.size() <= nb.size()) {
      const std::vector<int>& n2 = nb.at(path.back());
      path.push_back(n2[0] == path[path.size() - 2] ? n2[1] : n2[0]);
    }
    if (path.back() == b) halves.push_back(path);
  }
  return halves;
}

// The disk (v, w_i, w_i+1) along a link path, or empty when a triangle is missing or a feature
// face, or an inner edge (v, w_i) lies on a feature curve.
std::vector<int> fan_disk(const TetMesh& m, int v, const std::vector<int>& path) {
  std::vector<int> disk;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int h = oriented_half_face(m, v, path[i], path[i + 1]);
    if (h < 0 || on_feature_surface(m, h)) return {};
    if (i > 0 && on_feature_curve(m, find_edge(m, v, path[i]))) return {};
    disk.push_back(h);
  }
  return disk;
}

}  // namespace

Dir outward_axis_in(const TetMesh& m, const OctField& f, const EdgeType& type, int e, int v, int t) {
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  for (int k = 0; k < n; ++k)
    if (fan.tets[k] == t) {
      const Dir a = fan_transport(m, f, e, 0, k).apply(type.axis);
      return m.edges[e][0] == v ? a : opposite(a);
    }
  throw Error(tet_name(t) + " is not in the fan of " + edge_name(e));
}

std::vector<PartnerPath> find_partners(const TetMesh& m, const OctField& f, int v, int e0, PartnerKind kind,
                                       double max_angle_deg) {
  const EdgeType t0 = edge_type(m, f, e0);
  if (t0.kind != EdgeKind::admissible || t0.boundary || (m.edges[e0][0] != v && m.edges[e0][1] != v)) return {};
  const int a = m.edges[e0][0] == v ? m.edges[e0][1] : m.edges[e0][0];
  const std::span<const int> star = vertex_tets(m, v);
  auto rank = [&](int t) { return static_cast<int>(std::lower_bound(star.begin(), star.end(), t) - star.begin()); };
  const int n = static_cast<int>(star.size());
  std::vector<Oct> transport(n);  // R_P: chart c0 -> chart of star[k]
  std::vector<int> parent(n, -2);
  std::vector<int> queue;
  const EdgeFan fan0 = edge_fan(m, e0);
  const Dir out0 = outward_axis_in(m, f, t0, e0, v, fan0.tets[0]);
  const Dir search = kind == PartnerKind::continuation ? opposite(out0) : out0;
  for (int k = 0; k < fan0.size(); ++k) {
    const int r = rank(fan0.tets[k]);
    transport[r] = fan_transport(m, f, e0, 0, k);
    parent[r] = -1;
    queue.push_back(r);
  }
  const double min_cos = std::cos(max_angle_deg * std::numbers::pi / 180.0);
  std::map<int, EdgeType> types;
  std::vector<char> found(m.num_edges(), 0);
  found[e0] = 1;
  std::vector<PartnerPath> out;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int r = queue[q], t = star[r];
    for (int i = 0; i < 6; ++i) {
      const int x = m.tets[t][kTetEdge[i][0]], y = m.tets[t][kTetEdge[i][1]];
      const int e = m.tet_edges[t][i];
      if ((x != v && y != v) || found[e] || m.edge_boundary[e] || on_feature_curve(m, e)) continue;
      if (!types.count(e)) types.emplace(e, edge_type(m, f, e));
      const EdgeType& te = types.at(e);
      if (te.kind != EdgeKind::admissible) continue;
      const Dir o = transport[r].inverse().apply(outward_axis_in(m, f, te, e, v, t));
      const bool match = kind == PartnerKind::continuation ? o == opposite(out0) && te.index4 == t0.index4
                                                           : o == out0 && te.index4 == -t0.index4 && std::abs(te.index4) == 1;
      if (!match) continue;
      found[e] = 1;
      PartnerPath p;
      p.partner = e;
      for (int k = r; k >= 0; k = parent[k]) p.tets.push_back(star[k]);
      std::reverse(p.tets.begin(), p.tets.end());
      const int b = x == v ? y : x;
      for (const std::vector<int>& path : loop_halves(m, v, p.tets, a, b)) {
        std::vector<int> disk = fan_disk(m, v, path);
        if (disk.empty()) continue;
        p.disks.push_back(std::move(disk));
        p.paths.push_back(path);
      }
      out.push_back(std::move(p));
    }
    const Vec3 d = rotate(f.frames[t], dir_vector(transport[r].apply(search)));
    for (int i = 0; i < 4; ++i) {
      if (m.tets[t][i] == v) continue;  // the face opposite v leaves the star
      const int h = half_face(t, i), o = m.opposite[h];
      if (o < 0 || on_feature_surface(m, h)) continue;
      const int r2 = rank(o / 4);
      if (parent[r2] != -2 || dot(m.half_face_normal(h), d) <= min_cos) continue;
      parent[r2] = r;
      transport[r2] = f.matching[h] * transport[r];
      queue.push_back(r2);
    }
  }
  return out;
}

}  // namespace hexable
