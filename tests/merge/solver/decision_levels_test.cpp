#include "core/merge/solver/decision_levels.h"

#include <gtest/gtest.h>

namespace hexable {
namespace {

TEST(DecisionLevels, Sets_union_deepest_and_removal) {
  DecisionLevels s = DecisionLevels::of(3);
  s |= DecisionLevels::of(70);
  s |= DecisionLevels::of(0);  // the root is no decision
  EXPECT_TRUE(s.has(3));
  EXPECT_TRUE(s.has(70));
  EXPECT_FALSE(s.has(4));
  EXPECT_FALSE(s.has(0));
  EXPECT_EQ(s.deepest(100), 70);
  EXPECT_EQ(s.deepest(50), 50);  // never deeper than the current level
  s.remove(70);
  EXPECT_EQ(s.deepest(100), 3);
  s.remove(3);
  EXPECT_TRUE(s.empty());
  EXPECT_EQ(s.deepest(100), 0);
  const DecisionLevels all = DecisionLevels::up_to(5);
  for (int k = 1; k <= 5; ++k) EXPECT_TRUE(all.has(k));
  EXPECT_FALSE(all.has(6));
}

// Beyond kCap the levels share one bit: the set over-approximates (sound for backjumping) and a
// deep conflict backtracks chronologically.
TEST(DecisionLevels, Deep_levels_saturate_soundly) {
  constexpr int cap = DecisionLevels::kCap;
  DecisionLevels s = DecisionLevels::of(cap + 50);
  EXPECT_TRUE(s.has(cap + 10));
  EXPECT_EQ(s.deepest(cap + 60), cap + 60);
  s.remove(cap + 60);
  EXPECT_TRUE(s.has(cap));  // still stands for the levels from kCap up
  s.remove(cap);
  EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace hexable
