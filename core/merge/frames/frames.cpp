#include "core/merge/frames/frames.h"

#include <cmath>

#include "core/field/frames/signed_lifts.h"

namespace hexable {

FrameConstraints merge_frame_constraints(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  FrameConstraints c;
  c.tets.assign(m.num_tets(), {});
  for (int t = 0; t < m.num_tets(); ++t) {
    TetAlignment& a = c.tets[t];
    // +u along the tetrahedron's singular edge, interior arcs included (5.1.4): without it the
    // frame axis of an interior arc may tilt away from the arc, and whether it points along the
    // arc (the sign of the index the check reads) changes along it (measured: the merged s06b
    // of tests/merge/merge_cli_test.cpp then reads 5 zipper nodes).
    if (p.tet_edge[t] >= 0) {
      const auto& e = m.edges[p.tet_edge[t]];
      const Vec3 &x = m.points[e[0]], &y = m.points[e[1]];
      a.axes[a.count++] = {dir_axis(kEdgeAxis), unit({y[0] - x[0], y[1] - x[1], y[2] - x[2]})};
    }
    if (p.tet_boundary[t] >= 0) a.axes[a.count++] = {dir_axis(kNormalAxis), m.half_face_normal(p.tet_boundary[t])};
  }
  c.holonomy.assign(m.num_edges(), std::nullopt);
  for (int e = 0; e < m.num_edges(); ++e)
    if (!m.edge_boundary[e]) c.holonomy[e] = index_lift(p.index4[e], {1, 0, 0});  // about +u
  return c;
}

std::vector<Quat> signed_lifts(const MergeProblem& p, const std::vector<Oct>& matching) {
  return signed_lifts(p.mesh, matching, merge_frame_constraints(p));
}

std::vector<Quat> smooth_frames(const MergeProblem& p, const std::vector<Oct>& matching, int iterations,
                                const std::vector<Quat>& lifts) {
  return averaged_frames(p.mesh, matching, merge_frame_constraints(p), iterations, lifts);
}

std::vector<Quat> eigen_frames(const MergeProblem& p, const std::vector<Oct>& matching, const FrameOptions& o,
                               FrameStats* stats) {
  return frames_for_fixed_matchings(p.mesh, matching, merge_frame_constraints(p), o, stats);
}

double dirichlet_energy(const MergeProblem& p, const std::vector<Oct>& matching, const std::vector<Quat>& q) {
  double e = 0;
  for (int h = 0; h < p.mesh.num_half_faces(); ++h) {
    const int o = p.mesh.opposite[h];
    if (o < h) continue;
    const Quat x = quat_mul(q[h / 4], quat_conj(matching[h].quaternion()));
    e += 2 - 2 * std::min(1.0, std::abs(quat_dot(x, q[o / 4])));
  }
  return e;
}

double max_alignment_error_deg(const MergeProblem& p, const std::vector<Quat>& q) {
  return max_alignment_error_deg(merge_frame_constraints(p), q);
}

}  // namespace hexable
