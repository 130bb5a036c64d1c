// Cut fields for the node and zipper repairs: identity frames on a split n x n x n hex grid with
// the matching of one triangle (hex centre, face centre, corner) replaced by a quarter turn about
// the face normal, so that the singular edges are exactly the triangle's interior edges. On one
// hexahedron the two edges at the centre are a fundamental zipper node whose +-1/4 arcs end on
// the boundary (thesis 7.2.3); in a larger grid they close into a loop through the two other
// vertices. An optional random gauge turns every chart by a group element.
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/error.h"
#include "tests/operations/feature_cube.h"

namespace hexable::test {

// The vertex at p, which must exist (vertex_at of feature_cube.h returns -1 otherwise).
inline int vertex_here(const TetMesh& m, const Vec3& p) {
  const int v = vertex_at(m, p);
  if (v < 0) throw Error("no vertex at the requested point");
  return v;
}

struct CutField {
  HexSplit split;
  OctField field;
  int centre = -1, face_centre = -1, corner = -1;
};

// Cuts triangle (centre of hex (i, j, k), centre of its face `face` (axis = face / 2, side =
// face % 2), corner `corner` (0..3) of that face) with `q` (+-1) quarter turns about the face's
// axis, on identity frames (before any gauge change).
inline void add_cut(CutField& c, std::array<int, 3> hex, int face, int corner, int q) {
  const TetMesh& m = c.split.mesh;
  const int axis = face / 2, u = (axis + 1) % 3, w = (axis + 2) % 3;
  Vec3 centre = {hex[0] + 0.5, hex[1] + 0.5, hex[2] + 0.5};
  Vec3 fc = centre, cn = centre;
  fc[axis] = cn[axis] = hex[axis] + face % 2;
  cn[u] = hex[u] + corner % 2;
  cn[w] = hex[w] + corner / 2;
  c.centre = vertex_here(m, centre), c.face_centre = vertex_here(m, fc), c.corner = vertex_here(m, cn);
  const int h0 = find_face(m, c.centre, c.face_centre, c.corner);
  if (h0 < 0) throw Error("cut triangle is not a face");
  c.field.matching[h0] = Oct::rot(axis, q);
  c.field.matching[m.opposite[h0]] = Oct::rot(axis, q).inverse();
}

inline CutField cut_field(int n, std::array<int, 3> hex, int face, int corner, int q, const std::vector<Oct>& gauge = {}) {
  const HexMesh h = structured_grid(n, n, n);
  CutField c{split_hexes(h.points, h.hexes), {}};
  c.field = field_from_frames(c.split.mesh, c.split.frames);
  add_cut(c, hex, face, corner, q);
  if (!gauge.empty()) c.field = change_gauge(c.split.mesh, c.field, gauge);
  return c;
}

}  // namespace hexable::test
