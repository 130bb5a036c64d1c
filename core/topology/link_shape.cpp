#include "core/topology/link_shape.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "core/util/union_find.h"

namespace hexable {

namespace {

int after(const std::array<int, 3>& tri, int x) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == x) return tri[(k + 1) % 3];
  return -1;
}
int before(const std::array<int, 3>& tri, int x) {
  for (int k = 0; k < 3; ++k)
    if (tri[k] == x) return tri[(k + 2) % 3];
  return -1;
}

}  // namespace

LinkShape link_shape(const VertexLink& link) {
  const int nv = link.num_vertices, nt = static_cast<int>(link.triangles.size());
  if (nv < 3 || nt == 0) return LinkShape::other;  // a triangle needs three distinct vertices
  // The triangle on the left of each directed edge a->b, and per-vertex arrays: on the stack
  // for links of up to kSmall vertices (all practically relevant ones, and every link
  // build_link_rotation takes, which the enumeration builds by the million), a sorted list and
  // a buffer beyond.
  constexpr int kSmall = 32;
  int table[kSmall * kSmall];
  int small_per_vertex[3 * kSmall];
  thread_local std::vector<std::pair<long long, int>> sorted;
  thread_local std::vector<int> large_per_vertex;
  const bool small = nv <= kSmall;
  int* per_vertex = small_per_vertex;
  if (small) {
    std::fill(table, table + nv * nv, -1);
  } else {
    sorted.clear();
    large_per_vertex.resize(3 * static_cast<std::size_t>(nv));
    per_vertex = large_per_vertex.data();
  }
  const std::span<int> parent(per_vertex, nv);
  int* around = per_vertex + nv;
  int* first = around + nv;
  for (int x = 0; x < nv; ++x) parent[x] = x, around[x] = 0, first[x] = -1;
  const auto key = [nv](int a, int b) { return static_cast<long long>(a) * nv + b; };
  for (int t = 0; t < nt; ++t) {
    const auto& tri = link.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (a < 0 || a >= nv || b < 0 || b >= nv || a == b) return LinkShape::other;
      if (small) {
        if (table[a * nv + b] >= 0) return LinkShape::other;  // two triangles on one side of an edge
        table[a * nv + b] = t;
      } else {
        sorted.emplace_back(key(a, b), t);
      }
      ++around[a];
      if (first[a] < 0) first[a] = t;
      parent[find_root(parent, a)] = find_root(parent, b);
    }
  }
  if (!small) {
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].first == sorted[i - 1].first) return LinkShape::other;
  }
  const auto triangle_with = [&](int a, int b) {
    if (small) return table[a * nv + b];
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key(a, b), -1));
    return it != sorted.end() && it->first == key(a, b) ? it->second : -1;
  };
  const int directed = 3 * nt;
  int boundary = 0;
  for (const auto& tri : link.triangles)
    for (int k = 0; k < 3; ++k) boundary += triangle_with(tri[(k + 1) % 3], tri[k]) < 0;
  for (int x = 0; x < nv; ++x) {
    if (around[x] == 0 || find_root(parent, x) != find_root(parent, 0)) return LinkShape::other;
    // Walk the fan of x forwards from one of its triangles, then backwards if it is open: it
    // must reach all triangles at x (one cycle or one path).
    const int start = first[x];
    int seen = 1;
    bool open = false;
    for (int t = start;;) {
      const int next = triangle_with(x, before(link.triangles[t], x));
      if (next < 0) {
        open = true;
        break;
      }
      if (next == start) break;
      ++seen, t = next;
      if (seen > around[x]) return LinkShape::other;
    }
    if (open)
      for (int t = start;;) {
        const int prev = triangle_with(after(link.triangles[t], x), x);
        if (prev < 0) break;
        ++seen, t = prev;
        if (seen > around[x]) return LinkShape::other;
      }
    if (seen != around[x]) return LinkShape::other;
  }
  const int edges = (directed + boundary) / 2;  // interior edges twice, boundary edges once
  const int euler = nv - edges + nt;
  if (boundary == 0) return euler == 2 ? LinkShape::sphere : LinkShape::other;
  return euler == 1 ? LinkShape::disc : LinkShape::other;
}

}  // namespace hexable
