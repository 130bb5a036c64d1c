#include "core/util/rational.h"

#include <gtest/gtest.h>

namespace {

using hexable::Rational;

TEST(Rational, ReducesAndPrints) {
  EXPECT_EQ(Rational(6, -16).str(), "-3/8");
  EXPECT_EQ(Rational(8, 4).str(), "2");
  EXPECT_EQ(Rational(0, 5).str(), "0");
  EXPECT_EQ(Rational(0, 5), Rational(0));
  EXPECT_EQ((Rational(1, 8) + Rational(1, 4)).str(), "3/8");
  EXPECT_EQ((Rational(1, 4) - Rational(3, 4)).str(), "-1/2");
  EXPECT_EQ((Rational(2, 3) * Rational(3, 4)).str(), "1/2");
  EXPECT_TRUE(Rational(-1, 2) < Rational(1, 3));
  EXPECT_THROW(Rational(1, 0), hexable::Error);
  EXPECT_THROW(Rational(INT64_MAX) + Rational(1), hexable::Error);
}

TEST(Rational, SumsOfEighthsAreExact) {
  Rational s;
  for (int i = 0; i < 800; ++i) s += Rational(1, 8);
  EXPECT_EQ(s, Rational(100));
  for (int i = 0; i < 400; ++i) s -= Rational(1, 4);
  EXPECT_TRUE(s.is_zero());
}

}  // namespace
