// Quarter-integer indices print as reduced fractions (core/topology/quarter_index.h).
#include "core/topology/quarter_index.h"

#include <gtest/gtest.h>

TEST(QuarterIndex, QuarterStrings) {
  EXPECT_EQ(hexable::quarter_string(1), "1/4");
  EXPECT_EQ(hexable::quarter_string(-2), "-1/2");
  EXPECT_EQ(hexable::quarter_string(-4), "-1");
  EXPECT_EQ(hexable::quarter_string(-5), "-5/4");
  EXPECT_EQ(hexable::quarter_string(6), "3/2");
  EXPECT_EQ(hexable::quarter_string(0), "0");
}
