#include "core/param/seamless/seamless_system.h"

#include <array>

#include "core/param/jacobian_energy.h"
#include "core/field/edge_type.h"
#include "core/mesh/feature_tags.h"
#include "core/util/rotation_eigen.h"

namespace hexable {

namespace {

Eigen::Matrix3d frame_inverse(const Quat& q) {
  return to_eigen(quat_to_matrix(q)).transpose();
}

// Accumulates the rows as triplets; column 9 t + 3 r + c is J_t(r, c).
class Rows {
 public:
  explicit Rows(SeamlessSystem& s) : s_(s) {}
  // (J_t b)_axis = 0.
  void axis_row(int t, int axis, const Eigen::Vector3d& b) {
    for (int c = 0; c < 3; ++c) put(9 * t + 3 * axis + c, b[c]);
    ++row_;
  }
  // J_j b - R J_i b = 0 (three rows).
  void conformity(int i, int j, const Eigen::Matrix3d& r, const Eigen::Vector3d& b) {
    for (int a = 0; a < 3; ++a, ++row_)
      for (int c = 0; c < 3; ++c) {
        put(9 * j + 3 * a + c, b[c]);
        for (int k = 0; k < 3; ++k) put(9 * i + 3 * k + c, -r(a, k) * b[c]);
      }
  }
  void group(StarConstraint kind, int element) {
    s_.groups.push_back({kind, element, first_, row_ - first_});
    first_ = row_;
  }
  void finish() {
    s_.c.resize(row_, 9 * s_.tets);
    s_.c.setFromTriplets(triplets_.begin(), triplets_.end());
  }

 private:
  void put(int col, double v) {
    if (v != 0) triplets_.emplace_back(row_, col, v);
  }
  SeamlessSystem& s_;
  std::vector<Eigen::Triplet<double>> triplets_;
  int row_ = 0, first_ = 0;
};

std::array<Eigen::Vector3d, 2> plane_basis(const TetMesh& m, int h) {
  const auto v = m.half_face_vertices(h);
  const Eigen::Vector3d p0 = to_eigen(m.points[v[0]]);
  const Eigen::Vector3d b1 = (to_eigen(m.points[v[1]]) - p0).normalized();
  const Eigen::Vector3d e2 = to_eigen(m.points[v[2]]) - p0;
  return {b1, (e2 - e2.dot(b1) * b1).normalized()};
}

}  // namespace

Eigen::Matrix3d matching_matrix(Oct g) {
  Eigen::Matrix3d r;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) r(a, b) = g.matrix()[a][b];
  return r;
}

int chart_axis(const OctField& f, int t, const Vec3& v) {
  return dir_axis(closest_dir(from_eigen(Eigen::Vector3d(frame_inverse(f.frames[t]) * to_eigen(v)))));
}

SeamlessSystem build_seamless_system(const TetMesh& m, const OctField& f) {
  SeamlessSystem s;
  s.tets = m.num_tets();
  s.initial.resize(9 * s.tets);
  double total = 0;
  for (int t = 0; t < s.tets; ++t) {
    const auto& v = m.tets[t];
    s.weight.push_back(tet_signed_volume(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]));
    total += s.weight.back();
    s.initial.segment<9>(9 * t) = flatten(frame_inverse(f.frames[t]));
  }
  for (double& w : s.weight) w *= s.tets / total;
  Rows rows(s);
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h], t = m.half_face_tet(h);
    if (o >= 0 && o < h) continue;  // each interior face once, from its lower half-face
    const auto b = plane_basis(m, h);
    if (o < 0 || on_feature_surface(m, h)) {
      const int axis = chart_axis(f, t, m.half_face_normal(h));
      for (const auto& e : b) rows.axis_row(t, axis, e);
      rows.group(o < 0 ? StarConstraint::boundary_face : StarConstraint::feature_face, h);
      ++s.aligned_faces;
    }
    if (o < 0) continue;
    const Eigen::Matrix3d rm = matching_matrix(f.matching[h]);
    for (const auto& e : b) rows.conformity(t, m.half_face_tet(o), rm, e);
    rows.group(StarConstraint::integrability, h);
    ++s.integrability_faces;
  }
  for (int e = 0; e < static_cast<int>(m.edges.size()); ++e) {
    if (!on_feature_curve(m, e)) continue;
    const int t = edge_fan(m, e).tets.front();
    const Eigen::Vector3d d = to_eigen(sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]])).normalized();
    const int axis = chart_axis(f, t, from_eigen(d));
    for (int a = 0; a < 3; ++a)
      if (a != axis) rows.axis_row(t, a, d);
    rows.group(StarConstraint::feature_curve, e);
    ++s.curve_edges;
  }
  rows.finish();
  return s;
}

}  // namespace hexable
