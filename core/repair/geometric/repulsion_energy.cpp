#include "core/repair/geometric/repulsion_energy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/repair/geometric/target_edge_length.h"

namespace hexable {

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = sub(b, a);
  const double dd = dot(d, d);
  const double t = dd > 0 ? std::clamp(dot(sub(p, a), d) / dd, 0.0, 1.0) : 0.0;
  return {a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]};
}

std::vector<RepulsionTerm> repulsion_terms(const TetMesh& m, const SingularArcs& g, double scale, double w_r) {
  std::vector<RepulsionTerm> out;
  if (!(w_r > 0)) return out;
  const std::vector<double> tl = target_edge_lengths(m);
  std::vector<int> interior;
  for (int a = 0; a < static_cast<int>(g.arcs.size()); ++a)
    if (!g.arcs[a].boundary) interior.push_back(a);
  // Which interior arcs each vertex lies on (a node may be on several).
  std::vector<std::vector<int>> on(m.num_vertices());
  for (int a : interior)
    for (int v : g.vertices(g.arcs[a]))
      if (on[v].empty() || on[v].back() != a) on[v].push_back(a);
  for (int a : interior) {
    const auto verts = g.vertices(g.arcs[a]);
    double tl_min = std::numeric_limits<double>::infinity();
    for (int v : verts)
      if (!std::isnan(tl[v])) tl_min = std::min(tl_min, tl[v]);
    std::vector<char> touches(g.arcs.size(), 0);
    for (int v : verts)
      for (int b : on[v]) touches[b] = 1;
    for (std::size_t k = 0; k < verts.size(); ++k) {
      const int v = verts[k];
      if (on[v].size() != 1 || (!g.arcs[a].closed && (k == 0 || k + 1 == verts.size()))) continue;
      const Vec3& p = m.points[v];
      double best = std::numeric_limits<double>::infinity();
      Vec3 q{};
      for (int b : interior) {
        if (touches[b]) continue;
        for (int e : g.edges(g.arcs[b])) {
          const Vec3 c = closest_on_segment(p, m.points[m.edges[e][0]], m.points[m.edges[e][1]]);
          const double d = norm(sub(p, c));
          if (d < best) best = d, q = c;
        }
      }
      if (!(best <= tl_min) || !(best > 0)) continue;
      const Vec3 away = unit(sub(p, q));
      RepulsionTerm t;
      t.v = v;
      for (int i = 0; i < 3; ++i) t.target[i] = 0.5 * (p[i] + q[i]) + tl_min * away[i];
      t.weight = 0.1 * w_r / (2 * scale * best);
      out.push_back(t);
    }
  }
  return out;
}

}  // namespace hexable
