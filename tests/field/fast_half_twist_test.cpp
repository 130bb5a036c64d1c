// The half twists of the fast twist sum (core/field/twist_lanes.h: a reduction and a truncated
// series instead of an atan2, four at a time) against std::atan2: the bound kHalfTwistError that
// the valence decision's margin relies on, at random angles and magnitudes and at the points where
// the evaluation switches branch (s = 0, w = 0, |s| = w, |s| = tan(pi/8) w and its reciprocal).
#include <gtest/gtest.h>

#include <cmath>

#include "core/field/twist_lanes.h"
#include "core/util/random.h"

// twist_lanes.h is inlined: no 32-byte vector crosses a call (GCC's ABI note does not apply).
#pragma GCC diagnostic ignored "-Wpsabi"

namespace hexable {
namespace {

constexpr double kBound = twist_lanes::kHalfTwistError;

double fast_half_twist(double w, double s) {
  using twist_lanes::Lanes;
  return twist_lanes::half_twist(Lanes{} + w, Lanes{} + s)[0];
}

double error_at(double w, double s) { return std::abs(fast_half_twist(w, s) - std::atan2(s, w)); }

TEST(FastHalfTwist, Within_the_bound_at_random_angles_and_magnitudes) {
  Rng rng(2028);
  double worst = 0;
  int reduced = 0, swapped = 0;
  for (int k = 0; k < 200000; ++k) {
    const double theta = rng.uniform(-M_PI / 2, M_PI / 2);
    const double r = std::ldexp(rng.uniform(0.5, 1), rng.below(140) - 70);
    const double w = std::abs(r * std::cos(theta)), s = r * std::sin(theta);
    const double x = std::min(std::abs(s), w) / std::max(std::abs(s), w);
    reduced += x > 0.4142135623730950;
    swapped += std::abs(s) > w;
    worst = std::max(worst, error_at(w, s));
  }
  EXPECT_LE(worst, kBound);
  // Both reductions exercised: about half the quotients lie above tan(pi/8), half the angles
  // beyond pi/4.
  EXPECT_GE(reduced, 90000);
  EXPECT_GE(swapped, 90000);
}

TEST(FastHalfTwist, Within_the_bound_where_the_evaluation_switches) {
  const double t8 = std::tan(M_PI / 8);
  for (double w : {1e-300, 1e-20, 0.3, 1.0, 7.0, 1e20}) {
    EXPECT_EQ(fast_half_twist(w, 0), 0) << w;
    EXPECT_NEAR(fast_half_twist(0, w), M_PI / 2, kBound) << w;
    EXPECT_NEAR(fast_half_twist(0, -w), -M_PI / 2, kBound) << w;
    for (double q : {t8, 1 / t8, 1.0})
      for (double d : {-1e-15, 0.0, 1e-15})
        for (double sign : {1.0, -1.0}) {
          const double s = sign * w * q * (1 + d);
          EXPECT_LE(error_at(w, s), kBound) << w << " " << s;
        }
  }
}

}  // namespace
}  // namespace hexable
