// The rotation module against the exact group tables (all 24 elements, all 24^2 products) and
// seeded random rotations: matrix round trips, products, the shortest arc including opposite
// vectors, and the projector's constraints and optimality.
#include "core/util/rotation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "core/group/octahedral.h"
#include "core/util/error.h"
#include "core/util/random.h"
#include "core/util/rotation_eigen.h"

using hexable::AxisConstraint;
using hexable::Mat3d;
using hexable::Oct;
using hexable::Quat;
using hexable::Vec3;

namespace {

constexpr std::uint64_t kSeed = 20261217;
constexpr double kTol = 1e-12;

hexable::Rng seeded(std::uint64_t offset) {
  std::cout << "seed " << kSeed + offset << "\n";
  return hexable::Rng(kSeed + offset);
}

Mat3d mul(const Mat3d& a, const Mat3d& b) {
  Mat3d c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
double max_diff(const Mat3d& a, const Mat3d& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a[i][j] - b[i][j]));
  return d;
}
double max_diff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
// Distance between the rotations of two unit quaternions (q and -q are the same rotation).
double rotation_diff(const Quat& a, const Quat& b) { return 1 - std::abs(hexable::quat_dot(a, b)); }
Mat3d to_double(const hexable::Mat3i& m) {
  Mat3d d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d[i][j] = m[i][j];
  return d;
}
Vec3 random_unit(hexable::Rng& rng) {
  return hexable::rotate(hexable::random_unit_quaternion(rng), {1, 0, 0});
}
std::vector<Quat> sample_rotations() {
  std::vector<Quat> q;
  for (int g = 0; g < Oct::order; ++g) q.push_back(Oct::from_id(g).quaternion());
  hexable::Rng rng = seeded(0);
  for (int i = 0; i < 200; ++i) q.push_back(hexable::random_unit_quaternion(rng));
  return q;
}
std::vector<Vec3> axis_directions() {
  std::vector<Vec3> d;
  for (int k = 0; k < 3; ++k)
    for (int s : {1, -1}) {
      Vec3 v = {0, 0, 0};
      v[k] = s;
      d.push_back(v);
    }
  return d;
}

}  // namespace

TEST(Rotation, MatrixRoundTripOverTheGroupAndRandomRotations) {
  for (int g = 0; g < Oct::order; ++g) {
    const Oct e = Oct::from_id(g);
    EXPECT_LT(max_diff(hexable::quat_to_matrix(e.quaternion()), to_double(e.matrix())), kTol) << e.name();
    // Both pick w >= 0; at w == 0 (half turns) the signs may differ, the rotation not.
    EXPECT_LT(rotation_diff(hexable::matrix_to_quat(to_double(e.matrix())), e.quaternion()), kTol) << e.name();
  }
  for (const Quat& q : sample_rotations()) {
    const Quat back = hexable::matrix_to_quat(hexable::quat_to_matrix(q));
    EXPECT_GE(back[0], 0);
    EXPECT_LT(rotation_diff(back, q), kTol);
    for (int k = 0; k < 3; ++k) {
      const Vec3 c = hexable::rotate_axis(q, k);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(c[i], hexable::quat_to_matrix(q)[i][k]);  // exactly
    }
  }
}

TEST(Rotation, ProductIsTheMatrixProductOverAllPairs) {
  for (int a = 0; a < Oct::order; ++a)
    for (int b = 0; b < Oct::order; ++b) {
      const Oct x = Oct::from_id(a), y = Oct::from_id(b);
      const Quat p = hexable::quat_mul(x.quaternion(), y.quaternion());
      EXPECT_LT(max_diff(hexable::quat_to_matrix(p), to_double((x * y).matrix())), kTol) << x.name() << y.name();
    }
  const auto q = sample_rotations();
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const Mat3d m = hexable::quat_to_matrix(hexable::quat_mul(q[i], q[i + 1]));
    EXPECT_LT(max_diff(m, mul(hexable::quat_to_matrix(q[i]), hexable::quat_to_matrix(q[i + 1]))), kTol);
    const Mat3d t = hexable::quat_to_matrix(hexable::quat_conj(q[i])), f = hexable::quat_to_matrix(q[i]);
    EXPECT_LT(max_diff(mul(t, f), to_double(Oct::identity().matrix())), kTol);  // conj is the inverse
  }
}

TEST(Rotation, RotateAgreesWithTheMatrixAndItsInverse) {
  hexable::Rng rng = seeded(1);
  for (const Quat& q : sample_rotations()) {
    const Vec3 v = random_unit(rng);
    const Mat3d m = hexable::quat_to_matrix(q);
    Vec3 mv = {0, 0, 0};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mv[i] += m[i][j] * v[j];
    EXPECT_LT(max_diff(hexable::rotate(q, v), mv), kTol);
    EXPECT_LT(max_diff(hexable::rotate_inverse(q, hexable::rotate(q, v)), v), kTol);
  }
}

TEST(Rotation, AxisAngleGivesTheGroupLifts) {
  for (int g = 1; g < Oct::order; ++g) {
    const Oct e = Oct::from_id(g);
    const auto& n = e.axis();
    const Vec3 axis = hexable::unit({double(n[0]), double(n[1]), double(n[2])});
    const Quat q = hexable::axis_angle_quat(axis, e.angle_deg() * M_PI / 180);
    EXPECT_LT(rotation_diff(q, e.quaternion()), kTol) << e.name();
    EXPECT_GT(hexable::quat_dot(q, e.quaternion()), 0) << e.name();  // the same lift, not its negative
  }
}

TEST(Rotation, EigenConversionsAreExactAndAgreeOnTheConvention) {
  int g = 0;
  for (const Quat& q : sample_rotations()) {
    EXPECT_EQ(hexable::from_eigen(hexable::to_eigen(q)), q);
    const Mat3d m = hexable::quat_to_matrix(q);
    EXPECT_EQ(hexable::from_eigen(hexable::to_eigen(m)), m);
    const Vec3 v = {q[1], q[2], q[3]};
    EXPECT_EQ(hexable::from_eigen(hexable::to_eigen(v)), v);
    // Eigen's Hamilton product and rotation matrix use the same [w, x, y, z] convention.
    const Quat r = hexable::Oct::from_id(g++ % Oct::order).quaternion();
    const Quat p = hexable::from_eigen(hexable::to_eigen(q) * hexable::to_eigen(r));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(p[k], hexable::quat_mul(q, r)[k], kTol);
    EXPECT_LT(max_diff(hexable::from_eigen(Eigen::Matrix3d(hexable::to_eigen(q).toRotationMatrix())), m), kTol);
  }
}

TEST(Rotation, NormalisationDividesAndMapsZeroToTheIdentity) {
  EXPECT_EQ(hexable::quat_normalised({0, 0, 0, 0}), hexable::kQuatIdentity);
  EXPECT_EQ(hexable::quat_normalised({0, 0, 0, -3}), (Quat{0, 0, 0, -1}));
  for (const Quat& q : sample_rotations()) {
    const Quat n = hexable::quat_normalised(hexable::quat_scale(q, 7.5));
    EXPECT_NEAR(hexable::quat_dot(n, n), 1, kTol);
    EXPECT_LT(rotation_diff(n, q), kTol);
    EXPECT_GT(hexable::quat_dot(n, q), 0);
  }
}

TEST(Rotation, ShortestArcTakesAOntoBWithTheSmallestAngle) {
  hexable::Rng rng = seeded(2);
  std::vector<std::pair<Vec3, Vec3>> pairs;
  for (const Vec3& a : axis_directions())
    for (const Vec3& b : axis_directions()) pairs.emplace_back(a, b);
  for (int i = 0; i < 200; ++i) pairs.emplace_back(random_unit(rng), random_unit(rng));
  for (const auto& [a, b] : pairs) {
    const Quat s = hexable::shortest_arc(a, b);
    EXPECT_NEAR(hexable::quat_dot(s, s), 1, kTol);
    EXPECT_LT(max_diff(hexable::rotate(s, a), b), 1e-9);
    EXPECT_GE(s[0], 0);
    // Rotation angle 2 acos(w) equals the angle between a and b: nothing smaller takes a to b.
    EXPECT_NEAR(2 * std::acos(std::min(1.0, s[0])), std::acos(std::clamp(hexable::dot(a, b), -1.0, 1.0)), 1e-7);
  }
}

TEST(Rotation, ShortestArcBetweenOppositeVectorsFollowsTheDocumentedRule) {
  // +-x and +-y turn about e_z, +-z about e_x: exactly, with positive zeros.
  const std::vector<Vec3> dirs = axis_directions();
  const Quat expected[6] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 1, 0, 0}, {0, 1, 0, 0}};
  for (int i = 0; i < 6; ++i) {
    const Vec3& a = dirs[i];
    const Quat s = hexable::shortest_arc(a, {-a[0], -a[1], -a[2]});
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(s[k], expected[i][k]) << i << " " << k;
      EXPECT_FALSE(std::signbit(s[k]) && s[k] == 0) << "negative zero at " << i << " " << k;
    }
  }
  hexable::Rng rng = seeded(3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = random_unit(rng), b = {-a[0], -a[1], -a[2]};
    const Quat s = hexable::shortest_arc(a, b);
    EXPECT_EQ(s[0], 0);  // a half turn
    const Vec3 axis = {s[1], s[2], s[3]};
    EXPECT_LT(std::abs(hexable::dot(axis, a)), kTol);
    // About e_z made orthogonal to a, unless a is nearer the z axis than the x axis.
    const Vec3 e = std::abs(a[2]) > std::abs(a[0]) ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
    EXPECT_GT(hexable::dot(axis, e), 0.5);
    EXPECT_LT(max_diff(hexable::rotate(s, a), b), 1e-9);
  }
}

TEST(Rotation, ProjectorSatisfiesOneConstraintAndIsNearest) {
  hexable::Rng rng = seeded(4);
  for (const Quat& q : sample_rotations())
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<Vec3> targets = axis_directions();
      targets.push_back(random_unit(rng));
      targets.push_back(hexable::rotate_axis(q, axis));  // already satisfied: q itself
      for (const Vec3& d : targets) {
        const AxisConstraint c[1] = {{axis, d}};
        const Quat p = hexable::project_rotation(q, c);
        EXPECT_NEAR(hexable::quat_dot(p, p), 1, kTol);
        EXPECT_LT(max_diff(hexable::rotate_axis(p, axis), d), 1e-9);
        // Nearest on the circle of rotations p exp(theta e_axis / 2), which all satisfy it.
        Vec3 e = {0, 0, 0};
        e[axis] = 1;
        for (int i = 1; i < 64; ++i) {
          const Quat other = hexable::quat_mul(p, hexable::axis_angle_quat(e, 2 * M_PI * i / 64));
          EXPECT_LE(std::abs(hexable::quat_dot(other, q)), std::abs(hexable::quat_dot(p, q)) + kTol);
        }
      }
      const AxisConstraint own[1] = {{axis, hexable::rotate_axis(q, axis)}};
      EXPECT_LT(rotation_diff(hexable::project_rotation(q, own), q), kTol);  // already satisfied: unchanged
    }
}

TEST(Rotation, ProjectorSatisfiesTwoConstraintsOnAnyAxisPair) {
  const auto rotations = sample_rotations();
  for (std::size_t i = 0; i + 1 < rotations.size(); ++i) {
    const Quat& target = rotations[i];
    const Quat& q = rotations[i + 1];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        if (a == b) continue;
        const AxisConstraint c[2] = {{a, hexable::rotate_axis(target, a)}, {b, hexable::rotate_axis(target, b)}};
        const Quat p = hexable::project_rotation(q, c);
        EXPECT_LT(rotation_diff(p, target), kTol);
        EXPECT_GE(hexable::quat_dot(p, q), 0);  // the sign of q
      }
  }
}

TEST(Rotation, ProjectorWithoutConstraintsNormalisesAndRejectsBadConstraints) {
  for (const Quat& q : sample_rotations()) {
    const Quat p = hexable::project_rotation(hexable::quat_scale(q, 3), {});
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(p[k], q[k], kTol);
  }
  const Quat q = hexable::kQuatIdentity;
  const AxisConstraint three[3] = {{0, {1, 0, 0}}, {1, {0, 1, 0}}, {2, {0, 0, 1}}};
  EXPECT_THROW(hexable::project_rotation(q, three), hexable::Error);
  const AxisConstraint twice[2] = {{1, {1, 0, 0}}, {1, {0, 1, 0}}};
  EXPECT_THROW(hexable::project_rotation(q, twice), hexable::Error);
  const AxisConstraint out_of_range[1] = {{3, {1, 0, 0}}};
  EXPECT_THROW(hexable::project_rotation(q, out_of_range), hexable::Error);
}
