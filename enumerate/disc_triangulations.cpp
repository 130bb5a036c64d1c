// Disc links of boundary hex vertices (thesis 2.1.3, after [LZC+18]): breadth-first over the
// number of triangles, one representative per isomorphism class at every level. Complete
// because every triangulated disc is shellable and every prefix of a shelling is a disc whose
// interior vertices are already complete (their degree is final) and whose boundary vertices
// have at most their final triangle count: the pruning below only discards discs that are no
// prefix of any disc within the bounds.
#include <algorithm>

#include "enumerate/growing_link.h"
#include "enumerate/triangulations.h"

namespace hexable::enumerate {

namespace {

bool adjacent(const VertexLink& link, int a, int b) {
  for (const auto& t : link.triangles)
    for (int i = 0; i < 3; ++i)
      if ((t[i] == a && t[(i + 1) % 3] == b) || (t[i] == b && t[(i + 1) % 3] == a)) return true;
  return false;
}

// With interior degrees <= 5 and boundary counts <= 3, every term of a final disc's Euler
// identity  sum_inner (6 - deg) + sum_boundary (3 - t) = 6  is >= 0, and a prefix's inner
// vertices, and its boundary vertices above max(B) (which must still become inner), are inner
// in the final disc with a term >= 1. So those terms of a prefix sum to at most 6.
bool within_euler_budget(const GrowingLink& g, const ValenceSet& boundary) {
  std::vector<bool> on_boundary(g.count.size(), false);
  for (int x : g.boundary) on_boundary[x] = true;
  int sum = 0;
  for (std::size_t x = 0; x < g.count.size(); ++x)
    sum += on_boundary[x] ? (g.count[x] > boundary.max() ? 1 : 0) : 6 - g.count[x];
  return sum <= 6;
}

void keep(LinkLevel& level, GrowingLink&& g) {
  LinkCode code = oriented_code(g.link);
  level.try_emplace(std::move(code), std::move(g));
}

}  // namespace

std::vector<VertexLink> disc_triangulations(const ValenceSet& interior, const ValenceSet& boundary,
                                            int max_triangles) {
  // A boundary vertex above max(B) must still become interior, so it needs one more triangle.
  const int cap = std::max(boundary.max(), interior.max() - 1);
  const bool euler_prune = interior.max() <= 5 && boundary.max() <= 3;
  std::vector<VertexLink> out;
  LinkLevel level = single_triangle_level();
  for (int t = 1; t <= max_triangles && !level.empty(); ++t) {
    LinkLevel next;
    for (const auto& [code, g] : level) {
      const auto& c = g.count;
      if (std::all_of(g.boundary.begin(), g.boundary.end(), [&](int x) { return boundary.contains(c[x]); })) {
        VertexLink canonical;
        oriented_code(g.link, &canonical);
        out.push_back(std::move(canonical));
      }
      if (t == max_triangles) continue;
      const int len = static_cast<int>(g.boundary.size());
      const int n = g.link.num_vertices;
      for (int i = 0; i < len; ++i) {
        const int a = g.boundary[i], b = g.boundary[(i + 1) % len], d = g.boundary[(i + 2) % len];
        // Ear on the boundary edge a -> b: triangle (b, a, new).
        if (c[a] < cap && c[b] < cap) {
          GrowingLink e = g;
          e.link.triangles.push_back({b, a, n});
          e.link.num_vertices = n + 1;
          e.boundary.insert(e.boundary.begin() + i + 1, n);
          ++e.count[a];
          ++e.count[b];
          e.count.push_back(1);
          if (!euler_prune || within_euler_budget(e, boundary)) keep(next, std::move(e));
        }
        // Fill the corner a -> b -> d: triangle (a, d, b) makes b interior. Simpliciality
        // forbids a second edge a-d; a boundary of 3 would close a sphere.
        if (len > 3 && interior.contains(c[b] + 1) && c[a] < cap && c[d] < cap && !adjacent(g.link, a, d)) {
          GrowingLink f = g;
          f.link.triangles.push_back({a, d, b});
          f.boundary.erase(std::find(f.boundary.begin(), f.boundary.end(), b));
          ++f.count[a];
          ++f.count[b];
          ++f.count[d];
          if (!euler_prune || within_euler_budget(f, boundary)) keep(next, std::move(f));
        }
      }
    }
    level = std::move(next);
  }
  return out;
}

}  // namespace hexable::enumerate
