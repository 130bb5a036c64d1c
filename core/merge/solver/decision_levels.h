// Sets of decision levels for conflict-directed backjumping (Prosser's CBJ) in the chart-merging
// search (face_search.cpp). Every domain restriction records the levels of the decisions it
// follows from; a failed branch then names the decisions that caused it, and the search jumps
// back to the deepest of them instead of trying every value in between (docs/merging.md, "The
// search"). Level 0 is the root (no decision), level k the k-th open branch point.
//
// Fixed width: levels from kCap up share the top bit, which then stands for "some levels from kCap
// up to the current one". That over-approximates the set, which keeps backjumping sound (a jump
// to the current level is a chronological backtrack); it only jumps less beyond depth kCap.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>

namespace hexable {

class DecisionLevels {
 public:
  static constexpr int kCap = 127;

  static DecisionLevels of(int level) {
    DecisionLevels s;
    if (level > 0) s.set(std::min(level, kCap));
    return s;
  }
  // Every level 1..level (a conservative reason: "all decisions so far").
  static DecisionLevels up_to(int level) {
    DecisionLevels s;
    for (int k = 1; k <= std::min(level, kCap); ++k) s.set(k);
    return s;
  }

  DecisionLevels& operator|=(const DecisionLevels& o) {
    w_[0] |= o.w_[0];
    w_[1] |= o.w_[1];
    return *this;
  }
  bool empty() const { return (w_[0] | w_[1]) == 0; }
  bool has(int level) const {
    if (level <= 0) return false;
    const int b = std::min(level, kCap);
    return (w_[b >> 6] >> (b & 63)) & 1u;
  }
  // The deepest level in the set, 0 if none; at most `depth`, the current one.
  int deepest(int depth) const {
    int b = 0;
    if (w_[1]) b = 127 - std::countl_zero(w_[1]);
    else if (w_[0]) b = 63 - std::countl_zero(w_[0]);
    if (b == kCap) b = std::max(kCap, depth);
    return std::min(b, depth);
  }
  // Drops `level`; above kCap the shared top bit still stands for the lower levels it covers.
  void remove(int level) {
    if (level <= 0 || level > kCap) return;
    w_[level >> 6] &= ~(std::uint64_t{1} << (level & 63));
  }

 private:
  void set(int b) { w_[b >> 6] |= std::uint64_t{1} << (b & 63); }
  std::uint64_t w_[2] = {0, 0};
};

}  // namespace hexable
