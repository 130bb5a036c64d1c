#include "enumerate/sphere_moves.h"

#include <algorithm>
#include <set>


namespace hexable::enumerate {

namespace {
std::set<int> neighbours(const VertexLink& s, int x) {
  std::set<int> out;
  for (const auto& t : s.triangles)
    for (int i = 0; i < 3; ++i)
      if (t[i] == x) {
        out.insert(t[(i + 1) % 3]);
        out.insert(t[(i + 2) % 3]);
      }
  return out;
}

bool has_edge(const std::array<int, 3>& t, int a, int b) {
  const bool ha = t[0] == a || t[1] == a || t[2] == a, hb = t[0] == b || t[1] == b || t[2] == b;
  return ha && hb;
}
}  // namespace

std::vector<std::pair<int, int>> link_edges(const VertexLink& sphere) {
  std::set<std::pair<int, int>> e;
  for (const auto& t : sphere.triangles)
    for (int i = 0; i < 3; ++i) e.insert(std::minmax(t[i], t[(i + 1) % 3]));
  return {e.begin(), e.end()};
}

std::optional<VertexLink> collapse_edge(const VertexLink& sphere, int a, int b) {
  if (sphere.num_vertices <= 4) return std::nullopt;
  const auto na = neighbours(sphere, a), nb = neighbours(sphere, b);
  int common = 0;
  for (int x : na) common += nb.count(x) ? 1 : 0;
  if (common != 2) return std::nullopt;
  // The higher-numbered endpoint merges into the lower; the last vertex takes its number.
  const int keep = std::min(a, b), gone = std::max(a, b), last = sphere.num_vertices - 1;
  auto rename = [&](int x) { return x == gone ? keep : (x == last ? gone : x); };
  VertexLink out{sphere.num_vertices - 1, {}};
  for (const auto& t : sphere.triangles) {
    if (has_edge(t, a, b)) continue;
    out.triangles.push_back({rename(t[0]), rename(t[1]), rename(t[2])});
  }
  return out;
}

VertexLink split_edge(const VertexLink& sphere, int a, int b) {
  const int m = sphere.num_vertices;
  VertexLink out{m + 1, {}};
  for (const auto& t : sphere.triangles) {
    int i = 0;
    while (i < 3 && !(t[i] == a && t[(i + 1) % 3] == b) && !(t[i] == b && t[(i + 1) % 3] == a)) ++i;
    if (i == 3) {
      out.triangles.push_back(t);
      continue;
    }
    // Triangle (x, y, c) with {x, y} = {a, b} becomes (x, m, c) and (m, y, c).
    const int x = t[i], y = t[(i + 1) % 3], c = t[(i + 2) % 3];
    out.triangles.push_back({x, m, c});
    out.triangles.push_back({m, y, c});
  }
  return out;
}

}  // namespace hexable::enumerate
