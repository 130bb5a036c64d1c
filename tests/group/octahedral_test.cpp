// Exhaustive tests of the octahedral group over all 24, 24^2 and 24^3 cases.
#include "core/group/octahedral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/util/error.h"

using hexable::Dir;
using hexable::Oct;
using hexable::OctClass;

namespace {
std::vector<Oct> all() {
  std::vector<Oct> g;
  for (int i = 0; i < Oct::order; ++i) g.push_back(Oct::from_id(i));
  return g;
}
hexable::Mat3i mul(const hexable::Mat3i& a, const hexable::Mat3i& b) {
  hexable::Mat3i c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
}  // namespace

TEST(Octahedral, MatricesAreDistinctSignedPermutationsWithDetOne) {
  std::set<hexable::Mat3i> seen;
  for (Oct g : all()) {
    const auto& m = g.matrix();
    int det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
              m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
              m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    EXPECT_EQ(det, 1) << g.name();
    for (int i = 0; i < 3; ++i) {
      int nonzero = 0;
      for (int j = 0; j < 3; ++j) nonzero += m[i][j] != 0;
      EXPECT_EQ(nonzero, 1) << g.name();
    }
    seen.insert(m);
  }
  EXPECT_EQ(seen.size(), 24u);
}

TEST(Octahedral, ProductTableMatchesMatrixProductForAllPairs) {
  for (Oct a : all())
    for (Oct b : all()) EXPECT_EQ((a * b).matrix(), mul(a.matrix(), b.matrix()));
}

TEST(Octahedral, AssociativeOverAllTriples) {
  for (Oct a : all())
    for (Oct b : all())
      for (Oct c : all()) ASSERT_EQ((a * b) * c, a * (b * c));
}

TEST(Octahedral, IdentityAndInverses) {
  for (Oct g : all()) {
    EXPECT_EQ(g * Oct::identity(), g);
    EXPECT_EQ(Oct::identity() * g, g);
    EXPECT_TRUE((g * g.inverse()).is_identity());
    EXPECT_TRUE((g.inverse() * g).is_identity());
  }
}

TEST(Octahedral, QuaternionConventionAndAgreementWithMatrices) {
  for (Oct g : all()) {
    const auto& q = g.quaternion();
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-15);
    const bool w_positive = q[0] > 0;
    const double first = q[1] != 0 ? q[1] : q[2] != 0 ? q[2] : q[3];
    EXPECT_TRUE(w_positive || (q[0] == 0 && first > 0)) << g.name();
    const auto m = hexable::quat_to_matrix(q);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(m[i][j], g.matrix()[i][j], 1e-15);
  }
}

TEST(Octahedral, ClassSizesAndAdmissibility) {
  std::map<OctClass, int> size;
  int admissible = 0;
  for (Oct g : all()) {
    size[g.cls()]++;
    admissible += g.admissible();
    const bool about_frame_axis =
        g.is_identity() || std::abs(g.axis()[0]) + std::abs(g.axis()[1]) + std::abs(g.axis()[2]) == 1;
    EXPECT_EQ(g.admissible(), about_frame_axis) << g.name();
  }
  EXPECT_EQ(size[OctClass::identity], 1);
  EXPECT_EQ(size[OctClass::face90], 6);
  EXPECT_EQ(size[OctClass::face180], 3);
  EXPECT_EQ(size[OctClass::vertex120], 8);
  EXPECT_EQ(size[OctClass::edge180], 6);
  EXPECT_EQ(admissible, 10);
}

TEST(Octahedral, ClassesAreConjugacyClasses) {
  for (Oct g : all()) {
    std::set<Oct> orbit;
    for (Oct h : all()) orbit.insert(h * g * h.inverse());
    for (Oct c : orbit) EXPECT_EQ(c.cls(), g.cls());
    int same_class = 0;
    for (Oct c : all()) same_class += c.cls() == g.cls();
    EXPECT_EQ(static_cast<int>(orbit.size()), same_class) << g.name();
  }
}

TEST(Octahedral, RotConstructorRoundTripsFrameAxisAndQuarterTurns) {
  for (int axis = 0; axis < 3; ++axis)
    for (int q = -5; q <= 5; ++q) {
      const Oct g = Oct::rot(axis, q);
      const int qm = ((q % 4) + 4) % 4;
      if (qm == 0) {
        EXPECT_TRUE(g.is_identity());
        continue;
      }
      EXPECT_TRUE(g.admissible());
      EXPECT_EQ(g.frame_axis(), axis);
      EXPECT_EQ(((g.quarter_turns() % 4) + 4) % 4, qm);
      EXPECT_EQ(g.angle_deg(), qm == 2 ? 180 : 90);
    }
  EXPECT_EQ(Oct::rot(2, 1).apply(Dir::PosX), Dir::PosY);  // right-handed about z
  EXPECT_THROW(Oct::rot(3, 1), hexable::Error);
  EXPECT_THROW(Oct::from_id(18).frame_axis(), hexable::Error);
  EXPECT_THROW(Oct::from_id(24), hexable::Error);
  EXPECT_THROW(Oct::from_id(-1), hexable::Error);
}

TEST(Octahedral, ActionOnDirectionsIsTheMatrixAndAHomomorphism) {
  for (Oct a : all()) {
    std::set<Dir> image;
    for (int d = 0; d < 6; ++d) {
      const Dir dir = static_cast<Dir>(d);
      const Dir img = a.apply(dir);
      image.insert(img);
      EXPECT_EQ(a.matrix()[hexable::dir_axis(img)][hexable::dir_axis(dir)] * hexable::dir_sign(dir),
                hexable::dir_sign(img));
      for (Oct b : all()) EXPECT_EQ((a * b).apply(dir), a.apply(b.apply(dir)));
    }
    EXPECT_EQ(image.size(), 6u);
  }
}

TEST(Octahedral, AxisIsFixedAndAngleMatchesTrace) {
  for (Oct g : all()) {
    const auto& m = g.matrix();
    const auto& n = g.axis();
    for (int i = 0; i < 3; ++i) {
      int mv = 0;
      for (int j = 0; j < 3; ++j) mv += m[i][j] * n[j];
      EXPECT_EQ(mv, n[i]) << g.name();
    }
    const int trace = m[0][0] + m[1][1] + m[2][2];
    EXPECT_NEAR(1 + 2 * std::cos(g.angle_deg() * M_PI / 180), trace, 1e-12) << g.name();
  }
}

TEST(Octahedral, LiftSignsMakeQuaternionProductsExact) {
  for (Oct a : all())
    for (Oct b : all()) {
      const auto q = hexable::quat_mul(a.quaternion(), b.quaternion());
      const int s = hexable::lift_sign(a, b);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(q[k], s * (a * b).quaternion()[k], 1e-15);
    }
  // A 90-degree turn four times is the identity, but its lift is -1: 360 degrees.
  const Oct r = Oct::rot(0, 1);
  const std::vector<Oct> four(4, r);
  EXPECT_EQ(hexable::lift_sign_of_product(four), -1);
  const std::vector<Oct> eight(8, r);
  EXPECT_EQ(hexable::lift_sign_of_product(eight), 1);
}

TEST(Octahedral, ClosestOfGroupMatricesAndQuaternionsIsTheElement) {
  for (Oct g : all()) {
    hexable::Mat3d m{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = g.matrix()[i][j];
    EXPECT_EQ(hexable::closest(m), g);
    EXPECT_EQ(hexable::closest(g.quaternion()), g);
    auto neg = g.quaternion();
    for (double& c : neg) c = -c;
    EXPECT_EQ(hexable::closest(neg), g);  // double cover: q and -q are one rotation
  }
}

TEST(Octahedral, ClosestRejectsNanZeroAndReflections) {
  EXPECT_THROW(hexable::closest(hexable::Quat{NAN, 0, 0, 1}), hexable::Error);
  EXPECT_THROW(hexable::closest(hexable::Quat{0, 0, 0, 0}), hexable::Error);
  EXPECT_THROW(hexable::closest(hexable::Quat{INFINITY, 0, 0, 0}), hexable::Error);
  EXPECT_THROW(hexable::closest(hexable::Mat3d{}), hexable::Error);
  EXPECT_THROW(hexable::closest(hexable::Mat3d{{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}), hexable::Error);
  EXPECT_THROW(hexable::closest(hexable::Mat3d{{{NAN, 0, 0}, {0, 1, 0}, {0, 0, 1}}}), hexable::Error);
}
