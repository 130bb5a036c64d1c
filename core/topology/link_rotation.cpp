#include "core/topology/link_rotation.h"

#include <algorithm>
#include <numeric>

namespace hexable {

namespace {
constexpr int K = kMaxLinkVertices;

int find_root(std::array<std::int8_t, K>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}  // namespace

std::vector<int> LinkRotation::boundary_cycle() const {
  std::vector<int> cycle;
  if (shape == LinkShape::sphere) return cycle;
  int start = 0;
  while (!on_boundary(start)) ++start;
  int x = start;
  do {
    cycle.push_back(x);
    x = first[x];
  } while (x != start);
  return cycle;
}

bool build_link_rotation(const VertexLink& link, LinkRotation& rot) {
  const int n = link.num_vertices;
  const auto num_tris = link.triangles.size();
  // A sphere has 2n - 4 triangles and a disc at most 2n - 5: more cannot be a manifold.
  if (n < 3 || n > K || num_tris == 0 || num_tris > static_cast<std::size_t>(2 * n - 4))
    return false;
  rot.num_vertices = n;
  rot.num_triangles = static_cast<int>(num_tris);
  for (int x = 0; x < n; ++x) {
    std::fill_n(rot.succ.begin() + x * K, n, std::int8_t{-1});
    std::fill_n(rot.pred.begin() + x * K, n, std::int8_t{-1});
  }
  std::fill_n(rot.valence.begin(), n, std::int8_t{0});
  std::fill_n(rot.first.begin(), n, std::int8_t{-1});
  std::fill_n(rot.last.begin(), n, std::int8_t{-1});
  std::array<std::int8_t, K> parent, any;
  std::iota(parent.begin(), parent.begin() + n, std::int8_t{0});

  for (const auto& t : link.triangles) {
    for (int v : t)
      if (v < 0 || v >= n) return false;
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    for (int i = 0; i < 3; ++i) {
      const int x = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      // The corner (x, a, b) uses the directed edge x -> a; a second use means two triangles
      // on the same side of one edge: non-manifold or inconsistently oriented.
      auto& s = rot.succ[x * K + a];
      if (s >= 0) return false;
      s = static_cast<std::int8_t>(b);
      rot.pred[x * K + b] = static_cast<std::int8_t>(a);
      ++rot.valence[x];
      any[x] = static_cast<std::int8_t>(a);
    }
    const int r0 = find_root(parent, t[0]);
    parent[find_root(parent, t[1])] = static_cast<std::int8_t>(r0);
    parent[find_root(parent, t[2])] = static_cast<std::int8_t>(r0);
  }

  // Every neighbour a of x with no predecessor starts a fan around x; x -> a is then a boundary
  // edge. A manifold vertex has one fan: a cycle (interior) or a path (boundary).
  int boundary_edges = 0;
  for (const auto& t : link.triangles)
    for (int i = 0; i < 3; ++i) {
      const int x = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      if (rot.pred[x * K + a] < 0) {
        if (rot.first[x] >= 0) return false;
        rot.first[x] = static_cast<std::int8_t>(a);
        ++boundary_edges;
      }
      if (rot.succ[x * K + b] < 0) rot.last[x] = static_cast<std::int8_t>(b);
    }
  const int root = find_root(parent, 0);
  for (int x = 0; x < n; ++x) {
    if (rot.valence[x] == 0 || find_root(parent, x) != root) return false;
    // Walk the fan: it must cover all of x's triangles.
    int steps = 0;
    if (rot.first[x] >= 0) {
      for (int a = rot.first[x]; rot.succ[x * K + a] >= 0; a = rot.succ[x * K + a]) ++steps;
    } else {
      const int start = any[x];
      int a = start;
      do {
        a = rot.succ[x * K + a];
        ++steps;
      } while (a != start);
    }
    if (steps != rot.valence[x]) return false;
  }
  // Each triangle has 3 directed edges; an interior edge is used in both directions, a
  // boundary edge in one.
  const int edges = (3 * rot.num_triangles + boundary_edges) / 2;
  const int euler = n - edges + rot.num_triangles;
  rot.boundary_length = boundary_edges;
  if (boundary_edges == 0) {
    rot.shape = LinkShape::sphere;
    return euler == 2;
  }
  // Connected, orientable, with boundary: a disc iff the boundary is one cycle and chi = 1.
  rot.shape = LinkShape::disc;
  if (euler != 1) return false;
  int start = 0;
  while (rot.first[start] < 0) ++start;
  int length = 0, x = start;
  do {
    x = rot.first[x];
    ++length;
  } while (x != start && length <= boundary_edges);
  return length == boundary_edges;
}

}  // namespace hexable
