// The four-lane arithmetic of the fast twist sum of the edge types (core/field/edge_type.cpp):
// the half twists atan2(s, w) of four fan steps at once, without an atan2 call.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/util/rotation.h"

// The helpers below are inlined into their callers, so no 32-byte vector crosses a call and the
// ABI note GCC gives for them in the baseline build does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace hexable::twist_lanes {

// Four fan steps at once, one in each lane: GCC and Clang vector extensions (two SSE2 registers
// on baseline x86-64, one AVX2 register in the AVX2 clones). Each lane performs exactly the
// scalar operations, so the lanes give the bits of the scalar code.
using Lanes = double __attribute__((vector_size(32)));
using LaneMask = decltype(Lanes{} < Lanes{});  // 64-bit integer lanes

inline Lanes abs(const Lanes& x) { return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(x) & INT64_MAX); }
inline Lanes select(const LaneMask& m, const Lanes& a, const Lanes& b) {  // a where m, else b
  return reinterpret_cast<Lanes>((m & reinterpret_cast<LaneMask>(a)) | (~m & reinterpret_cast<LaneMask>(b)));
}

// Four quaternions, one per lane, as their four components' lanes (moves only: the same bits).
inline void transpose(const Quat* const q[4], Lanes out[4]) {
  Lanes a, b, c, d;
  std::memcpy(&a, q[0]->data(), sizeof a), std::memcpy(&b, q[1]->data(), sizeof b);
  std::memcpy(&c, q[2]->data(), sizeof c), std::memcpy(&d, q[3]->data(), sizeof d);
  const Lanes ab0 = __builtin_shufflevector(a, b, 0, 4, 2, 6), ab1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);
  const Lanes cd0 = __builtin_shufflevector(c, d, 0, 4, 2, 6), cd1 = __builtin_shufflevector(c, d, 1, 5, 3, 7);
  out[0] = __builtin_shufflevector(ab0, cd0, 0, 1, 4, 5), out[1] = __builtin_shufflevector(ab1, cd1, 0, 1, 4, 5);
  out[2] = __builtin_shufflevector(ab0, cd0, 2, 3, 6, 7), out[3] = __builtin_shufflevector(ab1, cd1, 2, 3, 6, 7);
}

// (w, s) -> (-w, -s) where w < 0 (not at w == -0, like the scalar test).
inline void make_w_nonnegative(double& w, double& s) {
  if (w < 0) w = -w, s = -s;
}
inline void make_w_nonnegative(Lanes& w, Lanes& s) {
  const LaneMask flip = (w < 0) & INT64_MIN;
  w = reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(w) ^ flip);
  s = reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(s) ^ flip);
}

// atan2(s, w) for w >= 0 (in [-pi/2, pi/2]) in each lane, within kHalfTwistError (not both
// zero). With a = |s|, the quotient x = min(a, w) / max(a, w) in [0, 1] is reduced to
// |y| <= tan(pi/8) by atan(x) = pi/4 + atan((x - 1) / (x + 1)) where x > tan(pi/8), one division
// either way; then atan(y) = y (1 - y^2/3 + y^4/5 - ...) to 8 terms, an alternating series of
// decreasing terms, so the truncation is below |y|^17 / 17 < 1.84e-8; the rounding of the
// quotient, of the series (its terms' magnitudes sum to below 1.1, each partial sum rounded at
// most 4 times) and of the reductions add a few units of 2^-53 (1.1e-16) each. The edge types
// need the sum of a fan's half twists only to within about pi/2 (valences of one residue are
// 2 pi apart in the angle), so 8 terms, not the 16 of a full double, with a margin of
// kFastTwistMargin (edge_type.h) around their decisions.
inline constexpr double kHalfTwistError = 1.9e-8;
[[gnu::always_inline]] inline Lanes half_twist(const Lanes& w, const Lanes& s) {
  constexpr double kTanPi8 = 0.41421356237309503;
  const Lanes a = abs(s);
  const LaneMask swap = a > w;
  const Lanes num = select(swap, w, a), den = select(swap, a, w);
  const LaneMask reduced = num > kTanPi8 * den;
  const Lanes y = select(reduced, num - den, num) / select(reduced, num + den, den);
  const Lanes t = y * y;
  static constexpr std::array<double, 8> kTerm = [] {
    std::array<double, 8> c{};
    for (int k = 0; k < 8; ++k) c[k] = (k % 2 ? -1.0 : 1.0) / (2 * k + 1);
    return c;
  }();
  // Estrin's scheme: a dependency chain of 4 operations instead of Horner's 16.
  const Lanes t2 = t * t;
  const Lanes pair[4] = {kTerm[0] + kTerm[1] * t, kTerm[2] + kTerm[3] * t, kTerm[4] + kTerm[5] * t,
                         kTerm[6] + kTerm[7] * t};
  const Lanes p = (pair[0] + pair[1] * t2) + (pair[2] + pair[3] * t2) * (t2 * t2);
  const Lanes base = select(reduced, Lanes{} + M_PI / 4, Lanes{}) + y * p;
  const Lanes mag = select(swap, M_PI / 2 - base, base);
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(mag) | (reinterpret_cast<LaneMask>(s) & INT64_MIN));
}

}  // namespace hexable::twist_lanes

#pragma GCC diagnostic pop
