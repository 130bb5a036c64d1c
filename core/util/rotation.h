// Rotations of R^3 as unit quaternions: the one home of the quaternion and rotation helpers of
// hexable (frames of octahedral fields, thesis 4.2 and 5.1; the group's lifts, 5.1.4).
// The storage types stay plain arrays -- Quat = std::array<double, 4> as [w, x, y, z], Vec3 and
// the row-major Mat3d -- so that the many call sites and the files on disk do not change: the
// point of this module is one home, not a new type everywhere. Eigen does the work where it
// helps (matrix -> quaternion, rotation_eigen.h converts); this header does not include Eigen,
// because nearly every file includes it through core/group/octahedral.h.
// Convention: F = quat_to_matrix(q) maps chart (parametric) vectors to world vectors, v -> q v q*.
#pragma once
#include <array>
#include <span>

#include "core/util/vec3.h"

namespace hexable {

using Quat = std::array<double, 4>;  // [w, x, y, z]
using Mat3d = std::array<std::array<double, 3>, 3>;

inline constexpr Quat kQuatIdentity = {1, 0, 0, 0};

// Hamilton product: the rotation of b followed by that of a.
constexpr Quat quat_mul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
constexpr Quat quat_conj(const Quat& q) { return {q[0], -q[1], -q[2], -q[3]}; }
constexpr double quat_dot(const Quat& a, const Quat& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}
constexpr Quat quat_scale(Quat q, double s) {
  for (double& x : q) x *= s;
  return q;
}
// q / |q|, component by component (correctly rounded, unlike a product with 1 / |q|); the
// identity for the zero quaternion, which defines no rotation (input checks reject it first:
// normalise_frames in core/field/oct_field.h).
Quat quat_normalised(const Quat& q);

// q must be unit. Column k of the matrix is rotate_axis(q, k).
Mat3d quat_to_matrix(const Quat& q);
// The unit quaternion (w >= 0) of a rotation matrix (Eigen's, normalised).
Quat matrix_to_quat(const Mat3d& r);
// Rotation by `angle` radians about a unit axis, right-handed: (cos angle/2, sin angle/2 axis).
Quat axis_angle_quat(const Vec3& unit_axis, double angle);

Vec3 rotate(const Quat& q, const Vec3& v);          // world <- chart: F v = q v q*
Vec3 rotate_inverse(const Quat& q, const Vec3& v);  // chart <- world: F^T v
// F e_axis (axis 0, 1, 2 for x, y, z): a column of the matrix, cheaper than rotate(). Inline:
// the edge types call it once per fan tetrahedron of an admissible edge.
inline Vec3 rotate_axis(const Quat& q, int axis) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  switch (axis) {
    case 0: return {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)};
    case 1: return {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)};
    default: return {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)};
  }
}

// The smallest rotation taking unit vector a onto unit vector b: (1 + a.b, a x b) normalised.
// Opposite vectors (a.b <= -1 + 1e-12), where every axis orthogonal to a gives a smallest
// rotation: the half turn about e_z made orthogonal to a (Gram-Schmidt) and normalised, or about
// e_x instead when a is closer to the z axis than to the x axis (|a_z| > |a_x|). So a frame
// axis +-x or +-y turns about e_z, +-z about e_x.
Quat shortest_arc(const Vec3& a, const Vec3& b);

// "The frame's axis e_axis points along the unit world direction d": F e_axis = d.
struct AxisConstraint {
  int axis;  // 0, 1, 2
  Vec3 direction;
};
// The unit quaternion nearest to q (in R^4, up to sign) among those satisfying the constraints:
//  - none: q normalised;
//  - one, F a = d: the rotations q0 exp(theta a / 2), q0 = shortest_arc(a, d), leave the turn
//    about a free (thesis 5.1.4, eq. 5.15), and the nearest of them is the projection
//    q_a = Q diag(1, 1, 0, 0) Q^-1 q normalised: q0 times r = q0* q restricted to its scalar
//    part and its part along a (q0 itself when that restriction vanishes);
//  - two, on different axes with orthogonal directions: the single rotation that satisfies both
//    (the third column by the right-hand rule), with the sign of q.
// Throws hexable::Error for more than two constraints, an axis out of range or one axis twice.
Quat project_rotation(const Quat& q, std::span<const AxisConstraint> constraints);

}  // namespace hexable
