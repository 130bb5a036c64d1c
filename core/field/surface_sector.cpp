#include "core/field/surface_sector.h"

#include <algorithm>
#include <cmath>

#include "core/field/edge_type.h"
#include "core/mesh/feature_tags.h"

namespace hexable {

namespace {

double angle_at(const TetMesh& m, int v, int p, int q) {
  const Vec3 a = sub(m.points[p], m.points[v]), b = sub(m.points[q], m.points[v]);
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

// The face of tetrahedron t other than `cur` that contains v and x.
int other_face(const TetMesh& m, int t, int cur, int v, int x) {
  for (int i = 0; i < 4; ++i) {
    const int h = half_face(t, i), y = m.tets[t][i];
    if (h != cur && y != v && y != x) return h;
  }
  return -1;
}

Vec3 in_plane(Vec3 d, Dir normal) {
  d[dir_axis(normal)] = 0;
  return d;
}

}  // namespace

bool is_surface_face(const TetMesh& m, int h, SurfaceKind kind) {
  return m.opposite[h] < 0 || (kind == SurfaceKind::boundary_and_features && on_feature_surface(m, h));
}

std::array<int, 3> face_from_vertex(const TetMesh& m, int h, int v) {
  auto f = m.half_face_vertices(h);
  std::rotate(f.begin(), std::find(f.begin(), f.end(), v), f.end());
  return f;
}

SurfaceSector walk_surface_sector(const TetMesh& m, const OctField& f, int v, int h0, SurfaceKind kind,
                                  const std::function<bool(int)>& cut) {
  SurfaceSector s;
  s.faces.push_back(h0);
  const auto first = face_from_vertex(m, h0, v);
  double angle = angle_at(m, v, first[1], first[2]);
  Oct r = Oct::identity();
  int h = h0, x = first[2];
  // Around {v, x} on this side, from surface face `from` through the tetrahedra to the next
  // surface face (-1 if none within 64 steps), the transport and the twists added to rr, aa.
  const auto around = [&](int from, Oct& rr, double& aa) {
    int t = from / 4, cur = from;
    // Twists about the normal of the face the step starts from: about h0's normal throughout, a
    // walk around a sharp corner (surface normals turning by a right angle and more) read the
    // frames' turn that follows the surface as twist, a sector off by 4 quarter turns.
    const Vec3 local = m.half_face_normal(from);
    for (int guard = 0; guard < 64; ++guard) {
      const int g = other_face(m, t, cur, v, x);
      if (is_surface_face(m, g, kind)) return g;
      const int o = m.opposite[g];
      rr = f.matching[g] * rr;
      aa -= twist(f.frames[t], f.frames[o / 4], f.matching[o], local);
      t = o / 4;
      cur = o;
    }
    return -1;
  };
  for (int steps = 0; !cut(x) && x != first[1] && steps < 64; ++steps) {
    const int g = around(h, r, angle);
    if (g >= 0) h = g;
    s.faces.push_back(h);
    const auto tri = face_from_vertex(m, h, v);
    angle += angle_at(m, v, tri[1], tri[2]);
    x = tri[2];
  }
  const int t0 = h0 / 4;
  const Dir n0 = closest_dir(rotate_inverse(f.frames[t0], m.half_face_normal(h0)));
  Oct loop = r;
  double loop_angle = angle;
  if (x == first[1] && !cut(x) && around(h, loop, loop_angle) == h0) {
    // Once around v: the loop closed through the tetrahedra around {v, x_0} back to the chart of
    // h0, so the quarter turns are the loop's holonomy about the normal, exact, compared in one
    // chart (comparing the edge's nearest axes in two charts reads frame twists as turns).
    const Dir d0 = closest_dir(in_plane(rotate_inverse(f.frames[t0], sub(m.points[x], m.points[v])), n0));
    if (dir_axis(d0) == dir_axis(n0) || loop.apply(n0) != n0) {
      s.aligned = false;
      return s;
    }
    s.valence = nearest_valence(loop_angle, quarter_turns(loop.apply(d0), d0, n0), 0);
    return s;
  }
  const int t1 = h / 4;
  const Dir n1 = closest_dir(rotate_inverse(f.frames[t1], m.half_face_normal(h)));
  const Dir d0 = closest_dir(in_plane(rotate_inverse(f.frames[t0], sub(m.points[first[1]], m.points[v])), n0));
  const Dir d1 = closest_dir(in_plane(rotate_inverse(f.frames[t1], sub(m.points[x], m.points[v])), n1));
  const Dir moved = r.apply(d0);
  if (dir_axis(moved) == dir_axis(n1) || dir_axis(d0) == dir_axis(n0)) {
    s.aligned = false;
    return s;
  }
  s.valence = nearest_valence(angle, quarter_turns(moved, d1, n1), 0);
  return s;
}

}  // namespace hexable
