// A 4x4x4 hex grid split into 24 tetrahedra per hex, with plane strips as zipping disks: the
// faces in the plane coord[P] == k with lo <= coord[S] <= hi, oriented towards +P, and the
// lines coord[P] == k, coord[S] == s of edges along the third axis C (the arcs bounding them).
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

namespace hexable::test {

struct StripGrid {
  HexSplit split;
  int P = 1, S = 0, C = 2, k = 2;

  explicit StripGrid(int plane_axis, int strip_axis, int level)
      : split([] {
          const HexMesh h = structured_grid(4, 4, 4);
          return split_hexes(h.points, h.hexes);
        }()),
        P(plane_axis), S(strip_axis), C(3 - plane_axis - strip_axis), k(level) {}

  const TetMesh& mesh() const { return split.mesh; }

  std::vector<int> strip(double lo, double hi) const {
    const TetMesh& m = split.mesh;
    std::vector<int> out;
    for (int h = 0; h < m.num_half_faces(); ++h) {
      if (m.opposite[h] < 0 || m.half_face_normal(h)[P] < 0.5) continue;
      bool in = true;
      for (int v : m.half_face_vertices(h)) {
        const Vec3& p = m.points[v];
        in = in && p[P] == k && p[S] >= lo && p[S] <= hi;
      }
      if (in) out.push_back(h);
    }
    return out;
  }

  // Interior edges of the line, in increasing coord[C].
  std::vector<int> line(int s) const {
    const TetMesh& m = split.mesh;
    std::vector<int> out;
    for (int e = 0; e < m.num_edges(); ++e) {
      const Vec3& a = m.points[m.edges[e][0]];
      const Vec3& b = m.points[m.edges[e][1]];
      if (a[P] == k && b[P] == k && a[S] == s && b[S] == s && !m.edge_boundary[e]) out.push_back(e);
    }
    return out;
  }
};

}  // namespace hexable::test
