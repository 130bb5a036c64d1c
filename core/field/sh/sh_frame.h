// Band-4 spherical-harmonic frames ([RSL16]; thesis 4.2 for frames and the closest element).
// A frame R (columns = its three axes) is represented by the 9 band-4 coefficients q(R) of its
// frame function f_R(v) = sum_i (r_i . v)^4 on the unit sphere, scaled to |q| = 1. Because f_R
// is invariant under the 24 rotations of the cube, q(R g) = q(R) for g in Oct: the coefficients
// forget the chart, and |q_i - q_j|^2 is a smoothness measure that needs no matching. Basis,
// ordering (m = -4..4 at index m + 4) and signs: docs/sh_frames.md.
#pragma once
#include <Eigen/Core>
#include <array>
#include <span>

#include "core/util/rotation.h"
#include "core/util/vec3.h"

namespace hexable::sh {

using Coeffs = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

// The orthonormal real band-4 harmonics Y_{4,m}(v), m = -4..4, at a unit vector.
std::array<double, 9> basis(const Vec3& v);

// q0 = q(identity) = (0, 0, 0, 0, sqrt(7/12), 0, 0, 0, sqrt(5/12)).
const Coeffs& reference();
// The generator of rotations about world axis 0, 1, 2: D(exp(t [e_a]x)) = exp(t L_a), with D the
// 9x9 action below. Antisymmetric; [L_x, L_y] = L_z.
const Mat9& generator(int axis);
// |L_a q(R)|^2, the same for every frame and axis (Oct-invariance makes J^T J isotropic).
double tangent_norm2();

// q(R) for the frame with quaternion r: closed form through the quartic monomials of f_R.
Coeffs frame_coeffs(const Quat& r);
// D(R) q: the coefficients of v -> f_q(R^T v), f_q = sum_m q_m Y_m; q(R S) = D(R) q(S).
Coeffs rotate(const Quat& r, const Coeffs& q);

// |q(R) - q(S)|^2 = (5/3) (3 - sum_ij P_ij^4) with P = S^T R (closed form, no coefficients).
double frame_distance2(const Quat& r, const Quat& s);

// The frames with third axis along a unit normal n: q(base Rz(t)) = fixed + cos(4t) u + sin(4t) w,
// base = shortest_arc(e_z, n) (core/util/rotation.h; its twist about n only shifts t). One free
// angle (thesis 5.1.4, alignment constraints).
struct AxisFrames {
  Quat base;
  Coeffs fixed, u, w;
};
AxisFrames axis_frames(const Vec3& n);
Quat axis_frame(const AxisFrames& a, double t);
// The angle t maximising <q, q(base Rz(t))>: exact, t = atan2(<q,w>, <q,u>) / 4.
double nearest_axis_angle(const AxisFrames& a, const Coeffs& q);

struct Projection {
  Quat frame{1, 0, 0, 0};
  double dot = 0;  // <q / |q|, q(frame)>, 1 for a frame
  int iterations = 0;
};
// The frame nearest to q (largest <q, q(R)>): Gauss-Newton ascent on SO(3) from each seed (the
// step is J^T q / |L q0|^2, halved while it does not ascend, until it is below 1e-10 radians),
// the best end point; ties keep the earlier seed. q must be non-zero and seeds non-empty.
Projection project(const Coeffs& q, std::span<const Quat> seeds);

}  // namespace hexable::sh
