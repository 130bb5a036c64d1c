#include "core/merge/solver/geometric_hint.h"

#include "core/field/edge_type.h"
#include "core/field/oct_field.h"
#include "core/field/sh/aligned_field.h"
#include "core/util/error.h"
#include "core/util/rotation.h"

namespace hexable {

std::vector<Oct> geometric_hint(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  std::vector<Quat> frames;
  OctField f;
  try {
    const sh::FeatureConstraints c = sh::feature_constraints(m);
    frames = sh::tet_frames(m, c, sh::smooth_vertex_frames(m, c));
    f = field_from_frames(m, frames);
  } catch (const Error&) {
    return {};
  }
  std::vector<Oct> gauge(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    Dir edge = kEdgeAxis, normal = kNormalAxis;
    if (const int e = p.tet_edge[t]; e >= 0)
      edge = closest_dir(rotate_inverse(frames[t], sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]])));
    if (const int h = p.tet_boundary[t]; h >= 0) normal = closest_dir(rotate_inverse(frames[t], m.half_face_normal(h)));
    // The field may put a boundary singular edge along the normal's axis (it does not know the
    // edge): that tetrahedron keeps the field's chart, a hint only.
    gauge[t] = dir_axis(edge) == dir_axis(normal) && p.tet_edge[t] >= 0 && p.tet_boundary[t] >= 0
                   ? Oct::identity()
                   : alignment_gauge(p, t, edge, normal);
  }
  return change_gauge(m, f, gauge).matching;
}

bool on_boundary_fan(const TetMesh& m, int h) {
  const std::array<int, 3> v = m.half_face_vertices(h);
  for (int a = 0; a < 3; ++a)
    if (const int e = find_edge(m, v[a], v[(a + 1) % 3]); e >= 0 && m.edge_boundary[e]) return true;
  return false;
}

}  // namespace hexable
