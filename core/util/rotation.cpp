#include "core/util/rotation.h"

#include <cmath>
#include <string>

#include "core/util/error.h"
#include "core/util/rotation_eigen.h"

namespace hexable {

Quat quat_normalised(const Quat& q) {
  const double n = std::sqrt(quat_dot(q, q));
  if (!(n > 0)) return kQuatIdentity;
  Quat out = q;
  for (double& x : out) x /= n;
  return out;
}

Mat3d quat_to_matrix(const Quat& q) {
  Mat3d m;
  for (int k = 0; k < 3; ++k) {
    const Vec3 c = rotate_axis(q, k);
    for (int i = 0; i < 3; ++i) m[i][k] = c[i];
  }
  return m;
}

Quat matrix_to_quat(const Mat3d& r) {
  Eigen::Quaterniond q(to_eigen(r));
  q.normalize();
  const Quat out = from_eigen(q);
  return out[0] < 0 ? quat_scale(out, -1) : out;
}

Quat axis_angle_quat(const Vec3& a, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * a[0], s * a[1], s * a[2]};
}

Vec3 rotate(const Quat& q, const Vec3& v) {
  const Quat r = quat_mul(quat_mul(q, {0, v[0], v[1], v[2]}), quat_conj(q));
  return {r[1], r[2], r[3]};
}

Vec3 rotate_inverse(const Quat& q, const Vec3& v) { return rotate(quat_conj(q), v); }

Quat shortest_arc(const Vec3& a, const Vec3& b) {
  const double c = dot(a, b);
  if (c > -1 + 1e-12) {
    const Vec3 x = cross(a, b);
    return quat_normalised({1 + c, x[0], x[1], x[2]});
  }
  const Vec3 e = std::abs(a[2]) > std::abs(a[0]) ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  const double along = dot(a, e);
  Vec3 o;
  for (int k = 0; k < 3; ++k) o[k] = e[k] - along * a[k];
  return quat_normalised({0, o[0], o[1], o[2]});
}

namespace {

Quat project_one(const Quat& q, const AxisConstraint& c) {
  Vec3 a = {0, 0, 0};
  a[c.axis] = 1;
  const Quat q0 = shortest_arc(a, c.direction);
  Quat r = quat_mul(quat_conj(q0), q);
  for (int k = 1; k < 4; ++k)
    if (k != 1 + c.axis) r[k] = 0;
  if (quat_dot(r, r) < 1e-24) r = kQuatIdentity;
  return quat_mul(q0, quat_normalised(r));
}

Quat project_two(const Quat& q, const AxisConstraint& c0, const AxisConstraint& c1) {
  const int third = 3 - c0.axis - c1.axis;
  // Columns c0.axis, c1.axis, third: cyclic order (x, y, z) takes the cross product that way.
  const bool cyclic = c1.axis == (c0.axis + 1) % 3;
  const Vec3 d = cyclic ? cross(c0.direction, c1.direction) : cross(c1.direction, c0.direction);
  Mat3d r;
  for (int k = 0; k < 3; ++k) {
    r[k][c0.axis] = c0.direction[k];
    r[k][c1.axis] = c1.direction[k];
    r[k][third] = d[k];
  }
  const Quat out = matrix_to_quat(r);
  return quat_dot(out, q) < 0 ? quat_scale(out, -1) : out;
}

}  // namespace

Quat project_rotation(const Quat& q, std::span<const AxisConstraint> constraints) {
  if (constraints.size() > 2)
    throw Error("project_rotation: " + std::to_string(constraints.size()) +
                " axis constraints; at most two (they fix the third axis)");
  for (const AxisConstraint& c : constraints)
    if (c.axis < 0 || c.axis > 2)
      throw Error("project_rotation: frame axis " + std::to_string(c.axis) + " is not 0, 1 or 2");
  if (constraints.empty()) return quat_normalised(q);
  if (constraints.size() == 1) return project_one(q, constraints[0]);
  if (constraints[0].axis == constraints[1].axis)
    throw Error("project_rotation: two constraints on frame axis " + std::to_string(constraints[0].axis));
  return project_two(q, constraints[0], constraints[1]);
}

}  // namespace hexable
