#include "core/topology/link_rotation.h"

#include <algorithm>

#include "core/topology/link_shape.h"

namespace hexable {

namespace {
constexpr int K = kMaxLinkVertices;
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
  if (n > K) return false;
  const LinkShape shape = link_shape(link);
  if (shape == LinkShape::other) return false;
  // An oriented sphere or disc from here on: every directed edge is used once, every fan is
  // one cycle or one path.
  rot.shape = shape;
  rot.num_vertices = n;
  rot.num_triangles = static_cast<int>(link.triangles.size());
  for (int x = 0; x < n; ++x) {
    std::fill_n(rot.succ.begin() + x * K, n, std::int8_t{-1});
    std::fill_n(rot.pred.begin() + x * K, n, std::int8_t{-1});
  }
  std::fill_n(rot.valence.begin(), n, std::int8_t{0});
  std::fill_n(rot.first.begin(), n, std::int8_t{-1});
  std::fill_n(rot.last.begin(), n, std::int8_t{-1});
  for (const auto& t : link.triangles)
    for (int i = 0; i < 3; ++i) {
      // The corner (x, a, b): turning around x, b follows a.
      const int x = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      rot.succ[x * K + a] = static_cast<std::int8_t>(b);
      rot.pred[x * K + b] = static_cast<std::int8_t>(a);
      ++rot.valence[x];
    }
  // A neighbour a of x with no predecessor starts the fan of x (a path): x -> a is a boundary edge.
  rot.boundary_length = 0;
  for (const auto& t : link.triangles)
    for (int i = 0; i < 3; ++i) {
      const int x = t[i], a = t[(i + 1) % 3], b = t[(i + 2) % 3];
      if (rot.pred[x * K + a] < 0) {
        rot.first[x] = static_cast<std::int8_t>(a);
        ++rot.boundary_length;
      }
      if (rot.succ[x * K + b] < 0) rot.last[x] = static_cast<std::int8_t>(b);
    }
  return true;
}

}  // namespace hexable
