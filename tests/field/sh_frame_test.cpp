// Band-4 spherical-harmonic frames (core/field/sh/sh_frame.h): the conventions against the
// octahedral group, the closed-form energy, the generators and the projections.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/field/random_field.h"
#include "core/field/sh/sh_frame.h"
#include "core/util/rotation.h"

namespace sh = hexable::sh;
using hexable::Oct;
using hexable::Quat;
using hexable::Vec3;

namespace {

rc::Gen<Quat> genRotation() {
  return rc::gen::map(rc::gen::suchThat(rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-100000, 100001)),
                                        [](const std::vector<int>& v) { return v[0] || v[1] || v[2] || v[3]; }),
                      [](const std::vector<int>& v) {
                        const double n = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2] +
                                                   double(v[3]) * v[3]);
                        return Quat{v[0] / n, v[1] / n, v[2] / n, v[3] / n};
                      });
}

rc::Gen<Vec3> genUnit() {
  return rc::gen::map(genRotation(), [](const Quat& q) { return hexable::rotate(q, Vec3{0, 0, 1}); });
}

Vec3 axis_of(const Quat& q, int a) {
  const hexable::Mat3d m = hexable::quat_to_matrix(q);
  return {m[0][a], m[1][a], m[2][a]};
}

}  // namespace

TEST(ShFrame, Reference_is_the_band4_coefficients_of_the_identity_frame) {
  sh::Coeffs want = sh::Coeffs::Zero();
  want(4) = std::sqrt(7.0 / 12);
  want(8) = std::sqrt(5.0 / 12);
  EXPECT_LT((sh::reference() - want).norm(), 1e-13);
  EXPECT_LT((sh::frame_coeffs({1, 0, 0, 0}) - want).norm(), 1e-13);
}

TEST(ShFrame, Coefficients_are_invariant_under_all_24_Oct_elements_and_only_those) {
  const std::vector<Quat> rs = hexable::uniform_random_frames(16, 7);
  for (const Quat& r : rs) {
    const sh::Coeffs q = sh::frame_coeffs(r);
    EXPECT_NEAR(q.norm(), 1, 1e-13);
    for (int id = 0; id < Oct::order; ++id) {
      EXPECT_LT((sh::frame_coeffs(hexable::quat_mul(r, Oct::from_id(id).quaternion())) - q).norm(), 1e-12);
    }
    // A rotation outside the group changes the frame function.
    const Quat off = hexable::quat_mul(r, hexable::axis_angle_quat({0, 0, 1}, std::numbers::pi / 8));
    EXPECT_GT((sh::frame_coeffs(off) - q).norm(), 0.5);
  }
}

RC_GTEST_PROP(ShFrameProperty, Energy_closed_form_equals_coefficient_distance, ()) {
  const Quat r = *genRotation(), s = *genRotation();
  const double d2 = (sh::frame_coeffs(r) - sh::frame_coeffs(s)).squaredNorm();
  RC_ASSERT(std::abs(d2 - sh::frame_distance2(r, s)) < 1e-11);
}

RC_GTEST_PROP(ShFrameProperty, Rotation_of_coefficients_composes_with_frames, ()) {
  const Quat r = *genRotation(), s = *genRotation();
  const sh::Coeffs a = sh::rotate(r, sh::frame_coeffs(s)), b = sh::frame_coeffs(hexable::quat_mul(r, s));
  RC_ASSERT((a - b).norm() < 1e-12);
}

TEST(ShFrame, Generators_are_antisymmetric_and_close_the_so3_algebra) {
  const sh::Mat9& lx = sh::generator(0);
  const sh::Mat9& ly = sh::generator(1);
  const sh::Mat9& lz = sh::generator(2);
  for (int a = 0; a < 3; ++a) EXPECT_LT((sh::generator(a) + sh::generator(a).transpose()).norm(), 1e-12);
  EXPECT_LT((lx * ly - ly * lx - lz).norm(), 1e-11);
  EXPECT_LT((ly * lz - lz * ly - lx).norm(), 1e-11);
  EXPECT_LT((lz * lx - lx * lz - ly).norm(), 1e-11);
  // The Casimir of band l = 4 is -l(l+1).
  EXPECT_LT((lx * lx + ly * ly + lz * lz + 20 * sh::Mat9::Identity()).norm(), 1e-10);
}

TEST(ShFrame, Exponential_of_a_generator_is_the_rotation_about_its_axis) {
  for (int a = 0; a < 3; ++a)
    for (double t : {0.3, 1.1, -2.5}) {
      Vec3 e = {0, 0, 0};
      e[a] = 1;
      const Quat r = hexable::axis_angle_quat(e, t);
      const sh::Mat9 d = (t * sh::generator(a)).exp();
      EXPECT_LT((d * sh::reference() - sh::frame_coeffs(r)).norm(), 1e-12) << "axis " << a << " angle " << t;
    }
}

TEST(ShFrame, Tangent_norm_is_the_same_for_every_axis_and_frame) {
  for (const Quat& r : hexable::uniform_random_frames(5, 3)) {
    const sh::Coeffs q = sh::frame_coeffs(r);
    Eigen::Matrix<double, 9, 3> j;
    for (int a = 0; a < 3; ++a) j.col(a) = sh::generator(a) * q;
    EXPECT_LT((j.transpose() * j - sh::tangent_norm2() * Eigen::Matrix3d::Identity()).norm(), 1e-11);
  }
}

RC_GTEST_PROP(ShFrameProperty, Projection_recovers_a_frame_from_perturbed_coefficients, ()) {
  const Quat r = *genRotation();
  const auto noise = *rc::gen::container<std::vector<int>>(9, rc::gen::inRange(-1000, 1001));
  sh::Coeffs q = sh::frame_coeffs(r);
  for (int i = 0; i < 9; ++i) q(i) += 0.05 * noise[i] / 1000;
  static const std::vector<Quat> seeds = hexable::uniform_random_frames(8, 11);
  const sh::Projection p = sh::project(q, seeds);
  // Noise of norm at most 0.15 moves the nearest frame by a small rotation only.
  RC_ASSERT(sh::frame_distance2(p.frame, r) < 0.05);
  RC_ASSERT(p.dot >= q.normalized().dot(sh::frame_coeffs(r)) - 1e-12);
  const sh::Projection exact = sh::project(sh::frame_coeffs(r), seeds);
  RC_ASSERT(exact.dot > 1 - 1e-12);
  RC_ASSERT(sh::frame_distance2(exact.frame, r) < 1e-10);
}

RC_GTEST_PROP(ShFrameProperty, Axis_constrained_projection_is_the_best_angle, ()) {
  const Vec3 n = *genUnit();
  const Quat r = *genRotation();
  const sh::AxisFrames a = sh::axis_frames(n);
  const sh::Coeffs q = sh::frame_coeffs(r);
  const double t = sh::nearest_axis_angle(a, q);
  const Quat best = sh::axis_frame(a, t);
  const Vec3 z = axis_of(best, 2);
  RC_ASSERT(std::abs(hexable::dot(z, n) - 1) < 1e-13);
  const double d = q.dot(sh::frame_coeffs(best));
  for (int k = 0; k < 90; ++k) {
    const sh::Coeffs s = sh::frame_coeffs(sh::axis_frame(a, k * std::numbers::pi / 180));
    RC_ASSERT(q.dot(s) <= d + 1e-12);
    RC_ASSERT((s - (a.fixed + std::cos(4 * k * std::numbers::pi / 180) * a.u +
                    std::sin(4 * k * std::numbers::pi / 180) * a.w)).norm() < 1e-12);
  }
}
