// Sphere links of interior hex vertices (thesis 2.1.3): breadth-first over the number of
// vertices along canonical orderings [de Fraysseix-Pach-Pollack 1990]. For every simplicial
// sphere and outer triangle there is an order v1..vn of its vertices such that each induced
// prefix is a disc and v(k+1) attaches to a path of at least two consecutive boundary vertices,
// whose inner vertices become interior; vn cones the last boundary cycle. The pruning only
// discards discs that are no such prefix of a sphere within the bounds.
#include <algorithm>

#include "enumerate/growing_link.h"
#include "enumerate/triangulations.h"

namespace hexable::enumerate {

namespace {

// When every degree is at most 5, the part still missing is a disc whose n' > 0 interior
// vertices each add at least 1 to the left side of its Euler identity
//   sum_inner (6 - deg) + sum_boundary (3 - t') = 6,
// and t' <= maxD - t at a boundary vertex with t triangles so far; so
// sum_boundary (t + 3 - maxD) <= 5 is necessary.
bool may_close(const GrowingLink& g, int max_degree) {
  if (max_degree > 5) return true;
  int sum = 0;
  for (int x : g.boundary) sum += g.count[x] + 3 - max_degree;
  return sum <= 5;
}

}  // namespace

std::vector<VertexLink> sphere_triangulations(const ValenceSet& degrees, int max_triangles) {
  const int max_degree = degrees.max();
  std::vector<VertexLink> out;
  LinkLevel level;
  {
    GrowingLink start{VertexLink{3, {{0, 1, 2}}}, {0, 1, 2}, {1, 1, 1}};
    LinkCode code = oriented_code(start.link);
    level.emplace(std::move(code), std::move(start));
  }
  LinkLevel spheres;
  while (!level.empty()) {
    LinkLevel next;
    for (const auto& [code, g] : level) {
      const int len = static_cast<int>(g.boundary.size());
      const int n = g.link.num_vertices;
      const int tris = static_cast<int>(g.link.triangles.size());
      // The last vertex cones the whole boundary cycle.
      if (degrees.contains(len) && tris + len <= max_triangles &&
          std::all_of(g.boundary.begin(), g.boundary.end(), [&](int x) { return degrees.contains(g.count[x] + 2); })) {
        VertexLink s = g.link;
        s.num_vertices = n + 1;
        for (int i = 0; i < len; ++i) s.triangles.push_back({g.boundary[(i + 1) % len], g.boundary[i], n});
        VertexLink canonical;
        LinkCode c = oriented_code(s, &canonical);
        spheres.try_emplace(std::move(c), GrowingLink{std::move(canonical), {}, {}});
      }
      // A new vertex on the path boundary[i .. i+m-1] (m - 1 new triangles).
      for (int i = 0; i < len; ++i)
        for (int m = 2; m <= len && m - 1 <= max_degree - 1 && tris + (m - 1) + 3 <= max_triangles; ++m) {
          const int p0 = g.boundary[i], pm = g.boundary[(i + m - 1) % len];
          if (g.count[p0] + 1 > max_degree - 1 || g.count[pm] + 1 > max_degree - 1) continue;
          bool ok = true;
          for (int j = 1; j + 1 < m && ok; ++j) ok = degrees.contains(g.count[g.boundary[(i + j) % len]] + 2);
          if (!ok) continue;
          GrowingLink e;
          e.link = g.link;
          e.link.num_vertices = n + 1;
          e.count = g.count;
          e.count.push_back(m - 1);
          for (int j = 0; j + 1 < m; ++j) {
            const int x = g.boundary[(i + j) % len], y = g.boundary[(i + j + 1) % len];
            e.link.triangles.push_back({y, x, n});
            ++e.count[x];
            ++e.count[y];
          }
          // New boundary: the old one with the path's inner vertices replaced by the new vertex.
          for (int j = 0; j < len; ++j) {
            const int k = (i + m - 1 + j) % len;  // from the path's last vertex round to its first
            if (j > 0 && j < len - m + 1) e.boundary.push_back(g.boundary[k]);
            if (j == 0) e.boundary.push_back(g.boundary[k]);
          }
          e.boundary.push_back(p0);
          e.boundary.push_back(n);
          if (!may_close(e, max_degree)) continue;
          LinkCode c = oriented_code(e.link);
          next.try_emplace(std::move(c), std::move(e));
        }
    }
    level = std::move(next);
  }
  for (auto& [code, g] : spheres) out.push_back(std::move(g.link));
  return out;
}

}  // namespace hexable::enumerate
