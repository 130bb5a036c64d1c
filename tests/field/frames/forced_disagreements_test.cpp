// forced_disagreements (core/field/frames/forced_disagreements.h): the bound on the residual's
// angle holds for every pair of frames meeting the alignments (sampled: random aligned
// directions, every matching, random turns about the aligned axes), and where it passes the
// cell's circumradius closest() never gives the matching (derived_matching, which shares no code
// with the bound). Hand-made cases fix the two branches of the bound.
#include "core/field/frames/forced_disagreements.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/field/oct_field.h"
#include "core/util/random.h"
#include "core/util/rotation.h"

using namespace hexable;

namespace {

Vec3 random_unit(Rng& rng) {
  const auto q = random_unit_quaternion(rng);
  const double l = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[1] / l, q[2] / l, q[3] / l};  // the direction of the rotation axis: uniform
}

Vec3 axis_vector(int a) {
  Vec3 v = {0, 0, 0};
  v[a] = 1;
  return v;
}

// A frame F with F e_a = d, turned by `turn` about that axis.
Quat aligned_frame(int a, const Vec3& d, double turn) {
  const double l = std::sqrt(dot(d, d));
  return quat_mul(shortest_arc(axis_vector(a), {d[0] / l, d[1] / l, d[2] / l}), axis_angle_quat(axis_vector(a), turn));
}

TetAlignment alignment(int a, const Vec3& d) {
  TetAlignment t;
  t.axes[0] = {a, d};
  t.count = 1;
  return t;
}

double degrees(double radians) { return radians * 180 / M_PI; }

}  // namespace

TEST(ForcedDisagreements, TheTwoBoundsOnHandMadeAlignments) {
  const double t = 70 * M_PI / 180;
  const Vec3 x = {1, 0, 0}, d = {std::cos(t), std::sin(t), 0};
  // The identity maps axis 0 onto axis 0: the residual turns x into d, by 70 degrees.
  EXPECT_NEAR(forced_angle_deg(alignment(0, x), alignment(0, d), Oct::identity()), 70, 1e-9);
  // A quarter turn about z maps axis 0 onto axis 1: x goes to a direction orthogonal to d.
  EXPECT_NEAR(forced_angle_deg(alignment(0, x), alignment(0, d), Oct::rot(2, 1)), 20, 1e-9);
  // Unaligned tetrahedra bound nothing.
  EXPECT_EQ(forced_angle_deg(TetAlignment{}, alignment(0, d), Oct::identity()), 0);
}

TEST(ForcedDisagreements, TheBoundHoldsForFramesMeetingTheAlignmentsAndForcedFacesDisagree) {
  Rng rng(20261225);
  int cases = 0, forced = 0, same_axis = 0, other_axis = 0, two_axes = 0;
  for (int round = 0; round < 150; ++round) {
    const int a = static_cast<int>(rng.uniform() * 3), b = static_cast<int>(rng.uniform() * 3);
    const Vec3 di = random_unit(rng), dj = random_unit(rng);
    TetAlignment ti = alignment(a, di), tj = alignment(b, dj);
    // Every fourth round, j also aligns a second axis orthogonal to the first (a normal and an
    // edge in a face): the frame is then fixed, up to nothing.
    const bool second = round % 4 == 3;
    Vec3 ej = cross(dj, random_unit(rng));
    const double el = std::sqrt(dot(ej, ej));
    ej = {ej[0] / el, ej[1] / el, ej[2] / el};
    const int b2 = (b + 1) % 3;
    if (second) tj.axes[1] = {b2, ej}, tj.count = 2;
    two_axes += second;
    for (int id = 0; id < Oct::order; ++id) {
      const Oct r = Oct::from_id(id);
      const double bound = forced_angle_deg(ti, tj, r);
      const bool forcing = bound > kCellCircumradiusDeg + kForcedMarginDeg;
      const int c = dir_axis(r.apply(make_dir(a, 1)));
      same_axis += c == b, other_axis += c != b;
      for (int k = 0; k < 6; ++k) {
        const Quat qi = aligned_frame(a, di, rng.uniform(-M_PI, M_PI));
        Quat qj = aligned_frame(b, dj, rng.uniform(-M_PI, M_PI));
        if (second) {
          // The turn about dj that takes axis b2 onto ej.
          const Vec3 now = rotate(qj, axis_vector(b2));
          const double turn = std::atan2(dot(cross(now, ej), dj), dot(now, ej));
          qj = quat_mul(axis_angle_quat(dj, turn), qj);
          ASSERT_LT(std::abs(dot(rotate(qj, axis_vector(b2)), ej) - 1), 1e-9);
        }
        const Quat x = quat_mul(quat_conj(r.quaternion()), quat_mul(quat_conj(qj), qi));
        const double angle = degrees(2 * std::acos(std::min(1.0, std::abs(x[0]))));
        ASSERT_GE(angle, bound - 1e-7) << "matching " << id << ", axes " << a << " " << b;
        if (forcing) {
          EXPECT_NE(derived_matching(qi, qj), r) << "matching " << id;
        }
        ++cases;
        forced += forcing;
      }
    }
  }
  std::printf("forced disagreements: %d frame pairs, %d forced; bounds by the same axis %d, by another %d; "
              "two aligned axes in %d rounds\n",
              cases, forced, same_axis, other_axis, two_axes);
  EXPECT_EQ(cases, 150 * 24 * 6);
  EXPECT_GE(forced, 2000);
  EXPECT_GE(cases - forced, 5000);
  EXPECT_GE(same_axis, 300);
  EXPECT_GE(other_axis, 600);
}
