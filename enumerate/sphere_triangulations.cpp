// Sphere links of interior hex vertices (thesis 2.1.3): breadth-first over the number of
// vertices along canonical orderings [de Fraysseix-Pach-Pollack 1990]. For every simplicial
// sphere and outer triangle there is an order v1..vn of its vertices such that each induced
// prefix is a disc and v(k+1) attaches to a path of at least two consecutive boundary vertices,
// whose inner vertices become interior; vn cones the last boundary cycle. The pruning only
// discards discs that are no such prefix of a sphere within the bounds.
#include <algorithm>

#include "enumerate/triangulations.h"
#include "enumerate/vertex_addition.h"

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
  // A vertex that stays on the boundary needs one more triangle later; the last vertex adds at
  // least 3 triangles.
  const AdditionBounds bounds{degrees, max_degree - 1, max_triangles - 3};
  std::vector<VertexLink> out;
  LinkLevel level = single_triangle_level();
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
      LinkLevel grown;
      add_vertex_extensions(g, bounds, grown);
      for (auto& [c, e] : grown)
        if (may_close(e, max_degree)) next.try_emplace(c, std::move(e));
    }
    level = std::move(next);
  }
  for (auto& [code, g] : spheres) out.push_back(std::move(g.link));
  return out;
}

}  // namespace hexable::enumerate

namespace hexable::enumerate {

std::vector<VertexLink> disc_triangulations_by_vertices(const ValenceSet& interior, const ValenceSet& boundary,
                                                        int max_triangles) {
  const AdditionBounds bounds{interior, std::max(boundary.max(), interior.max() - 1), max_triangles};
  std::vector<VertexLink> out;
  LinkLevel level = single_triangle_level();
  while (!level.empty()) {
    LinkLevel next;
    for (const auto& [code, g] : level) {
      if (std::all_of(g.boundary.begin(), g.boundary.end(), [&](int x) { return boundary.contains(g.count[x]); })) {
        VertexLink canonical;
        oriented_code(g.link, &canonical);
        out.push_back(std::move(canonical));
      }
      add_vertex_extensions(g, bounds, next);
    }
    level = std::move(next);
  }
  return out;
}

}  // namespace hexable::enumerate
