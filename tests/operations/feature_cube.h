// A split hex grid of the cube [0, n]^3 with HexMe-style feature tags (thesis 6.2): each side of
// the cube is a feature surface (tag 1 .. 6, by outward normal), the twelve cube edges are
// feature curves (tag 10 * s + t for the sides s < t meeting there) and the eight corners feature
// points (tag 100 + corner). Optionally an interior feature surface, the plane x == k (tag 7).
#pragma once
#include <algorithm>
#include <cmath>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

namespace hexable::test {

inline int side_tag(const Vec3& normal) {
  for (int a = 0; a < 3; ++a) {
    if (normal[a] > 0.9) return 2 * a + 2;
    if (normal[a] < -0.9) return 2 * a + 1;
  }
  return 0;
}

inline HexSplit feature_cube(int n, double jitter = 0, int interior_plane = -1) {
  const HexMesh h = jittered_grid(n, n, n, jitter, 5);
  HexSplit s = split_hexes(h.points, h.hexes);
  TetMesh& m = s.mesh;
  for (int f = 0; f < m.num_half_faces(); ++f) {
    if (m.opposite[f] < 0) {
      m.tags.half_face[f] = side_tag(m.half_face_normal(f));
    } else if (interior_plane >= 0) {
      const auto v = m.half_face_vertices(f);
      if (std::all_of(v.begin(), v.end(), [&](int x) { return std::abs(m.points[x][0] - interior_plane) < 1e-9; }))
        m.tags.half_face[f] = 7;
    }
  }
  for (int e = 0; e < m.num_edges(); ++e) {
    if (!m.edge_boundary[e]) continue;
    const int first = m.tags.half_face[m.fan_entry_boundary[e]];
    const int last = m.tags.half_face[m.fan_exit[m.fan_offset[e + 1] - 1]];
    if (first != last) m.tags.edge[e] = 10 * std::min(first, last) + std::max(first, last);
  }
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.points[v];
    int corner = 0;
    bool is_corner = true;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(p[a]) < 1e-9) continue;
      if (std::abs(p[a] - n) < 1e-9) {
        corner |= 1 << a;
        continue;
      }
      is_corner = false;
    }
    if (is_corner) m.tags.vertex[v] = 100 + corner;
  }
  return s;
}

inline int vertex_at(const TetMesh& m, const Vec3& p) {
  for (int v = 0; v < m.num_vertices(); ++v)
    if (std::abs(m.points[v][0] - p[0]) + std::abs(m.points[v][1] - p[1]) + std::abs(m.points[v][2] - p[2]) < 1e-9)
      return v;
  return -1;
}

}  // namespace hexable::test
