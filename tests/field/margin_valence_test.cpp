// margin_valence (core/field/edge_type.h), how the edge types decide a valence from their fast
// twist sum: a valence it returns must be the one that every sum within kFastTwistMargin gives
// (the reference's sum lies there, edge_type.cpp), and near the half-way points between valences
// and the odd multiples of pi it must decline, so that the reference decides. Floors on both
// outcomes, near the half-way points and far from them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/field/edge_type.h"
#include "core/util/random.h"

namespace hexable {
namespace {

// The smallest valence of the residue class at least min_valence (as nearest_valence starts).
int first_candidate(int residue, int min_valence) {
  int v = residue;
  while (v < min_valence) v += 4;
  return v;
}

TEST(MarginValence, A_returned_valence_is_that_of_every_sum_within_the_margin) {
  Rng rng(2029);
  int decided = 0, declined = 0, decided_near = 0;
  for (int k = 0; k < 100000; ++k) {
    const int residue = static_cast<int>(rng.below(4));
    const int min_valence = std::array{1, 2, 4}[rng.below(3)];
    const double base = rng.below(2) ? 2 * M_PI : rng.uniform(M_PI, 8 * M_PI);
    const bool near = rng.below(2);
    double h;
    if (near) {  // within three margins of the half-way point above a candidate v
      const int v = first_candidate(residue, min_valence) + 4 * static_cast<int>(rng.below(3));
      h = (base - (v + 2) * M_PI / 2) / 2 + rng.uniform(-3, 3) * kFastTwistMargin;
    } else {
      h = rng.uniform(-8, 8);
    }
    const int got = margin_valence(base, h, residue, min_valence);
    if (got < 0) {
      ++declined;
      continue;
    }
    ++decided, decided_near += near;
    for (double t : {-0.999, -0.5, -1e-3, 0.0, 1e-3, 0.5, 0.999})
      ASSERT_EQ(nearest_valence(base - 2 * (h + t * kFastTwistMargin), residue, min_valence), got)
          << base << " " << h << " " << residue << " " << min_valence;
  }
  // Near a half-way point a third of the draws lie within one margin (declined), the others
  // outside (decided); far from them nearly all are decided.
  EXPECT_GE(decided, 60000);
  EXPECT_GE(declined, 15000);
  EXPECT_GE(decided_near, 25000);
}

TEST(MarginValence, Declines_at_the_half_way_points_and_the_odd_multiples_of_pi) {
  for (int residue = 0; residue < 4; ++residue)
    for (int min_valence : {1, 2, 4}) {
      const int v = first_candidate(residue, min_valence);
      // The angle exactly half way between v and v + 4, and just inside the margin of it.
      for (double t : {0.0, 0.9, -0.9}) {
        const double h = (2 * M_PI - (v + 2) * M_PI / 2) / 2 + t * kFastTwistMargin;
        EXPECT_EQ(margin_valence(2 * M_PI, h, residue, min_valence), -1) << residue << " " << t;
      }
      // The angle of v itself, far from both half-way points: decided.
      EXPECT_EQ(margin_valence(v * M_PI / 2 + 0.5, 0.25, residue, min_valence), v) << residue;
    }
  for (double h : {M_PI, -M_PI, 3 * M_PI})
    for (double t : {0.0, 0.9, -0.9}) EXPECT_EQ(margin_valence(2 * M_PI, h + t * kFastTwistMargin, 0, 4), -1) << h;
}

}  // namespace
}  // namespace hexable
