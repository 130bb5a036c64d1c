#include "enumerate/vertex_addition.h"

namespace hexable::enumerate {

void add_vertex_extensions(const GrowingLink& g, const AdditionBounds& bounds, LinkLevel& next) {
  const int len = static_cast<int>(g.boundary.size());
  const int n = g.link.num_vertices;
  const int tris = static_cast<int>(g.link.triangles.size());
  const int cap = bounds.boundary_cap;
  // A new vertex on the path boundary[i .. i+m-1] (m - 1 new triangles).
  for (int i = 0; i < len; ++i)
    for (int m = 2; m <= len && m - 1 <= cap && tris + (m - 1) <= bounds.max_triangles; ++m) {
      const int p0 = g.boundary[i], pm = g.boundary[(i + m - 1) % len];
      if (g.count[p0] + 1 > cap || g.count[pm] + 1 > cap) continue;
      bool ok = true;
      for (int j = 1; j + 1 < m && ok; ++j) ok = bounds.interior.contains(g.count[g.boundary[(i + j) % len]] + 2);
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
      // New boundary: from the path's last vertex round the old cycle to its first, then the
      // new vertex.
      for (int j = 0; j <= len - m; ++j) e.boundary.push_back(g.boundary[(i + m - 1 + j) % len]);
      e.boundary.push_back(p0);
      e.boundary.push_back(n);
      LinkCode c = oriented_code(e.link);
      next.try_emplace(std::move(c), std::move(e));
    }
}

}  // namespace hexable::enumerate
